//! The solver's plain functions (core module `solver`): the piston's transfer function that
//! the active absorption's matched gain is built on, so that the Python side computes its
//! strokes with the same function.

use pyo3::prelude::*;

/// The piston's height-to-stroke ratio H/S = m1(kd) = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)
/// (dimensionless) at the dimensionless depth `kd` > 0 (Biesel & Suquet 1951): the core's
/// `solver::awas::piston_transfer`. The caller checks `kd`.
#[pyfunction]
pub fn piston_transfer(kd: f64) -> f64 {
    sphwave_core::solver::awas::piston_transfer(kd)
}
