//! `Engine`: the core engine behind numpy arrays. `advance` releases the GIL and returns to
//! Python every 100 ms of wall time to check for Ctrl-C.

use std::time::{Duration, Instant};

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArrayLike1, PyArrayLike2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use sphwave_core::engine::Advance;
use sphwave_core::params::{self, Domain, HealthLimits, ParamSpec};
use sphwave_core::{Engine, EngineState, KernelKind, Kind, ParticleInit, SolverParams, Vec2};

use crate::errors::{invalid, to_py};
use crate::motion;

/// How often `advance` hands control back to Python to check for signals.
const SIGNAL_CHECK: Duration = Duration::from_millis(100);

/// The SPH engine. Build it from 1-D particle arrays (caller's order, SI units) and solver
/// parameters; see `sphwave/_core.pyi` for every argument.
#[pyclass(name = "Engine", module = "sphwave._core")]
pub struct PyEngine {
    inner: Engine,
}

fn vec_of(a: &PyArrayLike1<'_, f64, AllowTypeChange>) -> Vec<f64> {
    a.as_array().iter().copied().collect()
}

fn pair_vec(a: &[f64], b: &[f64]) -> Vec<Vec2> {
    a.iter()
        .zip(b.iter())
        .map(|(&x, &z)| Vec2::new(x, z))
        .collect()
}

fn same_len(name: &str, len: usize, n: usize) -> PyResult<()> {
    if len != n {
        return Err(invalid(
            name,
            format!("has length {len} but x has length {n}: every particle array must have the same length"),
        ));
    }
    Ok(())
}

/// A whole-number setting in the core's integer type, checked against its range first.
fn whole<T: TryFrom<i64>>(spec: &ParamSpec, v: i64) -> PyResult<T> {
    spec.check(v as f64).map_err(to_py)?;
    T::try_from(v).map_err(|_| invalid(spec.name, format!("{v} is out of range")))
}

fn vec2_array<'py>(py: Python<'py>, v: &[Vec2]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = v.iter().flat_map(|p| [p.x, p.y]).collect();
    Array2::from_shape_vec((v.len(), 2), flat)
        .expect("shape matches")
        .into_pyarray(py)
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
        alpha_boundary_factor = None, delta = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        x: PyArrayLike1<'_, f64, AllowTypeChange>,
        z: PyArrayLike1<'_, f64, AllowTypeChange>,
        vx: PyArrayLike1<'_, f64, AllowTypeChange>,
        vz: PyArrayLike1<'_, f64, AllowTypeChange>,
        mass: PyArrayLike1<'_, f64, AllowTypeChange>,
        rho: PyArrayLike1<'_, f64, AllowTypeChange>,
        kind: PyArrayLike1<'_, i64, AllowTypeChange>,
        group: Option<PyArrayLike1<'_, i64, AllowTypeChange>>,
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
    ) -> PyResult<Self> {
        let n = x.as_array().len();
        for (name, len) in [
            ("z", z.as_array().len()),
            ("vx", vx.as_array().len()),
            ("vz", vz.as_array().len()),
            ("mass", mass.as_array().len()),
            ("rho", rho.as_array().len()),
            ("kind", kind.as_array().len()),
        ] {
            same_len(name, len, n)?;
        }
        let kinds = kind
            .as_array()
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                u8::try_from(k).ok().and_then(Kind::from_code).ok_or_else(|| {
                    invalid(
                        "kind",
                        format!("value {k} at index {i}: allowed are 0 (fluid), 1 (fixed boundary), 2 (moving boundary)"),
                    )
                })
            })
            .collect::<PyResult<Vec<Kind>>>()?;
        let groups = match group {
            None => vec![0u32; n],
            Some(g) => {
                same_len("group", g.as_array().len(), n)?;
                g.as_array()
                    .iter()
                    .zip(kinds.iter())
                    .enumerate()
                    .map(|(i, (&v, &k))| {
                        if k != Kind::Moving {
                            Ok(0)
                        } else {
                            u32::try_from(v).map_err(|_| {
                                invalid("group", format!("value {v} at index {i} must be >= 0"))
                            })
                        }
                    })
                    .collect::<PyResult<Vec<u32>>>()?
            }
        };
        let d = SolverParams::default();
        let kernel = match kernel {
            None => d.kernel,
            Some(name) => KernelKind::parse(name).ok_or_else(|| {
                invalid(
                    "kernel",
                    format!(
                        "unknown kernel {name:?}: allowed are {:?}",
                        KernelKind::NAMES
                    ),
                )
            })?,
        };
        let params = SolverParams {
            dp,
            h,
            rho0: rho0.unwrap_or(d.rho0),
            gamma: gamma.unwrap_or(d.gamma),
            c0,
            gravity: gravity.unwrap_or(d.gravity),
            alpha: alpha.unwrap_or(d.alpha),
            alpha_boundary_factor: alpha_boundary_factor.unwrap_or(d.alpha_boundary_factor),
            delta: delta.unwrap_or(d.delta),
            cfl: cfl.unwrap_or(d.cfl),
            shepard_every: shepard_every
                .map_or(Ok(d.shepard_every), |v| whole(&params::SHEPARD_EVERY, v))?,
            kernel,
            domain: Domain {
                x_min: domain.0,
                x_max: domain.1,
                z_min: domain.2,
                z_max: domain.3,
            },
            dt_floor: dt_floor.unwrap_or(d.dt_floor),
            threads: threads.map_or(Ok(d.threads), |v| whole(&params::THREADS, v))?,
        };
        let mut laws = Vec::new();
        if let Some(list) = motions {
            for (i, spec) in list.iter().enumerate() {
                laws.push(motion::from_spec(&spec, i, params.gravity)?);
            }
        }
        let (xv, zv) = (vec_of(&x), vec_of(&z));
        let init = ParticleInit {
            pos: pair_vec(&xv, &zv),
            vel: pair_vec(&vec_of(&vx), &vec_of(&vz)),
            mass: vec_of(&mass),
            rho: vec_of(&rho),
            kind: kinds,
            group: groups,
        };
        // the core names positions and velocities by their pair; name the array for the user
        let inner = Engine::new(init, params, laws).map_err(|e| match e {
            sphwave_core::SphError::InvalidInput { name, message } => {
                let name = match name.as_str() {
                    "positions" => "x/z",
                    "velocities" => "vx/vz",
                    "density" => "rho",
                    other => other,
                }
                .to_string();
                to_py(sphwave_core::SphError::InvalidInput { name, message })
            }
            other => to_py(other),
        })?;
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
            let engine = &mut self.inner;
            let outcome = py.detach(|| engine.advance(t_end, Some(Instant::now() + SIGNAL_CHECK)));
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
            let engine = &mut self.inner;
            py.detach(|| engine.step()).map_err(to_py)?;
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
    /// Number of particles that left the domain.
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
        vec2_array(py, &self.inner.positions())
    }
    /// Velocities (N, 2) [u, w] in m/s, caller's order.
    fn velocities<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        vec2_array(py, &self.inner.velocities())
    }
    /// Densities (N,) in kg/m^3.
    fn density<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.densities().into_pyarray(py)
    }
    /// Pressures (N,) in Pa, from the Tait equation.
    fn pressure<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.pressures().into_pyarray(py)
    }
    /// Masses (N,) in kg/m.
    fn mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.masses().into_pyarray(py)
    }
    /// Kind codes (N,) uint8: 0 fluid, 1 fixed boundary, 2 moving boundary.
    fn kind<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u8>> {
        self.inner.kinds().into_pyarray(py)
    }
    /// Lost flags (N,) bool: True once a particle has left the domain.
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
        let engine = &mut self.inner;
        let samples = py.detach(|| engine.interpolate(&pts));
        let out = PyDict::new(py);
        out.set_item(
            "fraction",
            samples
                .iter()
                .map(|s| s.fraction)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )?;
        out.set_item(
            "vx",
            samples
                .iter()
                .map(|s| s.vel.x)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )?;
        out.set_item(
            "vz",
            samples
                .iter()
                .map(|s| s.vel.y)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )?;
        out.set_item(
            "pressure",
            samples
                .iter()
                .map(|s| s.pressure)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )?;
        Ok(out)
    }

    /// Free-surface z (m) on the vertical lines x = xs (m), searched between z_min (m, one per
    /// line) and z_max (m): the highest z with fluid fraction >= 0.5; NaN where dry.
    fn free_surface<'py>(
        &mut self,
        py: Python<'py>,
        xs: PyArrayLike1<'py, f64, AllowTypeChange>,
        z_min: PyArrayLike1<'py, f64, AllowTypeChange>,
        z_max: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (xs, zl) = (vec_of(&xs), vec_of(&z_min));
        let engine = &mut self.inner;
        let z = py
            .detach(|| engine.free_surface(&xs, &zl, z_max))
            .map_err(to_py)?;
        Ok(z.into_pyarray(py))
    }

    /// (dx, dz, u, w) of motion `group` at time t (s): displacement (m) and velocity (m/s).
    fn paddle_motion(&self, group: usize, t: f64) -> PyResult<(f64, f64, f64, f64)> {
        let (d, u) = self
            .inner
            .motion_at(group, t)
            .ok_or_else(|| invalid("group", format!("no motion with index {group}")))?;
        Ok((d.x, d.y, u.x, u.y))
    }

    /// Raises SimulationError when a value is non-finite, a fluid density leaves
    /// [rho_min, rho_max] x rho0, or more than `max_lost_fraction` of the fluid has left the
    /// domain; the message names the check, time, step and worst particle. `None` takes the
    /// core's limit (`HealthLimits::default()`).
    #[pyo3(signature = (rho_min = None, rho_max = None, max_lost_fraction = None))]
    fn check_health(
        &self,
        rho_min: Option<f64>,
        rho_max: Option<f64>,
        max_lost_fraction: Option<f64>,
    ) -> PyResult<()> {
        let d = HealthLimits::default();
        let limits = HealthLimits {
            rho_min: rho_min.unwrap_or(d.rho_min),
            rho_max: rho_max.unwrap_or(d.rho_max),
            max_lost_fraction: max_lost_fraction.unwrap_or(d.max_lost_fraction),
            ..d
        };
        self.inner.check_health(&limits).map_err(to_py)
    }

    /// The complete dynamic state as a dict of scalars and 1-D arrays in the engine's internal
    /// order (for checkpoints; restore it with `set_state` into an engine built for the same
    /// case to continue bit-identically).
    fn get_state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.inner.state();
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
        Ok(d)
    }

    /// Restores a dict from `get_state` (every key required); refuses a state that does not
    /// belong to this engine's case, leaving the engine unchanged.
    fn set_state(&mut self, state: &Bound<'_, PyDict>) -> PyResult<()> {
        let item = |key: &str| -> PyResult<Bound<'_, PyAny>> {
            state
                .get_item(key)?
                .ok_or_else(|| invalid("state", format!("has no `{key}` entry")))
        };
        let wrong = |key: &str, e: PyErr| {
            invalid("state", format!("entry `{key}` has the wrong type: {e}"))
        };
        let scalar =
            |key: &str| -> PyResult<f64> { item(key)?.extract::<f64>().map_err(|e| wrong(key, e)) };
        let count =
            |key: &str| -> PyResult<u64> { item(key)?.extract::<u64>().map_err(|e| wrong(key, e)) };
        let f64s = |key: &str| -> PyResult<Vec<f64>> {
            let a = item(key)?
                .extract::<PyArrayLike1<'_, f64, AllowTypeChange>>()
                .map_err(|e| wrong(key, e))?;
            Ok(vec_of(&a))
        };
        let ints = |key: &str| -> PyResult<Vec<i64>> {
            let a = item(key)?
                .extract::<PyArrayLike1<'_, i64, AllowTypeChange>>()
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
        let s = EngineState {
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
        };
        self.inner.set_state(s).map_err(to_py)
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
