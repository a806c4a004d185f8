//! Measurements on the particle state: kernel interpolation at arbitrary points and the
//! free-surface rule of wave gauges.

pub mod free_surface;
pub mod interpolate;

pub use free_surface::{free_surface, surface_at};
pub use interpolate::{interpolate, Sample};
