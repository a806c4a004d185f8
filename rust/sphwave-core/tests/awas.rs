//! Active absorption at the paddle with the engine: a small tank with a harmonic piston whose
//! law states its target wave; with `awas` on the correction acts (the paddle leaves its law),
//! the run is bit-identical on one and two threads and across a restart from its state (the
//! controller's state included), and the engine refuses what cannot absorb.

use sphwave_core::eos::Tait;
use sphwave_core::params::{Domain, Scheme};
use sphwave_core::{Engine, HarmonicPiston, Kind, Motion, ParticleInit, SolverParams, Vec2};

const DP: f64 = 0.02;
const DEPTH: f64 = 0.1;
const LENGTH: f64 = 0.5;
const LAYERS: usize = 3;

/// Regular waves T = 0.7 s, H = 0.01 m in d = 0.1 m (kd = 0.96, k = 9.6 rad/m, H/S = 0.93),
/// ramped over 0.2 s; with their target wave when `target`.
fn piston(target: bool) -> HarmonicPiston {
    let w = 2.0 * std::f64::consts::PI / 0.7;
    let p = HarmonicPiston::new(vec![0.0054], vec![w], vec![0.0], 0.2).unwrap();
    if target {
        p.with_target(vec![0.005], vec![9.6]).unwrap()
    } else {
        p
    }
}

/// The tank [0, LENGTH] x [0, 2 DEPTH]: fluid to DEPTH, a bed and an end wall of LAYERS rows,
/// the paddle (group 0) LAYERS columns behind x = 0; the paper's scheme, AWAS as `awas` sets.
fn tank(threads: usize, law: Box<dyn Motion>, awas: impl FnOnce(&mut SolverParams)) -> Engine {
    try_tank(threads, law, awas).expect("valid test case")
}

/// [`tank`], or the engine's refusal.
fn try_tank(
    threads: usize,
    law: Box<dyn Motion>,
    awas: impl FnOnce(&mut SolverParams),
) -> Result<Engine, sphwave_core::SphError> {
    let margin = (LAYERS as f64 + 5.0) * DP;
    let mut params = SolverParams {
        dp: DP,
        h: 1.3 * DP,
        c0: 10.0 * (9.81 * DEPTH).sqrt(),
        threads,
        domain: Domain {
            x_min: -margin,
            x_max: LENGTH + margin,
            z_min: -margin,
            z_max: 3.0 * DEPTH,
        },
        ..SolverParams::for_scheme(Scheme::Paper)
    };
    params.awas.on = true;
    params.awas.depth = DEPTH;
    params.awas.still_level = DEPTH;
    awas(&mut params);
    let tait = Tait::new(params.rho0, params.gamma, params.c0);
    let mut init = ParticleInit::default();
    let mut push = |x: f64, z: f64, kind: Kind| {
        init.pos.push(Vec2::new(x, z));
        init.vel.push(Vec2::zeros());
        init.mass.push(params.rho0 * DP * DP);
        let rho = tait.hydrostatic_density((DEPTH - z).max(0.0), params.gravity);
        init.rho.push(rho);
        init.kind.push(kind);
        init.group.push(0);
    };
    let (nx, nz) = (
        (LENGTH / DP).round() as usize,
        (DEPTH / DP).round() as usize,
    );
    for i in 0..nx {
        for j in 0..nz {
            push((i as f64 + 0.5) * DP, (j as f64 + 0.5) * DP, Kind::Fluid);
        }
    }
    for l in 0..LAYERS {
        let off = (l as f64 + 0.5) * DP;
        for i in 0..(nx + 4 * LAYERS) {
            push(
                (i as f64 + 0.5) * DP - 2.0 * (LAYERS as f64) * DP,
                -off,
                Kind::Fixed,
            );
        }
        for j in 0..2 * nz {
            let z = (j as f64 + 0.5) * DP;
            push(-off, z, Kind::Moving);
            push(LENGTH + off, z, Kind::Fixed);
        }
    }
    Engine::new(init, params, vec![law])
}

fn absorbing(threads: usize) -> Engine {
    tank(threads, Box::new(piston(true)), |_| {})
}

#[test]
fn the_correction_moves_the_paddle_off_its_law() {
    let mut e = absorbing(2);
    e.advance(0.2, None).unwrap();
    let (x_c, u_c) = e.awas_correction().expect("on");
    assert!(x_c != 0.0 && u_c != 0.0, "{x_c} {u_c}");
    // well below the stroke (5.4 mm): the surface in front of the paddle is near the target
    assert!(x_c.abs() < 2e-3, "{x_c}");
    let (d, u) = e.motion_at(0, e.time()).unwrap();
    let law = piston(true);
    assert_eq!(d.x, law.position(e.time()) + x_c);
    assert_eq!(u.x, law.speed(e.time()) + u_c);
    // off, the paddle follows its law exactly
    let mut off = tank(2, Box::new(piston(true)), |p| p.awas.on = false);
    off.advance(0.1, None).unwrap();
    assert_eq!(off.awas_correction(), None);
    assert_eq!(off.motion_at(0, 0.1).unwrap().0.x, law.position(0.1));
    assert!(off.state().awas.is_empty());
}

#[test]
fn the_full_target_adds_the_law_near_field_at_the_gauge() {
    // one step each (the first reading calibrates m: U_c = 0, both runs alike), then the
    // second reading differs by the near field at t_1: U_c(full) - U_c(progressive) = G eta_n
    use sphwave_core::motion::near_field::near_field_gain;
    use sphwave_core::solver::awas::matched_gain;
    let mut runs: Vec<Engine> = [false, true]
        .into_iter()
        .map(|full| tank(1, Box::new(piston(true)), |p| p.awas.near_field = full))
        .collect();
    for e in &mut runs {
        e.step().unwrap();
        assert_eq!(e.awas_correction(), Some((0.0, 0.0)));
    }
    let t1 = runs[0].time();
    assert_eq!(t1, runs[1].time());
    for e in &mut runs {
        e.step().unwrap();
    }
    let w = 2.0 * std::f64::consts::PI / 0.7;
    let distance = 2.0 * 1.3 * DP; // awas_gauge_distance h
    let near = piston(true)
        .near_field(&|omega| near_field_gain(omega, DEPTH, 9.81, distance))
        .unwrap();
    let eta = near.position(t1);
    assert!(eta > 0.0, "{eta}");
    let du = runs[1].awas_correction().unwrap().1 - runs[0].awas_correction().unwrap().1;
    let want = matched_gain(w, 9.6, DEPTH) * eta;
    assert!((du - want).abs() < 1e-6 * want, "{du} vs {want}");
}

#[test]
fn bit_identical_on_one_and_two_threads() {
    let run = |threads| {
        let mut e = absorbing(threads);
        e.advance(0.2, None).unwrap();
        e.state()
    };
    let (one, two) = (run(1), run(2));
    assert!(one.steps > 100, "{} steps", one.steps);
    assert_eq!(one.awas.len(), 4);
    assert!(one.awas[0] != 0.0);
    assert_eq!(one, two);
}

/// Straight to 0.2 s, or to 0.1 s, state out, a new engine, state in, on to 0.2 s: every
/// array bit-identical, the controller's state included; a state without it is refused.
#[test]
fn restart_from_state_is_bit_identical() {
    let mut straight = absorbing(2);
    straight.advance(0.1, None).unwrap();
    straight.advance(0.2, None).unwrap();
    let mut first = absorbing(1);
    first.advance(0.1, None).unwrap();
    let saved = first.state();
    assert_eq!(saved.awas.len(), 4);
    let mut second = absorbing(2);
    second.set_state(saved.clone()).unwrap();
    second.advance(0.2, None).unwrap();
    assert_eq!(second.state(), straight.state());
    // the controller's state matters: restarted from a fresh one, the run differs
    let mut fresh = absorbing(2);
    let mut reset = saved.clone();
    reset.awas = vec![0.0; 4];
    fresh.set_state(reset).unwrap();
    fresh.advance(0.2, None).unwrap();
    assert_ne!(fresh.state().pos, straight.state().pos);
    let mut stripped = saved;
    stripped.awas.clear();
    let err = absorbing(1).set_state(stripped).unwrap_err().to_string();
    assert!(err.contains("state.awas"), "{err}");
}

/// With the delay compensation the controller's state has five numbers (z too), restarts
/// bit for bit, and z matters; a four-number state is refused.
#[test]
fn the_delayed_controller_restarts_bit_identically() {
    let delayed = |threads| tank(threads, Box::new(piston(true)), |p| p.awas.delay = true);
    let mut straight = delayed(2);
    straight.advance(0.1, None).unwrap();
    straight.advance(0.2, None).unwrap();
    let mut first = delayed(1);
    first.advance(0.1, None).unwrap();
    let saved = first.state();
    assert_eq!(saved.awas.len(), 5);
    assert!(saved.awas[4] != 0.0);
    let mut second = delayed(2);
    second.set_state(saved.clone()).unwrap();
    second.advance(0.2, None).unwrap();
    assert_eq!(second.state(), straight.state());
    let mut reset = saved.clone();
    reset.awas[4] = 0.0;
    let mut fresh = delayed(2);
    fresh.set_state(reset).unwrap();
    fresh.advance(0.2, None).unwrap();
    assert_ne!(fresh.state().pos, straight.state().pos);
    let mut short = saved.clone();
    short.awas.pop();
    let err = delayed(1).set_state(short).unwrap_err().to_string();
    assert!(
        err.contains("state.awas") && err.contains("5 finite"),
        "{err}"
    );
    // and it changes the run: undelayed, the paddle moves otherwise
    let mut plain = absorbing(2);
    plain.advance(0.1, None).unwrap();
    plain.advance(0.2, None).unwrap();
    assert_ne!(plain.awas_correction(), straight.awas_correction());
    // a target beyond half a wavelength from the gauge cannot be delayed
    let far = try_tank(1, Box::new(piston(true)), |p| {
        p.awas.delay = true;
        p.awas.gauge_distance = 20.0;
    });
    let err = far.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(err.contains("`awas_delay`"), "{err}");
}

#[test]
fn a_paddle_without_a_target_cannot_absorb() {
    let law: Box<dyn Motion> = Box::new(piston(false));
    let mut params = SolverParams::default();
    params.awas.on = true;
    let init = ParticleInit {
        pos: vec![Vec2::new(0.0, 0.1), Vec2::new(0.1, 0.1)],
        vel: vec![Vec2::zeros(); 2],
        mass: vec![0.4; 2],
        rho: vec![1000.0; 2],
        kind: vec![Kind::Moving, Kind::Fluid],
        group: vec![0; 2],
    };
    let err = Engine::new(init, params, vec![law])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`awas`") && err.contains("target elevation"),
        "{err}"
    );
}

/// The gain: after one step (the controller calibrates on its first reading, U_c = 0) the
/// correction's velocity is -G times the same reading in both runs, so that its ratio is the
/// ratio of the gains, omega / m1(kd) over sqrt(g/d); "matched" needs a wave number > 0.
#[test]
fn the_gain_is_matched_to_the_wave_or_shallow() {
    use sphwave_core::solver::awas::{matched_gain, GainKind};
    let two_steps = |gain| {
        let mut e = tank(1, Box::new(piston(true)), |p| p.awas.gain = gain);
        e.step().unwrap();
        assert_eq!(e.awas_correction().map(|c| c.1), Some(0.0));
        e.step().unwrap();
        e.awas_correction().expect("on").1
    };
    let (matched, shallow) = (two_steps(GainKind::Matched), two_steps(GainKind::Shallow));
    assert!(matched != 0.0, "{matched}");
    let w = 2.0 * std::f64::consts::PI / 0.7;
    let want = matched_gain(w, 9.6, DEPTH) / (9.81 / DEPTH).sqrt();
    assert!(
        (matched / shallow / want - 1.0).abs() < 1e-12,
        "{matched} {shallow} {want}"
    );
    assert!(want < 0.97, "{want}");
    // a target of wave number 0 has no matched gain; the shallow one needs none
    let flat = || {
        let w = 2.0 * std::f64::consts::PI / 0.7;
        let p = HarmonicPiston::new(vec![0.0054], vec![w], vec![0.0], 0.2).unwrap();
        Box::new(p.with_target(vec![0.005], vec![0.0]).unwrap())
    };
    let err = try_tank(1, flat(), |_| {}).unwrap_err().to_string();
    assert!(
        err.contains("`awas_gain`") && err.contains("wave number"),
        "{err}"
    );
    assert!(try_tank(1, flat(), |p| p.awas.gain = GainKind::Shallow).is_ok());
}

/// The stroke limit (`awas_max_drift`): held to a limit below what the correction reaches
/// free, |X_c| never passes it and the run restarts bit for bit; at the default (10 cm, far
/// above this paddle's 5.4 mm stroke) the run is the unlimited one bit for bit.
#[test]
fn the_stroke_limit_holds_the_correction() {
    const LIMIT: f64 = 2e-4;
    let limited = |max_drift| {
        tank(1, Box::new(piston(true)), move |p| {
            p.awas.max_drift = max_drift
        })
    };
    let worst = |max_drift| {
        let mut e = limited(max_drift);
        let mut worst = 0.0f64;
        while e.time() < 0.2 {
            e.step().unwrap();
            worst = worst.max(e.awas_correction().expect("on").0.abs());
        }
        (worst, e.state())
    };
    let (free, free_state) = worst(0.0);
    let (default, default_state) = worst(SolverParams::default().awas.max_drift);
    assert!(free > 2.0 * LIMIT, "{free}");
    assert_eq!((default, &default_state), (free, &free_state));
    let (held, held_state) = worst(LIMIT);
    assert!(held <= LIMIT && held > 0.9 * LIMIT, "{held}");
    assert_ne!(held_state.pos, free_state.pos);
    // a restart in the middle continues bit for bit (the limit adds no state)
    let mut first = limited(LIMIT);
    first.advance(0.1, None).unwrap();
    let mut second = limited(LIMIT);
    second.set_state(first.state()).unwrap();
    let mut straight = limited(LIMIT);
    straight.advance(0.1, None).unwrap();
    straight.advance(0.2, None).unwrap();
    second.advance(0.2, None).unwrap();
    assert_eq!(second.state(), straight.state());
}
