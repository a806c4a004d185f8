//! Small case builders shared by the integration tests (the user-facing tank geometry lives
//! in the Python package).
#![allow(dead_code)]

use sphwave_core::eos::Tait;
use sphwave_core::params::{Domain, Scheme};
use sphwave_core::{Engine, Kind, ParticleInit, SolverParams, Vec2};

/// A rectangular tank [0, length] x [0, height] with `layers` rows of boundary particles
/// outside it (bed and both side walls), and water filling [0, fill_x] x [0, fill_z].
pub struct Box2d {
    pub length: f64,
    pub height: f64,
    pub fill_x: f64,
    pub fill_z: f64,
    pub dp: f64,
    pub layers: usize,
    pub c0: f64,
}

/// A still water column 0.1 m x 0.1 m at dp = 0.01 m in a 0.3 m box (c0 = 20 m/s).
pub const WATER_COLUMN: Box2d = Box2d {
    length: 0.3,
    height: 0.3,
    fill_x: 0.1,
    fill_z: 0.1,
    dp: 0.01,
    layers: 3,
    c0: 20.0,
};

impl Box2d {
    pub fn build(&self, threads: usize) -> (Engine, ParticleInit) {
        self.build_with(threads, |_| {})
    }

    /// [`Box2d::build`] with the solver parameters changed by `tweak` first.
    pub fn build_with(
        &self,
        threads: usize,
        tweak: impl FnOnce(&mut SolverParams),
    ) -> (Engine, ParticleInit) {
        let (init, params) = self.init_with(threads, tweak);
        let engine = Engine::new(init.clone(), params, Vec::new()).expect("valid test case");
        (engine, init)
    }

    /// The particles and solver parameters [`Box2d::build_with`] builds its engine from.
    pub fn init_with(
        &self,
        threads: usize,
        tweak: impl FnOnce(&mut SolverParams),
    ) -> (ParticleInit, SolverParams) {
        let dp = self.dp;
        let mut params = SolverParams {
            dp,
            h: 1.3 * dp,
            c0: self.c0,
            alpha: 0.02,
            threads,
            domain: Domain {
                x_min: -(self.layers as f64 + 1.0) * dp,
                x_max: self.length + (self.layers as f64 + 1.0) * dp,
                z_min: -(self.layers as f64 + 1.0) * dp,
                z_max: self.height * 1.5,
            },
            ..SolverParams::for_scheme(Scheme::Paper)
        };
        tweak(&mut params);
        let tait = Tait::new(params.rho0, params.gamma, params.c0);
        let g = params.gravity;
        let mut init = ParticleInit::default();
        let mut push = |x: f64, z: f64, kind: Kind| {
            let depth = (self.fill_z - z).max(0.0);
            init.pos.push(Vec2::new(x, z));
            init.vel.push(Vec2::zeros());
            init.mass.push(params.rho0 * dp * dp);
            init.rho.push(tait.hydrostatic_density(depth, g));
            init.kind.push(kind);
            init.group.push(0);
        };
        let nx = (self.fill_x / dp).round() as usize;
        let nz = (self.fill_z / dp).round() as usize;
        for i in 0..nx {
            for j in 0..nz {
                push((i as f64 + 0.5) * dp, (j as f64 + 0.5) * dp, Kind::Fluid);
            }
        }
        let nwall_x = (self.length / dp).round() as usize;
        let nwall_z = (self.height / dp).round() as usize;
        for l in 0..self.layers {
            let off = (l as f64 + 0.5) * dp;
            // bed, spanning under the walls too
            let extra = self.layers;
            for i in 0..(nwall_x + 2 * extra) {
                let x = (i as f64 + 0.5) * dp - extra as f64 * dp;
                push(x, -off, Kind::Fixed);
            }
            for j in 0..nwall_z {
                let z = (j as f64 + 0.5) * dp;
                push(-off, z, Kind::Fixed);
                push(self.length + off, z, Kind::Fixed);
            }
        }
        (init, params)
    }
}

/// Fluid particle indices of `init`.
pub fn fluid_indices(init: &ParticleInit) -> Vec<usize> {
    (0..init.kind.len())
        .filter(|&i| init.kind[i] == Kind::Fluid)
        .collect()
}

/// The first sloshing mode's velocity field (potential flow phi = A cos(k x) cosh(k z),
/// k = pi / L, the bed at z = 0), scaled to a peak speed `u_max` (m/s): smooth and
/// divergence-free, so the flow it starts is smooth.
pub fn slosh(engine: &mut Engine, length: f64, depth: f64, u_max: f64) {
    let k = std::f64::consts::PI / length;
    let scale = u_max / (k * depth).cosh();
    let mut s = engine.state();
    for i in 0..s.kind.len() {
        if s.kind[i] == Kind::Fluid as u8 {
            let p = s.pos[i];
            s.vel[i] = Vec2::new(
                -scale * (k * p.x).sin() * (k * p.y).cosh(),
                scale * (k * p.x).cos() * (k * p.y).sinh(),
            );
        }
    }
    engine.set_state(s).expect("same case");
}
