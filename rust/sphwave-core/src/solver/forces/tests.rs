use super::laminar_tests::{with_laminar, with_laminar_and_artificial};
use super::*;
use crate::eos::Tait;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::params::Domain;
use crate::particles::{Kind, Particles};

/// Particles sorted by `grid`.
pub(super) struct Cluster {
    pub(super) p: Particles,
    pub(super) grid: CellGrid,
}

/// A jittered lattice of fluid particles with random velocities and densities, sorted.
pub(super) fn cluster(dp: f64, h: f64) -> Cluster {
    let mut seed = 12345u64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut pos, mut vel, mut rho) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..15 {
        for j in 0..15 {
            pos.push(Vec2::new(
                (i as f64 + 0.3 * rnd()) * dp,
                (j as f64 + 0.3 * rnd()) * dp,
            ));
            vel.push(Vec2::new(rnd(), rnd()));
            rho.push(1000.0 + 10.0 * rnd());
        }
    }
    let n = pos.len();
    let domain = Domain {
        x_min: -dp,
        x_max: 16.0 * dp,
        z_min: -dp,
        z_max: 16.0 * dp,
    };
    let mut grid = CellGrid::new(&domain, 2.0 * h);
    grid.build(&pos, &vec![false; n]);
    let perm = grid.perm.clone();
    let take = |v: &Vec<Vec2>| perm.iter().map(|&k| v[k as usize]).collect::<Vec<_>>();
    let p = Particles {
        pos: take(&pos),
        vel: take(&vel),
        rho: perm.iter().map(|&k| rho[k as usize]).collect(),
        mass: vec![1000.0 * dp * dp; n],
        kind: vec![Kind::Fluid; n],
        ..Particles::default()
    };
    Cluster { p, grid }
}

fn rates_of<K: Kernel>(c: &Cluster, h: f64, alpha: f64) -> Rates {
    let tait = Tait::new(1000.0, 7.0, 20.0);
    let n = c.p.pos.len();
    let pr: Vec<f64> =
        c.p.rho
            .iter()
            .map(|&r| tait.pressure(r) / (r * r))
            .collect();
    let cs: Vec<f64> = c.p.rho.iter().map(|&r| tait.sound_speed(r)).collect();
    let view = view_of(c, &pr, &cs);
    let consts = PairConstants::plain(h, alpha, 0.0);
    let mut out = Rates::default();
    out.resize(n);
    compute_rates(K::new(h), consts, view, &mut out);
    out
}

pub(super) fn view_of<'a>(c: &'a Cluster, pr: &'a [f64], cs: &'a [f64]) -> ForceInputs<'a> {
    ForceInputs {
        particles: c.p.view(),
        eos: Eos::Given {
            p_over_rho2: pr,
            sound: cs,
        },
        grid: &c.grid,
        slip: &[],
    }
}

pub(super) fn eos_of(c: &Cluster) -> (Vec<f64>, Vec<f64>) {
    let tait = Tait::new(1000.0, 7.0, 20.0);
    (
        c.p.rho
            .iter()
            .map(|&r| tait.pressure(r) / (r * r))
            .collect(),
        c.p.rho.iter().map(|&r| tait.sound_speed(r)).collect(),
    )
}

/// The pass (each pair once, one division per pair, lane-wise sums) agrees with the plain
/// scalar formulas to round-off, fluid and boundary particles alike, and so does its viscous
/// time-step limit.
#[test]
fn vectorised_pass_matches_the_scalar_reference() {
    let (dp, h) = (0.01, 0.013);
    let mut c = cluster(dp, h);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 5 == 0 {
            *kind = Kind::Fixed;
        }
    }
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    fn check<K: Kernel>(c: &Cluster, view: ForceInputs<'_>, consts: PairConstants, n: usize) {
        let h = consts.h;
        let (mut fast, mut slow) = (Rates::default(), Rates::default());
        fast.resize(n);
        slow.resize(n);
        compute_rates(K::new(h), consts, view, &mut fast);
        reference::compute_rates(K::new(h), consts, view, n, &mut slow);
        let a_scale = slow.acc.iter().map(|a| a.norm()).fold(0.0, f64::max);
        let d_scale = slow.drho.iter().map(|d| d.abs()).fold(0.0, f64::max);
        assert!(a_scale > 0.0 && d_scale > 0.0);
        for i in 0..n {
            let what = format!("particle {i} ({:?})", c.p.kind[i]);
            assert!(
                (fast.acc[i] - slow.acc[i]).norm() <= 1e-12 * a_scale,
                "{what}: acc {:?} vs {:?}",
                fast.acc[i],
                slow.acc[i]
            );
            assert!(
                (fast.drho[i] - slow.drho[i]).abs() <= 1e-12 * d_scale,
                "{what}: drho {} vs {}",
                fast.drho[i],
                slow.drho[i]
            );
        }
        assert!(slow.dt_cv.is_finite() && slow.dt_cv > 0.0);
        assert!(
            (fast.dt_cv - slow.dt_cv).abs() <= 1e-12 * slow.dt_cv,
            "dt_cv {} vs {}",
            fast.dt_cv,
            slow.dt_cv
        );
    }
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
        with_laminar_and_artificial(h),
    ] {
        check::<CubicSpline>(&c, view_of(&c, &pr, &cs), consts, n);
        check::<WendlandC2>(&c, view_of(&c, &pr, &cs), consts, n);
    }
}

/// The laminar term with laminar_alpha beside it is the sum of the two: its accelerations
/// are the laminar-only ones plus the artificial-only ones less the inviscid ones (to
/// round-off), the continuity and time-step terms unchanged, and the artificial part is
/// not zero (a laminar_alpha that did nothing would fail).
#[test]
fn laminar_alpha_adds_the_artificial_term() {
    let (dp, h) = (0.01, 0.013);
    let mut c = cluster(dp, h);
    c.p.kind[3] = Kind::Fixed;
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    let run = |consts: PairConstants| {
        let mut out = Rates::default();
        out.resize(n);
        compute_rates(WendlandC2::new(h), consts, view_of(&c, &pr, &cs), &mut out);
        out
    };
    let both = run(with_laminar_and_artificial(h));
    let laminar = run(with_laminar(h));
    // the artificial term alone, on the options path (alpha_b != alpha), and no viscosity
    let artificial = run(PairConstants {
        alpha: 0.1,
        alpha_boundary: 0.03,
        ..PairConstants::plain(h, 0.1, 9.81)
    });
    let inviscid = run(PairConstants::plain(h, 0.0, 9.81));
    let scale = both.acc.iter().map(|a| a.norm()).fold(0.0, f64::max);
    let mut art_max: f64 = 0.0;
    for i in 0..n {
        let sum = laminar.acc[i] + artificial.acc[i] - inviscid.acc[i];
        assert!(
            (both.acc[i] - sum).norm() <= 1e-12 * scale,
            "{i}: {:?} vs {sum:?}",
            both.acc[i]
        );
        assert_eq!(both.drho[i], laminar.drho[i]);
        art_max = art_max.max((artificial.acc[i] - inviscid.acc[i]).norm());
    }
    assert_eq!(both.dt_cv, laminar.dt_cv);
    assert!(art_max > 1e-6 * scale, "{art_max} vs {scale}");
}

/// Both options on: boundary pairs with a third of alpha, delta = 0.1.
pub(super) fn with_options(h: f64) -> PairConstants {
    PairConstants {
        alpha_boundary: 0.03,
        diffusion: DensityDiffusion::new(0.1, h, 20.0, 1000.0, 7.0, 9.81),
        ..PairConstants::plain(h, 0.1, 9.81)
    }
}

/// The density diffusion moves density between fluid particles without creating any:
/// sum_i m_i D_i = 0; and it smooths: the densest particle loses density to its
/// neighbours. Boundary particles take no part.
#[test]
fn density_diffusion_conserves_and_smooths() {
    let (dp, h) = (0.01, 0.013);
    let mut c = cluster(dp, h);
    c.p.kind[7] = Kind::Fixed;
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    let plain = PairConstants::plain(h, 0.1, 0.0);
    let diffusing = PairConstants {
        diffusion: DensityDiffusion::new(0.1, h, 20.0, 1000.0, 7.0, 0.0),
        ..plain
    };
    let (mut a, mut b) = (Rates::default(), Rates::default());
    a.resize(n);
    b.resize(n);
    compute_rates(CubicSpline::new(h), plain, view_of(&c, &pr, &cs), &mut a);
    compute_rates(
        CubicSpline::new(h),
        diffusing,
        view_of(&c, &pr, &cs),
        &mut b,
    );
    let d: Vec<f64> = (0..n).map(|i| b.drho[i] - a.drho[i]).collect();
    let net: f64 = (0..n).map(|i| c.p.mass[i] * d[i]).sum();
    let scale: f64 = (0..n).map(|i| (c.p.mass[i] * d[i]).abs()).sum();
    assert!(scale > 0.0);
    assert!(net.abs() < 1e-12 * scale, "net {net} vs scale {scale}");
    assert_eq!(d[7], 0.0, "a boundary particle gets no diffusion");
    let densest = (0..n)
        .filter(|&i| c.p.kind[i] == Kind::Fluid)
        .max_by(|&i, &j| c.p.rho[i].total_cmp(&c.p.rho[j]))
        .unwrap_or(0);
    assert!(d[densest] < 0.0, "the densest particle loses density");
    assert_eq!(a.acc, b.acc, "the diffusion touches density only");
}

/// More neighbours than one buffer holds (a compressed clump): the flush keeps every
/// pair, against the scalar reference.
#[test]
fn buffer_flush_keeps_every_neighbour() {
    let (dp, h) = (0.004, 0.013);
    let c = cluster(dp, h);
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    let consts = PairConstants::plain(h, 0.1, 0.0);
    let view = view_of(&c, &pr, &cs);
    let (mut fast, mut slow) = (Rates::default(), Rates::default());
    fast.resize(n);
    slow.resize(n);
    compute_rates(CubicSpline::new(h), consts, view, &mut fast);
    reference::compute_rates(CubicSpline::new(h), consts, view, n, &mut slow);
    let scale = slow.drho.iter().map(|d| d.abs()).fold(0.0, f64::max);
    for i in 0..n {
        assert!((fast.drho[i] - slow.drho[i]).abs() <= 1e-12 * scale);
    }
}

/// Pairwise antisymmetric forces: total momentum change is zero, with viscosity too.
#[test]
fn momentum_is_conserved_pairwise() {
    let (dp, h) = (0.01, 0.013);
    let c = cluster(dp, h);
    for alpha in [0.0, 0.1] {
        for r in [
            rates_of::<CubicSpline>(&c, h, alpha),
            rates_of::<WendlandC2>(&c, h, alpha),
        ] {
            let total: Vec2 = r.acc.iter().zip(&c.p.mass).map(|(a, m)| a * *m).sum();
            let scale: f64 = r.acc.iter().zip(&c.p.mass).map(|(a, m)| a.norm() * m).sum();
            assert!(scale > 0.0);
            assert!(
                total.norm() < 1e-12 * scale,
                "net force {total:?} vs scale {scale}"
            );
        }
    }
}

/// Continuity against a direct double loop over all pairs.
#[test]
fn continuity_matches_a_brute_force_sum() {
    let (dp, h) = (0.01, 0.013);
    let c = cluster(dp, h);
    let r = rates_of::<CubicSpline>(&c, h, 0.0);
    let k = CubicSpline::new(h);
    for i in 0..c.p.pos.len() {
        let mut d = 0.0;
        for j in 0..c.p.pos.len() {
            let dx = c.p.pos[i] - c.p.pos[j];
            let f = k.grad_factor(dx.norm());
            d += c.p.mass[j] * (c.p.vel[i] - c.p.vel[j]).dot(&dx) * f;
        }
        assert!(
            (d - r.drho[i]).abs() < 1e-9 * (1.0 + d.abs()),
            "{i}: {d} vs {}",
            r.drho[i]
        );
    }
}

/// Two particles approaching each other: density rises, they push apart, viscosity adds.
#[test]
fn approaching_pair_compresses_and_repels() {
    let (dp, h) = (0.01, 0.013);
    let domain = Domain {
        x_min: -0.1,
        x_max: 0.1,
        z_min: -0.1,
        z_max: 0.1,
    };
    let pos = vec![Vec2::new(0.0, 0.0), Vec2::new(dp, 0.0)];
    let mut grid = CellGrid::new(&domain, 2.0 * h);
    grid.build(&pos, &[false, false]);
    let p = Particles {
        pos: grid.perm.iter().map(|&k| pos[k as usize]).collect(),
        vel: vec![Vec2::new(0.5, 0.0), Vec2::new(-0.5, 0.0)],
        rho: vec![1001.0; 2],
        mass: vec![0.1; 2],
        kind: vec![Kind::Fluid; 2],
        ..Particles::default()
    };
    let c = Cluster { p, grid };
    // make velocities point at each other whatever the sorted order
    let mut c = c;
    if c.p.pos[0].x > c.p.pos[1].x {
        c.p.vel.swap(0, 1);
    }
    let no_visc = rates_of::<CubicSpline>(&c, h, 0.0);
    let visc = rates_of::<CubicSpline>(&c, h, 0.1);
    assert!(no_visc.drho[0] > 0.0 && no_visc.drho[1] > 0.0);
    let left = if c.p.pos[0].x < c.p.pos[1].x { 0 } else { 1 };
    assert!(
        no_visc.acc[left].x < 0.0,
        "pressure pushes the left one left"
    );
    assert!(
        visc.acc[left].x < no_visc.acc[left].x,
        "viscosity resists approach"
    );
    // the approach shortens the viscous time-step limit below h / c
    let c = Tait::new(1000.0, 7.0, 20.0).sound_speed(1001.0);
    assert!(no_visc.dt_cv < h / c, "{} vs {}", no_visc.dt_cv, h / c);
}

/// Particles sorted after the last range (here excluded ones, in the outside cell, within
/// the support of the last cell's particles) are never taken for neighbours: the pass
/// reads candidates four at a time, past the end of a range, and must mask those off.
#[test]
fn candidates_past_the_last_range_are_left_out() {
    let (dp, h) = (0.01, 0.013);
    let base = cluster(dp, h);
    let n = base.p.pos.len();
    for excluded in 1..=7 {
        let mut exclude = vec![false; n];
        // the last particles of the sort lie in the last cell
        exclude[n - excluded..].iter_mut().for_each(|e| *e = true);
        let mut c = Cluster {
            p: base.p.clone(),
            grid: base.grid.clone(),
        };
        c.p.kind[n - excluded - 1] = Kind::Fixed;
        c.grid.build(&c.p.pos, &exclude);
        let perm = c.grid.perm.clone();
        let take = |v: &Vec<Vec2>| perm.iter().map(|&k| v[k as usize]).collect::<Vec<_>>();
        c.p.pos = take(&c.p.pos);
        c.p.vel = take(&c.p.vel);
        c.p.rho = perm.iter().map(|&k| c.p.rho[k as usize]).collect();
        c.p.kind = perm.iter().map(|&k| c.p.kind[k as usize]).collect();
        let inside = c.grid.n_inside();
        assert_eq!(inside, n - excluded);
        let (pr, cs) = eos_of(&c);
        let view = view_of(&c, &pr, &cs);
        for consts in [PairConstants::plain(h, 0.1, 9.81), with_laminar(h)] {
            let (mut fast, mut slow) = (Rates::default(), Rates::default());
            fast.resize(n);
            slow.resize(n);
            compute_rates(CubicSpline::new(h), consts, view, &mut fast);
            reference::compute_rates(CubicSpline::new(h), consts, view, inside, &mut slow);
            let scale = slow.drho.iter().map(|d| d.abs()).fold(0.0, f64::max);
            for i in 0..inside {
                let d = (fast.drho[i] - slow.drho[i]).abs();
                assert!(d <= 1e-12 * scale, "{excluded} out, particle {i}: {d}");
            }
        }
    }
}
