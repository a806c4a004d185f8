//! A long shallow tank (the product's shape: many more cell columns than rows, where the
//! symmetric force pass splits the work by strips of columns) with a long standing wave in
//! both schemes: bit-identical on one, two and three threads, and across a restart from its
//! state.

mod common;

use common::{slosh, Box2d};
use sphwave_core::params::Scheme;
use sphwave_core::{Engine, SolverParams};

const LENGTH: f64 = 2.0;
const DEPTH: f64 = 0.1;
const DP: f64 = 0.01;

/// The tank of `scheme` (its kernel, h / dp, viscosity, filters and integrator) on `threads`
/// threads, the first sloshing mode's velocity field started (peak 0.1 m/s).
fn shallow(scheme: Scheme, threads: usize) -> Engine {
    let coef_h = scheme.settings().coef_h;
    let b = Box2d {
        length: LENGTH,
        height: 1.5 * DEPTH,
        fill_x: LENGTH,
        fill_z: DEPTH,
        dp: DP,
        layers: (2.0 * coef_h).ceil() as usize,
        c0: 10.0 * (9.81 * DEPTH).sqrt(),
    };
    let (mut e, _) = b.build_with(threads, |p| {
        *p = SolverParams {
            dp: p.dp,
            h: coef_h * p.dp,
            c0: p.c0,
            threads: p.threads,
            domain: p.domain,
            ..SolverParams::for_scheme(scheme)
        };
    });
    slosh(&mut e, LENGTH, DEPTH, 0.1);
    e
}

const SCHEMES: [Scheme; 2] = [Scheme::LowDamping, Scheme::Paper];

#[test]
fn bit_identical_on_one_two_and_three_threads() {
    for scheme in SCHEMES {
        let run = |threads| {
            let mut e = shallow(scheme, threads);
            e.advance(0.05, None).expect("the tank runs");
            e.state()
        };
        let one = run(1);
        assert!(one.steps > 20, "{scheme:?}: {} steps", one.steps);
        assert!(one.vel.iter().all(|v| v.norm().is_finite()));
        assert_eq!(one, run(2), "{scheme:?}: 2 threads");
        assert_eq!(one, run(3), "{scheme:?}: 3 threads");
    }
}

#[test]
fn restart_from_state_is_bit_identical() {
    for scheme in SCHEMES {
        let mut straight = shallow(scheme, 2);
        straight.advance(0.02, None).expect("runs");
        straight.advance(0.05, None).expect("runs");
        let mut first = shallow(scheme, 1);
        first.advance(0.02, None).expect("runs");
        let saved = first.state();
        let mut second = shallow(scheme, 3);
        second.set_state(saved).expect("same case");
        second.advance(0.05, None).expect("runs");
        assert_eq!(second.state(), straight.state(), "{scheme:?}");
    }
}
