//! Symplectic position-Verlet updates (docs/formulation.md, "Time integration"; Leimkuhler
//! et al. 1996; DualSPHysics, Crespo et al. 2015). Predictor with the rates of step n:
//!
//! ```text
//! r^{n+1/2} = r^n + dt/2 v^n,  v^{n+1/2} = v^n + dt/2 F^n,  rho^{n+1/2} = rho^n + dt/2 D^n
//! ```
//!
//! corrector with the rates at n+1/2:
//!
//! ```text
//! v^{n+1} = v^n + dt F^{n+1/2},  r^{n+1} = r^n + dt/2 (v^n + v^{n+1})
//! eps = -(D^{n+1/2} / rho^{n+1/2}) dt,  rho^{n+1} = rho^n (2 - eps) / (2 + eps)
//! ```
//!
//! Boundary particles take the same density update, clamped at rho0 (a boundary density below
//! rho0 would pull fluid in); moving ones take position and velocity from their motion law.

use rayon::prelude::*;

use crate::motion::Prescribed;
use crate::particles::{Kind, ParticleView, StateMut};
use crate::solver::Rates;
use crate::Vec2;

/// What an update reads besides the state it writes.
#[derive(Debug, Clone, Copy)]
pub struct Stage<'a> {
    /// The state at the start of the step (n).
    pub start: ParticleView<'a>,
    /// Where the moving boundary particles are at the stage's time.
    pub moving: Prescribed<'a>,
    /// The rates: of step n for the predictor, of the half step for the corrector.
    pub rates: &'a Rates,
    /// Reference density, the floor of boundary densities (kg/m^3).
    pub rho0: f64,
}

/// Predictor: advances the state by half a step with the rates of step n: writes every
/// half-step value into `state` from the state n (fixed boundary particles copy theirs), so
/// that `state` may be a spare buffer as well as the state n itself.
pub fn predictor(state: StateMut<'_>, stage: &Stage<'_>, dt: f64) {
    let (start, moving, rates, rho0) = (stage.start, stage.moving, stage.rates, stage.rho0);
    let half = 0.5 * dt;
    update_each(state, |i, r, v, rho| match start.kind[i] {
        Kind::Fluid => {
            *r = start.pos[i] + start.vel[i] * half;
            *v = start.vel[i] + rates.acc[i] * half;
            *rho = start.rho[i] + rates.drho[i] * half;
        }
        kind => {
            *rho = (start.rho[i] + rates.drho[i] * half).max(rho0);
            if kind == Kind::Moving {
                (*r, *v) = moving.place(i);
            } else {
                *r = start.pos[i];
                *v = start.vel[i];
            }
        }
    });
}

/// Corrector: completes the step from the stored state n and the half-step rates, writing
/// into `state`, which holds the half-step state.
pub fn corrector(state: StateMut<'_>, stage: &Stage<'_>, dt: f64) {
    let (start, moving, rates, rho0) = (stage.start, stage.moving, stage.rates, stage.rho0);
    let half = 0.5 * dt;
    update_each(state, |i, r, v, rho| {
        let eps = -(rates.drho[i] / *rho) * dt;
        let rho_new = start.rho[i] * (2.0 - eps) / (2.0 + eps);
        match start.kind[i] {
            Kind::Fluid => {
                let v_new = start.vel[i] + rates.acc[i] * dt;
                *r = start.pos[i] + (start.vel[i] + v_new) * half;
                *v = v_new;
                *rho = rho_new;
            }
            kind => {
                *rho = rho_new.max(rho0);
                if kind == Kind::Moving {
                    (*r, *v) = moving.place(i);
                }
            }
        }
    });
}

/// Runs `update(i, r_i, v_i, rho_i)` for every particle of `state`, in parallel.
#[inline(always)]
fn update_each(state: StateMut<'_>, update: impl Fn(usize, &mut Vec2, &mut Vec2, &mut f64) + Sync) {
    state
        .pos
        .par_iter_mut()
        .zip(state.vel.par_iter_mut())
        .zip(state.rho.par_iter_mut())
        .enumerate()
        .with_min_len(1024)
        .for_each(|(i, ((r, v), rho))| update(i, r, v, rho));
}
