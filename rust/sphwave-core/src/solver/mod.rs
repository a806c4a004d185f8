//! The WCSPH solver pieces: one fused force pass, the Shepard filter, the CFL time step,
//! the integrators' updates (symplectic and leapfrog) and the optional density diffusion
//! (delta-SPH).

pub mod density_diffusion;
pub mod forces;
pub mod integrator;
pub mod leapfrog;
pub mod shepard;
pub mod symplectic;
pub mod timestep;

pub use forces::{compute_rates, ForceInputs, PairConstants, Rates};
pub use integrator::Integrator;
