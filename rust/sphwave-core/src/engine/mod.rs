//! The engine: owns the particle state, the neighbour grid and every work buffer, and runs
//! the symplectic WCSPH step. Nothing is allocated inside the step once the buffers exist.
//!
//! Layout: this file holds the [`Engine`] and its accessors; `build` its construction and
//! the checks of the caller's input; `step` the step loop (sort, rates, predictor and
//! corrector, Shepard filter) and its dispatch to `step_leapfrog`, the one-evaluation
//! kick-drift-kick step; `state` the state in and out (the caller-order getters and
//! the checkpoint state); `health` the health checks; `measure` the measurements at points;
//! `density_out` the removal of fluid particles whose density left the band; `boundary` the mDBC boundary densities before each force evaluation; `awas` the active
//! absorption at the paddle.

mod awas;
mod boundary;
mod build;
mod density_out;
mod health;
mod measure;
mod state;
mod step;
mod step_leapfrog;

use std::sync::Arc;

use crate::eos::Tait;
use crate::motion::Motion;
use crate::neighbours::CellGrid;
use crate::params::SolverParams;
use crate::particles::{Kind, Particles};
use crate::solver::leapfrog::KickRates;
use crate::solver::shifting::ShiftBuffers;
use crate::solver::Rates;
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
    /// The active absorption at the paddle, when on.
    awas: Option<awas::AwasRun>,
    rates: Rates,
    /// Whether `rates` holds the leapfrog's kept rates, and the step they give.
    kick: KickRates,
    // state at the start of the step (pos_n: symplectic only, else empty); vel_n and rho_n
    // double as the permutation scratch of the sort
    pos_n: Vec<Vec2>,
    vel_n: Vec<Vec2>,
    rho_n: Vec<f64>,
    scratch_u32: Vec<u32>,
    scratch_kind: Vec<Kind>,
    scratch_bool: Vec<bool>,
    /// mDBC output (boundary densities, viscous-term velocities); empty under DBC.
    mdbc_rho: Vec<f64>,
    mdbc_vel: Vec<Vec2>,
    /// mDBC no-slip: mdbc_vel less the particles' own velocity, the slip continuity takes off
    /// ([`crate::solver::ForceInputs::slip`]); empty otherwise.
    mdbc_slip: Vec<Vec2>,
    /// Work buffers of the particle shifting (empty when it is off).
    shift: ShiftBuffers,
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
    /// Fluid particles removed for their density since the last log record.
    removal_notes: density_out::RemovalNotes,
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

impl Engine {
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

    /// Number of lost particles: those that left the domain, and the fluid ones removed for
    /// a density outside the band (`density_out` "remove").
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
    /// With active absorption on, the paddle's (group 0) include the correction as it stands
    /// now: its displacement at the engine's time and its velocity over the last step (exact
    /// for t the engine's time).
    pub fn motion_at(&self, group: usize, t: f64) -> Option<(Vec2, Vec2)> {
        let (mut d, mut u) = self
            .motions
            .get(group)
            .map(|m| (m.displacement(t), m.velocity(t)))?;
        if let Some(run) = self.awas.as_ref().filter(|_| group == awas::PADDLE) {
            d.x += run.state.displacement;
            u.x += run.state.velocity;
        }
        Some((d, u))
    }

    /// The active absorption's (displacement X_c (m), velocity U_c (m/s)) correction of the
    /// paddle now, None when it is off.
    pub fn awas_correction(&self) -> Option<(f64, f64)> {
        self.awas
            .as_ref()
            .map(|r| (r.state.displacement, r.state.velocity))
    }

    fn n_active(&self) -> usize {
        self.grid.n_inside()
    }

    fn with_pool<T: Send>(&mut self, f: impl FnOnce(&mut Self) -> T + Send) -> T {
        let pool = self.pool.clone();
        let out = pool.install(|| f(self));
        self.flush_notes();
        out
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
        if !self.removal_notes.first.is_empty() || self.removal_notes.more > 0 {
            self.flush_removals();
        }
    }

    /// Bytes held by the engine's per-particle and per-cell buffers (sum of `Vec`
    /// capacities; the thread pool and the motion laws excluded).
    pub fn memory_bytes(&self) -> usize {
        self.memory_breakdown().iter().map(|(_, b)| b).sum()
    }

    /// [`Engine::memory_bytes`] buffer by buffer: (name, bytes), empty buffers included.
    pub fn memory_breakdown(&self) -> Vec<(&'static str, usize)> {
        fn cap<T>(v: &Vec<T>) -> usize {
            v.capacity() * std::mem::size_of::<T>()
        }
        let p = &self.p;
        let mut out = vec![
            ("pos", cap(&p.pos)),
            ("vel", cap(&p.vel)),
            ("rho", cap(&p.rho)),
            ("mass", cap(&p.mass)),
            ("kind", cap(&p.kind)),
            ("slot", cap(&p.slot)),
            ("moving", cap(&p.moving)),
            ("id", cap(&p.id)),
            ("lost", cap(&p.lost)),
            ("normal", cap(&p.normal)),
            ("wall_dist", cap(&p.wall_dist)),
            ("mdbc_rho", cap(&self.mdbc_rho)),
            ("mdbc_vel", cap(&self.mdbc_vel)),
            ("mdbc_slip", cap(&self.mdbc_slip)),
            ("motion_now", cap(&self.motion_now)),
            ("pos_n", cap(&self.pos_n)),
            ("vel_n", cap(&self.vel_n)),
            ("rho_n", cap(&self.rho_n)),
            ("scratch_u32", cap(&self.scratch_u32)),
            ("scratch_kind", cap(&self.scratch_kind)),
            ("scratch_bool", cap(&self.scratch_bool)),
        ];
        out.extend(self.grid.memory_breakdown());
        out.extend(self.rates.memory_breakdown());
        out.extend(self.shift.memory_breakdown());
        out
    }
}
