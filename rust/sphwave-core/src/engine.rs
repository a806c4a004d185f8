//! The engine: owns the particle state, the neighbour grid and every work buffer, and runs
//! the symplectic WCSPH step. Nothing is allocated inside the step once the buffers exist.

use std::sync::Arc;
use std::time::Instant;

use rayon::prelude::*;

use crate::eos::Tait;
use crate::error::{Result, SphError};
use crate::kernel::{CubicSpline, Kernel, KernelKind, WendlandC2};
use crate::measure::interpolate::FieldView;
use crate::measure::{self, Sample};
use crate::motion::Motion;
use crate::neighbours::cell_list::permute;
use crate::neighbours::CellGrid;
use crate::params::{HealthLimits, SolverParams};
use crate::particles::{Kind, ParticleInit, Particles};
use crate::solver::density_diffusion::DensityDiffusion;
use crate::solver::symplectic::{self, StateMut, StepInputs};
use crate::solver::{compute_rates, shepard, timestep, ForceInputs, PairConstants, Rates};
use crate::state::EngineState;
use crate::Vec2;

/// Why [`Engine::advance`] returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Advance {
    /// Simulated time reached the requested end.
    Reached,
    /// The wall-clock deadline passed first (call again to continue).
    Deadline,
}

/// The WCSPH engine.
pub struct Engine {
    params: SolverParams,
    tait: Tait,
    p: Particles,
    grid: CellGrid,
    motions: Vec<Box<dyn Motion>>,
    motion_now: Vec<(Vec2, Vec2)>,
    rates: Rates,
    p_over_rho2: Vec<f64>,
    sound: Vec<f64>,
    // state at the start of the step; doubles as the permutation scratch of the sort
    pos_n: Vec<Vec2>,
    vel_n: Vec<Vec2>,
    rho_n: Vec<f64>,
    scratch_u32: Vec<u32>,
    scratch_kind: Vec<Kind>,
    scratch_bool: Vec<bool>,
    time: f64,
    steps: u64,
    dt_last: f64,
    dt_min: f64,
    dt_max: f64,
    n_lost: usize,
    /// True while the particle order and the grid match the positions (set by the sort,
    /// cleared when the step moves particles): measurements then need no re-sort.
    sorted: bool,
    /// (time, count) of particles that left the domain since the last log record.
    lost_note: Option<(f64, usize)>,
    pool: Arc<rayon::ThreadPool>,
}

impl std::fmt::Debug for Engine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Engine")
            .field("particles", &self.p.len())
            .field("time", &self.time)
            .field("steps", &self.steps)
            .finish()
    }
}

fn check_field<T>(name: &str, v: &[T], n: usize) -> Result<()> {
    if v.len() != n {
        return Err(SphError::invalid(
            name,
            format!(
                "has length {} but the positions have length {n}: every particle array must have the same length",
                v.len()
            ),
        ));
    }
    Ok(())
}

fn check_finite(name: &str, v: &[f64], positive: bool) -> Result<()> {
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(SphError::invalid(
                name,
                format!("has a non-finite value {x} at index {i}"),
            ));
        }
        if positive && x <= 0.0 {
            return Err(SphError::invalid(
                name,
                format!("must be > 0, got {x} at index {i}"),
            ));
        }
    }
    Ok(())
}

impl Engine {
    /// Builds an engine from the caller's particles, solver parameters and the motion laws of
    /// moving boundary groups (`init.group[i]` indexes `motions`). Checks every input first.
    pub fn new(
        init: ParticleInit,
        params: SolverParams,
        motions: Vec<Box<dyn Motion>>,
    ) -> Result<Engine> {
        params.validate()?;
        let n = init.pos.len();
        if n == 0 {
            return Err(SphError::invalid(
                "positions",
                "is empty: at least one particle is needed",
            ));
        }
        if n > u32::MAX as usize / 2 {
            return Err(SphError::invalid(
                "positions",
                format!("has {n} particles; at most {} are supported", u32::MAX / 2),
            ));
        }
        check_field("velocities", &init.vel, n)?;
        check_field("mass", &init.mass, n)?;
        check_field("density", &init.rho, n)?;
        check_field("kind", &init.kind, n)?;
        check_field("group", &init.group, n)?;
        let xs: Vec<f64> = init.pos.iter().flat_map(|p| [p.x, p.y]).collect();
        check_finite("positions", &xs, false)?;
        let vs: Vec<f64> = init.vel.iter().flat_map(|p| [p.x, p.y]).collect();
        check_finite("velocities", &vs, false)?;
        check_finite("mass", &init.mass, true)?;
        check_finite("density", &init.rho, true)?;
        for (i, (&k, &g)) in init.kind.iter().zip(init.group.iter()).enumerate() {
            if k == Kind::Moving && g as usize >= motions.len() {
                return Err(SphError::invalid(
                    "group",
                    format!(
                        "particle {i} is moving with group {g}, but only {} motion(s) are given",
                        motions.len()
                    ),
                ));
            }
        }
        if !init.kind.contains(&Kind::Fluid) {
            return Err(SphError::invalid(
                "kind",
                "has no fluid particle (kind 0): nothing to simulate",
            ));
        }
        let threads = if params.threads == 0 {
            std::thread::available_parallelism().map_or(1, |t| t.get())
        } else {
            params.threads
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("sphwave-{i}"))
            .build()
            .map_err(|e| SphError::invalid("threads", format!("cannot start the pool: {e}")))?;
        let tait = Tait::new(params.rho0, params.gamma, params.c0);
        let rho = init
            .rho
            .iter()
            .zip(init.kind.iter())
            .map(|(&r, &k)| {
                if k == Kind::Fluid {
                    r
                } else {
                    r.max(params.rho0)
                }
            })
            .collect();
        let p = Particles {
            origin: init.pos.clone(),
            pos: init.pos,
            vel: init.vel,
            rho,
            mass: init.mass,
            kind: init.kind,
            group: init.group,
            id: (0..n as u32).collect(),
            lost: vec![false; n],
        };
        let grid = CellGrid::new(&params.domain, 2.0 * params.h);
        let mut rates = Rates::default();
        rates.resize(n);
        let n_motions = motions.len();
        let mut engine = Engine {
            tait,
            p,
            grid,
            motions,
            motion_now: vec![(Vec2::zeros(), Vec2::zeros()); n_motions],
            rates,
            p_over_rho2: vec![0.0; n],
            sound: vec![0.0; n],
            pos_n: vec![Vec2::zeros(); n],
            vel_n: vec![Vec2::zeros(); n],
            rho_n: vec![0.0; n],
            scratch_u32: vec![0; n],
            scratch_kind: vec![Kind::Fluid; n],
            scratch_bool: vec![false; n],
            time: 0.0,
            steps: 0,
            dt_last: 0.0,
            dt_min: f64::INFINITY,
            dt_max: 0.0,
            n_lost: 0,
            sorted: false,
            lost_note: None,
            pool: Arc::new(pool),
            params,
        };
        // moving particles start where their law puts them at t = 0
        engine.set_motion(0.0);
        engine.place_moving();
        engine.with_pool(|e| e.sort());
        Ok(engine)
    }

    /// Solver parameters.
    pub fn params(&self) -> &SolverParams {
        &self.params
    }
    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Last time step (s); 0 before the first step.
    pub fn dt(&self) -> f64 {
        self.dt_last
    }
    /// Smallest and largest step so far (s); (inf, 0) before the first step.
    pub fn dt_range(&self) -> (f64, f64) {
        (self.dt_min, self.dt_max)
    }
    /// Number of particles, lost ones included.
    pub fn n_particles(&self) -> usize {
        self.p.len()
    }
    /// Number of particles that left the domain.
    pub fn n_lost(&self) -> usize {
        self.n_lost
    }
    /// Worker threads of the engine's pool.
    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }
    /// The Tait law in use.
    pub fn eos(&self) -> Tait {
        self.tait
    }

    /// (displacement, velocity) of motion `group` at time `t`, or None for an unknown group.
    pub fn motion_at(&self, group: usize, t: f64) -> Option<(Vec2, Vec2)> {
        self.motions
            .get(group)
            .map(|m| (m.displacement(t), m.velocity(t)))
    }

    fn set_motion(&mut self, t: f64) {
        for (slot, m) in self.motion_now.iter_mut().zip(self.motions.iter()) {
            *slot = (m.displacement(t), m.velocity(t));
        }
    }

    fn place_moving(&mut self) {
        for i in 0..self.p.len() {
            if self.p.kind[i] == Kind::Moving {
                let (d, u) = self.motion_now[self.p.group[i] as usize];
                self.p.pos[i] = self.p.origin[i] + d;
                self.p.vel[i] = u;
            }
        }
    }

    /// Sorts the particles by cell and flags those that left the domain.
    fn sort(&mut self) {
        self.grid.build(&self.p.pos, &self.p.lost);
        let perm = &self.grid.perm;
        permute(&mut self.p.pos, &mut self.pos_n, perm);
        permute(&mut self.p.vel, &mut self.vel_n, perm);
        permute(&mut self.p.origin, &mut self.pos_n, perm);
        permute(&mut self.p.rho, &mut self.rho_n, perm);
        permute(&mut self.p.mass, &mut self.rho_n, perm);
        permute(&mut self.p.kind, &mut self.scratch_kind, perm);
        permute(&mut self.p.group, &mut self.scratch_u32, perm);
        permute(&mut self.p.id, &mut self.scratch_u32, perm);
        permute(&mut self.p.lost, &mut self.scratch_bool, perm);
        let inside = self.grid.n_inside();
        let newly = self.p.lost[inside..].iter().filter(|l| !**l).count();
        if newly > 0 {
            self.p.lost[inside..].iter_mut().for_each(|l| *l = true);
            self.n_lost += newly;
            // logged by the calling thread once the pool is done (see `with_pool`)
            let before = self.lost_note.map_or(0, |(_, k)| k);
            self.lost_note = Some((self.time, before + newly));
        }
        self.sorted = true;
    }

    /// Logs what the pool's work noted. Log records are emitted here, on the caller's
    /// thread, never from a worker: a logger that needs the caller's lock (pyo3-log needs
    /// the GIL, which a Python caller holds while it waits) would deadlock on a worker.
    fn flush_notes(&mut self) {
        if let Some((t, newly)) = self.lost_note.take() {
            log::info!(
                "t = {t:.4} s: {newly} particle(s) left the domain ({} lost in all)",
                self.n_lost
            );
        }
    }

    fn n_active(&self) -> usize {
        self.grid.n_inside()
    }

    fn update_eos(&mut self) {
        let n = self.n_active();
        let tait = self.tait;
        self.p_over_rho2[..n]
            .par_iter_mut()
            .zip(self.sound[..n].par_iter_mut())
            .zip(self.p.rho[..n].par_iter())
            .with_min_len(1024)
            .for_each(|((pr, c), &rho)| {
                *pr = tait.pressure(rho) / (rho * rho);
                *c = tait.sound_speed(rho);
            });
    }

    fn pair_constants(&self) -> PairConstants {
        let p = &self.params;
        PairConstants {
            alpha_boundary: p.alpha * p.alpha_boundary_factor,
            diffusion: DensityDiffusion::new(p.delta, p.h, p.c0, p.rho0, p.gamma, p.gravity),
            ..PairConstants::plain(p.h, p.alpha, p.gravity)
        }
    }

    fn rates_now(&mut self) {
        self.update_eos();
        let n = self.n_active();
        let view = ForceInputs {
            particles: self.p.view(),
            p_over_rho2: &self.p_over_rho2,
            sound: &self.sound,
            grid: &self.grid,
        };
        let c = self.pair_constants();
        let h = self.params.h;
        match self.params.kernel {
            KernelKind::CubicSpline => {
                compute_rates(CubicSpline::new(h), c, view, n, &mut self.rates)
            }
            KernelKind::WendlandC2 => {
                compute_rates(WendlandC2::new(h), c, view, n, &mut self.rates)
            }
        }
    }

    /// The first active particle with a non-finite position, velocity or density, if any.
    fn first_non_finite(&self) -> Option<usize> {
        let n = self.n_active();
        (0..n).into_par_iter().position_first(|i| {
            let (r, v) = (self.p.pos[i], self.p.vel[i]);
            !(r.x.is_finite()
                && r.y.is_finite()
                && v.x.is_finite()
                && v.y.is_finite()
                && self.p.rho[i].is_finite()
                && self.p.rho[i] > 0.0)
        })
    }

    fn blow_up(&self, reason: String, i: usize) -> SphError {
        SphError::BlowUp {
            time: self.time,
            step: self.steps,
            reason,
            particle: self.p.id.get(i).map_or(i, |&id| id as usize),
            x: self.p.pos.get(i).map_or(f64::NAN, |p| p.x),
            z: self.p.pos.get(i).map_or(f64::NAN, |p| p.y),
        }
    }

    fn with_pool<T: Send>(&mut self, f: impl FnOnce(&mut Self) -> T + Send) -> T {
        let pool = self.pool.clone();
        let out = pool.install(|| f(self));
        self.flush_notes();
        out
    }

    /// One symplectic step; `t_limit` clips the step so that time does not pass it.
    fn step_inner(&mut self, t_limit: f64) -> Result<()> {
        if let Some(i) = self.first_non_finite() {
            return Err(self.blow_up("non-finite or non-positive state".into(), i));
        }
        if !self.sorted {
            self.sort();
        }
        let n = self.n_active();
        if n == 0 {
            // everything has left the domain: nothing to integrate, time just passes
            if !t_limit.is_finite() {
                return Err(self.blow_up("every particle has left the domain".into(), 0));
            }
            self.time = t_limit;
            self.steps += 1;
            return Ok(());
        }
        self.rates_now();
        let dt_cfl = timestep::cfl_step(
            &self.rates,
            &self.p.kind,
            &self.sound,
            self.params.h,
            self.params.cfl,
            n,
        );
        if dt_cfl.is_nan() || dt_cfl < self.params.dt_floor {
            let worst = (0..n)
                .max_by(|&a, &b| {
                    let fa = self.rates.acc[a].norm();
                    let fb = self.rates.acc[b].norm();
                    fa.partial_cmp(&fb).unwrap_or(std::cmp::Ordering::Greater)
                })
                .unwrap_or(0);
            return Err(self.blow_up(
                format!(
                    "time step {dt_cfl:.3e} s fell below the floor {:.3e} s",
                    self.params.dt_floor
                ),
                worst,
            ));
        }
        let dt = if t_limit - self.time < dt_cfl {
            (t_limit - self.time).max(0.0)
        } else {
            dt_cfl
        };
        // predictor: the half-step state is written into the spare buffers, which then swap
        // with the live ones, so that pos_n / vel_n / rho_n hold state n without a copy
        self.set_motion(self.time + 0.5 * dt);
        {
            let (pos, vel, rho) = (
                &mut self.pos_n[..n],
                &mut self.vel_n[..n],
                &mut self.rho_n[..n],
            );
            let inp = StepInputs {
                pos_n: &self.p.pos,
                vel_n: &self.p.vel,
                rho_n: &self.p.rho,
                kind: &self.p.kind,
                group: &self.p.group,
                origin: &self.p.origin,
                motion: &self.motion_now,
                rho0: self.params.rho0,
            };
            symplectic::predictor(StateMut { pos, vel, rho }, &inp, &self.rates, dt);
        }
        // particles that left the domain (after the first n) keep their values
        self.pos_n[n..].copy_from_slice(&self.p.pos[n..]);
        self.vel_n[n..].copy_from_slice(&self.p.vel[n..]);
        self.rho_n[n..].copy_from_slice(&self.p.rho[n..]);
        std::mem::swap(&mut self.p.pos, &mut self.pos_n);
        std::mem::swap(&mut self.p.vel, &mut self.vel_n);
        std::mem::swap(&mut self.p.rho, &mut self.rho_n);
        self.sorted = false;
        self.rates_now();
        self.set_motion(self.time + dt);
        {
            let (pos, vel, rho) = (
                &mut self.p.pos[..n],
                &mut self.p.vel[..n],
                &mut self.p.rho[..n],
            );
            let inp = StepInputs {
                pos_n: &self.pos_n,
                vel_n: &self.vel_n,
                rho_n: &self.rho_n,
                kind: &self.p.kind,
                group: &self.p.group,
                origin: &self.p.origin,
                motion: &self.motion_now,
                rho0: self.params.rho0,
            };
            symplectic::corrector(StateMut { pos, vel, rho }, &inp, &self.rates, dt);
        }
        self.time += dt;
        self.steps += 1;
        self.dt_last = dt;
        self.dt_min = self.dt_min.min(dt_cfl);
        self.dt_max = self.dt_max.max(dt_cfl);
        let every = self.params.shepard_every as u64;
        if every > 0 && self.steps % every == 0 {
            self.shepard();
        }
        Ok(())
    }

    fn shepard(&mut self) {
        let n = self.n_active();
        let h = self.params.h;
        let (grid, pos, rho, mass, kind) = (
            &self.grid,
            &self.p.pos,
            &self.p.rho,
            &self.p.mass,
            &self.p.kind,
        );
        let out = &mut self.rho_n;
        match self.params.kernel {
            KernelKind::CubicSpline => {
                shepard::shepard_filter(CubicSpline::new(h), grid, pos, rho, mass, kind, n, out)
            }
            KernelKind::WendlandC2 => {
                shepard::shepard_filter(WendlandC2::new(h), grid, pos, rho, mass, kind, n, out)
            }
        }
        self.rho_n[n..].copy_from_slice(&self.p.rho[n..]);
        std::mem::swap(&mut self.p.rho, &mut self.rho_n);
    }

    /// Takes one step (its length set by the CFL condition).
    pub fn step(&mut self) -> Result<()> {
        self.with_pool(|e| e.step_inner(f64::INFINITY))
    }

    /// Steps until the simulated time reaches `t_end` (s), the last step clipped to land on it,
    /// or until the wall-clock `deadline` passes. Returns which happened.
    pub fn advance(&mut self, t_end: f64, deadline: Option<Instant>) -> Result<Advance> {
        if t_end.is_nan() {
            return Err(SphError::invalid("t_end", "must be a number, got NaN"));
        }
        self.with_pool(|e| {
            // landing within 1e-12 s of t_end counts as reaching it
            while e.time < t_end - 1e-12 {
                e.step_inner(t_end)?;
                if let Some(d) = deadline {
                    if Instant::now() >= d && e.time < t_end - 1e-12 {
                        return Ok(Advance::Deadline);
                    }
                }
            }
            Ok(Advance::Reached)
        })
    }

    /// Re-sorts the particles so that the grid matches the current positions (measurements
    /// need it; the trajectory is unchanged, the sort being stable and idempotent).
    fn refresh(&mut self) {
        if !self.sorted {
            self.with_pool(|e| e.sort());
        }
    }

    /// Diagnostic entry point (benchmarks, profiling): sorts the particles by cell and
    /// rebuilds the grid now, as a step does first, even if the order is already current.
    /// The trajectory does not change: the sort is stable and idempotent.
    pub fn sort_now(&mut self) {
        self.with_pool(|e| e.sort());
    }

    /// Diagnostic entry point (benchmarks, profiling): one force evaluation (equation of
    /// state, then continuity + momentum + viscosity in one pass) at the current state, into
    /// the engine's rate buffers; sorts first if particles moved since the last sort. The
    /// trajectory does not change: a step evaluates its own rates.
    pub fn evaluate_rates(&mut self) {
        self.with_pool(|e| {
            if !e.sorted {
                e.sort();
            }
            e.rates_now();
        });
    }

    /// Bytes held by the engine's per-particle and per-cell buffers (sum of `Vec`
    /// capacities; the thread pool and the motion laws excluded).
    pub fn memory_bytes(&self) -> usize {
        fn cap<T>(v: &Vec<T>) -> usize {
            v.capacity() * std::mem::size_of::<T>()
        }
        let p = &self.p;
        cap(&p.pos)
            + cap(&p.vel)
            + cap(&p.rho)
            + cap(&p.mass)
            + cap(&p.kind)
            + cap(&p.group)
            + cap(&p.origin)
            + cap(&p.id)
            + cap(&p.lost)
            + self.grid.memory_bytes()
            + cap(&self.motion_now)
            + cap(&self.rates.acc)
            + cap(&self.rates.drho)
            + cap(&self.rates.mu_max)
            + cap(&self.p_over_rho2)
            + cap(&self.sound)
            + cap(&self.pos_n)
            + cap(&self.vel_n)
            + cap(&self.rho_n)
            + cap(&self.scratch_u32)
            + cap(&self.scratch_kind)
            + cap(&self.scratch_bool)
    }

    fn field_view(&self) -> FieldView<'_> {
        FieldView {
            pos: &self.p.pos,
            vel: &self.p.vel,
            rho: &self.p.rho,
            mass: &self.p.mass,
            kind: &self.p.kind,
            eos: self.tait,
            grid: &self.grid,
        }
    }

    /// Fluid fraction, velocity and pressure interpolated at `points` (see
    /// [`measure::interpolate`]).
    pub fn interpolate(&mut self, points: &[Vec2]) -> Vec<Sample> {
        self.refresh();
        let h = self.params.h;
        let pool = self.pool.clone();
        let view = self.field_view();
        pool.install(|| match self.params.kernel {
            KernelKind::CubicSpline => measure::interpolate(CubicSpline::new(h), view, points),
            KernelKind::WendlandC2 => measure::interpolate(WendlandC2::new(h), view, points),
        })
    }

    /// Free-surface z at each gauge x (see [`measure::free_surface`]); NaN where dry.
    pub fn free_surface(&mut self, xs: &[f64], z_min: &[f64], z_max: f64) -> Result<Vec<f64>> {
        if xs.len() != z_min.len() {
            return Err(SphError::invalid(
                "z_min",
                format!("has length {} but xs has length {}", z_min.len(), xs.len()),
            ));
        }
        check_finite("xs", xs, false)?;
        check_finite("z_min", z_min, false)?;
        check_finite("z_max", &[z_max], false)?;
        self.refresh();
        let (h, dp) = (self.params.h, self.params.dp);
        let pool = self.pool.clone();
        let view = self.field_view();
        Ok(pool.install(|| match self.params.kernel {
            KernelKind::CubicSpline => {
                measure::free_surface(CubicSpline::new(h), view, xs, z_min, z_max, dp)
            }
            KernelKind::WendlandC2 => {
                measure::free_surface(WendlandC2::new(h), view, xs, z_min, z_max, dp)
            }
        }))
    }

    /// Copies a per-particle field into the caller's original order.
    fn in_caller_order<T: Copy + Default>(&self, field: &[T]) -> Vec<T> {
        let mut out = vec![T::default(); field.len()];
        for (k, &id) in self.p.id.iter().enumerate() {
            out[id as usize] = field[k];
        }
        out
    }

    /// Positions (m) in the caller's order.
    pub fn positions(&self) -> Vec<Vec2> {
        self.in_caller_order(&self.p.pos)
    }
    /// Velocities (m/s) in the caller's order.
    pub fn velocities(&self) -> Vec<Vec2> {
        self.in_caller_order(&self.p.vel)
    }
    /// Densities (kg/m^3) in the caller's order.
    pub fn densities(&self) -> Vec<f64> {
        self.in_caller_order(&self.p.rho)
    }
    /// Pressures (Pa) from the equation of state, in the caller's order.
    pub fn pressures(&self) -> Vec<f64> {
        let p: Vec<f64> = self.p.rho.iter().map(|&r| self.tait.pressure(r)).collect();
        self.in_caller_order(&p)
    }
    /// Masses (kg/m) in the caller's order.
    pub fn masses(&self) -> Vec<f64> {
        self.in_caller_order(&self.p.mass)
    }
    /// Kind codes (0 fluid, 1 fixed, 2 moving) in the caller's order.
    pub fn kinds(&self) -> Vec<u8> {
        let k: Vec<u8> = self.p.kind.iter().map(|&k| k as u8).collect();
        self.in_caller_order(&k)
    }
    /// Lost flags in the caller's order.
    pub fn lost(&self) -> Vec<bool> {
        self.in_caller_order(&self.p.lost)
    }

    /// The complete dynamic state, for a checkpoint (see [`EngineState`]).
    pub fn state(&self) -> EngineState {
        EngineState {
            time: self.time,
            steps: self.steps,
            dt_last: self.dt_last,
            dt_min: self.dt_min,
            dt_max: self.dt_max,
            n_lost: self.n_lost as u64,
            pos: self.p.pos.clone(),
            vel: self.p.vel.clone(),
            rho: self.p.rho.clone(),
            mass: self.p.mass.clone(),
            kind: self.p.kind.iter().map(|&k| k as u8).collect(),
            group: self.p.group.clone(),
            origin: self.p.origin.clone(),
            id: self.p.id.clone(),
            lost: self.p.lost.clone(),
        }
    }

    /// Restores a state taken by [`Engine::state`] from an engine built for the same case
    /// (same particle count and kinds). Everything is checked before anything is replaced.
    pub fn set_state(&mut self, s: EngineState) -> Result<()> {
        let n = self.p.len();
        for (name, len) in [
            ("pos", s.pos.len()),
            ("vel", s.vel.len()),
            ("rho", s.rho.len()),
            ("mass", s.mass.len()),
            ("kind", s.kind.len()),
            ("group", s.group.len()),
            ("origin", s.origin.len()),
            ("id", s.id.len()),
            ("lost", s.lost.len()),
        ] {
            if len != n {
                return Err(SphError::invalid(
                    format!("state.{name}"),
                    format!("has length {len}, the engine has {n} particles"),
                ));
            }
        }
        let mut seen = vec![false; n];
        for &id in &s.id {
            let slot = seen.get_mut(id as usize).ok_or_else(|| {
                SphError::invalid("state.id", format!("index {id} out of range 0..{n}"))
            })?;
            if *slot {
                return Err(SphError::invalid("state.id", format!("index {id} repeats")));
            }
            *slot = true;
        }
        let mut kind = Vec::with_capacity(n);
        let own_kinds = self.kinds();
        for (k, (&code, &id)) in s.kind.iter().zip(s.id.iter()).enumerate() {
            let kd = Kind::from_code(code).ok_or_else(|| {
                SphError::invalid(
                    "state.kind",
                    format!("value {code} at {k} is not 0, 1 or 2"),
                )
            })?;
            if code != own_kinds[id as usize] {
                return Err(SphError::invalid(
                    "state.kind",
                    format!("particle {id} has kind {code} in the state but {} in this case: the checkpoint belongs to another case", own_kinds[id as usize]),
                ));
            }
            if kd == Kind::Moving && s.group[k] as usize >= self.motions.len() {
                return Err(SphError::invalid(
                    "state.group",
                    format!("group {} has no motion", s.group[k]),
                ));
            }
            kind.push(kd);
        }
        let scalars_ok = s.time.is_finite() && s.time >= 0.0 && s.dt_last.is_finite();
        if !scalars_ok {
            return Err(SphError::invalid(
                "state.time",
                format!("time {} / dt {} not valid", s.time, s.dt_last),
            ));
        }
        self.p = Particles {
            pos: s.pos,
            vel: s.vel,
            rho: s.rho,
            mass: s.mass,
            kind,
            group: s.group,
            origin: s.origin,
            id: s.id,
            lost: s.lost,
        };
        self.time = s.time;
        self.steps = s.steps;
        self.dt_last = s.dt_last;
        self.dt_min = s.dt_min;
        self.dt_max = s.dt_max;
        self.n_lost = s.n_lost as usize;
        // rebuild the cell ranges for the restored order; a stable re-sort of a state that
        // was sorted at these positions leaves the order as it was
        self.with_pool(|e| e.sort());
        Ok(())
    }

    /// Sanity checks between output intervals (docs/formulation.md, "Health checks"): every
    /// active value finite, every fluid density within `[rho_min, rho_max]` times rho0, and
    /// at most `max_lost_fraction` of the fluid particles lost (see [`HealthLimits`], whose
    /// `Default` is the table's). The error names the check, the time, the step and the
    /// worst particle.
    pub fn check_health(&self, limits: &HealthLimits) -> Result<()> {
        limits.validate()?;
        let (rho_lo, rho_hi, max_lost_fraction) =
            (limits.rho_min, limits.rho_max, limits.max_lost_fraction);
        if let Some(i) = self.first_non_finite() {
            return Err(self.blow_up("non-finite or non-positive state".into(), i));
        }
        let n = self.n_active();
        let rho0 = self.params.rho0;
        // worst fluid density: the largest distance outside the band, ties to the lowest index
        let worst = (0..n)
            .into_par_iter()
            .filter(|&i| self.p.kind[i] == Kind::Fluid)
            .map(|i| {
                let r = self.p.rho[i] / rho0;
                let excess = (rho_lo - r).max(r - rho_hi);
                (excess, std::cmp::Reverse(i))
            })
            .reduce(
                || (f64::NEG_INFINITY, std::cmp::Reverse(usize::MAX)),
                |a, b| {
                    if b.0 > a.0 || (b.0 == a.0 && b.1 > a.1) {
                        b
                    } else {
                        a
                    }
                },
            );
        if worst.0 > 0.0 {
            let i = worst.1 .0;
            return Err(self.blow_up(
                format!(
                    "fluid density {:.1} kg/m^3 outside the band [{:.0}, {:.0}] kg/m^3",
                    self.p.rho[i],
                    rho_lo * rho0,
                    rho_hi * rho0
                ),
                i,
            ));
        }
        let n_fluid = self.p.kind.iter().filter(|&&k| k == Kind::Fluid).count();
        if n_fluid > 0 && self.n_lost as f64 > max_lost_fraction * n_fluid as f64 {
            let i = self.p.len() - 1; // lost particles sit at the end
            return Err(self.blow_up(
                format!(
                    "{} of {n_fluid} fluid particles ({:.2} %) left the domain, more than the allowed {:.2} %",
                    self.n_lost,
                    100.0 * self.n_lost as f64 / n_fluid as f64,
                    100.0 * max_lost_fraction
                ),
                i,
            ));
        }
        Ok(())
    }
}
