//! The leapfrog's step (docs/formulation.md, "Time integration"; solver/leapfrog.rs for the
//! formulas): kick and drift with the kept rates F^n, D^n; sort at r^{n+1}; predictor;
//! one force pass; the CFL step of the next step from its rates; the last kick; the Shepard
//! filter every `shepard_every` steps.

use super::Engine;
use crate::error::Result;
use crate::motion::Prescribed;
use crate::particles::StateMut;
use crate::solver::leapfrog::{self, Kick};

impl Engine {
    /// One kick-drift-kick step; `t_limit` clips it so that time does not pass it. The
    /// particles are sorted and at least one is active (see `begin_step`).
    pub(super) fn step_leapfrog(&mut self, t_limit: f64) -> Result<()> {
        if !self.kick.valid {
            // first step, or a state restored without the kept rates: F^n, D^n at state n
            self.evaluate_kick();
        }
        let dt_cfl = self.kick.dt_next;
        let dt = self.checked_step(dt_cfl, &self.rates.acc, t_limit)?;
        self.awas_cap(dt);
        let rho0 = self.params.rho0;
        // kick + drift in place: r^{n+1}, v^{n+1/2}, rho^{n+1/2}; the paddle at t_{n+1}
        self.set_motion(self.time + dt);
        {
            let n = self.n_active();
            let p = &mut self.p;
            let state = StateMut {
                pos: &mut p.pos[..n],
                vel: &mut p.vel[..n],
                rho: &mut p.rho[..n],
            };
            let k = Kick {
                kind: &p.kind,
                acc: &self.rates.acc,
                drho: &self.rates.drho,
                rho0,
            };
            let moving = Prescribed {
                slot: &p.slot,
                moving: &p.moving,
                motion: &self.motion_now,
            };
            leapfrog::kick_drift(state, &k, moving, dt);
        }
        // the particles moved: sort them (the kept rates with them), flag those that left
        self.sort();
        let n = self.n_active();
        // predictor (v*, rho*) into the spares, which then swap with the live fields: the
        // force pass reads the prediction, the spares keep v^{n+1/2} and rho^{n+1/2}
        {
            let p = &self.p;
            let k = Kick {
                kind: &p.kind,
                acc: &self.rates.acc,
                drho: &self.rates.drho,
                rho0,
            };
            leapfrog::half_kick(
                &mut self.vel_n[..n],
                &mut self.rho_n[..n],
                &p.vel,
                &p.rho,
                &k,
                dt,
            );
        }
        // particles that left the domain (after the first n) keep their values
        self.vel_n[n..].copy_from_slice(&self.p.vel[n..]);
        self.rho_n[n..].copy_from_slice(&self.p.rho[n..]);
        std::mem::swap(&mut self.p.vel, &mut self.vel_n);
        std::mem::swap(&mut self.p.rho, &mut self.rho_n);
        if n > 0 {
            self.evaluate_kick();
            // last kick: v^{n+1}, rho^{n+1} from the half-step values in the spares
            let p = &mut self.p;
            let k = Kick {
                kind: &p.kind,
                acc: &self.rates.acc,
                drho: &self.rates.drho,
                rho0,
            };
            leapfrog::half_kick(
                &mut p.vel[..n],
                &mut p.rho[..n],
                &self.vel_n,
                &self.rho_n,
                &k,
                dt,
            );
        } else {
            // everything left the domain in this step: nothing to evaluate
            self.kick.valid = false;
        }
        self.finish_step(dt, dt_cfl);
        Ok(())
    }

    /// The force pass at the current (sorted) state, kept as the leapfrog's rates with the
    /// CFL step they give (the next step's length).
    fn evaluate_kick(&mut self) {
        self.rates_now();
        let n = self.n_active();
        self.kick.dt_next = self.cfl_now(n);
        self.kick.valid = true;
    }
}
