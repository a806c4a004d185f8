//! The removal of fluid particles whose density leaves the band (docs/formulation.md,
//! "Health checks"; `density_out` "remove", DualSPHysics' RhopOut): at the end of every step,
//! each active fluid particle with rho / rho0 outside [rho_min, rho_max] (and an otherwise
//! finite state: a non-finite one is the blow-up check's) becomes lost, as a particle that
//! leaves the domain does, and the particles are sorted again so that the grid, the
//! measurements and the next step no longer see it.

use rayon::prelude::*;

use super::Engine;
use crate::error::{Result, SphError};
use crate::params::{DensityOut, SolverParams};
use crate::particles::Kind;
use crate::Vec2;

/// At most this many removals are logged one by one between two log flushes (the rest are
/// counted in one record).
pub(super) const NOTED: usize = 8;

/// One removal, for the log: time (s), the particle's caller index, x, z (m), density (kg/m^3).
#[derive(Debug, Clone, Copy)]
pub(super) struct Removal {
    pub time: f64,
    pub id: u32,
    pub x: f64,
    pub z: f64,
    pub rho: f64,
}

/// The removals since the last log flush: the first [`NOTED`] in full, the rest counted.
#[derive(Debug, Default)]
pub(super) struct RemovalNotes {
    pub first: Vec<Removal>,
    pub more: usize,
}

/// Checks, before the engine is built, that the density band [rho_min, rho_max] rho0 holds
/// every fluid particle's initial density: a band that does not would remove the state as
/// given (or stop on it) at the first step, before any physics. Errors name the end of the
/// band that fails, the particle (caller's index, position, density) and the span of the
/// initial fluid densities, which the band must contain.
pub(super) fn check_initial_band(
    rho: &[f64],
    kind: &[Kind],
    pos: &[Vec2],
    params: &SolverParams,
) -> Result<()> {
    let fluid = || (0..rho.len()).filter(|&i| kind[i] == Kind::Fluid);
    // the lowest and the highest density, ties to the lowest index
    let lowest = fluid().min_by(|a, b| rho[*a].total_cmp(&rho[*b]));
    let highest = fluid().min_by(|a, b| rho[*b].total_cmp(&rho[*a]));
    let (Some(lo), Some(hi)) = (lowest, highest) else {
        return Ok(());
    };
    let rho0 = params.rho0;
    let span = format!(
        "the initial fluid densities span {:.6}-{:.6} rho0, which the band [rho_min, rho_max] \
         must hold",
        rho[lo] / rho0,
        rho[hi] / rho0
    );
    let at = |i: usize| {
        format!(
            "fluid particle {i} at (x, z) = ({:.4}, {:.4}) m starts at {:.6} rho0",
            pos[i].x,
            pos[i].y,
            rho[i] / rho0
        )
    };
    if rho[lo] / rho0 < params.rho_min {
        return Err(SphError::invalid(
            "rho_min",
            format!("{} is too high: {}; {span}", params.rho_min, at(lo)),
        ));
    }
    if rho[hi] / rho0 > params.rho_max {
        return Err(SphError::invalid(
            "rho_max",
            format!("{} is too low: {}; {span}", params.rho_max, at(hi)),
        ));
    }
    Ok(())
}

impl Engine {
    /// Whether active particle `i` is fluid with a finite state and a density outside the band.
    fn density_out_of_band(&self, i: usize) -> bool {
        let p = &self.p;
        if p.kind[i] != Kind::Fluid {
            return false;
        }
        let (r, v) = (p.pos[i], p.vel[i]);
        let finite = r.x.is_finite() && r.y.is_finite() && v.x.is_finite() && v.y.is_finite();
        let ratio = p.rho[i] / self.params.rho0;
        finite && (ratio < self.params.rho_min || ratio > self.params.rho_max)
    }

    /// Under `density_out` "remove", flags lost the active fluid particles whose density left
    /// the band, counts and notes them, and sorts them out of the active range. A pure
    /// function of the state, whatever the thread count.
    pub(super) fn remove_density_outliers(&mut self) {
        if self.params.density_out != DensityOut::Remove {
            return;
        }
        let n = self.n_active();
        if !(0..n).into_par_iter().any(|i| self.density_out_of_band(i)) {
            return;
        }
        for i in 0..n {
            if !self.density_out_of_band(i) {
                continue;
            }
            self.p.lost[i] = true;
            self.n_lost += 1;
            let notes = &mut self.removal_notes;
            if notes.first.len() < NOTED {
                notes.first.push(Removal {
                    time: self.time,
                    id: self.p.id[i],
                    x: self.p.pos[i].x,
                    z: self.p.pos[i].y,
                    rho: self.p.rho[i],
                });
            } else {
                notes.more += 1;
            }
        }
        // out of the active range now, as the next step's sort would do (the same stable
        // permutation): the measurements at this time and a checkpoint taken now see it lost
        self.sort();
    }

    /// Logs the removals noted since the last flush (on the caller's thread, see
    /// `flush_notes`).
    pub(super) fn flush_removals(&mut self) {
        let notes = std::mem::take(&mut self.removal_notes);
        let rho0 = self.params.rho0;
        let (lo, hi) = (self.params.rho_min * rho0, self.params.rho_max * rho0);
        for r in &notes.first {
            log::warn!(
                "t = {:.4} s: fluid particle #{} at (x, z) = ({:.4}, {:.4}) m removed: its \
                 density {:.1} kg/m^3 left the band [{lo:.0}, {hi:.0}] kg/m^3 \
                 (density_out = \"remove\"; {} lost in all)",
                r.time,
                r.id,
                r.x,
                r.z,
                r.rho,
                self.n_lost
            );
        }
        if notes.more > 0 {
            log::warn!(
                "{} more fluid particle(s) removed for a density outside [{lo:.0}, {hi:.0}] \
                 kg/m^3 ({} lost in all)",
                notes.more,
                self.n_lost
            );
        }
        // keep the buffer's capacity for the next flush
        self.removal_notes.first = notes.first;
        self.removal_notes.first.clear();
    }
}
