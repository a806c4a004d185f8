//! The ghost-node sums in their plain scalar form (tests only): each fluid neighbour summed
//! in turn, with the kernel's own `w` and `grad_factor`, then the fast pass's own solution
//! (`ghost::solve`, tested on its own in `tests`). The fast pass's sums (`ghost`) must agree
//! with these (`fast_tests`).

use super::*;

/// Which branch of the module doc gave a boundary particle its values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Branch {
    /// No fluid neighbour: rho0 and the wall's velocity.
    NoFluid,
    /// The first-order (kernel-corrected) solution.
    FirstOrder,
    /// The Shepard fallback (|det A| < DET_MIN).
    Shepard,
}

/// The ghost-node values of boundary particle `b`: (rho_b, v_b).
pub(super) fn ghost<K: Kernel>(
    kernel: &K,
    v: &ParticleView<'_>,
    walls: &Walls<'_>,
    grid: &CellGrid,
    b: usize,
) -> (f64, Vec2, Branch) {
    let rb = v.pos[b];
    let vw = v.vel[b];
    let rg = rb + walls.normal[b] * (2.0 * walls.dist[b]);
    let s2 = kernel.support() * kernel.support();
    // a: the matrix, row-major; m: sum m [W, Gx, Gz]; u, w: sum V v [W, Gx, Gz]
    let mut s = ghost::Sums::default();
    for (lo, hi) in grid.ranges_around(&rg) {
        for j in lo..hi {
            if v.kind[j] != Kind::Fluid {
                continue;
            }
            let dx = v.pos[j].x - rg.x;
            let dz = v.pos[j].y - rg.y;
            let r2 = dx * dx + dz * dz;
            if r2 >= s2 {
                continue;
            }
            s.count += 1;
            let r = r2.sqrt();
            let wk = kernel.w(r);
            let f = kernel.grad_factor(r);
            let row = [wk, -dx * f, -dz * f];
            let vol = v.mass[j] / v.rho[j];
            for (k, &e) in row.iter().enumerate() {
                let ve = vol * e;
                s.a[3 * k] += ve;
                s.a[3 * k + 1] += ve * dx;
                s.a[3 * k + 2] += ve * dz;
                s.m[k] += v.mass[j] * e;
                s.u[k] += ve * v.vel[j].x;
                s.w[k] += ve * v.vel[j].y;
            }
        }
    }
    let branch = if s.count == 0 {
        Branch::NoFluid
    } else if ghost::first_column_cofactors(&s.a).1.abs() >= DET_MIN {
        Branch::FirstOrder
    } else {
        Branch::Shepard
    };
    let (rho_b, vb) = ghost::solve(&s, rb, rg, vw, walls);
    (rho_b, vb, branch)
}
