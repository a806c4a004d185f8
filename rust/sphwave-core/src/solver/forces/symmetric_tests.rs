//! The symmetric pass (strips of cell columns) against the scalar reference, and the same on
//! every build and thread count, on a small square cluster and on a long shallow one (many
//! strips, few rows, as the product's tanks).

use super::laminar_tests::{with_laminar, with_laminar_and_artificial};
use super::simd::simd_level;
use super::tests::{cluster, eos_of, view_of, with_options, Cluster};
use super::*;
use crate::kernel::{CubicSpline, WendlandC2};

/// A jittered `nx x nz` lattice of spacing `dp` (every `boundary`-th particle a fixed
/// boundary one), random velocities and densities, sorted on cells of side 2h.
pub(super) fn lattice(nx: usize, nz: usize, dp: f64, h: f64, boundary: usize) -> Cluster {
    let mut seed = 987_654_321u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut pos, mut vel, mut rho, mut kind) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for i in 0..nx {
        for j in 0..nz {
            pos.push(Vec2::new(
                (i as f64 + 0.3 * rnd()) * dp,
                (j as f64 + 0.3 * rnd()) * dp,
            ));
            vel.push(Vec2::new(rnd(), rnd()));
            rho.push(1000.0 + 10.0 * rnd());
            kind.push(if pos.len() % boundary == 0 {
                Kind::Fixed
            } else {
                Kind::Fluid
            });
        }
    }
    let n = pos.len();
    let domain = crate::params::Domain {
        x_min: -dp,
        x_max: (nx + 1) as f64 * dp,
        z_min: -dp,
        z_max: (nz + 1) as f64 * dp,
    };
    let mut grid = CellGrid::new(&domain, 2.0 * h);
    grid.build(&pos, &vec![false; n]);
    let perm = grid.perm.clone();
    let p = crate::particles::Particles {
        pos: perm.iter().map(|&k| pos[k as usize]).collect(),
        vel: perm.iter().map(|&k| vel[k as usize]).collect(),
        rho: perm.iter().map(|&k| rho[k as usize]).collect(),
        mass: vec![1000.0 * dp * dp; n],
        kind: perm.iter().map(|&k| kind[k as usize]).collect(),
        ..Default::default()
    };
    Cluster { p, grid }
}

/// The long shallow cluster of the tests at h: 160 x 6 particles at dp = 0.01 (tens of
/// strips over two or three rows of cells).
fn shallow(h: f64) -> Cluster {
    let c = lattice(160, 6, 0.01, h, 7);
    assert!(
        c.grid.ncx >= 10 * c.grid.ncz,
        "{} x {}",
        c.grid.ncx,
        c.grid.ncz
    );
    c
}

/// The square cluster of the tests at h, every seventh particle a boundary one.
fn square(h: f64) -> Cluster {
    let mut c = cluster(0.01, h);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 7 == 0 {
            *kind = Kind::Fixed;
        }
    }
    c
}

/// The symmetric pass of every viscosity / diffusion variant of `K` at h over `c` against
/// the scalar reference, to round-off (rates and viscous time-step limit).
#[allow(clippy::needless_range_loop)]
fn check<K: Kernel>(c: &Cluster, h: f64) {
    let (pr, cs) = eos_of(c);
    let n = c.p.pos.len();
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
        with_laminar_and_artificial(h),
    ] {
        let view = view_of(c, &pr, &cs);
        let (mut a, mut sym) = (Rates::default(), Rates::default());
        a.resize(n);
        sym.resize(n);
        reference::compute_rates(K::new(h), consts, view, n, &mut a);
        compute_rates(K::new(h), consts, view, &mut sym);
        let (acc, drho, dt) = (&sym.acc, &sym.drho, sym.dt_cv);
        let sa = a.acc.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let sd = a.drho.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(sa > 0.0 && sd > 0.0);
        for i in 0..n {
            assert!(
                (acc[i] - a.acc[i]).norm() <= 1e-12 * sa,
                "{i} {:?} {:?}",
                acc[i],
                a.acc[i]
            );
            assert!(
                (drho[i] - a.drho[i]).abs() <= 1e-12 * sd,
                "{i} {} {}",
                drho[i],
                a.drho[i]
            );
        }
        assert!(a.dt_cv.is_finite() && a.dt_cv > 0.0);
        assert!(
            (dt - a.dt_cv).abs() <= 1e-12 * a.dt_cv,
            "dt_cv {dt} {}",
            a.dt_cv
        );
        // with the gravity taken out, the fluid-fluid forces cancel: only the walls push
        let (mut tot, mut scale) = (Vec2::zeros(), 0.0);
        for i in 0..n {
            if c.p.kind[i] == Kind::Fluid {
                let f = (acc[i] + Vec2::new(0.0, consts.gravity)) * c.p.mass[i];
                tot += f;
                scale += f.norm();
            }
        }
        assert!(scale > 0.0 && tot.norm().is_finite());
    }
}

#[test]
fn symmetric_pass_matches_the_scalar_reference() {
    // the paper's h = 1.3 dp (cubic spline), the default's 2.5 dp (Wendland C2)
    check::<CubicSpline>(&square(0.013), 0.013);
    check::<WendlandC2>(&square(0.02), 0.02);
    check::<CubicSpline>(&shallow(0.013), 0.013);
    check::<WendlandC2>(&shallow(0.025), 0.025);
}

/// The symmetric pass of `consts` over cluster `c` with `slip` ([`ForceInputs::slip`]) on
/// instruction set `level` in a pool of `threads` threads: (acc, drho, dt_cv).
fn sym_on<K: Kernel>(
    c: &Cluster,
    consts: PairConstants,
    slip: &[Vec2],
    level: super::simd::Simd,
    threads: usize,
) -> (Vec<Vec2>, Vec<f64>, f64) {
    let (pr, cs) = eos_of(c);
    let view = ForceInputs {
        slip,
        ..view_of(c, &pr, &cs)
    };
    let n = c.p.pos.len();
    let x = consts.extended() || !slip.is_empty();
    let (mut pack, mut fluid) = (Vec::new(), Vec::new());
    fill_pack(&view, &consts, x, &mut pack, &mut fluid);
    let pass = Pass {
        kernel: K::new(consts.h),
        c: consts,
        v: view.cut(),
        pack: &pack,
        fluid: &fluid,
    };
    let (mut acc, mut drho) = (vec![Vec2::zeros(); n], vec![0.0; n]);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a pool");
    let dt = pool.install(|| {
        if !slip.is_empty() {
            super::symmetric::compute::<K, true, true>(level, &pass, n, &mut acc, &mut drho)
        } else if x {
            super::symmetric::compute::<K, true, false>(level, &pass, n, &mut acc, &mut drho)
        } else {
            super::symmetric::compute::<K, false, false>(level, &pass, n, &mut acc, &mut drho)
        }
    });
    (acc, drho, dt)
}

/// Same bits of `K` at h on `c` on the baseline and the AVX2 build, and on 1, 2 and 3
/// threads, for every viscosity / diffusion variant, with and without a slip (one on every
/// boundary particle of `c`, as mDBC's no-slip variant gives).
fn same_everywhere<K: Kernel>(c: &Cluster, h: f64) {
    use super::simd::Simd;
    let avx2 = std::arch::is_x86_feature_detected!("avx2");
    let slip: Vec<Vec2> = (0..c.p.pos.len())
        .map(|k| match c.p.kind[k] {
            Kind::Fluid => Vec2::zeros(),
            _ => Vec2::new(0.3 - c.p.vel[k].y, 0.2 + c.p.vel[k].x),
        })
        .collect();
    let variants = [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
        with_laminar_and_artificial(h),
    ];
    for (consts, slip) in variants
        .iter()
        .flat_map(|&c| [(c, &[][..]), (c, &slip[..])])
    {
        let (a, d, t) = sym_on::<K>(c, consts, slip, Simd::Baseline, 1);
        assert!(t.is_finite() && t > 0.0);
        let mut others = vec![
            sym_on::<K>(c, consts, slip, Simd::Baseline, 2),
            sym_on::<K>(c, consts, slip, Simd::Baseline, 3),
        ];
        if avx2 {
            others.push(sym_on::<K>(c, consts, slip, Simd::Avx2, 1));
            others.push(sym_on::<K>(c, consts, slip, Simd::Avx2, 2));
            others.push(sym_on::<K>(c, consts, slip, Simd::Avx2, 3));
        }
        for (a2, d2, t2) in others {
            assert_eq!(t.to_bits(), t2.to_bits());
            for i in 0..a.len() {
                assert_eq!(a[i].x.to_bits(), a2[i].x.to_bits(), "{i}");
                assert_eq!(a[i].y.to_bits(), a2[i].y.to_bits(), "{i}");
                assert_eq!(d[i].to_bits(), d2[i].to_bits(), "{i}");
            }
        }
    }
}

#[test]
fn symmetric_pass_is_the_same_on_every_build_and_thread_count() {
    let mut c = cluster(0.01, 0.02);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 5 == 0 {
            *kind = Kind::Fixed;
        }
    }
    same_everywhere::<WendlandC2>(&c, 0.02);
    same_everywhere::<CubicSpline>(&square(0.013), 0.013);
}

/// As above on the long shallow cluster (dozens of strips, so that two and three threads
/// really split them), at the default's h = 2.5 dp and the paper's 1.3 dp.
#[test]
fn on_a_long_shallow_cluster_threads_and_builds_do_not_matter() {
    same_everywhere::<WendlandC2>(&shallow(0.025), 0.025);
    same_everywhere::<CubicSpline>(&shallow(0.013), 0.013);
}

/// Each pair is evaluated once and its reaction is the exact opposite: two fluid particles
/// of equal mass, no gravity, get accelerations of opposite sign bit for bit (and a
/// boundary neighbour gets none), whatever the viscous terms.
#[test]
fn the_reaction_is_exactly_opposite() {
    let h = 0.013;
    let domain = crate::params::Domain {
        x_min: -0.1,
        x_max: 0.1,
        z_min: -0.1,
        z_max: 0.1,
    };
    // (0, 0) in cell (3, 3) of 7 x 7 (side 0.2 / 7, numbered x * 7 + z); the other particle
    // in the same cell or cells (4, 3), (4, 4), (3, 4), (4, 2), (2, 4): every offset of the
    // half stencil, from either side
    for (p1, (cx, cz), kind1) in [
        (Vec2::new(0.007, 0.004), (3, 3), Kind::Fluid),
        (Vec2::new(0.018, 0.003), (4, 3), Kind::Fluid),
        (Vec2::new(0.016, 0.016), (4, 4), Kind::Fluid),
        (Vec2::new(0.0, 0.018), (3, 4), Kind::Fluid),
        (Vec2::new(0.016, -0.016), (4, 2), Kind::Fluid),
        (Vec2::new(-0.016, 0.016), (2, 4), Kind::Fluid),
        (Vec2::new(0.018, 0.003), (4, 3), Kind::Fixed),
        (Vec2::new(-0.016, 0.016), (2, 4), Kind::Fixed),
    ] {
        let pos = vec![Vec2::new(0.0, 0.0), p1];
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        grid.build(&pos, &[false, false]);
        let perm = grid.perm.clone();
        let at = |k: u32| perm.iter().position(|&p| p == k).expect("sorted");
        assert_eq!((grid.ncx, grid.ncz), (7, 7));
        assert_eq!(grid.cell_index(at(0)), 24);
        assert_eq!(grid.cell_index(at(1)), cx * 7 + cz);
        let vel = [Vec2::new(0.4, -0.1), Vec2::new(-0.3, 0.2)];
        let kind = [Kind::Fluid, kind1];
        let p = crate::particles::Particles {
            pos: perm.iter().map(|&k| pos[k as usize]).collect(),
            vel: perm.iter().map(|&k| vel[k as usize]).collect(),
            rho: perm.iter().map(|&k| [1003.0, 998.5][k as usize]).collect(),
            mass: vec![0.1; 2],
            kind: perm.iter().map(|&k| kind[k as usize]).collect(),
            ..Default::default()
        };
        let c = super::tests::Cluster { p, grid };
        for consts in [
            PairConstants::plain(h, 0.1, 0.0),
            PairConstants {
                gravity: 0.0,
                ..with_options(h)
            },
            PairConstants {
                gravity: 0.0,
                ..with_laminar_and_artificial(h)
            },
        ] {
            let (a, d, _) = sym_on::<CubicSpline>(&c, consts, &[], simd_level(), 1);
            // the boundary particle (sorted first or second), if any
            let b = usize::from(c.p.kind[1] != Kind::Fluid);
            assert!(d[0] != 0.0 && d[1] != 0.0);
            if kind1 == Kind::Fluid {
                assert!(a[0].norm() > 0.0);
                // exactly (== on floats; a zero component may be -0 on one side)
                assert_eq!(a[0], -a[1]);
            } else {
                assert!(a[1 - b].norm() > 0.0);
                assert_eq!(a[b], Vec2::zeros());
            }
        }
    }
}
