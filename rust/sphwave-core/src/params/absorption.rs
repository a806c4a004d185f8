//! The table entries of issue 16's absorption: the damping zone (Altomare et al. 2017;
//! docs/formulation.md, "Wave makers"; [`crate::solver::damping_zone`]): where the velocity
//! relaxation starts and ends and how strong it is, off by default (x0 = x1 = 0); and the
//! active absorption at the paddle (AWAS; docs/formulation.md, "Active absorption";
//! [`crate::solver::awas`]), off by default. Re-exported by [`super`].

use super::spec::{ParamSpec, Range, Value};
use super::PAPER_DEPTH;
use crate::error::{Result, SphError};
use crate::solver::awas::{AwasSettings, GainKind};
use crate::solver::damping_zone::DampingZone;

/// Start of the damping zone's ramp.
pub const DAMPING_X0: ParamSpec = ParamSpec {
    name: "damping_x0",
    default: Value::Float(0.0),
    range: Range::ANY,
    choices: None,
    unit: "m",
    doc: "Damping zone: x where its quadratic ramp f starts (f = 0); off while equal to \
          damping_x1 (the default).",
};
/// End of the damping zone's ramp.
pub const DAMPING_X1: ParamSpec = ParamSpec {
    name: "damping_x1",
    default: Value::Float(0.0),
    range: Range::ANY,
    choices: None,
    unit: "m",
    doc: "Damping zone: x where its ramp reaches f = 1 (and stays 1 beyond); below damping_x0 \
          the zone rises towards -x.",
};
/// Strength beta of the damping zone.
pub const DAMPING_STRENGTH: ParamSpec = ParamSpec {
    name: "damping_strength",
    default: Value::Float(10.0),
    range: Range::closed(0.0, 1000.0),
    choices: None,
    unit: "s-1",
    doc: "Damping zone: strength beta of v <- v max(0, 1 - dt beta f(x)) at the end of every \
          step (Altomare et al. 2017; DualSPHysics' redumax, default 10); 0 is off.",
};

/// The default zone: off (x0 = x1 = 0), at the default strength.
pub(super) fn default_zone() -> DampingZone {
    DampingZone {
        x0: DAMPING_X0.default_f64(),
        x1: DAMPING_X1.default_f64(),
        strength: DAMPING_STRENGTH.default_f64(),
    }
}

/// Checks the zone's three settings against their ranges.
pub(super) fn check(zone: &DampingZone) -> Result<()> {
    DAMPING_X0.check(zone.x0)?;
    DAMPING_X1.check(zone.x1)?;
    DAMPING_STRENGTH.check(zone.strength)
}

/// The names of the choices of [`AWAS`]: off, on.
pub const AWAS_NAMES: [&str; 2] = ["off", "on"];

/// Active absorption at the paddle, on or off.
pub const AWAS: ParamSpec = ParamSpec {
    name: "awas",
    default: Value::Text(AWAS_NAMES[0]),
    range: Range::ANY,
    choices: Some(&AWAS_NAMES),
    unit: "-",
    doc: "Active absorption at the paddle (motion group 0, whose law must state its target \
          elevation): its velocity corrected by -G (eta_measured - eta_target) (Schaffer & \
          Klopman 2000; DualSPHysics' AWAS, Altomare et al. 2017), G set by awas_gain.",
};
/// The default gain (its name is the default of [`AWAS_GAIN`]).
const DEFAULT_GAIN: GainKind = GainKind::Matched;
/// The gain of the absorption's correction.
pub const AWAS_GAIN: ParamSpec = ParamSpec {
    name: "awas_gain",
    default: Value::Text(DEFAULT_GAIN.name()),
    range: Range::ANY,
    choices: Some(&GainKind::NAMES),
    unit: "-",
    doc: "Active absorption: the gain G of the correction. matched: omega / m1(kd), m1 the \
          piston's height-to-stroke ratio, at the paddle law's component of largest target \
          elevation (exact for a regular train; Schaffer & Klopman 2000); shallow: the \
          long-wave limit sqrt(g/d) (DualSPHysics' AWAS), 13 % above it at kd = 1.04.",
};
/// Parses a name of [`AWAS_GAIN`]'s choices (any case).
pub fn parse_awas_gain(name: &str) -> Option<GainKind> {
    GainKind::parse(name)
}

/// Delay compensation of the absorption's gauge.
pub const AWAS_DELAY: ParamSpec = ParamSpec {
    name: "awas_delay",
    default: Value::Text(AWAS_NAMES[0]),
    range: Range::ANY,
    choices: Some(&AWAS_NAMES),
    unit: "-",
    doc: "Active absorption: on delays eta_measured - eta_target by the phase k D of the \
          wave coming back, which passes the gauge (D = awas_gauge_distance h in front of the \
          paddle) before it reaches the paddle: a first-order all-pass tuned at the paddle \
          law's main component (omega, k), exact there; off reads it undelayed.",
};
/// Still-water depth in front of the paddle.
pub const AWAS_DEPTH: ParamSpec = ParamSpec {
    name: "awas_depth",
    default: Value::Float(PAPER_DEPTH),
    range: Range::POSITIVE,
    choices: None,
    unit: "m",
    doc: "Active absorption: still-water depth d in front of the paddle, of the gain \
          (omega / m1(kd) or sqrt(g/d); the default is the paper's tank's).",
};
/// z of the still-water surface.
pub const AWAS_STILL_LEVEL: ParamSpec = ParamSpec {
    name: "awas_still_level",
    default: Value::Float(PAPER_DEPTH),
    range: Range::ANY,
    choices: None,
    unit: "m",
    doc: "Active absorption: z of the still-water surface, from which the gauge measures eta \
          (the default: the paper's tank, bed at z = 0).",
};
/// Distance of the gauge in front of the paddle.
pub const AWAS_GAUGE_DISTANCE: ParamSpec = ParamSpec {
    name: "awas_gauge_distance",
    default: Value::Float(2.0),
    range: Range::closed(0.5, 1000.0),
    choices: None,
    unit: "1",
    doc: "Active absorption: distance of the gauge in front of the paddle's face, in units of \
          h; the gauge moves with the paddle. 2 (the kernel's support, 5 dp at h = 2.5 dp, \
          DualSPHysics' default) keeps the paddle out of its reading.",
};
/// Time constant of the drift filters.
pub const AWAS_DRIFT_TIME: ParamSpec = ParamSpec {
    name: "awas_drift_time",
    default: Value::Float(10.0),
    range: Range::closed(0.01, 1e6),
    choices: None,
    unit: "s",
    doc: "Active absorption: time constant tau of the drift control, a running mean of \
          eta_measured - eta_target taken off and a leak -X_c / tau of the correction's \
          displacement (a high-pass of cut-off 1 / (2 pi tau)): several wave periods.",
};

/// The stroke limit of the absorption's correction.
pub const AWAS_MAX_DRIFT: ParamSpec = ParamSpec {
    name: "awas_max_drift",
    default: Value::Float(0.1),
    range: Range::closed(0.0, 10.0),
    choices: None,
    unit: "m",
    doc: "Active absorption: the limit L of the correction's displacement |X_c| (the paddle \
          leaves its law by at most L): from L / 2 on, its velocity away from home falls \
          smoothly to 0 at L (DualSPHysics' AWAS limits the stroke too); 0 is no limit. The \
          tank leaves L more room behind the paddle.",
};

/// The names of the choices of [`AWAS_TARGET`]: the progressive wave alone, or with the
/// piston's near field (its evanescent modes).
pub const AWAS_TARGET_NAMES: [&str; 2] = ["progressive", "full"];

/// What the absorption's eta_target includes.
pub const AWAS_TARGET: ParamSpec = ParamSpec {
    name: "awas_target",
    default: Value::Text(AWAS_TARGET_NAMES[0]),
    range: Range::ANY,
    choices: Some(&AWAS_TARGET_NAMES),
    unit: "-",
    doc: "Active absorption: eta_target at the gauge. progressive: the paddle law's \
          progressive wave of linear theory; full: with the piston's near field, its \
          evanescent modes (Havelock 1929), in phase with the law's displacement and decaying \
          as exp(-k_n D) (motion::near_field).",
};

/// Parses a name of [`AWAS_TARGET_NAMES`] (any case): false for progressive, true for full.
pub fn parse_awas_target(name: &str) -> Option<bool> {
    match name.to_ascii_lowercase().as_str() {
        "progressive" => Some(false),
        "full" => Some(true),
        _ => None,
    }
}

/// Parses a name of [`AWAS_NAMES`] (any case): false for off, true for on.
pub fn parse_awas(name: &str) -> Option<bool> {
    match name.to_ascii_lowercase().as_str() {
        "off" => Some(false),
        "on" => Some(true),
        _ => None,
    }
}

/// The default absorption: off, at the table's defaults.
pub(super) fn default_awas() -> AwasSettings {
    AwasSettings {
        on: false,
        gain: DEFAULT_GAIN,
        delay: matches!(AWAS_DELAY.default, Value::Text(t) if parse_awas(t) == Some(true)),
        depth: AWAS_DEPTH.default_f64(),
        still_level: AWAS_STILL_LEVEL.default_f64(),
        gauge_distance: AWAS_GAUGE_DISTANCE.default_f64(),
        drift_time: AWAS_DRIFT_TIME.default_f64(),
        max_drift: AWAS_MAX_DRIFT.default_f64(),
        near_field: matches!(AWAS_TARGET.default, Value::Text(t) if parse_awas_target(t) == Some(true)),
    }
}

/// Checks the absorption's settings against their ranges (checked whether on or off).
pub(super) fn check_awas(awas: &AwasSettings) -> Result<()> {
    AWAS_DEPTH.check(awas.depth)?;
    AWAS_STILL_LEVEL.check(awas.still_level)?;
    AWAS_GAUGE_DISTANCE.check(awas.gauge_distance)?;
    AWAS_DRIFT_TIME.check(awas.drift_time)?;
    AWAS_MAX_DRIFT.check(awas.max_drift)
}

/// The error of an engine asked to absorb with a paddle that cannot (`why`).
pub fn awas_refused(why: &str) -> SphError {
    SphError::invalid("awas", format!("= \"on\" {why}"))
}
