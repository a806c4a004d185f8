//! The core's settings: `PARAMETERS`, its table ([`sphwave_core::params::specs`]) as a dict
//! of dicts for the Python package to read its defaults and ranges from, and the Engine's
//! optional arguments into [`SolverParams`] and [`HealthLimits`] (`None` = the core's
//! default; no default is written here).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use sphwave_core::params::{
    parse_awas, parse_awas_gain, parse_awas_target, specs, DensityOut, Domain, HealthLimits,
    ParamSpec, Scheme, SolverParams, Value, Viscosity, AWAS_NAMES, AWAS_TARGET_NAMES,
    SHEPARD_EVERY, THREADS,
};
use sphwave_core::solver::awas::{AwasSettings, GainKind};
use sphwave_core::solver::damping_zone::DampingZone;
use sphwave_core::solver::mdbc::BoundaryKind;
use sphwave_core::{Integrator, KernelKind};

use crate::errors::{invalid, to_py};

/// One entry: default, bounds (None when unbounded), integer flag, choices, unit and doc.
fn entry<'py>(py: Python<'py>, s: &ParamSpec) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    set_value(&d, "default", s.default)?;
    d.set_item("min", s.range.min)?;
    d.set_item("max", s.range.max)?;
    d.set_item("min_inclusive", s.range.min_inclusive)?;
    d.set_item("max_inclusive", s.range.max_inclusive)?;
    d.set_item("integer", s.range.integer)?;
    match s.choices {
        Some(c) => d.set_item("choices", PyTuple::new(py, c)?)?,
        None => d.set_item("choices", py.None())?,
    }
    d.set_item("unit", s.unit)?;
    d.set_item("doc", s.doc)?;
    Ok(d)
}

/// `d[key] = value` as a Python float, int or str.
fn set_value(d: &Bound<'_, PyDict>, key: &str, value: Value) -> PyResult<()> {
    match value {
        Value::Float(x) => d.set_item(key, x),
        Value::Int(k) => d.set_item(key, k),
        Value::Text(t) => d.set_item(key, t),
    }
}

/// The named schemes ([`Scheme`]): name -> {setting: value} of the settings each one fixes.
pub fn schemes(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for scheme in Scheme::ALL {
        let bundle = PyDict::new(py);
        for (key, value) in scheme.values() {
            set_value(&bundle, key, value)?;
        }
        out.set_item(scheme.name(), bundle)?;
    }
    Ok(out)
}

/// The whole table, keyed by setting name, in the core's order.
pub fn parameters(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for s in specs() {
        out.set_item(s.name, entry(py, s)?)?;
    }
    Ok(out)
}

/// The Engine's optional settings as given (`None`: the core's default).
pub struct Settings<'a> {
    pub scheme: Option<&'a str>,
    pub rho0: Option<f64>,
    pub gamma: Option<f64>,
    pub gravity: Option<f64>,
    pub alpha: Option<f64>,
    pub alpha_boundary_factor: Option<f64>,
    pub delta: Option<f64>,
    pub viscosity: Option<&'a str>,
    pub nu: Option<f64>,
    pub laminar_alpha: Option<f64>,
    pub shifting: Option<f64>,
    pub shifting_surface_threshold: Option<f64>,
    pub cfl: Option<f64>,
    pub shepard_every: Option<i64>,
    pub kernel: Option<&'a str>,
    pub boundary: Option<&'a str>,
    pub integrator: Option<&'a str>,
    pub threads: Option<i64>,
    pub dt_floor: Option<f64>,
    pub damping_x0: Option<f64>,
    pub damping_x1: Option<f64>,
    pub damping_strength: Option<f64>,
    pub awas: Option<&'a str>,
    pub awas_gain: Option<&'a str>,
    pub awas_delay: Option<&'a str>,
    pub awas_depth: Option<f64>,
    pub awas_still_level: Option<f64>,
    pub awas_gauge_distance: Option<f64>,
    pub awas_drift_time: Option<f64>,
    pub awas_max_drift: Option<f64>,
    pub awas_target: Option<&'a str>,
    pub density_out: Option<&'a str>,
    pub rho_min: Option<f64>,
    pub rho_max: Option<f64>,
}

/// A whole-number setting in the core's integer type, checked against its range first.
fn whole<T: TryFrom<i64>>(spec: &ParamSpec, v: i64) -> PyResult<T> {
    spec.check(v as f64).map_err(to_py)?;
    T::try_from(v).map_err(|_| invalid(spec.name, format!("{v} is out of range")))
}

/// A setting given by name: `default` when not given, else the named choice, or an error
/// naming the setting and its allowed names.
fn choice<T>(
    setting: &str,
    given: Option<&str>,
    default: T,
    parse: fn(&str) -> Option<T>,
    names: &[&str],
) -> PyResult<T> {
    match given {
        None => Ok(default),
        Some(name) => parse(name).ok_or_else(|| {
            invalid(
                setting,
                format!("unknown {setting} {name:?}: allowed are {names:?}"),
            )
        }),
    }
}

impl Settings<'_> {
    /// The solver parameters: these settings over the core's defaults, with the case's
    /// spacing, smoothing length, sound speed and domain (x_min, x_max, z_min, z_max).
    /// The core checks the ranges ([`SolverParams::validate`]).
    pub fn solver_params(
        &self,
        dp: f64,
        h: f64,
        c0: f64,
        domain: (f64, f64, f64, f64),
    ) -> PyResult<SolverParams> {
        let scheme = choice(
            "scheme",
            self.scheme,
            Scheme::default(),
            Scheme::parse,
            &Scheme::NAMES,
        )?;
        let d = SolverParams::for_scheme(scheme);
        let kernel = choice(
            "kernel",
            self.kernel,
            d.kernel,
            KernelKind::parse,
            &KernelKind::NAMES,
        )?;
        let boundary = choice(
            "boundary",
            self.boundary,
            d.boundary,
            BoundaryKind::parse,
            &BoundaryKind::NAMES,
        )?;
        let integrator = choice(
            "integrator",
            self.integrator,
            d.integrator,
            Integrator::parse,
            &Integrator::NAMES,
        )?;
        let viscosity = choice(
            "viscosity",
            self.viscosity,
            d.viscosity,
            Viscosity::parse,
            &Viscosity::NAMES,
        )?;
        let on = choice("awas", self.awas, d.awas.on, parse_awas, &AWAS_NAMES)?;
        let gain = choice(
            "awas_gain",
            self.awas_gain,
            d.awas.gain,
            parse_awas_gain,
            &GainKind::NAMES,
        )?;
        let delay = choice(
            "awas_delay",
            self.awas_delay,
            d.awas.delay,
            parse_awas,
            &AWAS_NAMES,
        )?;
        let near_field = choice(
            "awas_target",
            self.awas_target,
            d.awas.near_field,
            parse_awas_target,
            &AWAS_TARGET_NAMES,
        )?;
        let density_out = choice(
            "density_out",
            self.density_out,
            d.density_out,
            DensityOut::parse,
            &DensityOut::NAMES,
        )?;
        Ok(SolverParams {
            dp,
            h,
            rho0: self.rho0.unwrap_or(d.rho0),
            gamma: self.gamma.unwrap_or(d.gamma),
            c0,
            gravity: self.gravity.unwrap_or(d.gravity),
            alpha: self.alpha.unwrap_or(d.alpha),
            alpha_boundary_factor: self
                .alpha_boundary_factor
                .unwrap_or(d.alpha_boundary_factor),
            delta: self.delta.unwrap_or(d.delta),
            viscosity,
            nu: self.nu.unwrap_or(d.nu),
            laminar_alpha: self.laminar_alpha.unwrap_or(d.laminar_alpha),
            shifting: self.shifting.unwrap_or(d.shifting),
            shifting_surface_threshold: self
                .shifting_surface_threshold
                .unwrap_or(d.shifting_surface_threshold),
            cfl: self.cfl.unwrap_or(d.cfl),
            shepard_every: self
                .shepard_every
                .map_or(Ok(d.shepard_every), |v| whole(&SHEPARD_EVERY, v))?,
            kernel,
            boundary,
            integrator,
            damping: DampingZone {
                x0: self.damping_x0.unwrap_or(d.damping.x0),
                x1: self.damping_x1.unwrap_or(d.damping.x1),
                strength: self.damping_strength.unwrap_or(d.damping.strength),
            },
            awas: AwasSettings {
                on,
                gain,
                delay,
                depth: self.awas_depth.unwrap_or(d.awas.depth),
                still_level: self.awas_still_level.unwrap_or(d.awas.still_level),
                gauge_distance: self.awas_gauge_distance.unwrap_or(d.awas.gauge_distance),
                drift_time: self.awas_drift_time.unwrap_or(d.awas.drift_time),
                max_drift: self.awas_max_drift.unwrap_or(d.awas.max_drift),
                near_field,
            },
            domain: Domain {
                x_min: domain.0,
                x_max: domain.1,
                z_min: domain.2,
                z_max: domain.3,
            },
            dt_floor: self.dt_floor.unwrap_or(d.dt_floor),
            rho_min: self.rho_min.unwrap_or(d.rho_min),
            rho_max: self.rho_max.unwrap_or(d.rho_max),
            density_out,
            threads: self.threads.map_or(Ok(d.threads), |v| whole(&THREADS, v))?,
        })
    }
}

/// The health limits: those given over the core's defaults (checked by the core). The
/// density band is not among them: it is the engine's (`rho_min`, `rho_max` of
/// [`SolverParams`], set when the engine is built).
pub fn health_limits(max_lost_fraction: Option<f64>) -> HealthLimits {
    let d = HealthLimits::default();
    HealthLimits {
        max_lost_fraction: max_lost_fraction.unwrap_or(d.max_lost_fraction),
        ..d
    }
}
