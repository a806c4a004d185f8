//! Still water in a tank stays still: velocity, pressure profile, surface level and mass.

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
    let mass0: f64 = engine.masses().iter().sum();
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
    let vmax = fluid.iter().map(|&i| vel[i].norm()).fold(0.0, f64::max);
    assert!(
        vmax < 0.05 * (g * d).sqrt(),
        "max fluid speed {vmax} m/s >= 0.05 sqrt(g d) = {}",
        0.05 * (g * d).sqrt()
    );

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
    assert!(
        err < 0.05,
        "bottom pressure {p_mean:.1} Pa vs hydrostatic {p_theory:.1} Pa: {:.2} % off",
        100.0 * err
    );

    let top = fluid.iter().map(|&i| pos[i].y).fold(f64::MIN, f64::max);
    assert!(
        (top - top0).abs() < dp,
        "highest fluid particle moved from {top0} to {top} m (more than dp = {dp})"
    );
    eprintln!(
        "hydrostatic ({label}): {} particles, {} steps; max speed {vmax:.4} m/s ({:.3} sqrt(gd)); bottom pressure error {:.2} %; top moved {:.5} m ({:.2} dp)",
        engine.n_particles(),
        engine.steps(),
        vmax / (g * d).sqrt(),
        100.0 * err,
        top - top0,
        (top - top0) / dp
    );
    let mass1: f64 = engine.masses().iter().sum();
    assert_eq!(mass0, mass1, "mass must be exactly conserved");
}
