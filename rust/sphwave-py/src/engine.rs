//! `Engine`: the core engine behind numpy arrays. Each method converts its arguments, calls
//! the core and converts the result; `advance` releases the GIL and returns to Python every
//! 100 ms of wall time to check for Ctrl-C.

use std::time::{Duration, Instant};

use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use sphwave_core::engine::Advance;
use sphwave_core::Engine;

use crate::errors::{engine_input, invalid, pending, to_py};
use crate::particles::{self, Floats, Ints};
use crate::{measure, motion, params, state};

/// How often `advance` hands control back to Python to check for signals.
const SIGNAL_CHECK: Duration = Duration::from_millis(100);

/// The SPH engine. Build it from 1-D particle arrays (caller's order, SI units) and solver
/// parameters; see `sphwave/_core.pyi` for every argument.
#[pyclass(name = "Engine", module = "sphwave._core")]
pub struct PyEngine {
    inner: Engine,
}

impl PyEngine {
    /// Runs `f` on the core engine with the GIL released, then raises what Python code run
    /// meanwhile (the core's log records) left pending (see [`pending`]).
    fn detached<T: Send>(
        &mut self,
        py: Python<'_>,
        f: impl FnOnce(&mut Engine) -> T + Send,
    ) -> PyResult<T> {
        let engine = &mut self.inner;
        let out = py.detach(|| f(engine));
        pending(py)?;
        Ok(out)
    }
}

#[pymethods]
impl PyEngine {
    /// Every optional setting is `None` by default: the core's default
    /// (`sphwave_core::params`, exported as `PARAMETERS`).
    #[new]
    #[pyo3(signature = (
        x, z, vx, vz, mass, rho, kind, *, group = None, dp, h, c0, rho0 = None,
        gamma = None, gravity = None, alpha = None, cfl = None, shepard_every = None,
        kernel = None, domain, motions = None, threads = None, dt_floor = None,
        alpha_boundary_factor = None, delta = None, boundary = None, normal_x = None,
        normal_z = None, wall_distance = None, integrator = None, viscosity = None, nu = None,
        shifting = None, shifting_surface_threshold = None, scheme = None,
        damping_x0 = None, damping_x1 = None, damping_strength = None, laminar_alpha = None,
        awas = None, awas_gain = None, awas_delay = None, awas_depth = None, awas_still_level = None, awas_gauge_distance = None,
        awas_drift_time = None, awas_max_drift = None, awas_target = None, density_out = None, rho_min = None, rho_max = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        x: Floats<'_>,
        z: Floats<'_>,
        vx: Floats<'_>,
        vz: Floats<'_>,
        mass: Floats<'_>,
        rho: Floats<'_>,
        kind: Ints<'_>,
        group: Option<Ints<'_>>,
        dp: f64,
        h: f64,
        c0: f64,
        rho0: Option<f64>,
        gamma: Option<f64>,
        gravity: Option<f64>,
        alpha: Option<f64>,
        cfl: Option<f64>,
        shepard_every: Option<i64>,
        kernel: Option<&str>,
        domain: (f64, f64, f64, f64),
        motions: Option<Bound<'_, PyList>>,
        threads: Option<i64>,
        dt_floor: Option<f64>,
        alpha_boundary_factor: Option<f64>,
        delta: Option<f64>,
        boundary: Option<&str>,
        normal_x: Option<Floats<'_>>,
        normal_z: Option<Floats<'_>>,
        wall_distance: Option<Floats<'_>>,
        integrator: Option<&str>,
        viscosity: Option<&str>,
        nu: Option<f64>,
        shifting: Option<f64>,
        shifting_surface_threshold: Option<f64>,
        scheme: Option<&str>,
        damping_x0: Option<f64>,
        damping_x1: Option<f64>,
        damping_strength: Option<f64>,
        laminar_alpha: Option<f64>,
        awas: Option<&str>,
        awas_gain: Option<&str>,
        awas_delay: Option<&str>,
        awas_depth: Option<f64>,
        awas_still_level: Option<f64>,
        awas_gauge_distance: Option<f64>,
        awas_drift_time: Option<f64>,
        awas_max_drift: Option<f64>,
        awas_target: Option<&str>,
        density_out: Option<&str>,
        rho_min: Option<f64>,
        rho_max: Option<f64>,
    ) -> PyResult<Self> {
        let init = particles::particle_init(&x, &z, &vx, &vz, &mass, &rho, &kind, group.as_ref())?;
        let walls =
            particles::wall_geometry(normal_x.as_ref(), normal_z.as_ref(), wall_distance.as_ref())?;
        let settings = params::Settings {
            scheme,
            rho0,
            gamma,
            gravity,
            alpha,
            alpha_boundary_factor,
            delta,
            viscosity,
            nu,
            laminar_alpha,
            shifting,
            shifting_surface_threshold,
            cfl,
            shepard_every,
            kernel,
            boundary,
            integrator,
            threads,
            dt_floor,
            damping_x0,
            damping_x1,
            damping_strength,
            awas,
            awas_gain,
            awas_delay,
            awas_depth,
            awas_still_level,
            awas_gauge_distance,
            awas_drift_time,
            awas_max_drift,
            awas_target,
            density_out,
            rho_min,
            rho_max,
        };
        let params = settings.solver_params(dp, h, c0, domain)?;
        let laws = match motions {
            None => Vec::new(),
            Some(list) => motion::laws(&list, params.gravity)?,
        };
        let inner = Engine::with_walls(init, walls, params, laws).map_err(engine_input)?;
        pending(py)?;
        Ok(PyEngine { inner })
    }

    /// Steps until simulated time reaches `t_end` (s). Releases the GIL; Ctrl-C raises
    /// KeyboardInterrupt between steps. Returns the number of steps taken.
    fn advance(&mut self, py: Python<'_>, t_end: f64) -> PyResult<u64> {
        if !t_end.is_finite() {
            return Err(invalid("t_end", format!("must be finite, got {t_end}")));
        }
        let start = self.inner.steps();
        loop {
            let deadline = Instant::now() + SIGNAL_CHECK;
            let outcome = self.detached(py, |e| e.advance(t_end, Some(deadline)))?;
            match outcome.map_err(to_py)? {
                Advance::Reached => break,
                Advance::Deadline => py.check_signals()?,
            }
        }
        Ok(self.inner.steps() - start)
    }

    /// Takes `n` steps of CFL length (GIL released).
    #[pyo3(signature = (n = 1))]
    fn step(&mut self, py: Python<'_>, n: u64) -> PyResult<()> {
        for _ in 0..n {
            self.detached(py, Engine::step)?.map_err(to_py)?;
        }
        Ok(())
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }
    /// Steps taken.
    #[getter]
    fn steps(&self) -> u64 {
        self.inner.steps()
    }
    /// Last time step (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt()
    }
    /// (smallest, largest) CFL step so far (s).
    #[getter]
    fn dt_range(&self) -> (f64, f64) {
        self.inner.dt_range()
    }
    /// Number of particles, lost ones included.
    #[getter]
    fn n_particles(&self) -> usize {
        self.inner.n_particles()
    }
    /// Number of lost particles: those that left the domain, and the fluid ones removed for
    /// a density outside the band (density_out "remove").
    #[getter]
    fn n_lost(&self) -> usize {
        self.inner.n_lost()
    }
    /// Worker threads.
    #[getter]
    fn threads(&self) -> usize {
        self.inner.threads()
    }

    /// Positions (N, 2) [x, z] in m, caller's order.
    fn positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        particles::vec2_array(py, &self.inner.positions())
    }
    /// Velocities (N, 2) [u, w] in m/s, caller's order.
    fn velocities<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        particles::vec2_array(py, &self.inner.velocities())
    }
    /// Densities (N,) in kg/m^3.
    fn densities<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.densities().into_pyarray(py)
    }
    /// Pressures (N,) in Pa, from the Tait equation.
    fn pressures<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.pressures().into_pyarray(py)
    }
    /// Masses (N,) in kg/m.
    fn masses<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.masses().into_pyarray(py)
    }
    /// Kind codes (N,) uint8: 0 fluid, 1 fixed boundary, 2 moving boundary.
    fn kinds<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u8>> {
        self.inner.kinds().into_pyarray(py)
    }
    /// Lost flags (N,) bool: True once a particle has left the domain or been removed for its
    /// density.
    fn lost<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.inner.lost().into_pyarray(py)
    }

    /// Kernel interpolation over fluid particles at points (M, 2) [x, z] (m). Returns a dict
    /// of (M,) arrays: "fraction" (-), "vx", "vz" (m/s) and "pressure" (Pa), the last three
    /// Shepard-normalised and NaN where the fraction is 0.
    fn interpolate<'py>(
        &mut self,
        py: Python<'py>,
        points: PyArrayLike2<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pts = measure::points_of(&points)?;
        let samples = self.detached(py, |e| e.interpolate(&pts))?;
        measure::samples_dict(py, &samples)
    }

    /// Free-surface z (m) on the vertical lines x = xs (m), searched between z_min (m, one per
    /// line) and z_max (m): the highest z with fluid fraction >= 0.5; NaN where dry.
    fn free_surface<'py>(
        &mut self,
        py: Python<'py>,
        xs: Floats<'py>,
        z_min: Floats<'py>,
        z_max: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (xs, zl) = (particles::vec_of(&xs), particles::vec_of(&z_min));
        let z = self.detached(py, |e| e.free_surface(&xs, &zl, z_max))?;
        Ok(z.map_err(to_py)?.into_pyarray(py))
    }

    /// (dx, dz, u, w) of motion `group` at time t (s): displacement (m) and velocity (m/s).
    fn motion_at(&self, group: usize, t: f64) -> PyResult<(f64, f64, f64, f64)> {
        let (d, u) = self
            .inner
            .motion_at(group, t)
            .ok_or_else(|| invalid("group", format!("no motion with index {group}")))?;
        Ok((d.x, d.y, u.x, u.y))
    }

    /// The active absorption's correction of the paddle now: (displacement X_c (m), velocity
    /// U_c over the last step (m/s)), or None when it is off.
    fn awas_correction(&self) -> Option<(f64, f64)> {
        self.inner.awas_correction()
    }

    /// Raises SimulationError when a value is non-finite, a fluid density leaves the
    /// engine's band [rho_min, rho_max] x rho0 (the settings it was built with; under
    /// density_out "stop" only: under "remove" every step has removed such particles), or
    /// more than `max_lost_fraction` of the fluid is lost; the message names the check, time,
    /// step and worst particle. `None` takes the core's limit (`HealthLimits::default()`).
    #[pyo3(signature = (max_lost_fraction = None))]
    fn check_health(&self, max_lost_fraction: Option<f64>) -> PyResult<()> {
        let limits = params::health_limits(max_lost_fraction);
        self.inner.check_health(&limits).map_err(to_py)
    }

    /// The complete dynamic state as a dict of scalars and 1-D arrays in the engine's internal
    /// order (for checkpoints; restore it with `set_state` into an engine built for the same
    /// case to continue bit-identically).
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        state::to_dict(py, self.inner.state())
    }

    /// Restores a dict from `state` (every key required); refuses a state that does not
    /// belong to this engine's case, leaving the engine unchanged.
    fn set_state(&mut self, py: Python<'_>, state: &Bound<'_, PyDict>) -> PyResult<()> {
        let s = state::from_dict(state)?;
        self.inner.set_state(s).map_err(to_py)?;
        pending(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "Engine(n_particles={}, time={:.6} s, steps={}, threads={})",
            self.inner.n_particles(),
            self.inner.time(),
            self.inner.steps(),
            self.inner.threads()
        )
    }
}
