//! The mDBC boundary densities of each force evaluation (docs/formulation.md, "Boundary
//! particles"; [`crate::solver::mdbc`]), and the check of the walls' geometry the caller
//! gives for them.

use rayon::prelude::*;

use super::Engine;
use crate::error::{Result, SphError};
use crate::kernel::with_kernel;
use crate::params::SolverParams;
use crate::particles::Kind;
use crate::solver::mdbc::{self, WallGeometry, Walls};
use crate::Vec2;

/// The walls' normals and distances in the caller's order, checked: under mDBC every
/// boundary particle needs a unit normal (normalised here if within 1e-6 of unit length)
/// and a distance in (0, 10 h]; fluid entries become zero. Under DBC the geometry is not
/// used and may be empty (then nothing is stored).
pub(super) fn checked_walls(
    walls: WallGeometry,
    kind: &[Kind],
    params: &SolverParams,
) -> Result<(Vec<Vec2>, Vec<f64>)> {
    let n = kind.len();
    if !params.boundary.is_mdbc() {
        return Ok((Vec::new(), Vec::new()));
    }
    let need = format!(
        "boundary = \"{}\" needs every boundary particle's wall normal and distance",
        params.boundary.name()
    );
    for (name, len) in [
        ("normal", walls.normal.len()),
        ("wall_distance", walls.dist.len()),
    ] {
        if len != n {
            return Err(SphError::invalid(
                name,
                format!("has length {len} but there are {n} particles: {need}"),
            ));
        }
    }
    let (mut normal, mut dist) = (walls.normal, walls.dist);
    for i in 0..n {
        if kind[i] == Kind::Fluid {
            normal[i] = Vec2::zeros();
            dist[i] = 0.0;
            continue;
        }
        let len = normal[i].norm();
        if !len.is_finite() || (len - 1.0).abs() > 1e-6 {
            return Err(SphError::invalid(
                "normal",
                format!("boundary particle {i} has a normal of length {len}; a unit vector into the fluid is needed: {need}"),
            ));
        }
        normal[i] /= len;
        let d = dist[i];
        if !(d.is_finite() && d > 0.0 && d <= 10.0 * params.h) {
            return Err(SphError::invalid(
                "wall_distance",
                format!(
                    "boundary particle {i} has distance {d} m; it must be in (0, 10 h] = (0, {}] m: {need}",
                    10.0 * params.h
                ),
            ));
        }
    }
    Ok((normal, dist))
}

impl Engine {
    /// Sets the density of every active boundary particle from its ghost node and, for the
    /// no-slip variant, the velocities the force pass's viscous terms read (`mdbc_vel`) and
    /// their excess over the wall's (`mdbc_slip`), which continuity takes off.
    pub(super) fn mdbc_densities(&mut self) {
        let n = self.n_active();
        let walls = Walls {
            normal: &self.p.normal,
            dist: &self.p.wall_dist,
            rho0: self.params.rho0,
            no_slip: self.params.boundary.no_slip(),
            gravity: self.params.gravity,
            tait: self.tait,
        };
        let (view, grid) = (self.p.view(), &self.grid);
        let (rho, vel) = (&mut self.mdbc_rho, &mut self.mdbc_vel);
        with_kernel!(self.params.kernel, self.params.h, |k| {
            mdbc::mdbc_boundary(k, view, walls, grid, n, rho, vel)
        });
        self.p.rho[..n].copy_from_slice(&self.mdbc_rho[..n]);
        if walls.no_slip {
            self.mdbc_slip[..n]
                .par_iter_mut()
                .zip(
                    self.mdbc_vel[..n]
                        .par_iter()
                        .zip(self.p.vel[..n].par_iter()),
                )
                .with_min_len(4096)
                .for_each(|(s, (vb, vw))| *s = vb - vw);
        }
    }
}
