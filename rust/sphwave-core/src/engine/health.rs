//! The health checks (docs/formulation.md, "Health checks"): a non-finite state, a fluid
//! density outside the engine's band (under `density_out` "stop"), too many particles lost;
//! each failure a [`SphError::BlowUp`] that names the check, the time, the step and the worst
//! particle.

use rayon::prelude::*;

use super::Engine;
use crate::error::{Result, SphError};
use crate::params::{DensityOut, HealthLimits};
use crate::particles::Kind;

impl Engine {
    /// The first active particle with a non-finite position, velocity or density, if any.
    pub(super) fn first_non_finite(&self) -> Option<usize> {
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

    pub(super) fn blow_up(&self, reason: String, i: usize) -> SphError {
        SphError::BlowUp {
            time: self.time,
            step: self.steps,
            reason,
            particle: self.p.id.get(i).map_or(i, |&id| id as usize),
            x: self.p.pos.get(i).map_or(f64::NAN, |p| p.x),
            z: self.p.pos.get(i).map_or(f64::NAN, |p| p.y),
        }
    }

    /// Sanity checks between output intervals (docs/formulation.md, "Health checks"): every
    /// active value finite, every fluid density within the engine's band
    /// [`crate::SolverParams::rho_min`], [`crate::SolverParams::rho_max`] times rho0 (under
    /// `density_out` "stop" only: under "remove" every step has removed the fluid particles
    /// outside that same band), and at most `max_lost_fraction` of the fluid particles lost,
    /// for whatever reason (see [`HealthLimits`], whose `Default` is the table's). The error
    /// names the check, the time, the step and the worst particle.
    pub fn check_health(&self, limits: &HealthLimits) -> Result<()> {
        limits.validate()?;
        let max_lost_fraction = limits.max_lost_fraction;
        // the band the steps remove with under "remove": one band, validated with the engine
        let (rho_lo, rho_hi) = (self.params.rho_min, self.params.rho_max);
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
        // under "remove" the step has taken such particles out with this same band
        if worst.0 > 0.0 && self.params.density_out == DensityOut::Stop {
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
                    "{} of {n_fluid} fluid particles ({:.2} %) left the domain or were removed for their density, more than the allowed {:.2} %",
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
