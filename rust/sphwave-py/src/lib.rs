//! `sphwave._core`: the thin pyo3 binding of `sphwave-core`. Each file mirrors a core module
//! and only converts types and calls the core; errors are converted in `errors.rs`.

use pyo3::prelude::*;

mod engine;
mod errors;
mod measure;
mod motion;
mod params;
mod particles;
mod solver;
mod state;

/// The compiled core of sphwave (Rust). Use the `sphwave` package rather than this module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // the core logs through `log`; forward it to Python's `logging` (logger "sphwave_core")
    let _ = pyo3_log::try_init();
    m.add_class::<engine::PyEngine>()?;
    m.add_function(wrap_pyfunction!(motion::goring_motion, m)?)?;
    m.add_function(wrap_pyfunction!(motion::goring_stroke, m)?)?;
    m.add_function(wrap_pyfunction!(motion::rayleigh_motion, m)?)?;
    m.add_function(wrap_pyfunction!(motion::table_motion, m)?)?;
    m.add_function(wrap_pyfunction!(solver::piston_transfer, m)?)?;
    m.add_function(wrap_pyfunction!(solver::piston_near_field, m)?)?;
    m.add(
        "SimulationError",
        m.py().get_type::<errors::SimulationError>(),
    )?;
    m.add("PARAMETERS", params::parameters(m.py())?)?;
    m.add("SCHEMES", params::schemes(m.py())?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("__build__", sphwave_core::BUILD_ID)?;
    Ok(())
}
