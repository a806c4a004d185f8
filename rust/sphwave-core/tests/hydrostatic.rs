//! Still water in a tank stays still: velocity, pressure profile, surface level and volume.

mod common;

use common::{fluid_indices, Box2d};
use sphwave_core::SolverParams;

#[test]
fn still_tank_stays_in_hydrostatic_balance() {
    still_tank(|_| {}, "paper's scheme");
}

/// delta-SPH in place of the Shepard filter and no viscous stress from the walls: the
/// hydrostatic correction of the diffusion term keeps still water still (without it the
/// term diffuses the hydrostatic density gradient away and the water creeps).
#[test]
fn still_tank_stays_still_with_density_diffusion() {
    still_tank(
        |p| {
            p.delta = 0.1;
            p.shepard_every = 0;
            p.alpha_boundary_factor = 0.0;
        },
        "delta-SPH",
    );
}

fn still_tank(tweak: impl FnOnce(&mut SolverParams), label: &str) {
    let d = 0.3;
    let dp = d / 20.0;
    let g: f64 = 9.81;
    let case = Box2d {
        length: 0.6,
        height: 0.45,
        fill_x: 0.6,
        fill_z: d,
        dp,
        layers: 3,
        c0: 20.0 * (g * d).sqrt(),
    };
    let (mut engine, init) = case.build_with(0, tweak);
    let fluid = fluid_indices(&init);
    let top0 = fluid
        .iter()
        .map(|&i| init.pos[i].y)
        .fold(f64::MIN, f64::max);
    engine
        .advance(2.0, None)
        .expect("the still tank must not blow up");
    assert!((engine.time() - 2.0).abs() < 1e-12);
    assert_eq!(engine.n_lost(), 0);

    let pos = engine.positions();
    let vel = engine.velocities();
    let p = engine.pressures();
    let rho = engine.densities();
    let vmax = fluid.iter().map(|&i| vel[i].norm()).fold(0.0, f64::max);
    let low: Vec<usize> = fluid
        .iter()
        .copied()
        .filter(|&i| pos[i].y < 3.0 * dp)
        .collect();
    assert!(
        low.len() > 50,
        "{} fluid particles in the lowest 3 dp",
        low.len()
    );
    let p_mean = low.iter().map(|&i| p[i]).sum::<f64>() / low.len() as f64;
    let p_theory = low
        .iter()
        .map(|&i| 1000.0 * g * (d - pos[i].y))
        .sum::<f64>()
        / low.len() as f64;
    let err = (p_mean - p_theory).abs() / p_theory;
    let top = fluid.iter().map(|&i| pos[i].y).fold(f64::MIN, f64::max);
    let vol0: f64 = fluid.iter().map(|&i| init.mass[i] / init.rho[i]).sum();
    let vol1: f64 = fluid.iter().map(|&i| init.mass[i] / rho[i]).sum();
    let drift = vol1 / vol0 - 1.0;
    let report = format!(
        "hydrostatic ({label}): {} particles, {} steps; max speed {vmax:.4} m/s ({:.3} sqrt(gd)); bottom pressure error {:.2} %; top moved {:.5} m ({:.3} dp); volume drift {:.1e}",
        engine.n_particles(),
        engine.steps(),
        vmax / (g * d).sqrt(),
        100.0 * err,
        top - top0,
        (top - top0) / dp,
        drift
    );
    eprintln!("{report}");
    // Bounds, each with the number measured at this commit (paper's scheme / delta-SPH) and
    // the broken schemes it fails (tried once by editing a copy of the formula):
    // - speed: the residual currents of a lattice released at rest, 0.022 / 0.010 sqrt(g d);
    //   bound 0.03. Shepard's filter without its normalisation (rho_i <- sum_j m_j W_ij, the
    //   paper's eq. 7 as printed) stirs the surface at 0.056.
    assert!(vmax < 0.03 * (g * d).sqrt(), "fluid moves: {report}");
    // - bed pressure: the column's weight fixes it at rho0 g d whatever the compression; what
    //   is left is of order the compression g d / c0^2 = 0.25 % at c0 = 20 sqrt(g d):
    //   measured 0.26 / 0.41 %; bound 1 %. Density diffusion without its hydrostatic
    //   correction (Molteni & Colagrossi's plain term) diffuses the hydrostatic gradient away:
    //   5.0 %; the unnormalised filter: 4.2 % (the old 5 % bound passed both).
    assert!(err < 0.01, "bed pressure off hydrostatic: {report}");
    // - surface level: the column settles by about its mean compression, (d/2) g d / c0^2 =
    //   0.025 dp; measured 0.06 / 0.02 dp; bound 0.15 dp. The unnormalised filter: 1.08 dp
    //   (the old 1 dp bound missed it by a hair).
    assert!((top - top0).abs() < 0.15 * dp, "surface moved: {report}");
    // - volume sum m/rho: still water keeps its hydrostatic density, so its volume; measured
    //   -3e-6 / -8e-6; bound 1e-4, a twentieth of the compression g d / (2 c0^2). Water
    //   started at rho0 instead of the hydrostatic density compresses by 1.2e-3. (Replaces
    //   an exact sum of the masses, which the engine only permutes.)
    assert!(drift.abs() < 1e-4, "volume drifts: {report}");
}
