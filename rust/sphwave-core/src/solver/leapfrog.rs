//! Kick-drift-kick leapfrog (velocity Verlet) with one force evaluation per step
//! (docs/formulation.md, "Time integration"; Monaghan 2005, Rep. Prog. Phys. 68, 1703-1759,
//! on time stepping; the variable-step KDK of Springel 2005, MNRAS 364, 1105-1134, as in
//! SWIFT, Schaller et al. 2024, MNRAS 530, 2378-2419). With F the acceleration and D the
//! density rate of the force pass, step n of length dt:
//!
//! ```text
//! kick + drift  v^{n+1/2}   = v^n + dt/2 F^n
//!               r^{n+1}     = r^n + dt v^{n+1/2}
//!               rho^{n+1/2} = rho^n + dt/2 D^n
//! predictor     v*   = v^{n+1/2} + dt/2 F^n,   rho* = rho^{n+1/2} + dt/2 D^n
//! force pass    F^{n+1}, D^{n+1} at (r^{n+1}, v*, rho*)
//! kick          v^{n+1}   = v^{n+1/2} + dt/2 F^{n+1}
//!               rho^{n+1} = rho^{n+1/2} + dt/2 D^{n+1}
//! ```
//!
//! The density takes the same kick-drift-kick as the velocity: rho^{n+1} = rho^n +
//! dt/2 (D^n + D^{n+1}), the trapezoidal rule, second order. (Advancing it with the rate at
//! the half step would need a force pass at n+1/2, a second evaluation.) The pressure of the
//! force pass needs a density at n+1 before D^{n+1} is known: the predictor
//! rho* = rho^n + dt D^n. Likewise the velocity-dependent terms
//! (artificial viscosity, the continuity equation, density diffusion) read the predicted
//! velocity v* = v^n + dt F^n, as in SWIFT (its "predicted velocities", drifted with the
//! last acceleration) and as PySPH's predictor steps do. Both predictors differ from
//! the final values by O(dt^2), which perturbs F^{n+1} by O(dt^2) and the step by O(dt^3):
//! the scheme stays second order (tests/leapfrog.rs measures the order), but is not exactly
//! time-reversible once the rates depend on velocity.
//!
//! F^{n+1} and D^{n+1} are kept ([`KickRates`]) for the first kick of step n+1, which takes
//! that step's own dt_{n+1}: with a variable step, step n closes with dt_n / 2 F^{n+1} and
//! step n+1 opens with dt_{n+1} / 2 F^{n+1} (the variable-step KDK of Springel 2005; each step
//! is a complete KDK of its own length, so a step shortened to land on an output time needs
//! nothing special). dt_{n+1} comes from the same rates (solver/timestep.rs), computed right
//! after the force pass. The very first step, and a state restored without stored rates,
//! evaluate F^n, D^n at the state n first. The Shepard filter (every `shepard_every` steps)
//! acts on rho^{n+1} at the end of the step, as with the symplectic integrator; the kept
//! rates were evaluated before it, so the filtered density enters the force pass at the end
//! of the next step (through its rho*).
//!
//! Boundary particles take the density kicks clamped at rho0 at every stage, as in
//! [`super::symplectic`]; fixed ones do not move, moving ones sit where their law puts them
//! at t_{n+1} (position and velocity) from the drift on, the force pass included.

use rayon::prelude::*;

use crate::motion::Prescribed;
use crate::particles::{Kind, StateMut};
use crate::Vec2;

/// What the leapfrog carries from one step to the next besides the rates of its last force
/// pass, which stay in the pass's own buffers ([`super::Rates`]' `acc` and `drho`, in the
/// particles' sorted order: the next pass overwrites them only once the step no longer
/// needs them): the step they give and whether they are current.
#[derive(Debug, Clone, Copy, Default)]
pub struct KickRates {
    /// CFL step from those rates (s): the length of the next step before clipping.
    pub dt_next: f64,
    /// Whether the kept rates and `dt_next` belong to the current state; false before the
    /// first step, after a restore without them and under the symplectic integrator.
    pub valid: bool,
}

/// What a kick reads besides the state it writes.
#[derive(Debug, Clone, Copy)]
pub struct Kick<'a> {
    /// Kinds of the particles.
    pub kind: &'a [Kind],
    /// The rates of the kick: F^n, D^n for the first kick and the predictor, F^{n+1},
    /// D^{n+1} for the last.
    pub acc: &'a [Vec2],
    /// Density rates (kg m-3 s-1).
    pub drho: &'a [f64],
    /// Reference density, the floor of boundary densities (kg m-3).
    pub rho0: f64,
}

/// First kick and drift, in place: from the state n in `state` to r^{n+1}, v^{n+1/2} and
/// rho^{n+1/2} (moving boundary particles at `moving`, their law at t_{n+1}).
pub fn kick_drift(state: StateMut<'_>, k: &Kick<'_>, moving: Prescribed<'_>, dt: f64) {
    let half = 0.5 * dt;
    state
        .pos
        .par_iter_mut()
        .zip(state.vel.par_iter_mut())
        .zip(state.rho.par_iter_mut())
        .enumerate()
        .with_min_len(1024)
        .for_each(|(i, ((r, v), rho))| match k.kind[i] {
            Kind::Fluid => {
                *v += k.acc[i] * half;
                *r += *v * dt;
                *rho += k.drho[i] * half;
            }
            kind => {
                *rho = (*rho + k.drho[i] * half).max(k.rho0);
                if kind == Kind::Moving {
                    (*r, *v) = moving.place(i);
                }
            }
        });
}

/// Half kick of velocity and density, `to = from + dt/2 rate` (boundary particles keep their
/// velocity and take the density clamped at rho0): the predictor (v*, rho*) from the
/// half-step state with F^n, D^n, and the last kick (v^{n+1}, rho^{n+1}) with F^{n+1},
/// D^{n+1}.
pub fn half_kick(
    to_vel: &mut [Vec2],
    to_rho: &mut [f64],
    from_vel: &[Vec2],
    from_rho: &[f64],
    k: &Kick<'_>,
    dt: f64,
) {
    let half = 0.5 * dt;
    to_vel
        .par_iter_mut()
        .zip(to_rho.par_iter_mut())
        .enumerate()
        .with_min_len(1024)
        .for_each(|(i, (v, rho))| {
            if k.kind[i] == Kind::Fluid {
                *v = from_vel[i] + k.acc[i] * half;
                *rho = from_rho[i] + k.drho[i] * half;
            } else {
                *v = from_vel[i];
                *rho = (from_rho[i] + k.drho[i] * half).max(k.rho0);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Under a constant acceleration the KDK is exact: r = r0 + v0 t + a t^2 / 2 after any
    /// sequence of steps, and the density takes the trapezoidal rule.
    #[test]
    fn constant_acceleration_is_integrated_exactly() {
        let kind = [Kind::Fluid, Kind::Fixed];
        let acc = [Vec2::new(0.5, -9.81), Vec2::zeros()];
        let drho = [2.0, -300.0];
        let k = Kick {
            kind: &kind,
            acc: &acc,
            drho: &drho,
            rho0: 1000.0,
        };
        let (mut pos, mut vel, mut rho) = (
            vec![Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0)],
            vec![Vec2::new(0.3, 0.0), Vec2::zeros()],
            vec![1000.0, 1000.5],
        );
        let moving = Prescribed {
            slot: &[],
            moving: &[],
            motion: &[],
        };
        let mut t = 0.0;
        for dt in [1e-3, 2.5e-3, 0.7e-3, 4e-3] {
            let state = StateMut {
                pos: &mut pos,
                vel: &mut vel,
                rho: &mut rho,
            };
            kick_drift(state, &k, moving, dt);
            let (half_v, half_rho) = (vel.clone(), rho.clone());
            half_kick(&mut vel, &mut rho, &half_v, &half_rho, &k, dt);
            t += dt;
        }
        let exact = Vec2::new(0.3 * t + 0.25 * t * t, 1.0 - 0.5 * 9.81 * t * t);
        assert!((pos[0] - exact).norm() < 1e-14, "{:?} vs {exact:?}", pos[0]);
        assert!((vel[0] - Vec2::new(0.3 + 0.5 * t, -9.81 * t)).norm() < 1e-14);
        assert!((rho[0] - (1000.0 + 2.0 * t)).abs() < 1e-10);
        // the boundary particle stays put, its density clamped at rho0
        assert_eq!(pos[1], Vec2::new(1.0, 0.0));
        assert_eq!(rho[1], 1000.0);
    }
}
