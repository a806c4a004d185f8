//! Dam break (water column a x 2a) against Martin & Moyce (1952), and thread-count determinism.

mod common;

use common::{fluid_indices, Box2d};
use sphwave_core::Integrator;

/// Martin, J.C. & Moyce, W.J. (1952), "An experimental study of the collapse of liquid
/// columns on a rigid horizontal plane", Phil. Trans. R. Soc. A 244, 312-324, Table 2
/// (n^2 = 2, a = 2.25 in): surge-front position Z = x_front/a against T = t sqrt(2g/a).
/// The published table, copied unchanged (tests/data/README.md).
const MARTIN_MOYCE_TABLE2: &str =
    include_str!("data/martin_moyce_1952_n2_2_a2.25in_table2_front.csv");

/// (T, Z) rows of a two-column CSV with a header line.
fn table(csv: &str) -> Vec<(f64, f64)> {
    csv.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut cols = l
                .split(',')
                .map(|c| c.trim().parse::<f64>().expect("a number"));
            (cols.next().expect("T"), cols.next().expect("Z"))
        })
        .collect()
}

fn dam_break(a: f64, threads: usize) -> (sphwave_core::Engine, sphwave_core::ParticleInit) {
    dam_break_with(a, threads, Integrator::Symplectic)
}

fn dam_break_with(
    a: f64,
    threads: usize,
    integrator: Integrator,
) -> (sphwave_core::Engine, sphwave_core::ParticleInit) {
    Box2d {
        length: 5.0 * a,
        height: 2.5 * a,
        fill_x: a,
        fill_z: 2.0 * a,
        dp: a / 25.0,
        layers: 3,
        // front speed ~ 2 sqrt(2 g a); c0 at ten times that
        c0: 20.0 * (2.0 * 9.81 * a).sqrt(),
    }
    .build_with(threads, |p| p.integrator = integrator)
}

/// Linear interpolation of the samples (xs increasing) at x, clamped at the ends.
fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let k = xs.partition_point(|&v| v < x).clamp(1, xs.len() - 1);
    let (x0, x1, y0, y1) = (xs[k - 1], xs[k], ys[k - 1], ys[k]);
    y0 + (y1 - y0) * ((x - x0) / (x1 - x0)).clamp(0.0, 1.0)
}

/// The whole front curve, the method of tests/test_dambreak.py: the measured front lags an
/// instantaneous release by a nearly constant time (the experiment's finite release of the
/// column; the lead is a shift of about 0.2 a that does not shrink with resolution, +15 % at
/// T = 1.19 with dp = a/40 as with a/25, as other SPH and mesh codes report). So: the best
/// single time shift s in [0, 0.5] (bounded: s <= 0.3), then the RMS of Z(T - s) - Z_data
/// over every row with T in [0.8, 3] (12 rows), at most 0.05 (Table 2 itself scatters about a
/// straight line over T in [1.4, 3] by an RMS of 0.030, at most 0.060: a tighter bound would
/// test the table's noise); and the front speed dZ/dT over T in [1.4, 3] within 5 % of the
/// table's. Measured at this commit (dp = a/25, a = 0.1 m): shift 0.169, RMS 0.036, speed
/// -0.3 % (the old pointwise check from T = 1.8 on had 0.3 points of margin). With the
/// viscosity ten times (alpha 0.2) the run gives RMS 0.055 and speed -6.7 %: both fail.
/// Without the Shepard filter it passes (0.040, -1.8 %): the front does not depend on it.
#[test]
fn surge_front_follows_martin_and_moyce() {
    front_against_martin_and_moyce(Integrator::Symplectic);
}

/// The same with the one-evaluation leapfrog (solver/leapfrog.rs), at the same CFL number.
/// Measured at this commit: 6,410 steps (symplectic 6,413), shift 0.166, RMS 0.037 a, front
/// speed -0.5 %.
#[test]
fn surge_front_follows_martin_and_moyce_with_the_leapfrog() {
    front_against_martin_and_moyce(Integrator::Leapfrog);
}

fn front_against_martin_and_moyce(integrator: Integrator) {
    let a = 0.1;
    let g: f64 = 9.81;
    let data = table(MARTIN_MOYCE_TABLE2);
    assert_eq!(data.len(), 15, "Table 2 has 15 rows");
    let (mut engine, init) = dam_break_with(a, 0, integrator);
    let fluid = fluid_indices(&init);
    let dp = a / 25.0;
    let scale = (2.0 * g / a).sqrt();
    let (mut ts, mut zs) = (Vec::new(), Vec::new());
    let dt_star = 0.02;
    for k in 0..=155 {
        let t_star = k as f64 * dt_star;
        engine.advance(t_star / scale, None).unwrap();
        let pos = engine.positions();
        // the front of the leading particle's dp x dp cell
        let front = fluid.iter().map(|&i| pos[i].x).fold(f64::MIN, f64::max) + 0.5 * dp;
        ts.push(t_star);
        zs.push(front / a);
    }
    assert!((zs[0] - 1.0).abs() < 1e-12, "the column starts at Z = 1");
    let window: Vec<(f64, f64)> = data
        .iter()
        .copied()
        .filter(|&(t, _)| (0.8..=3.0).contains(&t))
        .collect();
    assert_eq!(window.len(), 12);
    let rms_at = |s: f64| {
        let sum: f64 = window
            .iter()
            .map(|&(t, z)| (interp(&ts, &zs, t - s) - z).powi(2))
            .sum();
        (sum / window.len() as f64).sqrt()
    };
    let (best_shift, best_rms) = (0..=500)
        .map(|k| k as f64 * 0.001)
        .map(|s| (s, rms_at(s)))
        .fold((0.0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
    let fit = |pts: &[(f64, f64)]| {
        let n = pts.len() as f64;
        let (mx, my) = (
            pts.iter().map(|p| p.0).sum::<f64>() / n,
            pts.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        sxy / sxx
    };
    let table_speed = fit(&data
        .iter()
        .copied()
        .filter(|&(t, _)| (1.4..=3.0).contains(&t))
        .collect::<Vec<_>>());
    let run: Vec<(f64, f64)> = ts
        .iter()
        .zip(&zs)
        .map(|(&t, &z)| (t, z))
        .filter(|&(t, _)| (1.4..=3.0).contains(&t))
        .collect();
    let speed = fit(&run);
    let mut report = format!(
        "{integrator:?}: {} steps; best shift {best_shift:.3}, RMS {best_rms:.4} a; front speed {speed:.4} vs table {table_speed:.4} ({:+.1} %)\n",
        engine.steps(),
        100.0 * (speed / table_speed - 1.0)
    );
    for &(t, z) in &data {
        report.push_str(&format!(
            "T = {t}: Z = {:.3} (shifted {:.3}) vs {z}\n",
            interp(&ts, &zs, t),
            interp(&ts, &zs, t - best_shift)
        ));
    }
    eprintln!("{report}");
    assert!(best_shift <= 0.3, "release delay out of bounds:\n{report}");
    assert!(best_rms <= 0.05, "front curve off the data:\n{report}");
    assert!(
        (speed / table_speed - 1.0).abs() <= 0.05,
        "front speed off by more than 5 %:\n{report}"
    );
}

#[test]
fn bit_identical_on_one_and_two_threads() {
    let a = 0.1;
    let run = |threads| {
        let (mut e, _) = dam_break(a, threads);
        for _ in 0..200 {
            e.step().unwrap();
        }
        (e.positions(), e.velocities(), e.densities(), e.time())
    };
    let one = run(1);
    let two = run(2);
    assert_eq!(one.3.to_bits(), two.3.to_bits(), "time differs");
    for (k, (p, q)) in one.0.iter().zip(two.0.iter()).enumerate() {
        assert!(
            p.x.to_bits() == q.x.to_bits() && p.y.to_bits() == q.y.to_bits(),
            "position {k} differs: {p:?} vs {q:?}"
        );
    }
    for (p, q) in one.1.iter().zip(two.1.iter()) {
        assert!(p.x.to_bits() == q.x.to_bits() && p.y.to_bits() == q.y.to_bits());
    }
    for (p, q) in one.2.iter().zip(two.2.iter()) {
        assert_eq!(p.to_bits(), q.to_bits());
    }
    // the run did something
    let moved = one.1.iter().map(|v| v.norm()).fold(0.0, f64::max);
    assert!(moved > 0.1, "max speed after 200 steps {moved}");
}
