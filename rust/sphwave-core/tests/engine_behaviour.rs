//! Engine-level behaviour: exact free fall, prescribed paddle motion, lost particles.

mod common;

use sphwave_core::params::{DensityOut, Domain, HealthLimits, Scheme};
use sphwave_core::{Engine, GoringPiston, Kind, ParticleInit, SolverParams, Vec2};

fn params(domain: Domain) -> SolverParams {
    SolverParams {
        dp: 0.01,
        h: 0.013,
        c0: 20.0,
        domain,
        threads: 1,
        ..SolverParams::for_scheme(Scheme::Paper)
    }
}

/// The symplectic scheme integrates constant acceleration exactly: an isolated particle
/// falls as z0 - g t^2 / 2 to round-off, however the variable step is chosen.
#[test]
fn isolated_particle_falls_exactly() {
    let domain = Domain {
        x_min: -1.0,
        x_max: 1.0,
        z_min: -1.0,
        z_max: 1.0,
    };
    let init = ParticleInit {
        pos: vec![Vec2::new(0.0, 0.5)],
        vel: vec![Vec2::new(0.3, 0.0)],
        mass: vec![0.1],
        rho: vec![1000.0],
        kind: vec![Kind::Fluid],
        group: vec![0],
    };
    let mut e = Engine::new(init, params(domain), Vec::new()).unwrap();
    e.advance(0.25, None).unwrap();
    let t = e.time();
    let p = e.positions()[0];
    let v = e.velocities()[0];
    assert!(
        (p.y - (0.5 - 0.5 * 9.81 * t * t)).abs() < 1e-12,
        "z = {}",
        p.y
    );
    assert!((p.x - 0.3 * t).abs() < 1e-12);
    assert!((v.y + 9.81 * t).abs() < 1e-12);
    assert!(e.steps() > 100);
    // it keeps falling, leaves the domain, is flagged and the run goes on
    e.advance(1.0, None).unwrap();
    assert_eq!(e.n_lost(), 1);
    assert!(e.lost()[0]);
    assert!((e.time() - 1.0).abs() < 1e-12);
}

/// Paddle particles sit exactly at origin + X_p(t) of the Goring law, with its velocity.
#[test]
fn paddle_particles_follow_the_goring_law() {
    let (d, hgt) = (0.3, 0.09);
    let dp = 0.02;
    let domain = Domain {
        x_min: -0.2,
        x_max: 2.0,
        z_min: -0.1,
        z_max: 0.6,
    };
    let mut init = ParticleInit::default();
    let mut add = |x: f64, z: f64, kind: Kind| {
        init.pos.push(Vec2::new(x, z));
        init.vel.push(Vec2::zeros());
        init.mass.push(1000.0 * dp * dp);
        init.rho.push(1000.0);
        init.kind.push(kind);
        init.group.push(0);
    };
    for i in 0..40 {
        for j in 0..10 {
            add(
                dp + (i as f64 + 0.5) * dp,
                (j as f64 + 0.5) * dp,
                Kind::Fluid,
            );
        }
    }
    for j in 0..20 {
        add(0.0, (j as f64 + 0.5) * dp, Kind::Moving);
        add(-dp, (j as f64 + 0.5) * dp, Kind::Moving);
    }
    for i in -3..100 {
        add((i as f64 + 0.5) * dp, -0.5 * dp, Kind::Fixed);
        add((i as f64 + 0.5) * dp, -1.5 * dp, Kind::Fixed);
    }
    let origin = init.pos.clone();
    let kinds = init.kind.clone();
    let law = GoringPiston::new(hgt, d, 9.81).unwrap();
    let mut e = Engine::new(
        init,
        SolverParams {
            dp,
            h: 1.3 * dp,
            c0: 20.0,
            domain,
            threads: 2,
            ..SolverParams::for_scheme(Scheme::Paper)
        },
        vec![Box::new(law)],
    )
    .unwrap();
    e.advance(1.0, None).unwrap();
    let t = e.time();
    let pos = e.positions();
    let vel = e.velocities();
    let xp = law.position(t);
    assert!(xp > 0.01, "the paddle has moved ({xp} m)");
    for i in 0..pos.len() {
        match kinds[i] {
            Kind::Moving => {
                assert_eq!(pos[i].x, origin[i].x + xp);
                assert_eq!(pos[i].y, origin[i].y);
                assert_eq!(vel[i].x, law.speed(t));
            }
            Kind::Fixed => assert_eq!(pos[i], origin[i]),
            Kind::Fluid => {}
        }
    }
    // the paddle pushed water forward
    let fluid_u: f64 = (0..pos.len())
        .filter(|&i| kinds[i] == Kind::Fluid)
        .map(|i| vel[i].x)
        .sum();
    assert!(fluid_u > 0.0);
}

/// Invalid input is refused with the argument's name, before anything runs.
#[test]
fn bad_input_names_the_argument() {
    let domain = Domain {
        x_min: 0.0,
        x_max: 1.0,
        z_min: 0.0,
        z_max: 1.0,
    };
    let ok = ParticleInit {
        pos: vec![Vec2::new(0.5, 0.5)],
        vel: vec![Vec2::zeros()],
        mass: vec![0.1],
        rho: vec![1000.0],
        kind: vec![Kind::Fluid],
        group: vec![0],
    };
    let name_of = |init: ParticleInit, p: SolverParams| match Engine::new(init, p, Vec::new()) {
        Err(sphwave_core::SphError::InvalidInput { name, .. }) => name,
        other => panic!("expected InvalidInput, got {other:?}"),
    };
    let mut bad = ok.clone();
    bad.mass[0] = -1.0;
    assert_eq!(name_of(bad, params(domain)), "mass");
    let mut bad = ok.clone();
    bad.rho.push(1.0);
    assert_eq!(name_of(bad, params(domain)), "density");
    let mut bad = ok.clone();
    bad.pos[0].x = f64::NAN;
    assert_eq!(name_of(bad, params(domain)), "positions");
    let mut bad = ok.clone();
    bad.kind[0] = Kind::Moving;
    assert_eq!(name_of(bad, params(domain)), "group");
    assert_eq!(
        name_of(ParticleInit::default(), params(domain)),
        "positions"
    );
    let mut p = params(domain);
    p.h = 0.0;
    assert_eq!(name_of(ok.clone(), p), "h");
    let mut p = params(domain);
    p.cfl = 2.0;
    assert_eq!(name_of(ok, p), "cfl");
}

/// Run 2N steps; or run N, take the state, restore it into a freshly built engine and run N
/// more: every array is bit-identical.
#[test]
fn restart_from_state_is_bit_identical() {
    let build = || {
        common::Box2d {
            length: 0.5,
            height: 0.25,
            fill_x: 0.1,
            fill_z: 0.2,
            dp: 0.005,
            layers: 3,
            c0: 20.0 * (2.0f64 * 9.81 * 0.1).sqrt(),
        }
        .build(2)
    };
    let (mut straight, _) = build();
    for _ in 0..300 {
        straight.step().unwrap();
    }
    let (mut first, _) = build();
    for _ in 0..150 {
        first.step().unwrap();
    }
    let saved = first.state();
    drop(first);
    let (mut second, _) = build();
    second.set_state(saved).unwrap();
    for _ in 0..150 {
        second.step().unwrap();
    }
    assert_eq!(second.steps(), straight.steps());
    assert_eq!(second.time().to_bits(), straight.time().to_bits());
    assert_eq!(second.state(), straight.state());
    // a state from another case is refused
    let (mut other, _) = common::Box2d {
        length: 0.5,
        height: 0.25,
        fill_x: 0.1,
        fill_z: 0.1,
        dp: 0.005,
        layers: 3,
        c0: 20.0,
    }
    .build(1);
    assert!(other.set_state(straight.state()).is_err());
}

/// The health check flags a fluid density outside the band with the particle's position
/// (under density_out "stop": "remove" would have taken the particle out).
#[test]
fn health_check_reports_the_worst_density() {
    let (mut e, init) = common::WATER_COLUMN.build_with(1, |p| p.density_out = DensityOut::Stop);
    // the table's limits, but a tighter lost fraction (none is lost here)
    let limits = HealthLimits {
        max_lost_fraction: 0.01,
        ..HealthLimits::default()
    };
    assert!(e.check_health(&limits).is_ok());
    let mut s = e.state();
    let victim = (0..s.kind.len()).find(|&k| s.kind[k] == 0).unwrap();
    s.rho[victim] = 1500.0;
    e.set_state(s.clone()).unwrap();
    match e.check_health(&limits) {
        Err(sphwave_core::SphError::BlowUp {
            reason,
            particle,
            x,
            ..
        }) => {
            assert!(reason.contains("density"), "{reason}");
            assert_eq!(particle, s.id[victim] as usize);
            assert_eq!(x, init.pos[particle].x);
        }
        other => panic!("expected a blow-up, got {other:?}"),
    }
}
