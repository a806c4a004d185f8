//! The ghost-node pass in its plain scalar form (tests only): each fluid neighbour summed
//! in turn, with the kernel's own `w` and `grad_factor`. The fast pass (`ghost`) must agree
//! with it (`fast_tests`).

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
    let mut a = [0.0f64; 9];
    let (mut m, mut u, mut w) = ([0.0f64; 3], [0.0f64; 3], [0.0f64; 3]);
    let mut count = 0usize;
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
            count += 1;
            let r = r2.sqrt();
            let wk = kernel.w(r);
            let f = kernel.grad_factor(r);
            let row = [wk, -dx * f, -dz * f];
            let vol = v.mass[j] / v.rho[j];
            for (k, &e) in row.iter().enumerate() {
                let ve = vol * e;
                a[3 * k] += ve;
                a[3 * k + 1] += ve * dx;
                a[3 * k + 2] += ve * dz;
                m[k] += v.mass[j] * e;
                u[k] += ve * v.vel[j].x;
                w[k] += ve * v.vel[j].y;
            }
        }
    }
    if count == 0 {
        return (walls.rho0, vw, Branch::NoFluid);
    }
    // cofactors of A's first column, then det A = sum_k a[3k] c[k]; row 0 of A^-1 = c / det
    let c0 = a[4] * a[8] - a[5] * a[7];
    let c1 = a[2] * a[7] - a[1] * a[8];
    let c2 = a[1] * a[5] - a[2] * a[4];
    let det = a[0] * c0 + a[3] * c1 + a[6] * c2;
    let first_order = det.abs() >= DET_MIN;
    let (rho_b, vg) = if first_order {
        let inv = 1.0 / det;
        // rows 1 and 2 of A^-1 (the gradient) from the remaining cofactors
        let r1 = [
            a[5] * a[6] - a[3] * a[8],
            a[0] * a[8] - a[2] * a[6],
            a[2] * a[3] - a[0] * a[5],
        ];
        let r2 = [
            a[3] * a[7] - a[4] * a[6],
            a[1] * a[6] - a[0] * a[7],
            a[0] * a[4] - a[1] * a[3],
        ];
        let dot = |r: [f64; 3], b: [f64; 3]| (r[0] * b[0] + r[1] * b[1]) + r[2] * b[2];
        let row0 = [c0, c1, c2];
        let rho_g = dot(row0, m) * inv;
        let grad = Vec2::new(dot(r1, m) * inv, dot(r2, m) * inv);
        let vg = Vec2::new(dot(row0, u) * inv, dot(row0, w) * inv);
        (rho_g + (rb - rg).dot(&grad), vg)
    } else {
        // Shepard: sum m W / sum V W, and the velocity normalised alike; the density
        // extrapolated to r_b with the hydrostatic gradient
        let inv = 1.0 / a[0];
        let rho_g = m[0] * inv;
        let c = walls.tait.sound_speed(rho_g);
        let drho_dz = -rho_g * walls.gravity / (c * c);
        (
            rho_g + (rb.y - rg.y) * drho_dz,
            Vec2::new(u[0] * inv, w[0] * inv),
        )
    };
    let vb = if walls.no_slip { vw * 2.0 - vg } else { vw };
    let branch = if first_order {
        Branch::FirstOrder
    } else {
        Branch::Shepard
    };
    (rho_b.max(walls.rho0), vb, branch)
}
