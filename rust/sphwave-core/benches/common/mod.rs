//! Bench cases: a still tank of water at rest in hydrostatic balance, sized to a particle
//! count, with layers of fixed boundary particles along the bed and the side walls (three for
//! the paper's scheme, h = 1.3 dp; five for the default scheme, h = 2.5 dp: enough to fill the
//! kernel's support 2h).
#![allow(dead_code)]

use sphwave_core::eos::Tait;
use sphwave_core::params::{Domain, Scheme};
use sphwave_core::solver::mdbc::{BoundaryKind, WallGeometry};
use sphwave_core::solver::Integrator;
use sphwave_core::{Engine, Kind, ParticleInit, SolverParams, Vec2};

/// Depth of the still tank (m); the tank is twice as long as deep.
pub const DEPTH: f64 = 0.3;
/// A still tank [0, 2 d] x [0, d] of fluid on a `2 nz x nz` lattice, walls up to 1.2 d.
#[derive(Debug, Clone, Copy)]
pub struct StillTank {
    /// Fluid particles across the depth.
    pub nz: usize,
    /// The scheme whose kernel, h / dp, viscosity, filters and integrator the tank runs.
    pub scheme: Scheme,
    /// h / dp in place of the scheme's (None: the scheme's `coef_h`).
    pub coef_h: Option<f64>,
}

impl StillTank {
    /// The tank of the paper's scheme (cubic spline, h = 1.3 dp, symplectic) whose total
    /// particle count (fluid and boundary) is closest to `n`.
    pub fn with_particles(n: usize) -> StillTank {
        StillTank::for_scheme(n, Scheme::Paper)
    }

    /// The tank of `scheme` whose total particle count is closest to `n`.
    pub fn for_scheme(n: usize, scheme: Scheme) -> StillTank {
        StillTank::for_scheme_h(n, scheme, None)
    }

    /// The tank of `scheme` at h = `coef_h` dp (None: the scheme's h) closest to `n`.
    pub fn for_scheme_h(n: usize, scheme: Scheme, coef_h: Option<f64>) -> StillTank {
        let mut best = StillTank {
            nz: 2,
            scheme,
            coef_h,
        };
        for nz in 2..10_000 {
            let t = StillTank { nz, scheme, coef_h };
            if t.count().abs_diff(n) < best.count().abs_diff(n) {
                best = t;
            }
            if t.count() > n {
                break;
            }
        }
        best
    }

    fn nx(&self) -> usize {
        2 * self.nz
    }

    /// Lattice spacing (m).
    pub fn dp(&self) -> f64 {
        DEPTH / self.nz as f64
    }

    /// h / dp: the override or the scheme's.
    pub fn coef_h(&self) -> f64 {
        self.coef_h.unwrap_or(self.scheme.settings().coef_h)
    }

    /// Boundary layers along the bed and walls: the kernel support 2h in spacings.
    pub fn layers(&self) -> usize {
        (2.0 * self.coef_h()).ceil() as usize
    }

    fn wall_rows(&self) -> usize {
        (1.2 * self.nz as f64).round() as usize
    }

    /// Total particle count.
    pub fn count(&self) -> usize {
        let layers = self.layers();
        let fluid = self.nx() * self.nz;
        let bed = layers * (self.nx() + 2 * layers);
        let walls = 2 * layers * self.wall_rows();
        fluid + bed + walls
    }

    /// Solver parameters of the case on `threads` threads.
    pub fn params(&self, threads: usize) -> SolverParams {
        let dp = self.dp();
        let pad = (self.layers() as f64 + 1.0) * dp;
        SolverParams {
            dp,
            h: self.coef_h() * dp,
            c0: 20.0 * (9.81 * DEPTH).sqrt(),
            alpha: 0.02,
            threads,
            domain: Domain {
                x_min: -pad,
                x_max: 2.0 * DEPTH + pad,
                z_min: -pad,
                z_max: 1.5 * DEPTH,
            },
            ..SolverParams::for_scheme(self.scheme)
        }
    }

    /// The initial particles (hydrostatic densities).
    pub fn particles(&self) -> ParticleInit {
        let dp = self.dp();
        let params = self.params(1);
        let tait = Tait::new(params.rho0, params.gamma, params.c0);
        let mut init = ParticleInit::default();
        let mut push = |x: f64, z: f64, kind: Kind| {
            init.pos.push(Vec2::new(x, z));
            init.vel.push(Vec2::zeros());
            init.mass.push(params.rho0 * dp * dp);
            init.rho
                .push(tait.hydrostatic_density((DEPTH - z).max(0.0), params.gravity));
            init.kind.push(kind);
            init.group.push(0);
        };
        for i in 0..self.nx() {
            for j in 0..self.nz {
                push((i as f64 + 0.5) * dp, (j as f64 + 0.5) * dp, Kind::Fluid);
            }
        }
        let length = 2.0 * DEPTH;
        let layers = self.layers();
        for l in 0..layers {
            let off = (l as f64 + 0.5) * dp;
            for i in 0..(self.nx() + 2 * layers) {
                push(
                    (i as f64 + 0.5) * dp - (layers as f64) * dp,
                    -off,
                    Kind::Fixed,
                );
            }
            for j in 0..self.wall_rows() {
                let z = (j as f64 + 0.5) * dp;
                push(-off, z, Kind::Fixed);
                push(length + off, z, Kind::Fixed);
            }
        }
        init
    }

    /// An engine for the case on `threads` threads, with the scheme's integrator.
    pub fn engine(&self, threads: usize) -> Engine {
        self.engine_with(threads, self.scheme.settings().integrator)
    }

    /// An engine for the case on `threads` threads with `integrator`.
    pub fn engine_with(&self, threads: usize, integrator: Integrator) -> Engine {
        self.engine_full(threads, integrator, BoundaryKind::Dbc)
    }

    /// An engine for the case on `threads` threads with the scheme's integrator and the
    /// boundary scheme `boundary` (the walls' geometry from [`StillTank::walls`]).
    pub fn engine_boundary(&self, threads: usize, boundary: BoundaryKind) -> Engine {
        self.engine_full(threads, self.scheme.settings().integrator, boundary)
    }

    fn engine_full(
        &self,
        threads: usize,
        integrator: Integrator,
        boundary: BoundaryKind,
    ) -> Engine {
        let params = SolverParams {
            integrator,
            boundary,
            ..self.params(threads)
        };
        let init = self.particles();
        let walls = self.walls(&init);
        match Engine::with_walls(init, walls, params, Vec::new()) {
            Ok(e) => e,
            Err(e) => panic!("bench case is valid: {e}"),
        }
    }

    /// The walls' geometry of `init` (this tank's particles): each boundary particle's normal
    /// points to the nearest point of the fluid's box [0, 2 d] x [0, inf) and its distance to
    /// the interface is the distance to that point (under the bed's corners, the corner).
    pub fn walls(&self, init: &ParticleInit) -> WallGeometry {
        let length = 2.0 * DEPTH;
        let mut walls = WallGeometry::default();
        for (r, &kind) in init.pos.iter().zip(&init.kind) {
            let nearest = Vec2::new(r.x.clamp(0.0, length), r.y.max(0.0));
            let to = nearest - r;
            let d = to.norm();
            let fluid = kind == Kind::Fluid || d == 0.0;
            walls
                .normal
                .push(if fluid { Vec2::zeros() } else { to / d });
            walls.dist.push(if fluid { 0.0 } else { d });
        }
        walls
    }

    /// `n` gauge positions spread over the tank, with their search floors (m).
    pub fn gauges(&self, n: usize) -> (Vec<f64>, Vec<f64>) {
        let xs = (0..n)
            .map(|g| 2.0 * DEPTH * (g as f64 + 0.5) / n as f64)
            .collect();
        (xs, vec![0.0; n])
    }
}
