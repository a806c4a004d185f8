//! The engine's checkpoint state ([`EngineState`]) as a dict of scalars and 1-D arrays
//! (keys `time`, `steps`, `dt_last`, `dt_min`, `dt_max`, `n_lost`, `x`, `z`, `vx`, `vz`,
//! `ox`, `oz`, `rho`, `mass`, `kind`, `group`, `id`, `lost`, and the leapfrog's kept rates
//! `ax`, `az`, `drho`, `dt_next`, empty arrays and 0 for the symplectic integrator, and the
//! active absorption's controller `awas`, empty when it is off) and back.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sphwave_core::{EngineState, Vec2};

use crate::errors::invalid;
use crate::particles::{pair_vec, vec_of, Floats, Ints};

/// The state as a dict.
pub fn to_dict(py: Python<'_>, s: EngineState) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", s.time)?;
    d.set_item("steps", s.steps)?;
    d.set_item("dt_last", s.dt_last)?;
    d.set_item("dt_min", s.dt_min)?;
    d.set_item("dt_max", s.dt_max)?;
    d.set_item("n_lost", s.n_lost)?;
    let xs = |v: &[Vec2]| v.iter().map(|p| p.x).collect::<Vec<f64>>();
    let zs = |v: &[Vec2]| v.iter().map(|p| p.y).collect::<Vec<f64>>();
    d.set_item("x", xs(&s.pos).into_pyarray(py))?;
    d.set_item("z", zs(&s.pos).into_pyarray(py))?;
    d.set_item("vx", xs(&s.vel).into_pyarray(py))?;
    d.set_item("vz", zs(&s.vel).into_pyarray(py))?;
    d.set_item("ox", xs(&s.origin).into_pyarray(py))?;
    d.set_item("oz", zs(&s.origin).into_pyarray(py))?;
    d.set_item("rho", s.rho.into_pyarray(py))?;
    d.set_item("mass", s.mass.into_pyarray(py))?;
    d.set_item("kind", s.kind.into_pyarray(py))?;
    d.set_item("group", s.group.into_pyarray(py))?;
    d.set_item("id", s.id.into_pyarray(py))?;
    d.set_item("lost", s.lost.into_pyarray(py))?;
    d.set_item("ax", xs(&s.acc).into_pyarray(py))?;
    d.set_item("az", zs(&s.acc).into_pyarray(py))?;
    d.set_item("drho", s.drho.into_pyarray(py))?;
    d.set_item("dt_next", s.dt_next)?;
    d.set_item("awas", s.awas.into_pyarray(py))?;
    Ok(d)
}

/// The state from a dict of [`to_dict`]'s keys, every key required (but `awas`, empty when
/// absent), each of the right type and range (the core then checks that it belongs to the
/// engine's case).
pub fn from_dict(state: &Bound<'_, PyDict>) -> PyResult<EngineState> {
    let item = |key: &str| -> PyResult<Bound<'_, PyAny>> {
        state
            .get_item(key)?
            .ok_or_else(|| invalid("state", format!("has no `{key}` entry")))
    };
    let wrong =
        |key: &str, e: PyErr| invalid("state", format!("entry `{key}` has the wrong type: {e}"));
    let scalar =
        |key: &str| -> PyResult<f64> { item(key)?.extract::<f64>().map_err(|e| wrong(key, e)) };
    let count =
        |key: &str| -> PyResult<u64> { item(key)?.extract::<u64>().map_err(|e| wrong(key, e)) };
    let f64s = |key: &str| -> PyResult<Vec<f64>> {
        let a = item(key)?
            .extract::<Floats<'_>>()
            .map_err(|e| wrong(key, e))?;
        Ok(vec_of(&a))
    };
    let ints = |key: &str| -> PyResult<Vec<i64>> {
        let a = item(key)?
            .extract::<Ints<'_>>()
            .map_err(|e| wrong(key, e))?;
        Ok(a.as_array().iter().copied().collect())
    };
    let narrow = |key: &str, v: Vec<i64>, max: i64| -> PyResult<Vec<i64>> {
        if let Some(bad) = v.iter().find(|&&x| x < 0 || x > max) {
            return Err(invalid(
                "state",
                format!("entry `{key}` has out-of-range value {bad}"),
            ));
        }
        Ok(v)
    };
    let kind = narrow("kind", ints("kind")?, 255)?;
    let group = narrow("group", ints("group")?, u32::MAX as i64)?;
    let id = narrow("id", ints("id")?, u32::MAX as i64)?;
    let lost = ints("lost")?;
    Ok(EngineState {
        time: scalar("time")?,
        steps: count("steps")?,
        dt_last: scalar("dt_last")?,
        dt_min: scalar("dt_min")?,
        dt_max: scalar("dt_max")?,
        n_lost: count("n_lost")?,
        pos: pair_vec(&f64s("x")?, &f64s("z")?),
        vel: pair_vec(&f64s("vx")?, &f64s("vz")?),
        origin: pair_vec(&f64s("ox")?, &f64s("oz")?),
        rho: f64s("rho")?,
        mass: f64s("mass")?,
        kind: kind.into_iter().map(|k| k as u8).collect(),
        group: group.into_iter().map(|g| g as u32).collect(),
        id: id.into_iter().map(|g| g as u32).collect(),
        lost: lost.into_iter().map(|l| l != 0).collect(),
        acc: pair_vec(&f64s("ax")?, &f64s("az")?),
        drho: f64s("drho")?,
        dt_next: scalar("dt_next")?,
        awas: match state.get_item("awas")? {
            None => Vec::new(),
            Some(_) => f64s("awas")?,
        },
    })
}
