//! Prescribed motions: the piston laws as plain functions, and the Python motion
//! specifications (`{"law": "goring", ...}`) into core motions.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use sphwave_core::motion::Still;
use sphwave_core::params::GRAVITY;
use sphwave_core::{GoringPiston, HarmonicPiston, Motion, RayleighPiston, TabulatedPiston};

use crate::errors::{invalid, to_py};

/// (X_p (m), U_p (m/s)) at time t (s) of the piston law `new` builds for a solitary wave of
/// height `wave_height` (m) in depth `depth` (m), `gravity` (m/s^2) `None` being the core's.
fn piston_at<M: Motion>(
    new: fn(f64, f64, f64) -> sphwave_core::error::Result<M>,
    t: f64,
    wave_height: f64,
    depth: f64,
    gravity: Option<f64>,
) -> PyResult<(f64, f64)> {
    let g = gravity.unwrap_or(GRAVITY.default_f64());
    let law = new(wave_height, depth, g).map_err(to_py)?;
    Ok((law.displacement(t).x, law.velocity(t).x))
}

/// Goring (1978) piston position X_p (m) and velocity U_p (m/s) at time t (s) for a
/// solitary wave of height `wave_height` (m) in depth `depth` (m); `gravity` (m/s^2) `None`
/// takes the core's default.
#[pyfunction]
#[pyo3(signature = (t, wave_height, depth, gravity = None))]
pub fn goring_motion(
    t: f64,
    wave_height: f64,
    depth: f64,
    gravity: Option<f64>,
) -> PyResult<(f64, f64)> {
    piston_at(GoringPiston::new, t, wave_height, depth, gravity)
}

/// Rayleigh-type piston (Guizien & Barthelemy 2002) position X_p (m) and velocity U_p (m/s),
/// arguments as [`goring_motion`].
#[pyfunction]
#[pyo3(signature = (t, wave_height, depth, gravity = None))]
pub fn rayleigh_motion(
    t: f64,
    wave_height: f64,
    depth: f64,
    gravity: Option<f64>,
) -> PyResult<(f64, f64)> {
    piston_at(RayleighPiston::new, t, wave_height, depth, gravity)
}

/// Displacement X (m) and velocity U (m/s) at time t (s) of the piston that follows the table
/// (`time` (s), `displacement` (m), `velocity` (m/s)) by cubic Hermite interpolation, as the
/// engine's motion `{"law": "table", ...}` does.
#[pyfunction]
pub fn table_motion(
    t: f64,
    time: Vec<f64>,
    displacement: Vec<f64>,
    velocity: Vec<f64>,
) -> PyResult<(f64, f64)> {
    let table = TabulatedPiston::new(time, displacement, velocity).map_err(to_py)?;
    Ok(table.at(t))
}

/// Goring piston stroke sqrt(16 H d / 3) (m).
#[pyfunction]
pub fn goring_stroke(wave_height: f64, depth: f64) -> PyResult<f64> {
    // the stroke does not depend on gravity
    let p = GoringPiston::new(wave_height, depth, GRAVITY.default_f64()).map_err(to_py)?;
    Ok(p.stroke())
}

fn number(spec: &Bound<'_, PyDict>, key: &str, index: usize) -> PyResult<Option<f64>> {
    match spec.get_item(key)? {
        None => Ok(None),
        Some(v) => v.extract::<f64>().map(Some).map_err(|_| {
            invalid(
                "motions",
                format!("motion {index}: `{key}` must be a number, got {v}"),
            )
        }),
    }
}

fn numbers(spec: &Bound<'_, PyDict>, key: &str, index: usize, law: &str) -> PyResult<Vec<f64>> {
    let value = spec.get_item(key)?.ok_or_else(|| {
        invalid(
            "motions",
            format!("motion {index} ({law}) needs `{key}` (a list of numbers)"),
        )
    })?;
    value.extract::<Vec<f64>>().map_err(|_| {
        invalid(
            "motions",
            format!("motion {index}: `{key}` must be a list of numbers, got {value}"),
        )
    })
}

/// The core motions of a list of specification dicts; `gravity` (m/s^2) is the engine's,
/// used where a dict gives none.
pub fn laws(list: &Bound<'_, PyList>, gravity: f64) -> PyResult<Vec<Box<dyn Motion>>> {
    list.iter()
        .enumerate()
        .map(|(i, spec)| from_spec(&spec, i, gravity))
        .collect()
}

/// Builds the core motion of one specification dict.
fn from_spec(spec: &Bound<'_, PyAny>, index: usize, gravity: f64) -> PyResult<Box<dyn Motion>> {
    let spec = spec.cast::<PyDict>().map_err(|_| {
        invalid(
            "motions",
            format!("motion {index} must be a dict such as {{\"law\": \"goring\", \"wave_height\": 0.09, \"depth\": 0.3}}"),
        )
    })?;
    let law: String = match spec.get_item("law")? {
        Some(v) => v
            .extract()
            .map_err(|_| invalid("motions", format!("motion {index}: `law` must be a string")))?,
        None => {
            return Err(invalid(
                "motions",
                format!("motion {index} has no `law` key"),
            ))
        }
    };
    let need = |key: &str, unit: &str| -> PyResult<f64> {
        number(spec, key, index)?.ok_or_else(|| {
            invalid(
                "motions",
                format!("motion {index} ({law}) needs `{key}` ({unit})"),
            )
        })
    };
    match law.as_str() {
        "goring" | "rayleigh" => {
            let h = need("wave_height", "m")?;
            let d = need("depth", "m")?;
            let g = number(spec, "gravity", index)?.unwrap_or(gravity);
            if law == "goring" {
                Ok(Box::new(GoringPiston::new(h, d, g).map_err(to_py)?))
            } else {
                Ok(Box::new(RayleighPiston::new(h, d, g).map_err(to_py)?))
            }
        }
        "harmonic" => {
            let mut piston = HarmonicPiston::new(
                numbers(spec, "amplitudes", index, &law)?,
                numbers(spec, "frequencies", index, &law)?,
                numbers(spec, "phases", index, &law)?,
                need("ramp", "s")?,
            )
            .map_err(to_py)?;
            // the target wave of active absorption, when the spec states it
            if spec.contains("elevations")? || spec.contains("wave_numbers")? {
                piston = piston
                    .with_target(
                        numbers(spec, "elevations", index, &law)?,
                        numbers(spec, "wave_numbers", index, &law)?,
                    )
                    .map_err(to_py)?;
            }
            Ok(Box::new(piston))
        }
        "table" => {
            let piston = TabulatedPiston::new(
                numbers(spec, "time", index, &law)?,
                numbers(spec, "displacement", index, &law)?,
                numbers(spec, "velocity", index, &law)?,
            );
            Ok(Box::new(piston.map_err(to_py)?))
        }
        "still" => Ok(Box::new(Still)),
        other => Err(invalid(
            "motions",
            format!("motion {index}: unknown law {other:?}; known laws: \"goring\", \"rayleigh\", \"harmonic\", \"table\", \"still\""),
        )),
    }
}
