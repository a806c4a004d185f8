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

/// Predictor: advances the state by half a step with the rates of step n: writes every
/// half-step value into `state` from the state n in `start` (fixed boundary particles copy
/// theirs), so that `state` may be a spare buffer as well as the state n itself. Boundary
/// densities are floored at `rho0` (kg/m^3).
pub fn predictor(
    state: StateMut<'_>,
    start: ParticleView<'_>,
    moving: Prescribed<'_>,
    rho0: f64,
    rates: &Rates,
    dt: f64,
) {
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

/// Corrector: completes the step from the stored state n in `start` and the half-step rates,
/// writing into `state`, which holds the half-step state.
pub fn corrector(
    state: StateMut<'_>,
    start: ParticleView<'_>,
    moving: Prescribed<'_>,
    rho0: f64,
    rates: &Rates,
    dt: f64,
) {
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
