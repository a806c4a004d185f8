//! Construction of the [`Engine`] from the caller's particles, with every input checked
//! before anything is allocated for the run.

use std::sync::Arc;

use super::awas::awas_run;
use super::boundary::checked_walls;
use super::density_out;
use super::Engine;
use crate::eos::Tait;
use crate::error::{Result, SphError};
use crate::motion::Motion;
use crate::neighbours::CellGrid;
use crate::params::SolverParams;
use crate::particles::{Kind, ParticleInit, Particles};
use crate::solver::leapfrog::KickRates;
use crate::solver::mdbc::WallGeometry;
use crate::solver::shifting::ShiftBuffers;
use crate::solver::{Integrator, Rates};
use crate::Vec2;

fn check_field<T>(name: &str, v: &[T], n: usize) -> Result<()> {
    if v.len() != n {
        return Err(SphError::invalid(
            name,
            format!(
                "has length {} but the positions have length {n}: every particle array must have the same length",
                v.len()
            ),
        ));
    }
    Ok(())
}

pub(super) fn check_finite(name: &str, v: &[f64], positive: bool) -> Result<()> {
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(SphError::invalid(
                name,
                format!("has a non-finite value {x} at index {i}"),
            ));
        }
        if positive && x <= 0.0 {
            return Err(SphError::invalid(
                name,
                format!("must be > 0, got {x} at index {i}"),
            ));
        }
    }
    Ok(())
}

impl Engine {
    /// Builds an engine from the caller's particles, solver parameters and the motion laws of
    /// moving boundary groups (`init.group[i]` indexes `motions`). Checks every input first.
    /// For DBC only; mDBC needs the walls' geometry ([`Engine::with_walls`]).
    pub fn new(
        init: ParticleInit,
        params: SolverParams,
        motions: Vec<Box<dyn Motion>>,
    ) -> Result<Engine> {
        Engine::with_walls(init, WallGeometry::default(), params, motions)
    }

    /// [`Engine::new`] with each boundary particle's wall normal and distance to the wall's
    /// interface (caller's order), which mDBC needs (`params.boundary`; checked then, ignored
    /// under DBC).
    pub fn with_walls(
        mut init: ParticleInit,
        walls: WallGeometry,
        params: SolverParams,
        motions: Vec<Box<dyn Motion>>,
    ) -> Result<Engine> {
        params.validate()?;
        let n = init.pos.len();
        if n == 0 {
            return Err(SphError::invalid(
                "positions",
                "is empty: at least one particle is needed",
            ));
        }
        if n > u32::MAX as usize / 2 {
            return Err(SphError::invalid(
                "positions",
                format!("has {n} particles; at most {} are supported", u32::MAX / 2),
            ));
        }
        check_field("velocities", &init.vel, n)?;
        check_field("mass", &init.mass, n)?;
        check_field("density", &init.rho, n)?;
        check_field("kind", &init.kind, n)?;
        check_field("group", &init.group, n)?;
        let xs: Vec<f64> = init.pos.iter().flat_map(|p| [p.x, p.y]).collect();
        check_finite("positions", &xs, false)?;
        let vs: Vec<f64> = init.vel.iter().flat_map(|p| [p.x, p.y]).collect();
        check_finite("velocities", &vs, false)?;
        check_finite("mass", &init.mass, true)?;
        check_finite("density", &init.rho, true)?;
        density_out::check_initial_band(&init.rho, &init.kind, &init.pos, &params)?;
        for (i, (&k, &g)) in init.kind.iter().zip(init.group.iter()).enumerate() {
            if k == Kind::Moving && g as usize >= motions.len() {
                return Err(SphError::invalid(
                    "group",
                    format!(
                        "particle {i} is moving with group {g}, but only {} motion(s) are given",
                        motions.len()
                    ),
                ));
            }
        }
        if !init.kind.contains(&Kind::Fluid) {
            return Err(SphError::invalid(
                "kind",
                "has no fluid particle (kind 0): nothing to simulate",
            ));
        }
        let (mut normal, mut wall_dist) = checked_walls(walls, &init.kind, &params)?;
        normal.shrink_to_fit();
        wall_dist.shrink_to_fit();
        let threads = if params.threads == 0 {
            std::thread::available_parallelism().map_or(1, |t| t.get())
        } else {
            params.threads
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("sphwave-{i}"))
            .build()
            .map_err(|e| SphError::invalid("threads", format!("cannot start the pool: {e}")))?;
        let tait = Tait::new(params.rho0, params.gamma, params.c0);
        let rho = init
            .rho
            .iter()
            .zip(init.kind.iter())
            .map(|(&r, &k)| {
                if k == Kind::Fluid {
                    r
                } else {
                    r.max(params.rho0)
                }
            })
            .collect();
        // the caller's vectors may have grown by pushes: trimmed to n, so that the buffers the
        // sort swaps them with (same length) hold no more than n either
        init.pos.shrink_to_fit();
        init.vel.shrink_to_fit();
        init.mass.shrink_to_fit();
        init.kind.shrink_to_fit();
        let (slot, moving) = Particles::moving_table(&init.kind, &init.group, &init.pos);
        let p = Particles {
            pos: init.pos,
            vel: init.vel,
            rho,
            mass: init.mass,
            kind: init.kind,
            slot,
            moving,
            id: (0..n as u32).collect(),
            lost: vec![false; n],
            normal,
            wall_dist,
        };
        let awas = awas_run(&params, &p, &motions)?;
        let mdbc_n = if params.boundary.is_mdbc() { n } else { 0 };
        let grid = CellGrid::new(&params.domain, 2.0 * params.h);
        let mut rates = Rates::default();
        rates.resize(n);
        let n_motions = motions.len();
        // the symplectic predictor's positions; the sort permutes through vel_n
        let pos_n_len = match params.integrator {
            Integrator::Symplectic => n,
            Integrator::Leapfrog => 0,
        };
        let mut engine = Engine {
            tait,
            p,
            grid,
            motions,
            motion_now: vec![(Vec2::zeros(), Vec2::zeros()); n_motions],
            awas,
            rates,
            kick: KickRates::default(),
            pos_n: vec![Vec2::zeros(); pos_n_len],
            vel_n: vec![Vec2::zeros(); n],
            rho_n: vec![0.0; n],
            scratch_u32: vec![0; n],
            scratch_kind: vec![Kind::Fluid; n],
            scratch_bool: vec![false; n],
            mdbc_rho: vec![0.0; mdbc_n],
            mdbc_vel: vec![Vec2::zeros(); mdbc_n],
            mdbc_slip: vec![Vec2::zeros(); if params.boundary.no_slip() { n } else { 0 }],
            shift: ShiftBuffers::new(if params.shifting > 0.0 { n } else { 0 }),
            time: 0.0,
            steps: 0,
            dt_last: 0.0,
            dt_min: f64::INFINITY,
            dt_max: 0.0,
            n_lost: 0,
            sorted: false,
            lost_note: None,
            removal_notes: density_out::RemovalNotes {
                first: Vec::with_capacity(density_out::NOTED),
                more: 0,
            },
            pool: Arc::new(pool),
            params,
        };
        // moving particles start where their law puts them at t = 0
        engine.set_motion(0.0);
        engine.place_moving();
        engine.with_pool(|e| e.sort());
        Ok(engine)
    }
}
