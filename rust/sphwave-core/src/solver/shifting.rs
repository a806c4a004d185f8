//! Particle shifting with a free-surface treatment (docs/formulation.md, "Particle
//! shifting"): Lind, Xu, Stansby & Rogers (2012), J. Comput. Phys. 231, 1499-1523, in the
//! velocity-scaled form of Skillen, Lind, Stansby & Rogers (2013), Comput. Methods Appl.
//! Mech. Eng. 265, 163-173, that DualSPHysics uses (Mokos et al. 2017, J. Hydraul. Res. 55).
//! Once per step, after the corrector, every fluid particle a moves by
//!
//! ```text
//! delta r_a = -D_a grad C_a,   D_a = A h |v_a| dt            (A = `shifting`, 2 usual)
//! grad C_a  = sum_b (m_b / rho_b) grad_a W_ab                 (fluid and boundary b)
//! div r_a   = -sum_b (m_b / rho_b) r_ab . grad_a W_ab         (2 inside the fluid in 2D)
//! ```
//!
//! Free surface (Lind et al. 2012, section 3.2; thresholds as DualSPHysics' in 2D): grad C
//! points into the fluid at the surface, so the plain shift would push surface particles out
//! through it. A fluid particle with div r_a < tau (`shifting_surface_threshold`, 1.5) is a
//! surface particle; it and every fluid particle with a surface particle inside its support
//! shift tangentially only, delta r_a <- (I - n n^T) delta r_a, with the normal n along the
//! gradient of the divergence of position,
//!
//! ```text
//! grad (div r)_a = sum_b (m_b / rho_b) (div r_b - div r_a) grad_a W_ab   (fluid b)
//! ```
//!
//! (not along grad C itself, whose own direction would leave nothing tangential); where that
//! gradient vanishes the particle does not shift. A particle with div r_a < tau / 2 has lost
//! half the neighbours a surface particle has: it is spray (isolated) and does not shift.
//! Each shift is capped at 0.1 dp, as DualSPHysics caps it. Positions only: velocity and
//! density are not corrected (DualSPHysics' choice), mass is untouched.
//!
//! Neighbours are those of the grid the step was sorted by (the one the half-step force
//! pass uses as well). Every particle sums its own neighbours in sorted order, so the result
//! is bit-identical for any thread count; the buffers are the engine's ([`ShiftBuffers`]),
//! allocated once.

use rayon::prelude::*;

use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::Kind;
use crate::Vec2;

/// Particles per parallel work item (they share the walk over the cells).
const CHUNK: usize = 256;

/// Largest shift over dp (DualSPHysics' cap, "recommended").
pub const MAX_SHIFT_OVER_DP: f64 = 0.1;

/// Constants of one shifting pass.
#[derive(Debug, Clone, Copy)]
pub struct ShiftConstants {
    /// Shifting coefficient A (-).
    pub coef: f64,
    /// Free-surface threshold tau on div r (-).
    pub threshold: f64,
    /// Smoothing length h (m).
    pub h: f64,
    /// Particle spacing dp (m), for the cap.
    pub dp: f64,
    /// The step's length dt (s).
    pub dt: f64,
}

/// The work buffers of the pass, one entry per particle.
#[derive(Debug, Clone, Default)]
pub struct ShiftBuffers {
    /// div r of each particle (-).
    pub divr: Vec<f64>,
    /// grad C of each particle (1/m), then its shift (m).
    pub shift: Vec<Vec2>,
}

impl ShiftBuffers {
    /// Buffers for `n` particles.
    pub fn new(n: usize) -> Self {
        ShiftBuffers {
            divr: vec![0.0; n],
            shift: vec![Vec2::zeros(); n],
        }
    }

    /// Bytes held.
    pub fn memory_bytes(&self) -> usize {
        self.memory_breakdown().iter().map(|(_, b)| b).sum()
    }

    /// [`ShiftBuffers::memory_bytes`] buffer by buffer: (name, bytes).
    pub fn memory_breakdown(&self) -> [(&'static str, usize); 2] {
        [
            (
                "shift.divr",
                self.divr.capacity() * std::mem::size_of::<f64>(),
            ),
            (
                "shift.shift",
                self.shift.capacity() * std::mem::size_of::<Vec2>(),
            ),
        ]
    }
}

/// The particle fields the pass reads and the positions it moves.
pub struct ShiftState<'a> {
    /// Positions (m), moved in place.
    pub pos: &'a mut [Vec2],
    /// Velocities (m/s).
    pub vel: &'a [Vec2],
    /// Densities (kg/m^3).
    pub rho: &'a [f64],
    /// Masses (kg/m).
    pub mass: &'a [f64],
    /// Kinds.
    pub kind: &'a [Kind],
}

/// Shifts the fluid among the first `n` particles of `s` (sorted by `grid`, up to the
/// motion of the step) as the module documentation says.
pub fn shift_particles<K: Kernel>(
    kernel: K,
    c: &ShiftConstants,
    s: ShiftState<'_>,
    grid: &CellGrid,
    n: usize,
    buf: &mut ShiftBuffers,
) {
    let ShiftState {
        pos,
        vel,
        rho,
        mass,
        kind,
    } = s;
    let support2 = kernel.support() * kernel.support();
    // particle i of cell c
    let neighbours = |i: usize, c: u32, f: &mut dyn FnMut(usize, Vec2, f64)| {
        for (a, b) in grid.neighbour_ranges(c) {
            for j in a..b {
                let r = pos[i] - pos[j];
                let r2 = r.norm_squared();
                if r2 < support2 && j != i {
                    f(j, r, mass[j] / rho[j] * kernel.grad_factor(r2.sqrt()));
                }
            }
        }
    };
    // pass 1: div r and grad C of each fluid particle
    buf.divr[..n]
        .par_chunks_mut(CHUNK)
        .zip(buf.shift[..n].par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(k, (ds, gs))| {
            let mut cell = grid.cell_index(k * CHUNK);
            for (i, (d, g)) in (k * CHUNK..).zip(ds.iter_mut().zip(gs.iter_mut())) {
                cell = grid.cell_after(cell, i);
                let (mut divr, mut grad) = (0.0, Vec2::zeros());
                if kind[i] == Kind::Fluid {
                    neighbours(i, cell, &mut |_, r, vf| {
                        divr -= vf * r.norm_squared();
                        grad += r * vf;
                    });
                }
                *d = divr;
                *g = grad;
            }
        });
    // pass 2: the shift, tangential at and near the surface
    let (divr, tau) = (&buf.divr, c.threshold);
    let cap = MAX_SHIFT_OVER_DP * c.dp;
    let shift_one = |i: usize, cell: u32, g: &mut Vec2| {
        if kind[i] != Kind::Fluid || divr[i] < 0.5 * tau {
            *g = Vec2::zeros();
            return;
        }
        let mut d = *g * (-c.coef * c.h * vel[i].norm() * c.dt);
        let mut surface = divr[i] < tau;
        let mut grad_divr = Vec2::zeros();
        neighbours(i, cell, &mut |j, r, vf| {
            if kind[j] == Kind::Fluid {
                surface |= divr[j] < tau;
                grad_divr += r * (vf * (divr[j] - divr[i]));
            }
        });
        if surface {
            let norm = grad_divr.norm();
            d = if norm > 0.0 {
                let nrm = grad_divr / norm;
                d - nrm * d.dot(&nrm)
            } else {
                Vec2::zeros()
            };
        }
        let len = d.norm();
        *g = if len > cap { d * (cap / len) } else { d };
    };
    buf.shift[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(k, gs)| {
            let mut cell = grid.cell_index(k * CHUNK);
            for (i, g) in (k * CHUNK..).zip(gs.iter_mut()) {
                cell = grid.cell_after(cell, i);
                shift_one(i, cell, g);
            }
        });
    // pass 3: move
    pos[..n]
        .par_iter_mut()
        .zip(buf.shift[..n].par_iter())
        .with_min_len(1024)
        .for_each(|(p, d)| *p += *d);
}

#[cfg(test)]
#[path = "shifting_tests.rs"]
mod tests;
