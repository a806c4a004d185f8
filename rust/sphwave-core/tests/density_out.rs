//! `density_out` (docs/formulation.md, "Health checks"): a fluid particle whose density
//! leaves [rho_min, rho_max] rho0 is removed at the end of the step under "remove" (lost, as
//! a particle that leaves the domain, the run going on), and stops the run through the
//! health check under "stop"; the removal is the same whatever the thread count and across a
//! restart.

mod common;

use sphwave_core::params::{DensityOut, HealthLimits, RHO_MAX, RHO_MIN};
use sphwave_core::{Engine, Integrator, Kind, SphError, Vec2};

/// The top row's sixth particle of the water column (caller index i nz + j, nz = 10 rows):
/// at the free surface, so that its removal leaves the column standing.
const VICTIM: usize = 5 * 10 + 9;

/// A still water column 0.1 m x 0.1 m (dp = 0.01 m) whose particle [`VICTIM`] has the
/// density `rho` (kg/m^3), the rest hydrostatic.
fn column(threads: usize, out: DensityOut, integrator: Integrator, rho: f64) -> Engine {
    let band = (RHO_MIN.default_f64(), RHO_MAX.default_f64());
    column_in_band(threads, out, integrator, rho, band)
}

/// [`column`] with the engine's density band `band` = (rho_min, rho_max), fractions of rho0.
fn column_in_band(
    threads: usize,
    out: DensityOut,
    integrator: Integrator,
    rho: f64,
    band: (f64, f64),
) -> Engine {
    let (mut e, init) = common::WATER_COLUMN.build_with(threads, |p| {
        p.density_out = out;
        p.integrator = integrator;
        (p.rho_min, p.rho_max) = band;
    });
    assert_eq!(init.kind[VICTIM], Kind::Fluid);
    let mut s = e.state();
    let k = s.id.iter().position(|&id| id as usize == VICTIM).unwrap();
    s.rho[k] = rho;
    e.set_state(s).unwrap();
    e
}

const BOTH: [Integrator; 2] = [Integrator::Symplectic, Integrator::Leapfrog];

/// Under "remove" the particle is lost at the end of the first step, counted, out of every
/// measurement, and the run goes on to its end with every other fluid density in the band;
/// the health check passes, but for a lost fraction below one particle.
#[test]
fn remove_takes_the_particle_out_and_the_run_goes_on() {
    for integrator in BOTH {
        for rho in [700.0, 1400.0] {
            let mut e = column(1, DensityOut::Remove, integrator, rho);
            assert!(e.check_health(&HealthLimits::default()).is_ok());
            e.step().unwrap();
            assert_eq!(e.n_lost(), 1, "{integrator:?} rho {rho}");
            let lost = e.lost();
            assert!(lost[VICTIM]);
            assert_eq!(lost.iter().filter(|&&l| l).count(), 1);
            e.advance(0.05, None).unwrap();
            assert!((e.time() - 0.05).abs() < 1e-12);
            assert_eq!(e.n_lost(), 1);
            let (rho_all, kinds) = (e.densities(), e.kinds());
            for i in (0..rho_all.len()).filter(|&i| kinds[i] == 0 && i != VICTIM) {
                assert!(
                    (800.0..=1300.0).contains(&rho_all[i]),
                    "#{i}: {}",
                    rho_all[i]
                );
            }
            assert!(e.check_health(&HealthLimits::default()).is_ok());
            // the lost fraction counts it: 1 of 100 fluid particles is over 0.5 %
            let tight = HealthLimits {
                max_lost_fraction: 0.005,
                ..HealthLimits::default()
            };
            match e.check_health(&tight) {
                Err(SphError::BlowUp { reason, .. }) => {
                    assert!(reason.contains("removed for their density"), "{reason}")
                }
                other => panic!("expected a blow-up, got {other:?}"),
            }
        }
    }
}

/// Under "stop" the particle stays, and the health check stops the run naming the density,
/// the time and the particle with its position.
#[test]
fn stop_leaves_it_to_the_health_check() {
    for integrator in BOTH {
        let mut e = column(1, DensityOut::Stop, integrator, 700.0);
        e.step().unwrap();
        assert_eq!(e.n_lost(), 0);
        assert!(!e.lost()[VICTIM]);
        let at = e.positions()[VICTIM];
        match e.check_health(&HealthLimits::default()) {
            Err(err @ SphError::BlowUp { .. }) => {
                let SphError::BlowUp {
                    time,
                    reason,
                    particle,
                    x,
                    z,
                    ..
                } = &err
                else {
                    unreachable!()
                };
                assert!(reason.contains("fluid density"), "{reason}");
                assert_eq!(*particle, VICTIM);
                assert_eq!(*time, e.time());
                assert_eq!(Vec2::new(*x, *z), at);
                let text = err.to_string();
                assert!(text.contains("density") && text.contains("t = "), "{text}");
            }
            other => panic!("expected a blow-up, got {other:?}"),
        }
    }
}

/// The band is the engine's, one for both choices: narrowed in the solver's settings to
/// [0.95, 1.05] rho0, a density of 1100 kg/m^3 (inside the default band, and alone outside
/// the narrow one: the column's hydrostatic densities stay below 1003 kg/m^3) is removed at
/// the end of the first step under "remove", and stops the run at the health check under
/// "stop", the message naming that band; with the default band it is neither.
#[test]
fn a_band_narrowed_in_the_settings_removes_and_stops() {
    let narrow = (0.95, 1.05);
    for integrator in BOTH {
        let mut e = column_in_band(1, DensityOut::Remove, integrator, 1100.0, narrow);
        e.step().unwrap();
        assert_eq!(e.n_lost(), 1, "{integrator:?}");
        assert!(e.lost()[VICTIM]);
        assert!(e.check_health(&HealthLimits::default()).is_ok());

        let mut e = column_in_band(1, DensityOut::Stop, integrator, 1100.0, narrow);
        e.step().unwrap();
        assert_eq!(e.n_lost(), 0);
        match e.check_health(&HealthLimits::default()) {
            Err(SphError::BlowUp {
                reason, particle, ..
            }) => {
                assert!(reason.contains("[950, 1050] kg/m^3"), "{reason}");
                assert_eq!(particle, VICTIM);
            }
            other => panic!("{integrator:?}: expected a blow-up, got {other:?}"),
        }

        for out in [DensityOut::Remove, DensityOut::Stop] {
            let mut e = column(1, out, integrator, 1100.0);
            e.step().unwrap();
            assert_eq!(e.n_lost(), 0, "{out:?}");
            assert!(e.check_health(&HealthLimits::default()).is_ok(), "{out:?}");
        }
    }
}

/// A band that does not hold the initial fluid densities is refused when the engine is built,
/// naming the end that fails and the particle: the column's hydrostatic densities reach
/// 1.0023 rho0 at its bed, so rho_max = 1.001 is refused there and 1.003 accepted; one
/// particle given 0.9 rho0 is refused by rho_min = 0.95.
#[test]
fn a_band_that_excludes_the_initial_state_is_refused_before_the_run() {
    let water = common::WATER_COLUMN;
    let (init, params) = water.init_with(1, |p| p.rho_max = 1.001);
    match Engine::new(init.clone(), params, Vec::new()) {
        Err(SphError::InvalidInput { name, message }) => {
            assert_eq!(name, "rho_max");
            let bed_row = init.pos[0].y;
            assert!(
                message.contains(&format!("(x, z) = (0.0050, {bed_row:.4}) m")),
                "{message}"
            );
            assert!(message.contains("starts at 1.0023"), "{message}");
        }
        other => panic!("expected rho_max refused, got {:?}", other.map(|_| ())),
    }
    let (init, params) = water.init_with(1, |p| p.rho_max = 1.003);
    assert!(Engine::new(init, params, Vec::new()).is_ok());

    let (mut init, params) = water.init_with(1, |p| p.rho_min = 0.95);
    init.rho[VICTIM] = 0.9 * params.rho0;
    match Engine::new(init, params, Vec::new()) {
        Err(SphError::InvalidInput { name, message }) => {
            assert_eq!(name, "rho_min");
            assert!(
                message.contains(&format!("fluid particle {VICTIM} ")),
                "{message}"
            );
            assert!(message.contains("starts at 0.900000 rho0"), "{message}");
        }
        other => panic!("expected rho_min refused, got {:?}", other.map(|_| ())),
    }
}

/// The run with a removal gives the same bits on 1, 2 and 3 threads.
#[test]
fn removal_is_the_same_on_any_thread_count() {
    for integrator in BOTH {
        let run = |threads| {
            let mut e = column(threads, DensityOut::Remove, integrator, 700.0);
            e.advance(0.03, None).unwrap();
            assert_eq!(e.n_lost(), 1);
            e.state()
        };
        let one = run(1);
        // (==, not assert_eq: the states' Debug would fill the screen)
        assert!(one == run(2), "{integrator:?}: 2 threads differ from 1");
        assert!(one == run(3), "{integrator:?}: 3 threads differ from 1");
    }
}

/// A run restarted from a state taken after the removal ends bit for bit as the run straight
/// through, the particle still lost and counted.
#[test]
fn restart_after_a_removal_is_bit_identical() {
    for integrator in BOTH {
        let mut straight = column(1, DensityOut::Remove, integrator, 1400.0);
        straight.advance(0.01, None).unwrap();
        let mid = straight.state();
        assert_eq!(mid.n_lost, 1);
        straight.advance(0.03, None).unwrap();
        // a fresh engine of the same case (its victim's density is overwritten by the state)
        let mut restarted = column(1, DensityOut::Remove, integrator, 1000.0);
        restarted.set_state(mid).unwrap();
        restarted.advance(0.03, None).unwrap();
        let same = straight.state() == restarted.state();
        assert!(
            same,
            "{integrator:?}: the restarted run differs from the straight one"
        );
        assert!(restarted.lost()[VICTIM]);
    }
}
