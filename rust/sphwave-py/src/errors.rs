//! The one place where core errors become Python exceptions.
//!
//! A Rust panic is not converted here: pyo3 catches it at every call from Python and raises
//! `pyo3_runtime.PanicException` (a `BaseException`), which `sphwave.simulate` turns into
//! `sphwave.InternalError`.

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::{PyErr, PyResult, Python};
use sphwave_core::SphError;

create_exception!(
    sphwave._core,
    SimulationError,
    PyRuntimeError,
    "The simulation became unphysical (non-finite state or collapsing time step). The \
     message says which check failed, the simulated time, the step and the worst particle."
);

/// Converts a core error: bad input -> `ValueError`, blow-up -> `SimulationError`.
pub fn to_py(err: SphError) -> PyErr {
    match err {
        SphError::InvalidInput { .. } => PyValueError::new_err(err.to_string()),
        SphError::BlowUp { .. } => SimulationError::new_err(err.to_string()),
    }
}

/// A `ValueError` naming the argument, for checks made in the binding itself.
pub fn invalid(name: &str, message: impl std::fmt::Display) -> PyErr {
    to_py(SphError::invalid(name, message.to_string()))
}

/// Converts an error of the engine's construction, naming the arrays as the caller passed
/// them (the core names positions and velocities by their pair, and the density `density`).
pub fn engine_input(err: SphError) -> PyErr {
    match err {
        SphError::InvalidInput { name, message } => {
            let name = match name.as_str() {
                "positions" => "x/z",
                "velocities" => "vx/vz",
                "density" => "rho",
                other => other,
            };
            to_py(SphError::invalid(name, message))
        }
        other => to_py(other),
    }
}

/// Raises the exception that Python code run during a core call left pending, if any.
///
/// The core logs through pyo3-log, which runs Python's `logging` on the calling thread; when
/// that raises (a filter that fails, or the `KeyboardInterrupt` that a Ctrl-C arriving just
/// then turns into), pyo3-log leaves the exception set instead of dropping it. Unraised, a
/// Ctrl-C consumed that way was lost (`advance` then ran on for ever) and any other error
/// surfaced later as a `SystemError`.
pub fn pending(py: Python<'_>) -> PyResult<()> {
    PyErr::take(py).map_or(Ok(()), Err)
}
