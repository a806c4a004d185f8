//! # sphwave-core
//!
//! The weakly compressible SPH (WCSPH) engine of the sphwave numerical wave tank, in 2D
//! (the x-z plane, gravity along -z). Formulation: `docs/formulation.md`, after
//! Ghadimi, Abtahi & Dashtimanesh (2012) with their typos corrected, and the DualSPHysics
//! choices of Crespo et al. (2007, 2015) for boundaries and time stepping.
//!
//! Layout, one concept per module:
//! - [`params`]: every setting's default, range and unit (the one source of them), the
//!   solver parameters and the health limits;
//! - [`particles`]: the particle state as a struct of arrays and its one view;
//! - [`kernel`]: cubic spline (Monaghan & Lattanzio 1985) and Wendland C2 smoothing kernels;
//! - [`eos`]: the Tait equation of state;
//! - [`neighbours`]: the cell-linked list with particles sorted by cell;
//! - [`solver`]: continuity + momentum + artificial viscosity in one pass, the Shepard filter,
//!   the CFL time step and the integrators (symplectic; kick-drift-kick leapfrog), the damping
//!   zone and the active absorption at the paddle (AWAS);
//! - [`motion`]: prescribed motions of boundary particles: the Goring (1978) piston and the
//!   Rayleigh-type piston of Guizien & Barthelemy (2002), the harmonic piston of wave trains
//!   and the tabulated piston that follows a caller's (t, X, U) samples; a law may state the
//!   wave it makes, the target of active absorption;
//! - [`measure`]: kernel interpolation at arbitrary points and the free-surface rule of gauges;
//! - [`engine`]: the [`Engine`] that owns the state and runs the loop (construction, step,
//!   state in and out, health checks, measurements);
//! - [`state`]: the engine's complete dynamic state, for checkpoints; [`error`]: the one
//!   error type; [`lanes`]: the SIMD-width arithmetic of the pair loops.
//!
//! The core never prints; it logs through the `log` crate.

pub mod engine;
pub mod eos;
pub mod error;
pub mod kernel;
pub mod lanes;
pub mod measure;
pub mod motion;
pub mod neighbours;
pub mod params;
pub mod particles;
pub mod solver;
pub mod state;

/// Fingerprint of this build's core sources (FNV-1a of every `src/**/*.rs`, 16 hex digits):
/// two builds with the same id run the same engine, so a checkpoint restarts bit-identically
/// only in a core with its id.
pub const BUILD_ID: &str = env!("SPHWAVE_CORE_SOURCE_HASH");

pub use engine::Engine;
pub use error::SphError;
pub use kernel::KernelKind;
pub use motion::{
    goring::GoringPiston, guizien_barthelemy::RayleighPiston, harmonic_piston::HarmonicPiston,
    tabulated::TabulatedPiston, Motion,
};
pub use params::{HealthLimits, SolverParams};
pub use particles::{Kind, ParticleInit};
pub use solver::Integrator;
pub use state::EngineState;

/// 2D vector type used for positions, velocities and accelerations (m, m/s, m/s^2).
pub type Vec2 = nalgebra::Vector2<f64>;
