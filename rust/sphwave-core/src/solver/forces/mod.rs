//! The force pass: one pass over the neighbour pairs computing continuity, momentum and
//! viscosity together. For a fluid particle i, summing over every neighbour j (fluid and
//! boundary):
//!
//! ```text
//! d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij  [+ D_i]
//! d v_i / dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij + g
//! Pi_ij = -alpha_ij cbar_ij mu_ij / rhobar_ij  if v_ij . r_ij < 0, else 0
//! mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2
//! ```
//!
//! (docs/formulation.md, "Continuity", "Momentum" and "Artificial viscosity"; Monaghan 1992,
//! Annu. Rev. Astron. Astrophys. 30, 543-574). With the laminar viscosity of Lo & Shao
//! (2002, Coastal Eng. 44, 119-138), as in DualSPHysics, Pi_ij grad_i W_ij is replaced by
//!
//! ```text
//! - 4 nu_ij (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r_ij^2 + eta^2)) v_ij
//! ```
//!
//! (a force along v_ij, not r_ij; antisymmetric in i, j), with Pi_ij kept beside it at the
//! coefficient `laminar_alpha` (0 by default: the laminar term alone). alpha_ij is alpha for fluid pairs and alpha
//! times `alpha_boundary_factor` for fluid-boundary ones (DualSPHysics' ViscoBoundFactor,
//! Crespo et al. 2015), and nu_ij likewise nu or nu times `alpha_boundary_factor` (as
//! DualSPHysics applies ViscoBoundFactor to its laminar term); D_i is the optional density diffusion of
//! [`super::density_diffusion`] (docs/formulation.md, "Density diffusion"). With both
//! options off the pass is the paper's.
//!
//! A boundary particle sums only the continuity equation, over its fluid neighbours
//! (docs/formulation.md, "Boundary particles"; Crespo et al. 2007). Under mDBC's no-slip
//! variant a boundary particle's velocity in the viscous terms (Pi_ij, mu_ij, the laminar
//! term) is its mirrored one and in continuity the wall's ([`ForceInputs::slip`]). The pass also reduces
//! the viscous time-step limit min_i h / (c_i + max_j |mu_ij|) (docs/formulation.md, "Time
//! step"). It is symmetric: each pair once, its reaction added to the other particle, strips
//! of cell columns coloured even / odd so that no two threads write one particle and every
//! particle's sums run in an order that does not depend on the thread count.
//!
//! Layout: this file is the pass's interface and the packing of its inputs; `symmetric` the
//! pass (each particle's half stencil compacted into lanes, the strips and their colours);
//! `symmetric_pair` the pair formulas, their one home; `simd` the lanes' instruction sets
//! and their choice at run time (the AVX2 intrinsics in `avx2`); `reference` the plain
//! scalar form the tests compare against.

mod simd;

#[cfg(target_arch = "x86_64")]
mod avx2;
#[cfg(test)]
mod eos_tests;
#[cfg(test)]
mod laminar_tests;
#[cfg(test)]
pub(crate) mod reference;
#[cfg(test)]
mod slip_tests;
mod symmetric;
mod symmetric_pair;
#[cfg(test)]
mod symmetric_tests;
#[cfg(test)]
mod tests;

use rayon::prelude::*;

pub(crate) use simd::best_simd;
pub use simd::{simd_level, Simd};

use super::density_diffusion::DensityDiffusion;
use crate::eos::Tait;
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, ParticleView};
use crate::Vec2;

/// Constants of the pair interaction.
#[derive(Debug, Clone, Copy)]
pub struct PairConstants {
    /// Smoothing length h (m).
    pub h: f64,
    /// eta^2 = 0.01 h^2 (m^2), keeps mu finite as r -> 0.
    pub eta2: f64,
    /// Artificial viscosity coefficient alpha (-); with the laminar viscosity, that of the
    /// artificial term added to it (`laminar_alpha`, 0 for none).
    pub alpha: f64,
    /// Gravity (m/s^2), acting along -z on fluid.
    pub gravity: f64,
    /// Artificial viscosity coefficient of fluid-boundary pairs alpha_b (-).
    pub alpha_boundary: f64,
    /// Density diffusion (delta-SPH); [`DensityDiffusion::OFF`] for none.
    pub diffusion: DensityDiffusion,
    /// True for the laminar viscosity of Lo & Shao (2002) instead of the artificial one.
    pub laminar: bool,
    /// Kinematic viscosity of fluid pairs nu (m^2/s; laminar only).
    pub nu: f64,
    /// Kinematic viscosity of fluid-boundary pairs nu_b (m^2/s; laminar only).
    pub nu_boundary: f64,
}

impl PairConstants {
    /// The paper's pair terms: `alpha` for every pair, no density diffusion.
    pub fn plain(h: f64, alpha: f64, gravity: f64) -> Self {
        PairConstants {
            h,
            eta2: 0.01 * h * h,
            alpha,
            gravity,
            alpha_boundary: alpha,
            diffusion: DensityDiffusion::OFF,
            laminar: false,
            nu: 0.0,
            nu_boundary: 0.0,
        }
    }

    /// The laminar viscosity without an artificial term beside it (alpha and alpha_b zero).
    #[inline(always)]
    pub fn laminar_only(&self) -> bool {
        self.laminar && self.alpha == 0.0 && self.alpha_boundary == 0.0
    }

    /// Whether an option is on (then the pass also tells fluid from boundary neighbours).
    #[inline(always)]
    pub fn extended(&self) -> bool {
        self.diffusion.is_on() || self.alpha_boundary != self.alpha || self.laminar
    }
}

/// Where the pass takes each particle's P_i / rho_i^2 (m^5 / (kg s^2)) and sound speed c_i
/// (m/s) from.
#[derive(Debug, Clone, Copy)]
pub enum Eos<'a> {
    /// The Tait law at the particle's density, evaluated as the pass packs its records (no
    /// per-particle buffer of its own).
    Tait(Tait),
    /// Given per particle (tests, and callers with an equation of state of their own).
    Given {
        /// P_i / rho_i^2 (m^5 / (kg s^2)).
        p_over_rho2: &'a [f64],
        /// Sound speeds c_i (m/s).
        sound: &'a [f64],
    },
}

impl Eos<'_> {
    /// (P_i / rho_i^2, c_i) of particle `i` of density `rho`.
    #[inline(always)]
    fn at(&self, i: usize, rho: f64) -> (f64, f64) {
        match self {
            Eos::Tait(t) => (t.pressure(rho) / (rho * rho), t.sound_speed(rho)),
            Eos::Given { p_over_rho2, sound } => (p_over_rho2[i], sound[i]),
        }
    }

    /// c_i of particle `i` of density `rho`.
    #[inline(always)]
    fn sound(&self, i: usize, rho: f64) -> f64 {
        match self {
            Eos::Tait(t) => t.sound_speed(rho),
            Eos::Given { sound, .. } => sound[i],
        }
    }
}

/// What the pass reads: the sorted particles, their equation of state and the grid they are
/// sorted by.
#[derive(Debug, Clone, Copy)]
pub struct ForceInputs<'a> {
    /// The particles.
    pub particles: ParticleView<'a>,
    /// Their P / rho^2 and sound speeds.
    pub eos: Eos<'a>,
    /// The neighbour grid the particles are sorted by.
    pub grid: &'a CellGrid,
    /// Per particle, how much the velocity the viscous terms read (`particles.vel`) exceeds
    /// the one continuity reads (m/s): v_b - v_w for the boundary particles of mDBC's no-slip
    /// variant (their mirrored velocity enters the viscosity only), zero for fluid ones;
    /// empty when the two are the same velocity.
    pub slip: &'a [Vec2],
}

impl ForceInputs<'_> {
    /// Every per-particle field cut to the length of the positions (see
    /// [`ParticleView::cut`]).
    #[inline(always)]
    fn cut(self) -> Self {
        let m = self.particles.pos.len();
        ForceInputs {
            particles: self.particles.cut(),
            eos: match self.eos {
                Eos::Given { p_over_rho2, sound } => Eos::Given {
                    p_over_rho2: &p_over_rho2[..m],
                    sound: &sound[..m],
                },
                tait => tait,
            },
            grid: self.grid,
            slip: if self.slip.is_empty() {
                self.slip
            } else {
                &self.slip[..m]
            },
        }
    }
}

/// What the pair terms read of a neighbour, packed into one cache line per particle so that
/// four neighbours load with eight vector loads instead of thirty-two scalar ones: x, z, vx,
/// vz, then m, rho, P/rho^2, c (copies of the pass's inputs, and the equation of state
/// evaluated into them: the only copy of P/rho^2 and c); with the laminar viscosity alone,
/// which needs no sound speed in the pair terms, the fluid flag (1 or 0) in place of c.
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
pub struct Packed(pub(super) [f64; 8]);

/// Rates of change written by the force pass, one entry per active particle, and the pass's
/// own scratch buffers.
#[derive(Debug, Clone, Default)]
pub struct Rates {
    /// Acceleration dv/dt (m/s^2); zero for boundary particles.
    pub acc: Vec<Vec2>,
    /// d rho / dt (kg/m^3/s).
    pub drho: Vec<f64>,
    /// min_i h / (c_i + max_j |h v_ij . r_ij / (r_ij^2 + eta^2)|) over the active particles
    /// (s; NaN if any is): the viscous time-step limit before the Courant number
    /// (solver/timestep.rs), a thread-count independent reduction (the minimum is exact).
    pub dt_cv: f64,
    /// The inputs packed per particle (refilled by every pass; grows once).
    pack: Vec<Packed>,
    /// 1 for a fluid particle, 0 for a boundary one (options only, when the records cannot
    /// carry it; refilled by every pass).
    fluid: Vec<f64>,
}

impl Rates {
    /// Grows the rates to `n` entries (no allocation once grown).
    pub fn resize(&mut self, n: usize) {
        self.acc.resize(n, Vec2::zeros());
        self.drho.resize(n, 0.0);
    }

    /// Bytes held by the buffers (sum of `Vec` capacities).
    pub fn memory_bytes(&self) -> usize {
        self.memory_breakdown().iter().map(|(_, b)| b).sum()
    }

    /// [`Rates::memory_bytes`] buffer by buffer: (name, bytes).
    pub fn memory_breakdown(&self) -> [(&'static str, usize); 4] {
        fn cap<T>(v: &Vec<T>) -> usize {
            v.capacity() * std::mem::size_of::<T>()
        }
        [
            ("rates.acc", cap(&self.acc)),
            ("rates.drho", cap(&self.drho)),
            ("rates.pack", cap(&self.pack)),
            ("rates.fluid", cap(&self.fluid)),
        ]
    }
}

/// Fills `pack` from `v`, one entry per particle of `v`'s positions, with the equation of
/// state evaluated into it, and with the options (`x`) the fluid flags: in the records' last
/// slot when the sound speed is unused (the laminar viscosity alone,
/// [`PairConstants::laminar_only`]), else in `fluid` (which otherwise stays empty).
fn fill_pack(
    v: &ForceInputs<'_>,
    c: &PairConstants,
    x: bool,
    pack: &mut Vec<Packed>,
    fluid: &mut Vec<f64>,
) {
    let v = v.cut();
    let (p, eos) = (&v.particles, v.eos);
    let flag_in_pack = x && c.laminar_only();
    pack.resize(p.pos.len(), Packed::default());
    pack.par_iter_mut()
        .zip(p.pos.par_iter().zip(p.vel.par_iter()))
        .zip(p.mass.par_iter().zip(p.rho.par_iter()))
        .zip(p.kind.par_iter())
        .enumerate()
        .with_min_len(4096)
        .for_each(|(i, (((o, (r, u)), (m, rho)), k))| {
            let (pr, cs) = eos.at(i, *rho);
            let last = if flag_in_pack { fluid_flag(*k) } else { cs };
            *o = Packed([r.x, r.y, u.x, u.y, *m, *rho, pr, last]);
        });
    if x && !flag_in_pack {
        fill_fluid_flags(fluid, p.kind);
    }
}

/// `fluid[i]` = [`fluid_flag`] of `kind[i]`, `fluid` sized to `kind` (it grows once).
fn fill_fluid_flags(fluid: &mut Vec<f64>, kind: &[Kind]) {
    fluid.resize(kind.len(), 0.0);
    fluid
        .par_iter_mut()
        .zip(kind.par_iter())
        .with_min_len(4096)
        .for_each(|(f, k)| *f = fluid_flag(*k));
}

/// 1 for a fluid particle, 0 for a boundary one.
#[inline(always)]
fn fluid_flag(k: Kind) -> f64 {
    f64::from(u8::from(k == Kind::Fluid))
}

/// Everything the pass reads: the kernel, the pair constants, the inputs and their packed
/// copies ([`Packed`]; `fluid` empty without the options or with the flags in the records).
#[derive(Debug, Clone, Copy)]
struct Pass<'a, K> {
    kernel: K,
    c: PairConstants,
    v: ForceInputs<'a>,
    pack: &'a [Packed],
    fluid: &'a [f64],
}

/// Lanes of the vectorised pair loop (4 doubles: one AVX2 register, two SSE2 ones).
const LANES: usize = 4;
/// Neighbours buffered per flush of the compaction (a power of two, a multiple of LANES).
const BUF: usize = 64;

/// Runs the symmetric pass over every particle the grid holds (`inputs.grid.n_inside()`, the
/// first ones of `inputs`; the pass adds each pair's reaction to the other particle, so it
/// covers the whole grid): writes their rates into `out.acc` and `out.drho` (at least that
/// long) and the viscous time-step limit into `out.dt_cv`.
///
/// How: each particle compacts the indices of its half-stencil neighbours inside the support
/// (a cheap squared-distance test over two candidate ranges) into a small stack buffer, then
/// evaluates the pair terms on that buffer four neighbours at a time, each lane keeping its
/// own partial sums, combined in a fixed order at the end. The summation order depends only
/// on the sorted particles: bit-identical for any thread count, and for any instruction set
/// (no fused multiply-add; the AVX2 build is the same arithmetic on wider registers, picked
/// at run time).
///
/// # Panics
/// If `out` is shorter than the grid's particles.
pub fn compute_rates<K: Kernel>(
    kernel: K,
    c: PairConstants,
    inputs: ForceInputs<'_>,
    out: &mut Rates,
) {
    if !inputs.slip.is_empty() {
        compute_rates_with::<K, true, true>(kernel, c, inputs, out)
    } else if c.extended() {
        compute_rates_with::<K, true, false>(kernel, c, inputs, out)
    } else {
        compute_rates_with::<K, false, false>(kernel, c, inputs, out)
    }
}

/// [`compute_rates`] with the options (`X`) and the slip (`S`, [`ForceInputs::slip`]; only
/// with `X`) compiled in or out.
fn compute_rates_with<K: Kernel, const X: bool, const S: bool>(
    kernel: K,
    c: PairConstants,
    inputs: ForceInputs<'_>,
    out: &mut Rates,
) {
    let n_active = inputs.grid.n_inside();
    let level = simd_level();
    fill_pack(&inputs, &c, X, &mut out.pack, &mut out.fluid);
    let pass = Pass {
        kernel,
        c,
        v: inputs,
        pack: &out.pack,
        fluid: &out.fluid,
    };
    out.dt_cv = symmetric::compute::<K, X, S>(level, &pass, n_active, &mut out.acc, &mut out.drho);
}
