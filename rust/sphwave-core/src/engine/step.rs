//! The step loop (docs/formulation.md, "Time integration", "Time step", "Neighbour
//! search"): sort by cell, equation of state and force pass, CFL step, predictor, force pass
//! again, corrector, the damping zone and the particle shifting if on, the active absorption's
//! reading and correction of the paddle if on, and the Shepard filter every `shepard_every` steps; the leapfrog's step (one force evaluation) is `step_leapfrog`,
//! chosen by `integrator`.

use std::time::Instant;

use super::{Advance, Engine};
use crate::error::{Result, SphError};
use crate::kernel::with_kernel;
use crate::motion::Prescribed;
use crate::neighbours::cell_list::permute;
use crate::params::Viscosity;
use crate::particles::{Kind, ParticleView, StateMut};
use crate::solver::density_diffusion::DensityDiffusion;
use crate::solver::shifting::{self, ShiftConstants, ShiftState};
use crate::solver::symplectic::{self, Stage};
use crate::solver::{
    compute_rates, mdbc, shepard, timestep, Eos, ForceInputs, Integrator, PairConstants,
};
use crate::Vec2;

impl Engine {
    pub(super) fn set_motion(&mut self, t: f64) {
        for (slot, m) in self.motion_now.iter_mut().zip(self.motions.iter()) {
            *slot = (m.displacement(t), m.velocity(t));
        }
        self.awas_add(t);
    }

    pub(super) fn place_moving(&mut self) {
        let p = &mut self.p;
        let moving = Prescribed {
            slot: &p.slot,
            moving: &p.moving,
            motion: &self.motion_now,
        };
        for i in 0..p.pos.len() {
            if p.kind[i] == Kind::Moving {
                (p.pos[i], p.vel[i]) = moving.place(i);
            }
        }
    }

    /// Sorts the particles by cell and flags those that left the domain.
    pub(super) fn sort(&mut self) {
        // the particles' cells in scratch_u32, free until the permutation below
        self.grid
            .build_with(&self.p.pos, &self.p.lost, &mut self.scratch_u32);
        let perm = &self.grid.perm;
        // every Vec2 field through vel_n, every f64 one through rho_n: both are free at
        // every sort (the step writes them after it), unlike pos_n, which only the
        // symplectic integrator has
        permute(&mut self.p.pos, &mut self.vel_n, perm);
        permute(&mut self.p.vel, &mut self.vel_n, perm);
        permute(&mut self.p.rho, &mut self.rho_n, perm);
        permute(&mut self.p.mass, &mut self.rho_n, perm);
        permute(&mut self.p.kind, &mut self.scratch_kind, perm);
        permute(&mut self.p.slot, &mut self.scratch_u32, perm);
        permute(&mut self.p.id, &mut self.scratch_u32, perm);
        permute(&mut self.p.lost, &mut self.scratch_bool, perm);
        if !self.p.normal.is_empty() {
            permute(&mut self.p.normal, &mut self.vel_n, perm);
            permute(&mut self.p.wall_dist, &mut self.rho_n, perm);
        }
        if self.kick.valid {
            // the leapfrog's kept rates follow their particles
            permute(&mut self.rates.acc, &mut self.vel_n, perm);
            permute(&mut self.rates.drho, &mut self.rho_n, perm);
        }
        let inside = self.grid.n_inside();
        let newly = self.p.lost[inside..].iter().filter(|l| !**l).count();
        if newly > 0 {
            self.p.lost[inside..].iter_mut().for_each(|l| *l = true);
            self.n_lost += newly;
            // logged by the calling thread once the pool is done (see `with_pool`)
            let before = self.lost_note.map_or(0, |(_, k)| k);
            self.lost_note = Some((self.time, before + newly));
        }
        self.sorted = true;
    }

    fn pair_constants(&self) -> PairConstants {
        let p = &self.params;
        let laminar = p.viscosity == Viscosity::Laminar;
        // under the laminar term, the artificial one is laminar_alpha's (0: none)
        let alpha = if laminar { p.laminar_alpha } else { p.alpha };
        PairConstants {
            alpha_boundary: alpha * p.alpha_boundary_factor,
            diffusion: DensityDiffusion::new(p.delta, p.h, p.c0, p.rho0, p.gamma, p.gravity),
            laminar,
            nu: p.nu,
            nu_boundary: p.nu * p.alpha_boundary_factor,
            ..PairConstants::plain(p.h, alpha, p.gravity)
        }
    }

    pub(super) fn rates_now(&mut self) {
        let mdbc = self.params.boundary;
        if mdbc.is_mdbc() {
            self.mdbc_densities();
        }
        let n = self.n_active();
        let view = self.p.view();
        let inputs = ForceInputs {
            particles: if mdbc.no_slip() {
                ParticleView {
                    vel: &self.mdbc_vel,
                    ..view
                }
            } else {
                view
            },
            // the pass evaluates the Tait law as it packs its records
            eos: Eos::Tait(self.tait),
            grid: &self.grid,
            slip: if mdbc.no_slip() { &self.mdbc_slip } else { &[] },
        };
        let c = self.pair_constants();
        with_kernel!(self.params.kernel, self.params.h, |k| {
            compute_rates(k, c, inputs, &mut self.rates)
        });
        if mdbc.is_mdbc() {
            mdbc::freeze_boundary_rates(&self.p.kind, &mut self.rates.drho, n);
        }
    }

    /// One step of the configured integrator; `t_limit` clips the step so that time does not
    /// pass it.
    fn step_inner(&mut self, t_limit: f64) -> Result<()> {
        if !self.begin_step(t_limit)? {
            return Ok(());
        }
        match self.params.integrator {
            Integrator::Symplectic => self.step_symplectic(t_limit),
            Integrator::Leapfrog => self.step_leapfrog(t_limit),
        }
    }

    /// What every step does first: the finiteness check and the sort; false when no particle
    /// is left (time then just passes to `t_limit`, the step counted).
    fn begin_step(&mut self, t_limit: f64) -> Result<bool> {
        if let Some(i) = self.first_non_finite() {
            return Err(self.blow_up("non-finite or non-positive state".into(), i));
        }
        if !self.sorted {
            self.sort();
        }
        if self.n_active() == 0 {
            // everything has left the domain: nothing to integrate, time just passes
            if !t_limit.is_finite() {
                return Err(self.blow_up("every particle has left the domain".into(), 0));
            }
            self.time = t_limit;
            self.steps += 1;
            return Ok(false);
        }
        self.awas_start_step()?;
        Ok(true)
    }

    /// The step to take from the CFL step `dt_cfl` (s) of the rates whose accelerations are
    /// `acc`: a blow-up if it is NaN or below the floor (naming the particle of the largest
    /// acceleration), else `dt_cfl` clipped to land on `t_limit`.
    pub(super) fn checked_step(&self, dt_cfl: f64, acc: &[Vec2], t_limit: f64) -> Result<f64> {
        let n = self.n_active();
        if dt_cfl.is_nan() || dt_cfl < self.params.dt_floor {
            let worst = (0..n)
                .max_by(|&a, &b| {
                    let fa = acc[a].norm();
                    let fb = acc[b].norm();
                    fa.partial_cmp(&fb).unwrap_or(std::cmp::Ordering::Greater)
                })
                .unwrap_or(0);
            return Err(self.blow_up(
                format!(
                    "time step {dt_cfl:.3e} s fell below the floor {:.3e} s",
                    self.params.dt_floor
                ),
                worst,
            ));
        }
        Ok(if t_limit - self.time < dt_cfl {
            (t_limit - self.time).max(0.0)
        } else {
            dt_cfl
        })
    }

    /// The CFL step (s) of the current rates over the first `n` particles, with the laminar
    /// viscosity's own limit when it is on (solver/timestep.rs).
    pub(super) fn cfl_now(&self, n: usize) -> f64 {
        let p = &self.params;
        let dt = timestep::cfl_step(&self.rates, &self.p.kind, p.h, p.cfl, n);
        match p.viscosity {
            Viscosity::Laminar => timestep::laminar_limit(dt, p.h, p.nu),
            Viscosity::Artificial => dt,
        }
    }

    /// What every step does last: the damping zone's relaxation of the velocities v^{n+1} at
    /// r^{n+1} if on (both integrators alike), the particle shifting if on, time, counters,
    /// step range, the active absorption's state if on, the Shepard filter every
    /// `shepard_every` steps and, under `density_out` "remove", the removal of the fluid
    /// particles whose density left the band.
    pub(super) fn finish_step(&mut self, dt: f64, dt_cfl: f64) {
        let zone = self.params.damping;
        if zone.is_on() {
            let n = self.n_active();
            zone.apply(&self.p.pos, &mut self.p.vel, &self.p.kind, n, dt);
        }
        if self.params.shifting > 0.0 {
            self.shift(dt);
        }
        self.awas_end_step(dt);
        self.time += dt;
        self.steps += 1;
        self.dt_last = dt;
        self.dt_min = self.dt_min.min(dt_cfl);
        self.dt_max = self.dt_max.max(dt_cfl);
        let every = self.params.shepard_every as u64;
        if every > 0 && self.steps % every == 0 {
            self.shepard();
        }
        self.remove_density_outliers();
    }

    /// One symplectic step (solver/symplectic.rs): two force evaluations.
    fn step_symplectic(&mut self, t_limit: f64) -> Result<()> {
        let n = self.n_active();
        self.rates_now();
        let dt_cfl = self.cfl_now(n);
        let dt = self.checked_step(dt_cfl, &self.rates.acc, t_limit)?;
        self.awas_cap(dt);
        // predictor: the half-step state is written into the spare buffers, which then swap
        // with the live ones, so that pos_n / vel_n / rho_n hold state n without a copy
        self.set_motion(self.time + 0.5 * dt);
        {
            let p = &self.p;
            let half_step = StateMut {
                pos: &mut self.pos_n[..n],
                vel: &mut self.vel_n[..n],
                rho: &mut self.rho_n[..n],
            };
            let moving = Prescribed {
                slot: &p.slot,
                moving: &p.moving,
                motion: &self.motion_now,
            };
            let stage = Stage {
                start: p.view(),
                moving,
                rates: &self.rates,
                rho0: self.params.rho0,
            };
            symplectic::predictor(half_step, &stage, dt);
        }
        // particles that left the domain (after the first n) keep their values
        self.pos_n[n..].copy_from_slice(&self.p.pos[n..]);
        self.vel_n[n..].copy_from_slice(&self.p.vel[n..]);
        self.rho_n[n..].copy_from_slice(&self.p.rho[n..]);
        std::mem::swap(&mut self.p.pos, &mut self.pos_n);
        std::mem::swap(&mut self.p.vel, &mut self.vel_n);
        std::mem::swap(&mut self.p.rho, &mut self.rho_n);
        self.sorted = false;
        self.rates_now();
        self.set_motion(self.time + dt);
        {
            // the half-step state in p is completed in place from the state n in the spares
            let p = &mut self.p;
            let state = StateMut {
                pos: &mut p.pos[..n],
                vel: &mut p.vel[..n],
                rho: &mut p.rho[..n],
            };
            let start = ParticleView {
                pos: &self.pos_n,
                vel: &self.vel_n,
                rho: &self.rho_n,
                mass: &p.mass,
                kind: &p.kind,
            };
            let moving = Prescribed {
                slot: &p.slot,
                moving: &p.moving,
                motion: &self.motion_now,
            };
            let stage = Stage {
                start,
                moving,
                rates: &self.rates,
                rho0: self.params.rho0,
            };
            symplectic::corrector(state, &stage, dt);
        }
        self.finish_step(dt, dt_cfl);
        Ok(())
    }

    /// Particle shifting of the fluid at the end of the step ([`shifting`]).
    fn shift(&mut self, dt: f64) {
        let n = self.n_active();
        let p = &self.params;
        let c = ShiftConstants {
            coef: p.shifting,
            threshold: p.shifting_surface_threshold,
            h: p.h,
            dp: p.dp,
            dt,
        };
        let s = ShiftState {
            pos: &mut self.p.pos,
            vel: &self.p.vel,
            rho: &self.p.rho,
            mass: &self.p.mass,
            kind: &self.p.kind,
        };
        let (grid, buf) = (&self.grid, &mut self.shift);
        with_kernel!(p.kernel, p.h, |k| {
            shifting::shift_particles(k, &c, s, grid, n, buf)
        });
        // the particles moved: the leapfrog, whose step ends sorted, sorts again
        self.sorted = false;
    }

    pub(super) fn shepard(&mut self) {
        let n = self.n_active();
        let (view, grid, out) = (self.p.view(), &self.grid, &mut self.rho_n);
        with_kernel!(self.params.kernel, self.params.h, |k| {
            shepard::shepard_filter(k, view, grid, n, out)
        });
        self.rho_n[n..].copy_from_slice(&self.p.rho[n..]);
        std::mem::swap(&mut self.p.rho, &mut self.rho_n);
    }

    /// Takes one step (its length set by the CFL condition).
    pub fn step(&mut self) -> Result<()> {
        self.with_pool(|e| e.step_inner(f64::INFINITY))
    }

    /// Steps until the simulated time reaches `t_end` (s), the last step clipped to land on it,
    /// or until the wall-clock `deadline` passes. Returns which happened.
    pub fn advance(&mut self, t_end: f64, deadline: Option<Instant>) -> Result<Advance> {
        if t_end.is_nan() {
            return Err(SphError::invalid("t_end", "must be a number, got NaN"));
        }
        self.with_pool(|e| {
            // landing within 1e-12 s of t_end counts as reaching it
            while e.time < t_end - 1e-12 {
                e.step_inner(t_end)?;
                if let Some(d) = deadline {
                    if Instant::now() >= d && e.time < t_end - 1e-12 {
                        return Ok(Advance::Deadline);
                    }
                }
            }
            Ok(Advance::Reached)
        })
    }

    /// Re-sorts the particles so that the grid matches the current positions (measurements
    /// need it; the trajectory is unchanged, the sort being stable and idempotent).
    pub(super) fn refresh(&mut self) {
        if !self.sorted {
            self.with_pool(|e| e.sort());
        }
    }

    /// Diagnostic entry point (benchmarks, profiling): sorts the particles by cell and
    /// rebuilds the grid now, as a step does first, even if the order is already current.
    /// The trajectory does not change: the sort is stable and idempotent.
    pub fn sort_now(&mut self) {
        self.with_pool(|e| e.sort());
    }

    /// Diagnostic entry point (benchmarks, profiling): one force evaluation (equation of
    /// state, then continuity + momentum + viscosity in one pass) at the current state, into
    /// the engine's rate buffers; sorts first if particles moved since the last sort. The
    /// symplectic trajectory does not change (a step evaluates its own rates); the
    /// leapfrog's kept rates, which share the buffers, are dropped, and its next step
    /// evaluates them afresh at its state, as after a restore without them.
    pub fn evaluate_rates(&mut self) {
        self.with_pool(|e| {
            if !e.sorted {
                e.sort();
            }
            e.rates_now();
            e.kick.valid = false;
        });
    }
}
