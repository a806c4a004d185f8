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

/// The piston's near field sum_n m_n exp(-k_n x) (dimensionless) at `x` (m) in front of its
/// face, per unit of its displacement, at the angular frequency `omega` (rad/s) in depth
/// `depth` (m) under `gravity` (m s-2): the core's `motion::near_field::near_field_gain`, the
/// one the active absorption's full target uses. The caller checks the arguments.
#[pyfunction]
pub fn piston_near_field(omega: f64, depth: f64, gravity: f64, x: f64) -> f64 {
    sphwave_core::motion::near_field::near_field_gain(omega, depth, gravity, x)
}
