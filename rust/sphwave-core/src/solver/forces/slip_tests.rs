//! The slip of mDBC's no-slip variant ([`ForceInputs::slip`]): the boundary particles'
//! mirrored velocity enters the viscous terms only, continuity reads the wall's.

use super::laminar_tests::with_laminar;
use super::tests::{cluster, eos_of, view_of, with_options, Cluster};
use super::*;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::particles::Kind;

/// The cluster with every fifth particle a boundary one, the velocities they carry (the
/// cluster's, standing for the wall's) and mirrored ones unlike them.
fn walled() -> (Cluster, Vec<Vec2>, Vec<Vec2>) {
    let (dp, h) = (0.01, 0.013);
    let mut c = cluster(dp, h);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 5 == 0 {
            *kind = Kind::Fixed;
        }
    }
    let wall = c.p.vel.clone();
    let mirrored = (0..wall.len())
        .map(|k| match c.p.kind[k] {
            Kind::Fluid => wall[k],
            _ => Vec2::new(0.7 - wall[k].y, -0.4 + 2.0 * wall[k].x),
        })
        .collect();
    (c, wall, mirrored)
}

/// The rates of the pass (or of the scalar reference) over `c` with velocities `vel` and
/// `slip` ([`ForceInputs::slip`]).
fn rates<K: Kernel>(
    c: &Cluster,
    consts: PairConstants,
    vel: &[Vec2],
    slip: &[Vec2],
    scalar: bool,
) -> Rates {
    let (pr, cs) = eos_of(c);
    let n = c.p.pos.len();
    let view = view_of(c, &pr, &cs);
    let inputs = ForceInputs {
        particles: ParticleView {
            vel,
            ..view.particles
        },
        slip,
        ..view
    };
    let mut out = Rates::default();
    out.resize(n);
    if scalar {
        reference::compute_rates(K::new(consts.h), consts, inputs, n, &mut out);
    } else {
        compute_rates(K::new(consts.h), consts, inputs, &mut out);
    }
    out
}

fn run<K: Kernel>(c: &Cluster, consts: PairConstants, vel: &[Vec2], slip: &[Vec2]) -> Rates {
    rates::<K>(c, consts, vel, slip, false)
}

fn reference_run<K: Kernel>(
    c: &Cluster,
    consts: PairConstants,
    vel: &[Vec2],
    slip: &[Vec2],
) -> Rates {
    rates::<K>(c, consts, vel, slip, true)
}

fn close(a: &[f64], b: &[f64], what: &str) {
    let scale = b.iter().map(|x| x.abs()).fold(0.0, f64::max);
    assert!(scale > 0.0, "{what}: all zero");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= 1e-12 * scale, "{what} {i}: {x} vs {y}");
    }
}

fn parts(r: &Rates) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    (
        r.acc.iter().map(|a| a.x).collect(),
        r.acc.iter().map(|a| a.y).collect(),
        r.drho.clone(),
    )
}

/// With the mirrored velocities in the records and their slip beside them, continuity is
/// the one of the wall's velocities and the viscous terms are the mirrored ones': the
/// densities' rates equal those of a pass on the wall's velocities, the accelerations those
/// of a pass on the mirrored velocities without a slip, and the two passes differ (the test
/// would pass on a slip that did nothing only if the mirrored velocities changed nothing).
#[test]
fn continuity_reads_the_wall_and_viscosity_the_mirror() {
    let (c, wall, mirrored) = walled();
    let slip: Vec<Vec2> = mirrored.iter().zip(&wall).map(|(m, w)| m - w).collect();
    let h = 0.013;
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
    ] {
        let split = parts(&run::<WendlandC2>(&c, consts, &mirrored, &slip));
        let on_wall = parts(&run::<WendlandC2>(&c, consts, &wall, &[]));
        let on_mirror = parts(&run::<WendlandC2>(&c, consts, &mirrored, &[]));
        close(&split.2, &on_wall.2, "drho against the wall's");
        close(&split.0, &on_mirror.0, "acc x against the mirror's");
        close(&split.1, &on_mirror.1, "acc z against the mirror's");
        let dd = (0..split.2.len())
            .map(|i| (on_mirror.2[i] - on_wall.2[i]).abs())
            .fold(0.0, f64::max);
        let da = (0..split.0.len())
            .map(|i| (on_mirror.0[i] - on_wall.0[i]).abs())
            .fold(0.0, f64::max);
        assert!(
            dd > 1.0 && da > 1e-3,
            "the mirror changes nothing: {dd} {da}"
        );
    }
}

/// The vectorised pass with a slip agrees with the scalar reference's, with both kernels
/// and every viscosity.
#[test]
fn slip_pass_matches_the_scalar_reference() {
    let (c, wall, mirrored) = walled();
    let slip: Vec<Vec2> = mirrored.iter().zip(&wall).map(|(m, w)| m - w).collect();
    let h = 0.013;
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
    ] {
        for (fast, slow) in [
            (
                run::<CubicSpline>(&c, consts, &mirrored, &slip),
                reference_run::<CubicSpline>(&c, consts, &mirrored, &slip),
            ),
            (
                run::<WendlandC2>(&c, consts, &mirrored, &slip),
                reference_run::<WendlandC2>(&c, consts, &mirrored, &slip),
            ),
        ] {
            let (f, s) = (parts(&fast), parts(&slow));
            close(&f.0, &s.0, "acc x");
            close(&f.1, &s.1, "acc z");
            close(&f.2, &s.2, "drho");
            assert!((fast.dt_cv - slow.dt_cv).abs() <= 1e-12 * slow.dt_cv);
        }
    }
}
