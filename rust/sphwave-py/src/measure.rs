//! Measurements: points in as an (M, 2) array, interpolated samples out as a dict of arrays.

use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sphwave_core::measure::Sample;
use sphwave_core::Vec2;

use crate::errors::invalid;

/// Points from an (M, 2) array [x, z] (m), every coordinate finite.
pub fn points_of(points: &PyArrayLike2<'_, f64, AllowTypeChange>) -> PyResult<Vec<Vec2>> {
    let arr = points.as_array();
    if arr.ncols() != 2 {
        return Err(invalid(
            "points",
            format!("must have shape (M, 2), got {:?}", arr.shape()),
        ));
    }
    let pts: Vec<Vec2> = arr
        .rows()
        .into_iter()
        .map(|r| Vec2::new(r[0], r[1]))
        .collect();
    if pts.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(invalid("points", "has a non-finite coordinate"));
    }
    Ok(pts)
}

/// A column of the samples' dict: its key and the field it reads.
type Column = (&'static str, fn(&Sample) -> f64);

/// The samples as a dict of (M,) arrays: "fraction" (-), "vx", "vz" (m/s), "pressure" (Pa).
pub fn samples_dict<'py>(py: Python<'py>, samples: &[Sample]) -> PyResult<Bound<'py, PyDict>> {
    let columns: [Column; 4] = [
        ("fraction", |s| s.fraction),
        ("vx", |s| s.vel.x),
        ("vz", |s| s.vel.y),
        ("pressure", |s| s.pressure),
    ];
    let out = PyDict::new(py);
    for (name, column) in columns {
        let values: Vec<f64> = samples.iter().map(column).collect();
        out.set_item(name, values.into_pyarray(py))?;
    }
    Ok(out)
}
