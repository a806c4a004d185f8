//! The WCSPH solver pieces: one fused force pass, the Shepard filter, the CFL time step,
//! the symplectic integrator's updates, the optional density diffusion (delta-SPH) and the
//! optional particle shifting.

pub mod density_diffusion;
pub mod forces;
pub mod shepard;
pub mod shifting;
pub mod symplectic;
pub mod timestep;

pub use forces::{compute_rates, ForceInputs, PairConstants, Rates};
