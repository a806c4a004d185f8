//! The engine's active absorption ([`crate::solver::awas`]; docs/formulation.md, "Active
//! absorption"): the paddle (motion group 0) checked at construction, its surface read at
//! the start of every step (the particles then sorted: a deterministic reduction, the same
//! for any thread count), the correction's velocity bounded by the stroke limit (smoothly
//! there, capped once the step's length is known), the correction added to its law's motion
//! over the step, and the controller's state advanced at its end.

use super::Engine;
use crate::error::{Result, SphError};
use crate::kernel::with_kernel;
use crate::measure;
use crate::motion::harmonic_piston::HarmonicPiston;
use crate::motion::near_field::near_field_gain;
use crate::motion::Motion;
use crate::params::{awas_refused, SolverParams};
use crate::particles::Particles;
use crate::solver::awas::{allpass_time, AwasSettings, AwasState};

/// The motion group that absorbs.
pub(super) const PADDLE: usize = 0;

/// What the engine keeps of the absorption.
#[derive(Debug, Clone)]
pub(super) struct AwasRun {
    settings: AwasSettings,
    /// x of the paddle's face at rest (m): dp/2 in front of its foremost particle.
    face: f64,
    /// Distance of the gauge in front of the face (m).
    distance: f64,
    /// The gain G (s-1): omega / m1(kd) or sqrt(g / d) ([`AwasSettings::gain_for`]).
    gain: f64,
    /// The delay compensation's tau_a (s), None when off.
    pub(super) allpass: Option<f64>,
    /// The law's near field at the gauge (`awas_target = "full"`), None when off.
    near_field: Option<HarmonicPiston>,
    pub(super) state: AwasState,
}

/// The absorption of an engine about to be built: None when `awas` is off; refused (naming
/// `awas`) when no particle moves with group 0 or its law states no target elevation, and
/// (naming `awas_gain`) when "matched" finds no wave to match.
pub(super) fn awas_run(
    params: &SolverParams,
    p: &Particles,
    motions: &[Box<dyn Motion>],
) -> Result<Option<AwasRun>> {
    let settings = params.awas;
    if !settings.on {
        return Ok(None);
    }
    let law = motions
        .get(PADDLE)
        .ok_or_else(|| awas_refused("needs a paddle, motion group 0; no motion is given"))?;
    if law.target_elevation(1.0, 0.0).is_none() {
        return Err(awas_refused(
            "needs the paddle's law (motion group 0) to state its target elevation: a \
             \"harmonic\" motion with `elevations` and `wave_numbers` (the solitary-wave \
             laws and tables state none)",
        ));
    }
    let foremost = p
        .moving
        .iter()
        .filter(|m| m.group as usize == PADDLE)
        .map(|m| m.origin.x)
        .fold(f64::NEG_INFINITY, f64::max);
    if foremost == f64::NEG_INFINITY {
        return Err(awas_refused(
            "needs moving particles of motion group 0 (the paddle)",
        ));
    }
    let gain = settings
        .gain_for(params.gravity, law.target_wave())
        .ok_or_else(|| {
            SphError::invalid(
                "awas_gain",
                "= \"matched\" needs the paddle law's target wave to have a frequency and a \
                 wave number > 0 (its component of largest target elevation); \"shallow\" \
                 takes sqrt(g/d)",
            )
        })?;
    let distance = settings.gauge_distance * params.h;
    let allpass = if settings.delay {
        let tuned = law
            .target_wave()
            .and_then(|(omega, k)| allpass_time(omega, k, distance));
        Some(tuned.ok_or_else(|| {
            SphError::invalid(
                "awas_delay",
                format!(
                    "= \"on\" needs the paddle law's target wave (its component of largest \
                     target elevation) with 0 < k D < pi, D = awas_gauge_distance h = \
                     {distance} m"
                ),
            )
        })?)
    } else {
        None
    };
    let near_field = if settings.near_field {
        let gain = |omega: f64| near_field_gain(omega, settings.depth, params.gravity, distance);
        Some(law.near_field(&gain).ok_or_else(|| {
            SphError::invalid(
                "awas_target",
                "= \"full\" needs the paddle law's near field: a \"harmonic\" motion with a \
                 target, and gravity > 0",
            )
        })?)
    } else {
        None
    };
    Ok(Some(AwasRun {
        settings,
        near_field,
        face: foremost + 0.5 * params.dp,
        distance,
        allpass,
        gain,
        state: AwasState::default(),
    }))
}

impl Engine {
    /// Reads the surface at the gauge and sets the correction's velocity for the step about
    /// to be taken (the particles sorted). A dry gauge stops the run as a blow-up.
    pub(super) fn awas_start_step(&mut self) -> Result<()> {
        let Some(run) = &self.awas else {
            return Ok(());
        };
        let s = run.settings;
        let law = &self.motions[PADDLE];
        let offset = law.displacement(self.time).x + run.state.displacement + run.distance;
        let x = run.face + offset;
        let (lo, hi) = (s.still_level - s.depth, s.still_level + s.depth);
        let (view, grid, dp) = (self.p.view(), &self.grid, self.params.dp);
        let z = with_kernel!(self.params.kernel, self.params.h, |k| {
            measure::surface_at(&k, view, grid, x, lo, hi, dp)
        });
        if !z.is_finite() {
            return Err(self.blow_up(
                format!("the active absorption's gauge at x = {x:.4} m found no water"),
                0,
            ));
        }
        let mut target = law.target_elevation(self.time, offset).unwrap_or(0.0);
        if let Some(near) = &run.near_field {
            // decays from the face where the paddle is: at the gauge's distance D from it
            target += near.position(self.time);
        }
        let (gain, tau, allpass) = (run.gain, s.drift_time, run.allpass);
        if let Some(run) = &mut self.awas {
            run.state
                .start_step(z - s.still_level, target, gain, tau, allpass);
            run.state.limit(s.max_drift);
        }
        Ok(())
    }

    /// Caps the correction's velocity for the step of `dt` (s) about to be taken, so that
    /// |X_c| ends it within `awas_max_drift` ([`crate::solver::awas::cap_to_limit`]; the smooth
    /// limit of [`Engine::awas_start_step`] keeps it from acting but for steps of
    /// dt |U_c| > awas_max_drift / 2.25). Called once dt is known, before the paddle is placed.
    pub(super) fn awas_cap(&mut self, dt: f64) {
        if let Some(run) = &mut self.awas {
            run.state.cap(run.settings.max_drift, dt);
        }
    }

    /// Adds the correction at time `t` (s) within the step to the paddle's (displacement,
    /// velocity) in `motion_now`.
    pub(super) fn awas_add(&mut self, t: f64) {
        if let Some(run) = &self.awas {
            let slot = &mut self.motion_now[PADDLE];
            slot.0.x += run.state.displacement_at(t - self.time);
            slot.1.x += run.state.velocity;
        }
    }

    /// Advances the controller's state over the step of `dt` (s) just taken.
    pub(super) fn awas_end_step(&mut self, dt: f64) {
        if let Some(run) = &mut self.awas {
            run.state.end_step(dt, run.settings.drift_time, run.allpass);
        }
    }
}
