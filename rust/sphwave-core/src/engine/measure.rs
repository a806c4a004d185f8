//! Measurements at arbitrary points (docs/formulation.md, "Measurements"): kernel
//! interpolation and the free surface of gauges, on the sorted state.

use super::build::check_finite;
use super::Engine;
use crate::error::{Result, SphError};
use crate::kernel::with_kernel;
use crate::measure::{self, Sample};
use crate::Vec2;

impl Engine {
    /// Fluid fraction, velocity and pressure interpolated at `points` (see
    /// [`measure::interpolate()`]).
    pub fn interpolate(&mut self, points: &[Vec2]) -> Vec<Sample> {
        self.refresh();
        let (view, grid, eos) = (self.p.view(), &self.grid, self.tait);
        self.pool.install(|| {
            with_kernel!(self.params.kernel, self.params.h, |k| {
                measure::interpolate(k, view, eos, grid, points)
            })
        })
    }

    /// Free-surface z at each gauge x (see [`measure::free_surface()`]); NaN where dry.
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
        let (view, grid, dp) = (self.p.view(), &self.grid, self.params.dp);
        Ok(self.pool.install(|| {
            with_kernel!(self.params.kernel, self.params.h, |k| {
                measure::free_surface(k, view, grid, xs, z_min, z_max, dp)
            })
        }))
    }
}
