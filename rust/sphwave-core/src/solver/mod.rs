//! The WCSPH solver pieces: one fused force pass, the Shepard filter, the CFL time step,
//! the integrators' updates (symplectic and leapfrog), the optional density diffusion
//! (delta-SPH), the optional mDBC boundary densities, the optional particle shifting, the optional
//! damping zone and the optional active absorption at the paddle.

pub mod awas;
pub mod damping_zone;
pub mod density_diffusion;
pub mod forces;
pub mod integrator;
pub mod leapfrog;
pub mod mdbc;
pub mod shepard;
pub mod shifting;
pub mod symplectic;
pub mod timestep;

pub use forces::{compute_rates, Eos, ForceInputs, PairConstants, Rates};
pub use integrator::Integrator;
