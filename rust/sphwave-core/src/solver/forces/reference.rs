//! The plain scalar form of the force pass, one pair at a time, the formulas of
//! docs/formulation.md ("Continuity", "Momentum", "Artificial viscosity", "Density
//! diffusion") as written: the reference the vectorised pass is tested against.

use super::{ForceInputs, PairConstants, Rates};
use crate::kernel::Kernel;
use crate::particles::Kind;
use crate::Vec2;

pub fn compute_rates<K: Kernel>(
    kernel: K,
    c: PairConstants,
    view: ForceInputs<'_>,
    n_active: usize,
    out: &mut Rates,
) {
    let support2 = kernel.support() * kernel.support();
    for i in 0..n_active {
        let (a, d, m) = if view.particles.kind[i] == Kind::Fluid {
            fluid_particle(&kernel, &c, &view, i, support2)
        } else {
            boundary_particle(&kernel, &c, &view, i, support2)
        };
        out.acc[i] = a;
        out.drho[i] = d;
        out.mu_max[i] = m;
    }
}

#[inline(always)]
fn fluid_particle<K: Kernel>(
    kernel: &K,
    c: &PairConstants,
    v: &ForceInputs<'_>,
    i: usize,
    support2: f64,
) -> (Vec2, f64, f64) {
    let (ri, vi, rhoi, pri, ci) = (
        v.particles.pos[i],
        v.particles.vel[i],
        v.particles.rho[i],
        v.p_over_rho2[i],
        v.sound[i],
    );
    let mut ax = 0.0;
    let mut az = 0.0;
    let mut drho = 0.0;
    let mut ddt = 0.0;
    let mut mu_max: f64 = 0.0;
    for (a, b) in v.grid.neighbour_ranges(v.grid.cell[i]) {
        for j in a..b {
            let dx = ri.x - v.particles.pos[j].x;
            let dz = ri.y - v.particles.pos[j].y;
            let r2 = dx * dx + dz * dz;
            if r2 >= support2 {
                continue;
            }
            let f = kernel.grad_factor(r2.sqrt());
            let dvx = vi.x - v.particles.vel[j].x;
            let dvz = vi.y - v.particles.vel[j].y;
            let vdotr = dvx * dx + dvz * dz;
            let mj = v.particles.mass[j];
            drho += mj * vdotr * f;
            let mu = c.h * vdotr / (r2 + c.eta2);
            mu_max = mu_max.max(mu.abs());
            let fluid_j = v.particles.kind[j] == Kind::Fluid;
            let alpha = if fluid_j { c.alpha } else { c.alpha_boundary };
            let visc = if vdotr < 0.0 {
                -alpha * 0.5 * (ci + v.sound[j]) * mu / (0.5 * (rhoi + v.particles.rho[j]))
            } else {
                0.0
            };
            if fluid_j && c.diffusion.is_on() {
                ddt += c.diffusion.pair(rhoi, v.particles.rho[j], dz, f, mj);
            }
            let s = mj * (pri + v.p_over_rho2[j] + visc) * f;
            ax -= s * dx;
            az -= s * dz;
        }
    }
    (
        Vec2::new(ax, az - c.gravity),
        drho + c.diffusion.coef * ddt,
        mu_max,
    )
}

#[inline(always)]
fn boundary_particle<K: Kernel>(
    kernel: &K,
    c: &PairConstants,
    v: &ForceInputs<'_>,
    i: usize,
    support2: f64,
) -> (Vec2, f64, f64) {
    let (ri, vi) = (v.particles.pos[i], v.particles.vel[i]);
    let mut drho = 0.0;
    let mut mu_max: f64 = 0.0;
    for (a, b) in v.grid.neighbour_ranges(v.grid.cell[i]) {
        for j in a..b {
            if v.particles.kind[j] != Kind::Fluid {
                continue;
            }
            let dx = ri.x - v.particles.pos[j].x;
            let dz = ri.y - v.particles.pos[j].y;
            let r2 = dx * dx + dz * dz;
            if r2 >= support2 {
                continue;
            }
            let f = kernel.grad_factor(r2.sqrt());
            let vdotr = (vi.x - v.particles.vel[j].x) * dx + (vi.y - v.particles.vel[j].y) * dz;
            drho += v.particles.mass[j] * vdotr * f;
            mu_max = mu_max.max((c.h * vdotr / (r2 + c.eta2)).abs());
        }
    }
    (Vec2::zeros(), drho, mu_max)
}
