//! `PARAMETERS`: the core's table of settings ([`sphwave_core::params::specs`]) as a dict of
//! dicts, for the Python package to read its defaults and ranges from.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use sphwave_core::params::{specs, ParamSpec, Value};

/// One entry: default, bounds (None when unbounded), integer flag, choices, unit and doc.
fn entry<'py>(py: Python<'py>, s: &ParamSpec) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    match s.default {
        Value::Float(x) => d.set_item("default", x)?,
        Value::Int(k) => d.set_item("default", k)?,
        Value::Text(t) => d.set_item("default", t)?,
    }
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

/// The whole table, keyed by setting name, in the core's order.
pub fn parameters(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for s in specs() {
        out.set_item(s.name, entry(py, s)?)?;
    }
    Ok(out)
}
