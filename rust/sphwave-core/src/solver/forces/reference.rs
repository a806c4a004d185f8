//! The plain scalar form of the force pass, one pair at a time, the formulas of
//! docs/formulation.md ("Continuity", "Momentum", "Artificial viscosity", "Density
//! diffusion", "Time step"; Lo & Shao 2002 for the laminar viscosity) as written, each
//! particle summing its own neighbours: the independent reference the symmetric pass (and
//! its one home of the pair formulas, `symmetric_pair`) is tested against.

use super::{ForceInputs, PairConstants, Rates};
use crate::kernel::Kernel;
use crate::particles::Kind;
use crate::solver::timestep::nan_min;
use crate::Vec2;

/// [`super::compute_rates`] (`out.acc`, `out.drho`, `out.dt_cv`), one particle and one pair
/// at a time.
pub fn compute_rates<K: Kernel>(
    kernel: K,
    c: PairConstants,
    view: ForceInputs<'_>,
    n_active: usize,
    out: &mut Rates,
) {
    let mut dt_cv = f64::INFINITY;
    for i in 0..n_active {
        let (a, d, m) = particle_rates(&kernel, &c, &view, i);
        out.acc[i] = a;
        out.drho[i] = d;
        let (_, ci) = view.eos.at(i, view.particles.rho[i]);
        dt_cv = nan_min(dt_cv, c.h / (ci + m));
    }
    out.dt_cv = dt_cv;
}

/// (dv/dt, d rho/dt, max_j |mu_ij|) of particle i: a fluid particle sums over all its
/// neighbours, itself included (its terms vanish); a boundary particle sums continuity and
/// mu over its fluid neighbours.
fn particle_rates<K: Kernel>(
    kernel: &K,
    c: &PairConstants,
    v: &ForceInputs<'_>,
    i: usize,
) -> (Vec2, f64, f64) {
    let p = &v.particles;
    let fluid = p.kind[i] == Kind::Fluid;
    let (ri, vi, rhoi) = (p.pos[i], p.vel[i], p.rho[i]);
    let (pri, ci) = v.eos.at(i, rhoi);
    let support2 = kernel.support() * kernel.support();
    let (mut ax, mut az, mut drho, mut ddt) = (0.0, 0.0, 0.0, 0.0);
    let mut mu_max: f64 = 0.0;
    for (a, b) in v.grid.neighbour_ranges(v.grid.cell_index(i)) {
        for j in a..b {
            let fluid_j = p.kind[j] == Kind::Fluid;
            let dx = ri.x - p.pos[j].x;
            let dz = ri.y - p.pos[j].y;
            let r2 = dx * dx + dz * dz;
            if r2 >= support2 || !(fluid || fluid_j) {
                continue;
            }
            let f = kernel.grad_factor(r2.sqrt());
            let vdotr = (vi.x - p.vel[j].x) * dx + (vi.y - p.vel[j].y) * dz;
            let mj = p.mass[j];
            // continuity reads the velocities less their slips (the wall's under mDBC no-slip)
            let (si, sj) = match v.slip {
                [] => (Vec2::zeros(), Vec2::zeros()),
                s => (s[i], s[j]),
            };
            let (wi, wj) = (vi - si, p.vel[j] - sj);
            drho += mj * ((wi.x - wj.x) * dx + (wi.y - wj.y) * dz) * f;
            let mu = c.h * vdotr / (r2 + c.eta2);
            mu_max = mu_max.max(mu.abs());
            if !fluid {
                continue;
            }
            let alpha = if fluid_j { c.alpha } else { c.alpha_boundary };
            let (dvx, dvz) = (vi.x - p.vel[j].x, vi.y - p.vel[j].y);
            let visc = if c.laminar {
                let nu = if fluid_j { c.nu } else { c.nu_boundary };
                // 4 nu m_j (r . grad W) / ((rho_i + rho_j)(r^2 + eta^2)) v_ij, grad W = f r
                let lam = mj * 4.0 * nu * f * r2 / ((rhoi + p.rho[j]) * (r2 + c.eta2));
                ax += lam * dvx;
                az += lam * dvz;
                if vdotr < 0.0 && !c.laminar_only() {
                    -alpha * 0.5 * (ci + v.eos.at(j, p.rho[j]).1) * mu / (0.5 * (rhoi + p.rho[j]))
                } else {
                    0.0
                }
            } else if vdotr < 0.0 {
                -alpha * 0.5 * (ci + v.eos.at(j, p.rho[j]).1) * mu / (0.5 * (rhoi + p.rho[j]))
            } else {
                0.0
            };
            if fluid_j && c.diffusion.is_on() {
                ddt += c.diffusion.pair(rhoi, p.rho[j], dz, f, mj);
            }
            let s = mj * (pri + v.eos.at(j, p.rho[j]).0 + visc) * f;
            ax -= s * dx;
            az -= s * dz;
        }
    }
    if fluid {
        let acc = Vec2::new(ax, az - c.gravity);
        (acc, drho + c.diffusion.coef * ddt, mu_max)
    } else {
        (Vec2::zeros(), drho, mu_max)
    }
}
