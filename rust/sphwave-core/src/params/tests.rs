use std::collections::HashMap;

use super::*;
use crate::solver::awas::GainKind;

#[test]
fn the_defaults_are_valid() {
    assert_eq!(SolverParams::default().validate(), Ok(()));
    assert_eq!(HealthLimits::default().validate(), Ok(()));
}

#[test]
fn every_default_lies_in_its_range_and_names_are_unique() {
    let mut seen = std::collections::HashSet::new();
    for s in specs() {
        assert!(seen.insert(s.name), "{} twice", s.name);
        assert!(!s.doc.is_empty() && !s.unit.is_empty(), "{}", s.name);
        match (s.default, s.choices) {
            (Value::Text(t), Some(choices)) => assert!(choices.contains(&t), "{}", s.name),
            (Value::Text(_), None) | (_, Some(_)) => panic!("{}: text iff choices", s.name),
            _ => assert_eq!(s.check(s.default_f64()), Ok(()), "{}", s.name),
        }
        assert_eq!(
            s.range.integer,
            matches!(s.default, Value::Int(_)),
            "{}",
            s.name
        );
    }
}

/// The contract with the Python package: c0 = coef_sound sqrt(g d) at coef_sound 10 for the
/// paper's tank (d = 0.3 m), h = coef_h dp.
#[test]
fn the_default_sound_speed_and_smoothing_length_follow_the_coefficients() {
    let p = SolverParams::default();
    assert_eq!(p.c0, 10.0 * (9.81_f64 * 0.3).sqrt());
    assert_eq!(p.h, 2.5 * p.dp);
    assert_eq!(
        HealthLimits::default().dt_floor(&p),
        1e-3 * 0.3 * p.h / p.c0
    );
}

/// The doc comment of every field of `SolverParams` and `HealthLimits` states the table's
/// default and unit as "(default: D, U)" and its range: the documentation cannot drift from
/// the table; and every field but the domain has an entry in the table.
#[test]
fn the_field_docs_state_the_tables_defaults_units_and_ranges() {
    let docs = field_docs(include_str!("../params.rs"));
    for (field, doc) in &docs {
        if field == "domain" {
            continue;
        }
        if field == "damping" {
            // the zone's three entries in one struct: each default, unit and range stated
            for s in [DAMPING_X0, DAMPING_X1, DAMPING_STRENGTH] {
                let stated = format!("{} {}", short(s.default_f64()), s.unit);
                assert!(
                    doc.contains(&stated),
                    "`damping`: {} \"{stated}\": {doc}",
                    s.name
                );
            }
            assert!(doc.contains(&DAMPING_STRENGTH.range.interval()), "{doc}");
            continue;
        }
        if field == "awas" {
            // the absorption's five entries in one struct
            assert!(doc.contains("(default: \"off\""), "{doc}");
            let Value::Text(default_gain) = AWAS_GAIN.default else {
                panic!("awas_gain is a name")
            };
            assert_eq!(SolverParams::default().awas.gain.name(), default_gain);
            let gain = format!("awas_gain \"{default_gain}\"");
            assert!(
                doc.contains("awas_delay \"off\""),
                "`awas`: awas_delay: {doc}"
            );
            assert!(!SolverParams::default().awas.delay);
            assert!(doc.contains(&gain), "`awas`: {gain}: {doc}");
            for choice in GainKind::NAMES {
                assert!(doc.contains(&format!("\"{choice}\"")), "`awas`: {choice}");
            }
            for s in [
                AWAS_DEPTH,
                AWAS_STILL_LEVEL,
                AWAS_GAUGE_DISTANCE,
                AWAS_DRIFT_TIME,
                AWAS_MAX_DRIFT,
            ] {
                let stated = format!("{} {} {}", s.name, short(s.default_f64()), s.unit);
                assert!(doc.contains(&stated), "`awas`: \"{stated}\": {doc}");
            }
            for s in [AWAS_GAUGE_DISTANCE, AWAS_DRIFT_TIME, AWAS_MAX_DRIFT] {
                assert!(doc.contains(&s.range.interval()), "{}: {doc}", s.name);
            }
            continue;
        }
        let s = specs()
            .iter()
            .find(|s| s.name == field)
            .unwrap_or_else(|| panic!("field `{field}` has no entry in specs()"));
        let default = match s.default {
            Value::Text(t) => format!("\"{t}\""),
            v => short(v.as_f64()),
        };
        let stated = format!("{default}, {})", s.unit);
        assert!(
            doc.contains("(default: ") && doc.contains(&stated),
            "`{field}`: the doc should end in \"{stated}\": {doc}"
        );
        assert!(
            doc.contains(&s.range.interval()),
            "`{field}`: range {}",
            s.range.interval()
        );
        for choice in s.choices.unwrap_or(&[]) {
            assert!(
                doc.contains(&format!("\"{choice}\"")),
                "`{field}`: {choice}"
            );
        }
    }
    assert!(docs.len() >= 19, "{:?}", docs.keys());
    assert!(docs["h"].contains(&format!("coef_h in {}", COEF_H.range.interval())));
}

/// Doc comment of each `pub field:` of the structs, lines joined.
fn field_docs(source: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut doc = String::new();
    let mut inside = false;
    for line in source.lines().map(str::trim) {
        if line.starts_with("pub struct SolverParams")
            || line.starts_with("pub struct HealthLimits")
        {
            inside = true;
        } else if inside && line == "}" {
            inside = false;
        } else if let Some(text) = line.strip_prefix("///").filter(|_| inside) {
            doc.push_str(text);
        } else if let Some(field) = line.strip_prefix("pub ").filter(|_| inside) {
            let name = field.split(':').next().unwrap_or_default().to_string();
            out.insert(name, std::mem::take(&mut doc));
        }
    }
    out
}

fn refused(change: impl FnOnce(&mut SolverParams)) -> String {
    let mut p = SolverParams::default();
    change(&mut p);
    match p.validate() {
        Err(SphError::InvalidInput { name, .. }) => name,
        other => panic!("expected a refusal, got {other:?}"),
    }
}

fn accepted(change: impl FnOnce(&mut SolverParams)) {
    let mut p = SolverParams::default();
    change(&mut p);
    assert_eq!(p.validate(), Ok(()), "{p:?}");
}

#[test]
fn validate_takes_each_bound_and_refuses_just_past_it() {
    accepted(|p| p.alpha = 1.0);
    assert_eq!(refused(|p| p.alpha = 1.0 + 1e-12), "alpha");
    accepted(|p| p.cfl = 0.01);
    assert_eq!(refused(|p| p.cfl = 0.0099), "cfl");
    // h = coef_h dp as a caller computes it, where (3 dp) / dp > 3 in floating point
    accepted(|p| (p.dp, p.h) = (0.1, 3.0 * 0.1));
    accepted(|p| (p.dp, p.h) = (0.1, 0.5 * 0.1));
    assert_eq!(refused(|p| p.h = 3.01 * p.dp), "h");
    assert_eq!(refused(|p| p.h = 0.49 * p.dp), "h");
    accepted(|p| p.shepard_every = 1_000_000_000);
    assert_eq!(
        refused(|p| p.shepard_every = 1_000_000_001),
        "shepard_every"
    );
    accepted(|p| p.threads = 1024);
    assert_eq!(refused(|p| p.threads = 1025), "threads");
    accepted(|p| p.gravity = 0.0);
    assert_eq!(refused(|p| p.gravity = -1e-300), "gravity");
    assert_eq!(refused(|p| p.delta = f64::NAN), "delta");
    assert_eq!(
        refused(|p| p.alpha_boundary_factor = 10.5),
        "alpha_boundary_factor"
    );
    assert_eq!(refused(|p| p.dt_floor = 0.0), "dt_floor");
    // the density band, the engine's only one (HealthLimits holds none)
    assert_eq!(refused(|p| p.rho_min = 0.0), "rho_min");
    assert_eq!(refused(|p| p.rho_max = 0.7), "rho_max");
    // a band without rho0 would take still water's surface particles out at once
    assert_eq!(refused(|p| p.rho_min = 1.0), "rho_min");
    assert_eq!(refused(|p| p.rho_min = 1.25), "rho_min");
    assert_eq!(refused(|p| p.rho_max = 1.0), "rho_max");
    accepted(|p| (p.rho_min, p.rho_max) = (0.95, 1.05));
    assert_eq!(refused(|p| p.c0 = f64::INFINITY), "c0");
    accepted(|p| p.awas.gauge_distance = 0.5);
    assert_eq!(
        refused(|p| p.awas.gauge_distance = 0.49),
        "awas_gauge_distance"
    );
    assert_eq!(refused(|p| p.awas.depth = 0.0), "awas_depth");
    assert_eq!(refused(|p| p.awas.drift_time = 0.0), "awas_drift_time");
    accepted(|p| p.awas.max_drift = 0.0);
    accepted(|p| p.awas.max_drift = 10.0);
    assert_eq!(refused(|p| p.awas.max_drift = -1e-3), "awas_max_drift");
    assert_eq!(refused(|p| p.awas.max_drift = 10.5), "awas_max_drift");
    assert_eq!(refused(|p| p.awas.max_drift = f64::NAN), "awas_max_drift");
    assert_eq!(
        refused(|p| p.awas.still_level = f64::NAN),
        "awas_still_level"
    );
}

#[test]
fn health_limits_are_checked() {
    let bad = |change: fn(&mut HealthLimits)| {
        let mut l = HealthLimits::default();
        change(&mut l);
        match l.validate() {
            Err(SphError::InvalidInput { name, .. }) => name,
            other => panic!("expected a refusal, got {other:?}"),
        }
    };
    assert_eq!(bad(|l| l.max_lost_fraction = 1.5), "max_lost_fraction");
    assert_eq!(bad(|l| l.dt_floor_fraction = f64::NAN), "dt_floor_fraction");
}

#[test]
fn numbers_and_ranges_read_as_written() {
    let cases = [
        (0.013000000000000001, "0.013"),
        (17.155174168, "17.16"),
        (1000.0, "1000"),
        (1e-9, "1e-9"),
        (1e9, "1e9"),
        (1e-3, "0.001"),
        (0.0, "0"),
        (1.3, "1.3"),
    ];
    for (x, text) in cases {
        assert_eq!(short(x), text);
    }
    assert_eq!(ALPHA.range.describe(), "a finite number in [0, 1]");
    assert_eq!(DP.range.describe(), "a finite number > 0");
    assert_eq!(GRAVITY.range.interval(), ">= 0");
    assert_eq!(THREADS.range.describe(), "an integer in [0, 1024]");
    let err = ALPHA.check(2.0).unwrap_err().to_string();
    assert_eq!(
        err,
        "invalid `alpha`: must be a finite number in [0, 1], got 2"
    );
}

/// The default scheme's settings are the table's defaults (one home), the paper's are the
/// seed paper's, and `for_scheme` applies them over the defaults (h = coef_h dp).
#[test]
fn the_named_schemes_fix_their_settings() {
    let d = SolverParams::default();
    assert_eq!(SolverParams::for_scheme(Scheme::default()), d);
    assert_eq!(SCHEME.default, Value::Text(Scheme::LowDamping.name()));
    for (name, value) in Scheme::LowDamping.values() {
        let spec = specs().iter().find(|s| s.name == name).expect(name);
        assert_eq!(spec.default, value, "{name}");
    }
    let p = SolverParams::for_scheme(Scheme::Paper);
    assert_eq!(p.kernel, KernelKind::CubicSpline);
    assert_eq!(p.h, 1.3 * p.dp);
    assert_eq!(p.viscosity, Viscosity::Artificial);
    assert_eq!((p.delta, p.shepard_every), (0.0, 30));
    assert_eq!((p.integrator, p.cfl), (Integrator::Symplectic, 0.2));
    assert_eq!((d.integrator, d.cfl), (Integrator::Leapfrog, 0.3));
    assert_eq!(p.validate(), Ok(()));
    assert_eq!(
        SolverParams {
            kernel: d.kernel,
            h: d.h,
            viscosity: d.viscosity,
            delta: d.delta,
            shepard_every: d.shepard_every,
            integrator: d.integrator,
            cfl: d.cfl,
            ..p
        },
        d
    );
    for (k, name) in Scheme::NAMES.iter().enumerate() {
        assert_eq!(Scheme::parse(name), Some(Scheme::ALL[k]));
        assert_eq!(Scheme::ALL[k].name(), *name);
    }
    assert_eq!(Scheme::parse("PAPER"), Some(Scheme::Paper));
    assert_eq!(Scheme::parse("dualsphysics"), None);
}
