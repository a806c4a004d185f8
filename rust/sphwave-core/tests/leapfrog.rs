//! The kick-drift-kick leapfrog (`integrator = Leapfrog`; solver/leapfrog.rs): its order of
//! accuracy on a smooth flow, the energy of a still tank, thread-count independence and
//! bit-identical restarts. The dam break against Martin & Moyce runs in tests/dambreak.rs.

mod common;

use common::{fluid_indices, slosh, Box2d};
use sphwave_core::eos::Tait;
use sphwave_core::{Engine, Integrator, Kind, ParticleInit, SolverParams, Vec2};

/// A pool 0.4 m long and 0.2 m deep filling its box, at spacing `dp` (200 fluid particles
/// at dp = 0.02 m).
fn pool(dp: f64) -> Box2d {
    Box2d {
        length: 0.4,
        height: 0.3,
        fill_x: 0.4,
        fill_z: 0.2,
        dp,
        layers: 3,
        c0: 10.0 * (9.81f64 * 0.2).sqrt(),
    }
}

fn build(
    b: &Box2d,
    threads: usize,
    tweak: impl FnOnce(&mut SolverParams),
) -> (Engine, ParticleInit) {
    b.build_with(threads, tweak)
}

/// RMS distance (m) between the fluid positions of two runs.
fn rms(a: &[Vec2], b: &[Vec2], fluid: &[usize]) -> f64 {
    let sum: f64 = fluid.iter().map(|&i| (a[i] - b[i]).norm_squared()).sum();
    (sum / fluid.len() as f64).sqrt()
}

/// Observed orders log2(e(cfl) / e(cfl / 2)) of the fluid positions at t = 0.05 s of the
/// sloshing pool, against a run at 1/8 of the finest cfl, for cfl = 0.4, 0.2, 0.1 (no
/// Shepard filter: it acts every N steps, a change that does not shrink with dt).
fn observed_orders(integrator: Integrator) -> (Vec<f64>, Vec<f64>) {
    let b = pool(0.02);
    let t_end = 0.05;
    let run = |cfl: f64| {
        let (mut e, init) = build(&b, 1, |p| {
            p.integrator = integrator;
            p.cfl = cfl;
            p.shepard_every = 0;
        });
        slosh(&mut e, b.length, b.fill_z, 0.1);
        e.advance(t_end, None).unwrap();
        (e.positions(), fluid_indices(&init))
    };
    let (reference, fluid) = run(0.1 / 8.0);
    let errors: Vec<f64> = [0.4, 0.2, 0.1]
        .iter()
        .map(|&c| rms(&run(c).0, &reference, &fluid))
        .collect();
    let orders = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    (errors, orders)
}

/// The leapfrog is second order: the position error falls as dt^2 (observed order in
/// [1.7, 2.3]). Measured at this commit: errors 2.1e-6, 5.1e-7, 1.3e-7 m, orders 2.0, 2.0.
/// The force pass at v^{n+1/2} instead of the predicted v* (a tempting shortcut) gives
/// order 1.
#[test]
fn leapfrog_is_second_order() {
    let (errors, orders) = observed_orders(Integrator::Leapfrog);
    let (e_s, o_s) = observed_orders(Integrator::Symplectic);
    eprintln!("leapfrog errors {errors:?} orders {orders:?}; symplectic {e_s:?} {o_s:?}");
    assert!(errors[0] > 1e-9, "the runs differ measurably: {errors:?}");
    for o in orders.iter().chain(o_s.iter()) {
        assert!(
            (1.7..=2.3).contains(o),
            "order {o}: leapfrog {orders:?}, symplectic {o_s:?}"
        );
    }
}

/// Total energy (J/m): kinetic, gravitational and the Tait law's internal energy
/// e(rho) = int_rho0^rho P / rho'^2 d rho' of every particle (the semi-discrete SPH equations
/// conserve their sum; artificial viscosity dissipates it, the Shepard filter and the clamp
/// of boundary densities are not conservative), and the kinetic part alone.
fn energy(e: &Engine) -> (f64, f64) {
    let p = e.params();
    let tait = Tait::new(p.rho0, p.gamma, p.c0);
    let (b, g, rho0, gm) = (tait.b(), p.gravity, p.rho0, p.gamma);
    let internal = |rho: f64| {
        b / (gm - 1.0) * (rho.powf(gm - 1.0) / rho0.powf(gm) - 1.0 / rho0)
            + b * (1.0 / rho - 1.0 / rho0)
    };
    let (pos, vel, rho, m, kind) = (
        e.positions(),
        e.velocities(),
        e.densities(),
        e.masses(),
        e.kinds(),
    );
    let (mut total, mut kinetic) = (0.0, 0.0);
    for i in 0..pos.len() {
        let ke = 0.5 * m[i] * vel[i].norm_squared();
        if kind[i] == Kind::Fluid as u8 {
            kinetic += ke;
            total += ke + m[i] * g * pos[i].y;
        }
        total += m[i] * internal(rho[i]);
    }
    (total, kinetic)
}

/// Energy of the still pool over `t_end` s, sampled every 0.05 s, without the Shepard filter
/// (which is not conservative): (largest rise of E above E(0), largest kinetic energy), both
/// over m g d of the fluid (J/m per J/m).
fn still_energy(integrator: Integrator, t_end: f64) -> (f64, f64) {
    let b = pool(0.02);
    let (mut e, init) = build(&b, 2, |p| {
        p.integrator = integrator;
        p.shepard_every = 0;
    });
    let fluid_mass: f64 = fluid_indices(&init).iter().map(|&i| init.mass[i]).sum();
    let scale = fluid_mass * 9.81 * b.fill_z;
    let (e0, _) = energy(&e);
    let (mut rise, mut ke_max) = (f64::NEG_INFINITY, 0.0f64);
    let mut t = 0.0;
    while t < t_end - 1e-12 {
        t += 0.05;
        e.advance(t, None).unwrap();
        let (total, ke) = energy(&e);
        rise = rise.max((total - e0) / scale);
        ke_max = ke_max.max(ke / scale);
    }
    (rise, ke_max)
}

/// A still pool stays still: over 2 s the total energy never rises above its start by more
/// than 1e-6 m g d (the viscosity only dissipates), and the kinetic energy of the start's
/// settling stays below 5e-5 m g d. Measured at this commit (2 s): rise -7.6e-8 (E(0) is the
/// largest), kinetic at most 9.7e-6, for both integrators alike. With the Shepard filter every
/// 30 steps the energy rises by 3.4e-4 (leapfrog) and 3.5e-4 m g d (symplectic) in 2 s: the
/// filter, not the integrator. The 10 s run is `cargo test --release -- --ignored`.
#[test]
fn still_pool_energy_is_bounded() {
    for integrator in [Integrator::Leapfrog, Integrator::Symplectic] {
        let (rise, ke) = still_energy(integrator, 2.0);
        eprintln!("{integrator:?}: energy rise {rise:.3e}, kinetic max {ke:.3e} (m g d)");
        assert!(
            rise < 1e-6,
            "{integrator:?}: energy rose by {rise:.3e} m g d"
        );
        assert!(
            ke < 5e-5,
            "{integrator:?}: kinetic energy reached {ke:.3e} m g d"
        );
    }
}

/// The 10 s version of [`still_pool_energy_is_bounded`] (about a minute in release).
#[test]
#[ignore]
fn still_pool_energy_is_bounded_over_10_s() {
    for integrator in [Integrator::Leapfrog, Integrator::Symplectic] {
        let (rise, ke) = still_energy(integrator, 10.0);
        eprintln!("{integrator:?} 10 s: energy rise {rise:.3e}, kinetic max {ke:.3e} (m g d)");
        assert!(
            rise < 1e-6 && ke < 5e-5,
            "{integrator:?}: {rise:.3e}, {ke:.3e}"
        );
    }
}

/// A sloshing pool with a Shepard filter every 7 steps, run to 0.3 s.
fn sloshing(threads: usize) -> Engine {
    let b = pool(0.02);
    let (mut e, _) = build(&b, threads, |p| {
        p.integrator = Integrator::Leapfrog;
        p.shepard_every = 7;
        p.cfl = 0.3;
    });
    slosh(&mut e, b.length, b.fill_z, 0.2);
    e
}

#[test]
fn bit_identical_on_one_and_two_threads() {
    let run = |threads| {
        let mut e = sloshing(threads);
        e.advance(0.3, None).unwrap();
        e.state()
    };
    let (one, two) = (run(1), run(2));
    assert!(one.steps > 100, "{} steps", one.steps);
    assert_eq!(one, two);
}

/// Straight to 0.3 s, or to 0.1 s (an output time: a clipped step), state out, a new
/// engine, state in, on to 0.3 s: every array bit-identical, the kept rates included; and
/// the state carries them. A state without them restarts with a fresh force pass.
#[test]
fn restart_from_state_is_bit_identical() {
    let mut straight = sloshing(2);
    straight.advance(0.1, None).unwrap();
    straight.advance(0.3, None).unwrap();
    let mut first = sloshing(1);
    first.advance(0.1, None).unwrap();
    let saved = first.state();
    assert_eq!(
        saved.acc.len(),
        saved.pos.len(),
        "the state carries the kept rates"
    );
    assert!(saved.dt_next > 0.0);
    drop(first);
    let mut second = sloshing(2);
    second.set_state(saved.clone()).unwrap();
    second.advance(0.3, None).unwrap();
    assert_eq!(second.state(), straight.state());
    // without the kept rates: a valid restart, but not the same trajectory
    let mut bare = sloshing(2);
    let mut stripped = saved;
    stripped.acc.clear();
    stripped.drho.clear();
    bare.set_state(stripped.clone()).unwrap();
    bare.advance(0.3, None).unwrap();
    assert_ne!(bare.state().pos, straight.state().pos);
    // a state with kept rates of the wrong length is refused
    stripped.drho = vec![0.0; 3];
    assert!(sloshing(1).set_state(stripped).is_err());
}
