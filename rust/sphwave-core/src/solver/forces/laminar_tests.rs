//! Tests of the laminar viscosity (Lo & Shao 2002) of the force pass: analytic viscous
//! accelerations of a linear and a parabolic shear on a lattice, pairwise momentum
//! conservation and the vectorised pass against the scalar reference.

use super::*;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::params::Domain;
use crate::particles::{Kind, Particles};

/// Laminar viscosity nu = 1e-3 m2/s, boundary pairs with a third of it, delta off, no
/// artificial term beside it (laminar_alpha 0).
pub(super) fn with_laminar(h: f64) -> PairConstants {
    PairConstants {
        laminar: true,
        nu: 1e-3,
        nu_boundary: 1e-3 / 3.0,
        ..PairConstants::plain(h, 0.0, 9.81)
    }
}

/// [`with_laminar`] with an artificial term beside it (laminar_alpha): alpha 0.1, boundary
/// pairs 0.03.
pub(super) fn with_laminar_and_artificial(h: f64) -> PairConstants {
    PairConstants {
        alpha: 0.1,
        alpha_boundary: 0.03,
        ..with_laminar(h)
    }
}

/// A square lattice of n x n fluid particles at spacing dp with velocity `u(x, z)`, sorted,
/// uniform density rho0 = 1000, no pressure; returns the particles, grid and rates.
fn shear_rates<K: Kernel>(
    n: usize,
    dp: f64,
    h: f64,
    u: impl Fn(f64, f64) -> Vec2,
    c: PairConstants,
) -> (Particles, Rates) {
    let mut pos = Vec::new();
    for i in 0..n {
        for j in 0..n {
            pos.push(Vec2::new(i as f64 * dp, j as f64 * dp));
        }
    }
    let m = pos.len();
    let edge = n as f64 * dp;
    let domain = Domain {
        x_min: -dp,
        x_max: edge,
        z_min: -dp,
        z_max: edge,
    };
    let mut grid = CellGrid::new(&domain, 2.0 * h);
    grid.build(&pos, &vec![false; m]);
    let sorted: Vec<Vec2> = grid.perm.iter().map(|&k| pos[k as usize]).collect();
    let p = Particles {
        vel: sorted.iter().map(|r| u(r.x, r.y)).collect(),
        pos: sorted,
        rho: vec![1000.0; m],
        mass: vec![1000.0 * dp * dp; m],
        kind: vec![Kind::Fluid; m],
        ..Particles::default()
    };
    let zeros = vec![0.0; m];
    let view = ForceInputs {
        particles: p.view(),
        eos: Eos::Given {
            p_over_rho2: &zeros,
            sound: &zeros,
        },
        grid: &grid,
        slip: &[],
    };
    let mut out = Rates::default();
    out.resize(m);
    compute_rates(
        K::new(h),
        PairConstants { gravity: 0.0, ..c },
        view,
        &mut out,
    );
    (p, out)
}

/// Interior particles of the lattice: more than one support (2h) from every edge.
fn interior(p: &Particles, n: usize, dp: f64, h: f64) -> Vec<usize> {
    let (lo, hi) = (2.0 * h + 0.5 * dp, (n - 1) as f64 * dp - 2.0 * h - 0.5 * dp);
    (0..p.pos.len())
        .filter(|&i| {
            let r = p.pos[i];
            r.x > lo && r.x < hi && r.y > lo && r.y < hi
        })
        .collect()
}

/// A linear shear u = (gamma z, 0) has no viscous stress divergence: the interior
/// acceleration vanishes (to round-off, against the size of one pair's term).
#[test]
fn linear_shear_has_no_viscous_acceleration() {
    let (n, dp) = (20, 0.01);
    for coef_h in [1.3, 2.0] {
        let h = coef_h * dp;
        let c = with_laminar(h);
        let gamma = 3.0;
        let (p, r) = shear_rates::<CubicSpline>(n, dp, h, |_, z| Vec2::new(gamma * z, 0.0), c);
        let inner = interior(&p, n, dp, h);
        assert!(inner.len() > 20);
        let pair_scale = c.nu * gamma / h;
        for &i in &inner {
            assert!(r.acc[i].norm() < 1e-9 * pair_scale, "{:?}", r.acc[i]);
        }
        // the edges do feel it: the test can see a non-zero term
        let edge_max = r.acc.iter().map(|a| a.norm()).fold(0.0, f64::max);
        assert!(edge_max > 0.1 * pair_scale, "{edge_max}");
    }
}

/// A parabolic profile u = (z^2, 0) gives nu d2u/dz2 = 2 nu in the interior, within 3 %
/// (cubic spline at h = 1.3 and 2 dp, Wendland C2 at 2 dp).
#[test]
fn parabolic_shear_gives_the_laplacian() {
    let (n, dp) = (20, 0.01);
    for coef_h in [1.3, 2.0] {
        let h = coef_h * dp;
        let c = with_laminar(h);
        let z0 = 0.1; // a profile off-centre: u_z varies across the lattice
        let u = |_: f64, z: f64| Vec2::new((z - z0) * (z - z0), 0.0);
        let mut runs = vec![("cubic", shear_rates::<CubicSpline>(n, dp, h, u, c))];
        if coef_h >= 2.0 {
            // Wendland C2 at h = 1.3 dp has too few neighbours (4 % off; formulation.md, "Kernels")
            runs.push(("wendland", shear_rates::<WendlandC2>(n, dp, h, u, c)));
        }
        for (name, (p, r)) in runs {
            let expected = 2.0 * c.nu;
            for &i in &interior(&p, n, dp, h) {
                let a = r.acc[i];
                assert!(
                    (a.x - expected).abs() < 0.03 * expected && a.y.abs() < 1e-9 * expected,
                    "{name}, coef_h {coef_h}: {a:?} vs {expected}"
                );
            }
        }
    }
}

/// The laminar force is antisymmetric pair by pair: sum_i m_i a_i = 0 over the fluid.
#[test]
fn laminar_viscosity_conserves_momentum() {
    let (n, dp, h) = (12, 0.01, 0.013);
    let mut seed = 99u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let noise: Vec<Vec2> = (0..n * n).map(|_| Vec2::new(rnd(), rnd())).collect();
    let field = |x: f64, z: f64| {
        let k = ((x / dp).round() as usize) * n + (z / dp).round() as usize;
        noise[k.min(n * n - 1)]
    };
    let (p, r) = shear_rates::<WendlandC2>(n, dp, h, field, with_laminar(h));
    let total: Vec2 = r.acc.iter().zip(&p.mass).map(|(a, m)| a * *m).sum();
    let scale: f64 = r.acc.iter().zip(&p.mass).map(|(a, m)| a.norm() * m).sum();
    assert!(scale > 0.0);
    assert!(total.norm() < 1e-12 * scale, "{total:?} vs {scale}");
}
