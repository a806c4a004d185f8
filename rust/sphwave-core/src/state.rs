//! The complete dynamic state of an engine, for checkpoint and restart.
//!
//! Arrays are in the engine's internal (cell-sorted) order, with `id` mapping each entry to
//! the caller's index: restoring that order exactly is what makes a restarted run sum its
//! neighbours in the same order, and so give bit-identical results to an uninterrupted one.
//! Solver parameters and motion laws are not part of it: the caller rebuilds the engine from
//! the same case, then restores the state. The leapfrog integrator carries the rates of its
//! last force pass from one step to the next: they are part of its state (`acc`, `drho`,
//! `dt_next`); the symplectic integrator carries none, and leaves them empty. The active
//! absorption's controller is state too (`awas`), empty when it is off.

use crate::Vec2;

/// Everything that changes during a run.
#[derive(Debug, Clone, PartialEq)]
pub struct EngineState {
    /// Simulated time (s).
    pub time: f64,
    /// Steps taken (also the Shepard filter's counter).
    pub steps: u64,
    /// Last step (s).
    pub dt_last: f64,
    /// Smallest CFL step so far (s).
    pub dt_min: f64,
    /// Largest CFL step so far (s).
    pub dt_max: f64,
    /// Particles lost so far.
    pub n_lost: u64,
    /// Positions (m).
    pub pos: Vec<Vec2>,
    /// Velocities (m/s).
    pub vel: Vec<Vec2>,
    /// Densities (kg/m^3).
    pub rho: Vec<f64>,
    /// Masses (kg/m).
    pub mass: Vec<f64>,
    /// Kind codes (0 fluid, 1 fixed, 2 moving).
    pub kind: Vec<u8>,
    /// Motion groups.
    pub group: Vec<u32>,
    /// Rest positions of moving particles (m); zero for the others (the engine keeps none for
    /// them, and ignores theirs on restore).
    pub origin: Vec<Vec2>,
    /// Caller's index of each entry.
    pub id: Vec<u32>,
    /// Lost flags.
    pub lost: Vec<bool>,
    /// The leapfrog's kept accelerations (m s-2), zero for lost particles; empty when the
    /// integrator keeps none (symplectic) or has not stepped yet.
    pub acc: Vec<Vec2>,
    /// The leapfrog's kept density rates (kg m-3 s-1), zero for lost particles; empty with
    /// `acc`.
    pub drho: Vec<f64>,
    /// The leapfrog's next CFL step (s), from the kept rates; 0 when `acc` is empty.
    pub dt_next: f64,
    /// The active absorption's controller ([`crate::solver::awas::AwasState::to_vec`]:
    /// X_c (m), U_c (m/s), the drift filter's mean (m), calibrated (0 or 1), and the delay
    /// compensation's z (m) when `awas_delay` is on); empty when it is off.
    pub awas: Vec<f64>,
}
