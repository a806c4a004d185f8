//! Modified dynamic boundary conditions, mDBC (docs/formulation.md, "Boundary particles";
//! English, Dominguez, Vacondio, Crespo, Stansby, Lind, Chiapponi & Gomez-Gesteira 2022,
//! Comp. Part. Mech. 9, 1-15, their section 2.3, eqs. 13-17 as recalled here).
//!
//! Each boundary particle b carries the unit normal n_b of its wall (into the fluid) and its
//! distance d_b to the boundary interface, which lies dp/2 beyond the first boundary layer
//! (halfway between it and the first fluid layer). Its ghost node is the mirror image
//!
//! ```text
//! r_g = r_b + 2 d_b n_b
//! ```
//!
//! At r_g the density and its gradient come from the fluid neighbours j alone, by the
//! first-order (linear) kernel-corrected interpolation of Liu & Liu (2006), English et al.'s
//! eq. 14, with x_jg = x_j - x_g, z_jg = z_j - z_g, V_j = m_j / rho_j, W = W(|r_j - r_g|) and
//! G = grad_g W = (r_g - r_j) (1/r) dW/dr:
//!
//! ```text
//! | sum V W    sum V x_jg W    sum V z_jg W  | | rho_g      |   | sum m W  |
//! | sum V Gx   sum V x_jg Gx   sum V z_jg Gx | | drho/dx_g  | = | sum m Gx |
//! | sum V Gz   sum V x_jg Gz   sum V z_jg Gz | | drho/dz_g  |   | sum m Gz |
//! ```
//!
//! exact for any density field linear in x and z; the boundary particle then takes the
//! linear extrapolation back to its own position (English et al.'s eq. 15)
//!
//! ```text
//! rho_b = max(rho0, rho_g + (r_b - r_g) . grad rho_g)
//! ```
//!
//! When |det A| < [`DET_MIN`] (few neighbours, the ghost node next to the free surface) the
//! Shepard (zeroth-order) value rho_g = sum m W / sum V W is taken and extrapolated with the
//! hydrostatic gradient d rho/dz = -rho_g g / c(rho_g)^2 (Tait's c^2 = dp/drho):
//!
//! ```text
//! rho_b = max(rho0, rho_g (1 + g (z_g - z_b) / c(rho_g)^2))
//! ```
//!
//! as the body-force term of Adami, Hu & Adams' (2012, J. Comput. Phys. 231) wall pressure
//! does (theirs from each fluid neighbour, with the wall's acceleration, which is left out
//! here: the piston's would enter at its waterline only, horizontally): where gravity presses
//! the fluid onto a sloping wall at the waterline, the wall below the ghost node then pushes
//! back with the hydrostatic increment instead of the surface's zero pressure (without it, on
//! a 45-degree beach, a fluid particle reached 0.95 dp behind the interface; now none gets
//! behind it, docs/formulation.md, "Which walls hold the water"); with no fluid neighbour at
//! all, rho_b = rho0 (no fluid on the wall's side: zero pressure, as for
//! DBC particles above the water). The floor at rho0 is the one DBC particles already have
//! (docs/formulation.md, "Boundary particles"): a wall below rho0 would pull fluid onto it.
//!
//! Velocity, for the fluid's viscous terms only (Pi_ij, mu_ij and the laminar term; the
//! boundary particles themselves do not move by it, and continuity always reads the wall's
//! velocity v_w, the particle's own):
//! - `mdbc` (no-slip): v_b = 2 v_w - v_g, v_w the wall's velocity (0, or the paddle's), v_g
//!   the fluid velocity interpolated at r_g with the same correction (first row of A^-1;
//!   Shepard where A is singular; v_b = v_w with no fluid neighbour): the velocity mirrored
//!   through the interface, so that it averages to v_w on it. The force pass reads it with
//!   its excess over v_w as the slip continuity takes off (`ForceInputs::slip`): with the
//!   mirrored velocity in continuity as well, waves on a beach went through the walls
//!   (docs/formulation.md, "Which walls hold the water");
//! - `mdbc_slip`: v_b = v_w, as DBC, English et al. 2022's choice (DualSPHysics' SlipMode 1):
//!   the wall's tangential stress is then only the fluid-boundary artificial viscosity,
//!   alpha * alpha_boundary_factor (0 makes the wall free-slip).
//!
//! Each boundary particle sums its own sorted neighbours: bit-identical for any thread count.
//! How (`ghost`): the candidates of the ghost node's three column ranges are tested four at
//! a time (fluid, and squared distance below (2h)^2, without branches) and the indices that
//! pass compacted into a small stack buffer; the pair terms (one kernel evaluation giving
//! both W and (1/r) dW/dr) are then summed four neighbours at a time, each lane keeping its
//! own partial sums, combined in a fixed order at the end. The AVX2 build (`avx2`, picked at
//! run time as the force pass's, [`crate::solver::forces::simd_level`]) is the same
//! arithmetic on wider registers: the same bits as the plain build. `reference` (tests
//! only) is the plain scalar form, summing the neighbours one by one.
//!
//! The density of a boundary particle is set here before each force evaluation; its
//! continuity rate is zeroed ([`freeze_boundary_rates`]) so the integrator keeps the value.

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(test)]
mod fast_tests;
mod ghost;
#[cfg(test)]
mod reference;
#[cfg(test)]
mod tests;
use rayon::prelude::*;

use super::forces::{best_simd, simd_level, Simd};
use crate::eos::Tait;
use crate::kernel::Kernel;
use crate::lanes::F4;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, ParticleView};
use crate::Vec2;

/// Smallest |det A| for the first-order correction (dimensionless: A's entries scale as
/// 1, dp and 1/dp so that det A is about 1 in a full support); below it the Shepard value is
/// used. 1e-3 is DualSPHysics' DetermLimit for first-order mDBC.
pub const DET_MIN: f64 = 1e-3;

/// The boundary scheme (docs/formulation.md, "Boundary particles").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundaryKind {
    /// Dynamic boundary conditions (Crespo et al. 2007): boundary densities by continuity.
    Dbc,
    /// mDBC with the no-slip boundary velocity v_b = 2 v_w - v_g.
    Mdbc,
    /// mDBC with the wall's velocity v_b = v_w (English et al. 2022).
    MdbcSlip,
}

impl BoundaryKind {
    /// The names of the schemes, in the order of the variants ([`BoundaryKind::name`]).
    pub const NAMES: [&'static str; 3] = ["dbc", "mdbc", "mdbc_slip"];

    /// The scheme's name.
    pub const fn name(self) -> &'static str {
        match self {
            BoundaryKind::Dbc => Self::NAMES[0],
            BoundaryKind::Mdbc => Self::NAMES[1],
            BoundaryKind::MdbcSlip => Self::NAMES[2],
        }
    }

    /// Parses one of [`BoundaryKind::NAMES`] (case-insensitive).
    pub fn parse(name: &str) -> Option<BoundaryKind> {
        match name.to_ascii_lowercase().as_str() {
            "dbc" => Some(BoundaryKind::Dbc),
            "mdbc" => Some(BoundaryKind::Mdbc),
            "mdbc_slip" => Some(BoundaryKind::MdbcSlip),
            _ => None,
        }
    }

    /// Whether boundary densities come from ghost nodes.
    pub const fn is_mdbc(self) -> bool {
        !matches!(self, BoundaryKind::Dbc)
    }

    /// Whether boundary velocities are mirrored (no-slip).
    pub const fn no_slip(self) -> bool {
        matches!(self, BoundaryKind::Mdbc)
    }
}

/// The walls' geometry per particle in the caller's order: unit normal into the fluid and
/// distance d_b (m) to the boundary interface; for fluid particles both are ignored. Empty
/// when not given (DBC needs none).
#[derive(Debug, Clone, Default)]
pub struct WallGeometry {
    /// Unit normals n_b (-).
    pub normal: Vec<Vec2>,
    /// Distances d_b to the interface (m).
    pub dist: Vec<f64>,
}

/// The walls' geometry in the engine's order, and what the pass reads with it.
#[derive(Debug, Clone, Copy)]
pub struct Walls<'a> {
    /// Unit normals n_b (-).
    pub normal: &'a [Vec2],
    /// Distances d_b (m).
    pub dist: &'a [f64],
    /// Reference density rho0, the floor of boundary densities (kg/m^3).
    pub rho0: f64,
    /// No-slip velocity (v_b = 2 v_w - v_g) or the wall's (v_b = v_w).
    pub no_slip: bool,
    /// Gravity's magnitude g (m/s^2, along -z): the Shepard fallback extrapolates with the
    /// hydrostatic density gradient d rho/dz = -rho g / c^2.
    pub gravity: f64,
    /// The fluid's equation of state (its sound speed c(rho) for that gradient).
    pub tait: Tait,
}

/// Writes the mDBC density and pair-term velocity of each of the first `n` particles of `v`
/// (sorted by `grid`) into `rho` and `vel`: fluid particles copy theirs.
pub fn mdbc_boundary<K: Kernel>(
    kernel: K,
    v: ParticleView<'_>,
    walls: Walls<'_>,
    grid: &CellGrid,
    n: usize,
    rho: &mut [f64],
    vel: &mut [Vec2],
) {
    mdbc_boundary_on(simd_level(), kernel, v, walls, grid, n, rho, vel)
}

/// [`mdbc_boundary`] on the instruction set `level` (the baseline where the CPU lacks AVX2).
#[allow(clippy::too_many_arguments)]
pub(crate) fn mdbc_boundary_on<K: Kernel>(
    level: Simd,
    kernel: K,
    v: ParticleView<'_>,
    walls: Walls<'_>,
    grid: &CellGrid,
    n: usize,
    rho: &mut [f64],
    vel: &mut [Vec2],
) {
    let avx2 = level != Simd::Baseline && best_simd() != Simd::Baseline;
    let v = v.cut();
    rho[..n]
        .par_iter_mut()
        .zip(vel[..n].par_iter_mut())
        .enumerate()
        .with_min_len(256)
        .for_each(|(i, (r, u))| {
            if v.kind[i] == Kind::Fluid {
                (*r, *u) = (v.rho[i], v.vel[i]);
            } else {
                (*r, *u) = ghost_on(avx2, &kernel, &v, &walls, grid, i);
            }
        });
}

/// The ghost-node values of boundary particle `b` (`ghost::ghost`), on AVX2 if `avx2`.
#[inline(always)]
fn ghost_on<K: Kernel>(
    avx2: bool,
    kernel: &K,
    v: &ParticleView<'_>,
    walls: &Walls<'_>,
    grid: &CellGrid,
    b: usize,
) -> (f64, Vec2) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: `avx2` is true only once the CPU's AVX2 support has been checked.
        return unsafe {
            if walls.no_slip {
                avx2::ghost::<K, true>(kernel, v, walls, grid, b)
            } else {
                avx2::ghost::<K, false>(kernel, v, walls, grid, b)
            }
        };
    }
    let _ = avx2;
    if walls.no_slip {
        ghost::ghost::<K, F4, true>(kernel, v, walls, grid, b)
    } else {
        ghost::ghost::<K, F4, false>(kernel, v, walls, grid, b)
    }
}

/// Zeroes the continuity rate of the boundary particles among the first `n`: under mDBC
/// their density is set, not integrated.
pub fn freeze_boundary_rates(kind: &[Kind], drho: &mut [f64], n: usize) {
    drho[..n]
        .par_iter_mut()
        .zip(kind[..n].par_iter())
        .with_min_len(1024)
        .for_each(|(d, &k)| {
            if k != Kind::Fluid {
                *d = 0.0;
            }
        });
}
