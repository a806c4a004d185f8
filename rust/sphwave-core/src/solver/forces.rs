//! One gather pass over neighbours computing continuity, momentum and artificial viscosity
//! together (physics.md; Monaghan 1992, 1994; Crespo et al. 2007 for dynamic boundaries).
//!
//! For a fluid particle i, summing over every neighbour j (fluid and boundary):
//!
//! ```text
//! d rho_i / dt = sum_j m_j (v_i - v_j) . grad_i W_ij
//! d v_i / dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij + g
//! Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij  if v_ij . r_ij < 0, else 0
//! mu_ij = h v_ij . r_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2
//! ```
//!
//! Options (off by default, the paper's scheme): alpha_b, the viscosity of fluid-boundary
//! pairs, may differ from alpha (DualSPHysics' ViscoBoundFactor; 0 = walls exert no
//! viscous stress), and the density diffusion term D_i of [`super::density_diffusion`]
//! (delta-SPH) may be added to d rho_i / dt. With both off the pass is the plain one.
//!
//! A boundary particle sums only the continuity equation, over its fluid neighbours. Each
//! particle also records max_j |mu_ij| for the viscous time-step limit. Every particle sums
//! its own neighbours in sorted order: no atomics, and bit-identical for any thread count.

use rayon::prelude::*;

use super::density_diffusion::DensityDiffusion;
use crate::kernel::Kernel;
use crate::lanes::{Lanes, F4};
use crate::neighbours::CellGrid;
use crate::particles::Kind;
use crate::Vec2;

/// Constants of the pair interaction.
#[derive(Debug, Clone, Copy)]
pub struct PairConstants {
    /// Smoothing length h (m).
    pub h: f64,
    /// eta^2 = 0.01 h^2 (m^2), keeps mu finite as r -> 0.
    pub eta2: f64,
    /// Artificial viscosity coefficient alpha (-).
    pub alpha: f64,
    /// Gravity (m/s^2), acting along -z on fluid.
    pub gravity: f64,
    /// Artificial viscosity coefficient of fluid-boundary pairs alpha_b (-).
    pub alpha_boundary: f64,
    /// Density diffusion (delta-SPH); [`DensityDiffusion::OFF`] for none.
    pub diffusion: DensityDiffusion,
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
        }
    }

    /// Whether an option is on (then the pass also tells fluid from boundary neighbours).
    #[inline(always)]
    pub fn extended(&self) -> bool {
        self.diffusion.is_on() || self.alpha_boundary != self.alpha
    }
}

/// Read-only view of the sorted particle state and its per-particle EOS values.
#[derive(Clone, Copy)]
pub struct FluidView<'a> {
    /// Positions (m).
    pub pos: &'a [Vec2],
    /// Velocities (m/s).
    pub vel: &'a [Vec2],
    /// Densities (kg/m^3).
    pub rho: &'a [f64],
    /// Masses (kg/m).
    pub mass: &'a [f64],
    /// Kinds.
    pub kind: &'a [Kind],
    /// P_i / rho_i^2 (m^5 / (kg s^2)).
    pub p_over_rho2: &'a [f64],
    /// Particle sound speeds c_i (m/s).
    pub sound: &'a [f64],
    /// The neighbour grid the state is sorted by.
    pub grid: &'a CellGrid,
}

/// Rates of change written by the force pass, one entry per active particle.
#[derive(Debug, Clone, Default)]
pub struct Rates {
    /// Acceleration dv/dt (m/s^2); zero for boundary particles.
    pub acc: Vec<Vec2>,
    /// d rho / dt (kg/m^3/s).
    pub drho: Vec<f64>,
    /// max_j |h v_ij . r_ij / (r_ij^2 + eta^2)| (m/s), for the time step.
    pub mu_max: Vec<f64>,
}

impl Rates {
    /// Grows the buffers to `n` entries (no allocation once grown).
    pub fn resize(&mut self, n: usize) {
        self.acc.resize(n, Vec2::zeros());
        self.drho.resize(n, 0.0);
        self.mu_max.resize(n, 0.0);
    }
}

/// Lanes of the vectorised pair loop (4 doubles: one AVX2 register, two SSE2 ones).
const LANES: usize = 4;
/// Neighbours buffered per flush of the compaction (a power of two, a multiple of LANES).
const BUF: usize = 64;
/// Particles per parallel work item.
const CHUNK: usize = 128;

/// Runs the fused pass for the first `n_active` particles of `view`.
///
/// How: each particle first compacts the indices of its neighbours inside the support (a
/// cheap squared-distance test over the three candidate ranges) into a small stack buffer,
/// then evaluates the pair terms on that buffer four neighbours at a time, each lane keeping
/// its own partial sums, combined in a fixed order at the end. The summation order depends
/// only on the particle's own sorted neighbours: bit-identical for any thread count, and
/// for any instruction set (no fused multiply-add; the AVX2 build is the same arithmetic on
/// wider registers, picked at run time).
pub fn compute_rates<K: Kernel>(
    kernel: K,
    c: PairConstants,
    view: FluidView<'_>,
    n_active: usize,
    out: &mut Rates,
) {
    if c.extended() {
        compute_rates_with::<K, true>(kernel, c, view, n_active, out)
    } else {
        compute_rates_with::<K, false>(kernel, c, view, n_active, out)
    }
}

/// [`compute_rates`] with the options (`X`) compiled in or out.
fn compute_rates_with<K: Kernel, const X: bool>(
    kernel: K,
    c: PairConstants,
    view: FluidView<'_>,
    n_active: usize,
    out: &mut Rates,
) {
    #[cfg(target_arch = "x86_64")]
    let level = simd_level();
    out.acc[..n_active]
        .par_chunks_mut(CHUNK)
        .zip(out.drho[..n_active].par_chunks_mut(CHUNK))
        .zip(out.mu_max[..n_active].par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(k, ((acc, drho), mu_max))| {
            let first = k * CHUNK;
            #[cfg(target_arch = "x86_64")]
            if level == Simd::Avx512 {
                // SAFETY: the CPU supports AVX-512F/VL (checked at run time above).
                unsafe {
                    avx2::rates_chunk_avx512::<K, X>(&kernel, &c, &view, first, acc, drho, mu_max)
                };
                return;
            }
            #[cfg(target_arch = "x86_64")]
            if level == Simd::Avx2 {
                // SAFETY: the CPU supports AVX2 (checked at run time above).
                unsafe { avx2::rates_chunk::<K, X>(&kernel, &c, &view, first, acc, drho, mu_max) };
                return;
            }
            rates_chunk::<K, F4, X>(&kernel, &c, &view, first, acc, drho, mu_max);
        });
}

/// Instruction sets the pass can run on (all give the same bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Simd {
    /// x86-64 baseline (SSE2) or any other architecture.
    Baseline,
    /// AVX2.
    Avx2,
    /// AVX2 code with AVX-512F/VL available (twice the vector registers).
    Avx512,
}

/// The instruction set the force pass uses: the best this CPU has, unless the environment
/// variable `SPHWAVE_SIMD` (read once) asks for `baseline` or `avx2` (for comparisons).
pub fn simd_level() -> Simd {
    static LEVEL: std::sync::OnceLock<Simd> = std::sync::OnceLock::new();
    *LEVEL.get_or_init(|| {
        let best = best_simd();
        let wish = std::env::var("SPHWAVE_SIMD").unwrap_or_default();
        match wish.to_ascii_lowercase().as_str() {
            "baseline" => Simd::Baseline,
            "avx2" if best != Simd::Baseline => Simd::Avx2,
            _ => best,
        }
    })
}

fn best_simd() -> Simd {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
            && std::arch::is_x86_feature_detected!("avx2")
        {
            return Simd::Avx512;
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            return Simd::Avx2;
        }
    }
    Simd::Baseline
}

/// Four lanes that can be loaded from the particle arrays.
trait Lane4: Lanes {
    /// Lanes from a function of the lane index.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// The four lanes.
    fn to_array(self) -> [f64; 4];
    /// Appends to `idx[cnt..]` the indices `j0..j0 + 4` of the four candidates `pos` that lie
    /// within the support of particle `i` at `ri`, in order, `i` itself left out (its pair
    /// terms vanish); returns the new count. `cnt + 4 <= BUF`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn compact4(
        pos: &[Vec2],
        j0: usize,
        i: usize,
        ri: Vec2,
        support2: f64,
        idx: &mut [u32; BUF],
        mut cnt: usize,
    ) -> usize {
        for (j, pj) in (j0..).zip(pos.iter().take(4)) {
            let dx = ri.x - pj.x;
            let dz = ri.y - pj.y;
            let r2 = dx * dx + dz * dz;
            idx[cnt & (BUF - 1)] = j as u32;
            cnt += usize::from(r2 < support2 && j != i);
        }
        cnt
    }
}

impl Lane4 for F4 {
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        F4::from_fn(f)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        self.0
    }
}

#[cfg(target_arch = "x86_64")]
mod avx2 {
    //! The AVX2 build of the pass: `V4` holds one `__m256d`. Values of this type exist only
    //! inside [`rates_chunk`], which runs only once AVX2 support has been checked.
    use std::arch::x86_64::*;
    use std::ops::{Add, Div, Mul, Sub};

    use super::{FluidView, Kernel, Lane4, PairConstants, BUF};
    use crate::lanes::Lanes;
    use crate::Vec2;

    #[derive(Clone, Copy)]
    pub(super) struct V4(__m256d);

    macro_rules! op {
        ($tr:ident, $m:ident, $f:ident) => {
            impl $tr for V4 {
                type Output = V4;
                #[inline(always)]
                fn $m(self, o: V4) -> V4 {
                    // SAFETY: V4 values exist only where AVX2 is available (module doc).
                    V4(unsafe { $f(self.0, o.0) })
                }
            }
        };
    }
    op!(Add, add, _mm256_add_pd);
    op!(Sub, sub, _mm256_sub_pd);
    op!(Mul, mul, _mm256_mul_pd);
    op!(Div, div, _mm256_div_pd);

    // SAFETY (every block below): V4 values exist only where AVX2 is available.
    impl Lanes for V4 {
        #[inline(always)]
        fn splat(x: f64) -> Self {
            V4(unsafe { _mm256_set1_pd(x) })
        }
        #[inline(always)]
        fn sqrt(self) -> Self {
            V4(unsafe { _mm256_sqrt_pd(self.0) })
        }
        #[inline(always)]
        fn abs(self) -> Self {
            V4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
        }
        #[inline(always)]
        fn lt_select(self, other: Self, a: Self, b: Self) -> Self {
            V4(unsafe {
                let m = _mm256_cmp_pd::<_CMP_LT_OQ>(self.0, other.0);
                _mm256_blendv_pd(b.0, a.0, m)
            })
        }
    }

    impl Lane4 for V4 {
        #[inline(always)]
        fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
            let (a, b, c, d) = (f(0), f(1), f(2), f(3));
            V4(unsafe { _mm256_set_pd(d, c, b, a) })
        }
        #[inline(always)]
        fn to_array(self) -> [f64; 4] {
            let mut out = [0.0; 4];
            unsafe { _mm256_storeu_pd(out.as_mut_ptr(), self.0) };
            out
        }

        /// The squared distances of four candidates at once, then a table-driven left-pack
        /// of the indices inside the support (the same comparisons as the scalar code).
        #[inline(always)]
        fn compact4(
            pos: &[Vec2],
            j0: usize,
            i: usize,
            ri: Vec2,
            support2: f64,
            idx: &mut [u32; BUF],
            cnt: usize,
        ) -> usize {
            assert!(pos.len() >= 4 && cnt + 4 <= BUF);
            unsafe {
                // Vec2 is two contiguous f64 (x, z): four of them are 8 doubles
                let p = pos.as_ptr() as *const f64;
                let p01 = _mm256_loadu_pd(p); // x0 z0 x1 z1
                let p23 = _mm256_loadu_pd(p.add(4)); // x2 z2 x3 z3
                let xs = _mm256_unpacklo_pd(p01, p23); // x0 x2 x1 x3
                let zs = _mm256_unpackhi_pd(p01, p23); // z0 z2 z1 z3
                let dx = _mm256_sub_pd(_mm256_set1_pd(ri.x), xs);
                let dz = _mm256_sub_pd(_mm256_set1_pd(ri.y), zs);
                let r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
                let inside = _mm256_cmp_pd::<_CMP_LT_OQ>(r2, _mm256_set1_pd(support2));
                let mut m = _mm256_movemask_pd(inside) as usize & 15;
                // the particle itself: clear its lane (lanes hold offsets 0 2 1 3)
                let own = i.wrapping_sub(j0);
                if own < 4 {
                    m &= !(1 << [0usize, 2, 1, 3][own]);
                }
                let (offsets, n) = PACK[m];
                let ids = _mm_add_epi32(
                    _mm_set1_epi32(j0 as i32),
                    _mm_loadu_si128(offsets.as_ptr() as *const __m128i),
                );
                _mm_storeu_si128(idx.as_mut_ptr().add(cnt) as *mut __m128i, ids);
                cnt + n
            }
        }
    }

    /// For each movemask of the lanes (x0 x2 x1 x3), the candidate offsets inside the
    /// support in increasing order, and how many there are.
    const PACK: [([u32; 4], usize); 16] = {
        let lane_offset = [0u32, 2, 1, 3];
        let mut t = [([0u32; 4], 0usize); 16];
        let mut m = 0;
        while m < 16 {
            let mut n = 0;
            let mut off = 0;
            while off < 4 {
                // is candidate `off` inside? its lane is the one whose offset is `off`
                let mut lane = 0;
                while lane < 4 {
                    if lane_offset[lane] == off && (m >> lane) & 1 == 1 {
                        t[m].0[n] = off;
                        n += 1;
                    }
                    lane += 1;
                }
                off += 1;
            }
            t[m].1 = n;
            m += 1;
        }
        t
    };

    /// [`super::rates_chunk`] compiled for AVX2.
    ///
    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn rates_chunk<K: Kernel, const X: bool>(
        kernel: &K,
        c: &PairConstants,
        v: &FluidView<'_>,
        first: usize,
        acc: &mut [Vec2],
        drho: &mut [f64],
        mu_max: &mut [f64],
    ) {
        super::rates_chunk::<K, V4, X>(kernel, c, v, first, acc, drho, mu_max)
    }

    /// The same four-lane code compiled with AVX-512VL available (32 vector registers).
    ///
    /// # Safety
    /// The CPU must support AVX-512F and AVX-512VL.
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    pub(super) unsafe fn rates_chunk_avx512<K: Kernel, const X: bool>(
        kernel: &K,
        c: &PairConstants,
        v: &FluidView<'_>,
        first: usize,
        acc: &mut [Vec2],
        drho: &mut [f64],
        mu_max: &mut [f64],
    ) {
        super::rates_chunk::<K, V4, X>(kernel, c, v, first, acc, drho, mu_max)
    }
}

/// Rates of particles `first..first + acc.len()`.
#[inline(always)]
fn rates_chunk<K: Kernel, V: Lane4, const X: bool>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    first: usize,
    acc: &mut [Vec2],
    drho: &mut [f64],
    mu_max: &mut [f64],
) {
    // every field cut to the length of the positions: one bounds check per neighbour index
    // then covers all of its fields (a shorter field panics here, not mid-loop)
    let m = v.pos.len();
    let view = FluidView {
        pos: &v.pos[..m],
        vel: &v.vel[..m],
        rho: &v.rho[..m],
        mass: &v.mass[..m],
        kind: &v.kind[..m],
        p_over_rho2: &v.p_over_rho2[..m],
        sound: &v.sound[..m],
        grid: v.grid,
    };
    let v = &view;
    let support2 = kernel.support() * kernel.support();
    // particles of one cell share their candidate ranges
    let mut cell = u32::MAX;
    let mut ranges = [(0usize, 0usize); 3];
    for (k, ((a, d), m)) in acc
        .iter_mut()
        .zip(drho.iter_mut())
        .zip(mu_max.iter_mut())
        .enumerate()
    {
        let i = first + k;
        if v.grid.cell[i] != cell {
            cell = v.grid.cell[i];
            ranges = v.grid.neighbour_ranges(cell);
        }
        let (ai, di, mi) = particle_rates::<K, V, X>(kernel, c, v, i, &ranges, support2);
        *a = ai;
        *d = di;
        *m = mi;
    }
}

/// The state of the particle whose sums are being gathered, in every lane.
#[derive(Clone, Copy)]
struct Own<V> {
    x: V,
    z: V,
    vx: V,
    vz: V,
    rho: V,
    pr: V,
    c: V,
}

/// Per-lane partial sums of one particle.
#[derive(Clone, Copy)]
struct Sums<V> {
    ax: V,
    az: V,
    drho: V,
    mu: V,
    /// Density diffusion sum (options only).
    ddt: V,
}

/// Rates of particle `i`: compacts the indices of its neighbours inside the support (for a
/// boundary particle, its fluid neighbours only) into a stack buffer, evaluating the pair
/// terms each time the buffer fills and at the end; the tail is padded to whole lanes with
/// `i` itself, whose pair terms vanish exactly.
#[inline(always)]
fn particle_rates<K: Kernel, V: Lane4, const X: bool>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    i: usize,
    ranges: &[(usize, usize); 3],
    support2: f64,
) -> (Vec2, f64, f64) {
    let fluid = v.kind[i] == Kind::Fluid;
    let (ri, vi) = (v.pos[i], v.vel[i]);
    let own = Own {
        x: V::splat(ri.x),
        z: V::splat(ri.y),
        vx: V::splat(vi.x),
        vz: V::splat(vi.y),
        rho: V::splat(v.rho[i]),
        pr: V::splat(v.p_over_rho2[i]),
        c: V::splat(v.sound[i]),
    };
    let zero = V::splat(0.0);
    let mut s = Sums {
        ax: zero,
        az: zero,
        drho: zero,
        mu: zero,
        ddt: zero,
    };
    let mut idx = [0u32; BUF];
    let mut cnt = 0usize;
    for &(a, b) in ranges {
        let mut j = a;
        if fluid {
            while j + 4 <= b {
                if cnt + 4 > BUF {
                    flush::<K, V, X>(kernel, c, v, &own, fluid, &mut idx, &mut cnt, &mut s);
                }
                cnt = V::compact4(&v.pos[j..j + 4], j, i, ri, support2, &mut idx, cnt);
                j += 4;
            }
        }
        for (j, pj) in (j..b).zip(v.pos[j..b].iter()) {
            if cnt == BUF {
                flush::<K, V, X>(kernel, c, v, &own, fluid, &mut idx, &mut cnt, &mut s);
            }
            let dx = ri.x - pj.x;
            let dz = ri.y - pj.y;
            let r2 = dx * dx + dz * dz;
            idx[cnt & (BUF - 1)] = j as u32;
            cnt += usize::from(r2 < support2 && j != i && (fluid || v.kind[j] == Kind::Fluid));
        }
    }
    if cnt > 0 {
        let end = cnt.next_multiple_of(LANES);
        idx[cnt..end].fill(i as u32);
        eval_block::<K, V, X>(kernel, c, v, &own, fluid, &idx[..end], &mut s);
    }
    let sum = |x: V| {
        let x = x.to_array();
        (x[0] + x[1]) + (x[2] + x[3])
    };
    let mu = s.mu.to_array();
    let mx = |a: f64, b: f64| if b > a { b } else { a };
    let mu = mx(mx(mu[0], mu[1]), mx(mu[2], mu[3]));
    if fluid {
        let drho = if X && c.diffusion.is_on() {
            sum(s.drho) + c.diffusion.coef * sum(s.ddt)
        } else {
            sum(s.drho)
        };
        (Vec2::new(sum(s.ax), sum(s.az) - c.gravity), drho, mu)
    } else {
        (Vec2::zeros(), sum(s.drho), mu)
    }
}

/// Evaluates the whole lanes buffered so far and keeps the rest at the front: entry n of the
/// particle's neighbour sequence always lands in lane n % LANES, wherever flushes fall.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn flush<K: Kernel, V: Lane4, const X: bool>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    own: &Own<V>,
    fluid: bool,
    idx: &mut [u32; BUF],
    cnt: &mut usize,
    s: &mut Sums<V>,
) {
    let full = *cnt / LANES * LANES;
    eval_block::<K, V, X>(kernel, c, v, own, fluid, &idx[..full], s);
    idx.copy_within(full..*cnt, 0);
    *cnt -= full;
}

#[inline(always)]
fn eval_block<K: Kernel, V: Lane4, const X: bool>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    own: &Own<V>,
    fluid: bool,
    idx: &[u32],
    s: &mut Sums<V>,
) {
    for js in idx.chunks_exact(LANES) {
        if fluid {
            fluid_lanes::<K, V, X>(kernel, c, v, own, js, s);
        } else {
            boundary_lanes(kernel, c, v, own, js, s);
        }
    }
}

/// Pair terms of a fluid particle with LANES neighbours, one per lane.
///
/// One division per pair: with r_c = max(r, h), e = r^2 + eta^2 and s = rho_i + rho_j,
/// inv = 1 / (r_c e s) gives 1/r = e s inv (needed for r >= h only), mu = h v.r / e =
/// h v.r r_c s inv and Pi = -alpha cbar mu / rhobar = -alpha (c_i + c_j) h v.r r_c inv.
/// With the options (`X`), alpha is alpha_b for boundary neighbours, and the density
/// diffusion summand uses V_j = 2 m_j / s = 2 m_j r_c e inv.
#[inline(always)]
fn fluid_lanes<K: Kernel, V: Lane4, const X: bool>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    own: &Own<V>,
    js: &[u32],
    s: &mut Sums<V>,
) {
    let j = |k: usize| js[k] as usize;
    let xj = V::from_fn(|k| v.pos[j(k)].x);
    let zj = V::from_fn(|k| v.pos[j(k)].y);
    let vxj = V::from_fn(|k| v.vel[j(k)].x);
    let vzj = V::from_fn(|k| v.vel[j(k)].y);
    let mj = V::from_fn(|k| v.mass[j(k)]);
    let rhoj = V::from_fn(|k| v.rho[j(k)]);
    let prj = V::from_fn(|k| v.p_over_rho2[j(k)]);
    let cj = V::from_fn(|k| v.sound[j(k)]);
    let h = V::splat(c.h);
    let zero = V::splat(0.0);
    let dx = own.x - xj;
    let dz = own.z - zj;
    let r2 = dx * dx + dz * dz;
    let r = r2.sqrt();
    let r_c = h.lt_select(r, r, h);
    let e = r2 + V::splat(c.eta2);
    let rsum = own.rho + rhoj;
    let inv = V::splat(1.0) / (r_c * e * rsum);
    let f = kernel.grad_factor_lanes(r, e * rsum * inv);
    let dvx = own.vx - vxj;
    let dvz = own.vz - vzj;
    let vdotr = dvx * dx + dvz * dz;
    s.drho = s.drho + mj * vdotr * f;
    let hv = h * vdotr;
    let mu = (hv * (r_c * rsum * inv)).abs();
    s.mu = s.mu.lt_select(mu, mu, s.mu);
    let coef = if X {
        // 1 for a fluid neighbour, 0 for a boundary one
        let fl = V::from_fn(|k| f64::from(u8::from(v.kind[j(k)] == Kind::Fluid)));
        let d = &c.diffusion;
        let grad = V::splat(d.grad_a) + V::splat(d.grad_b) * rsum;
        let dynamic = (rhoj - own.rho) - grad * dz;
        let two_vol = V::splat(2.0) * mj * (r_c * e * inv);
        s.ddt = s.ddt + fl * dynamic * f * two_vol;
        V::splat(-c.alpha_boundary) - fl * V::splat(c.alpha - c.alpha_boundary)
    } else {
        V::splat(-c.alpha)
    };
    let visc_raw = coef * (own.c + cj) * hv * (r_c * inv);
    let visc = vdotr.lt_select(zero, visc_raw, zero);
    let sc = mj * (own.pr + prj + visc) * f;
    s.ax = s.ax - sc * dx;
    s.az = s.az - sc * dz;
}

/// Continuity and the viscous time-step term of a boundary particle with LANES fluid
/// neighbours; one division per pair, inv = 1 / (r_c e) (see [`fluid_lanes`]).
#[inline(always)]
fn boundary_lanes<K: Kernel, V: Lane4>(
    kernel: &K,
    c: &PairConstants,
    v: &FluidView<'_>,
    own: &Own<V>,
    js: &[u32],
    s: &mut Sums<V>,
) {
    let j = |k: usize| js[k] as usize;
    let xj = V::from_fn(|k| v.pos[j(k)].x);
    let zj = V::from_fn(|k| v.pos[j(k)].y);
    let vxj = V::from_fn(|k| v.vel[j(k)].x);
    let vzj = V::from_fn(|k| v.vel[j(k)].y);
    let mj = V::from_fn(|k| v.mass[j(k)]);
    let h = V::splat(c.h);
    let dx = own.x - xj;
    let dz = own.z - zj;
    let r2 = dx * dx + dz * dz;
    let r = r2.sqrt();
    let r_c = h.lt_select(r, r, h);
    let e = r2 + V::splat(c.eta2);
    let inv = V::splat(1.0) / (r_c * e);
    let f = kernel.grad_factor_lanes(r, e * inv);
    let vdotr = (own.vx - vxj) * dx + (own.vz - vzj) * dz;
    s.drho = s.drho + mj * vdotr * f;
    let mu = (h * vdotr * (r_c * inv)).abs();
    s.mu = s.mu.lt_select(mu, mu, s.mu);
}

/// The plain scalar form of the pass (one pair at a time, the physics.md formulas as
/// written): the reference the vectorised pass is tested against.
#[cfg(test)]
pub(crate) mod reference {
    use super::*;

    pub fn compute_rates<K: Kernel>(
        kernel: K,
        c: PairConstants,
        view: FluidView<'_>,
        n_active: usize,
        out: &mut Rates,
    ) {
        let support2 = kernel.support() * kernel.support();
        for i in 0..n_active {
            let (a, d, m) = if view.kind[i] == Kind::Fluid {
                fluid_particle(&kernel, &c, &view, i, support2)
            } else {
                boundary_particle(&kernel, &c, &view, i, support2)
            };
            out.acc[i] = a;
            out.drho[i] = d;
            out.mu_max[i] = m;
        }
    }

    #[inline(always)]
    fn fluid_particle<K: Kernel>(
        kernel: &K,
        c: &PairConstants,
        v: &FluidView<'_>,
        i: usize,
        support2: f64,
    ) -> (Vec2, f64, f64) {
        let (ri, vi, rhoi, pri, ci) = (v.pos[i], v.vel[i], v.rho[i], v.p_over_rho2[i], v.sound[i]);
        let mut ax = 0.0;
        let mut az = 0.0;
        let mut drho = 0.0;
        let mut ddt = 0.0;
        let mut mu_max: f64 = 0.0;
        for (a, b) in v.grid.neighbour_ranges(v.grid.cell[i]) {
            for j in a..b {
                let dx = ri.x - v.pos[j].x;
                let dz = ri.y - v.pos[j].y;
                let r2 = dx * dx + dz * dz;
                if r2 >= support2 {
                    continue;
                }
                let f = kernel.grad_factor(r2.sqrt());
                let dvx = vi.x - v.vel[j].x;
                let dvz = vi.y - v.vel[j].y;
                let vdotr = dvx * dx + dvz * dz;
                let mj = v.mass[j];
                drho += mj * vdotr * f;
                let mu = c.h * vdotr / (r2 + c.eta2);
                mu_max = mu_max.max(mu.abs());
                let fluid_j = v.kind[j] == Kind::Fluid;
                let alpha = if fluid_j { c.alpha } else { c.alpha_boundary };
                let visc = if vdotr < 0.0 {
                    -alpha * 0.5 * (ci + v.sound[j]) * mu / (0.5 * (rhoi + v.rho[j]))
                } else {
                    0.0
                };
                if fluid_j && c.diffusion.is_on() {
                    ddt += c.diffusion.pair(rhoi, v.rho[j], dz, f, mj);
                }
                let s = mj * (pri + v.p_over_rho2[j] + visc) * f;
                ax -= s * dx;
                az -= s * dz;
            }
        }
        (
            Vec2::new(ax, az - c.gravity),
            drho + c.diffusion.coef * ddt,
            mu_max,
        )
    }

    #[inline(always)]
    fn boundary_particle<K: Kernel>(
        kernel: &K,
        c: &PairConstants,
        v: &FluidView<'_>,
        i: usize,
        support2: f64,
    ) -> (Vec2, f64, f64) {
        let (ri, vi) = (v.pos[i], v.vel[i]);
        let mut drho = 0.0;
        let mut mu_max: f64 = 0.0;
        for (a, b) in v.grid.neighbour_ranges(v.grid.cell[i]) {
            for j in a..b {
                if v.kind[j] != Kind::Fluid {
                    continue;
                }
                let dx = ri.x - v.pos[j].x;
                let dz = ri.y - v.pos[j].y;
                let r2 = dx * dx + dz * dz;
                if r2 >= support2 {
                    continue;
                }
                let f = kernel.grad_factor(r2.sqrt());
                let vdotr = (vi.x - v.vel[j].x) * dx + (vi.y - v.vel[j].y) * dz;
                drho += v.mass[j] * vdotr * f;
                mu_max = mu_max.max((c.h * vdotr / (r2 + c.eta2)).abs());
            }
        }
        (Vec2::zeros(), drho, mu_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eos::Tait;
    use crate::kernel::{CubicSpline, WendlandC2};
    use crate::params::Domain;

    struct Cluster {
        pos: Vec<Vec2>,
        vel: Vec<Vec2>,
        rho: Vec<f64>,
        mass: Vec<f64>,
        kind: Vec<Kind>,
        grid: CellGrid,
    }

    /// A jittered lattice of fluid particles with random velocities and densities, sorted.
    fn cluster(dp: f64, h: f64) -> Cluster {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let (mut pos, mut vel, mut rho) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..15 {
            for j in 0..15 {
                pos.push(Vec2::new(
                    (i as f64 + 0.3 * rnd()) * dp,
                    (j as f64 + 0.3 * rnd()) * dp,
                ));
                vel.push(Vec2::new(rnd(), rnd()));
                rho.push(1000.0 + 10.0 * rnd());
            }
        }
        let n = pos.len();
        let domain = Domain {
            x_min: -dp,
            x_max: 16.0 * dp,
            z_min: -dp,
            z_max: 16.0 * dp,
        };
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        grid.build(&pos, &vec![false; n]);
        let perm = grid.perm.clone();
        let take = |v: &Vec<Vec2>| perm.iter().map(|&k| v[k as usize]).collect::<Vec<_>>();
        Cluster {
            pos: take(&pos),
            vel: take(&vel),
            rho: perm.iter().map(|&k| rho[k as usize]).collect(),
            mass: vec![1000.0 * dp * dp; n],
            kind: vec![Kind::Fluid; n],
            grid,
        }
    }

    fn rates_of<K: Kernel>(c: &Cluster, h: f64, alpha: f64) -> Rates {
        let tait = Tait::new(1000.0, 7.0, 20.0);
        let n = c.pos.len();
        let pr: Vec<f64> = c.rho.iter().map(|&r| tait.pressure(r) / (r * r)).collect();
        let cs: Vec<f64> = c.rho.iter().map(|&r| tait.sound_speed(r)).collect();
        let view = FluidView {
            pos: &c.pos,
            vel: &c.vel,
            rho: &c.rho,
            mass: &c.mass,
            kind: &c.kind,
            p_over_rho2: &pr,
            sound: &cs,
            grid: &c.grid,
        };
        let consts = PairConstants::plain(h, alpha, 0.0);
        let mut out = Rates::default();
        out.resize(n);
        compute_rates(K::new(h), consts, view, n, &mut out);
        out
    }

    fn view_of<'a>(c: &'a Cluster, pr: &'a [f64], cs: &'a [f64]) -> FluidView<'a> {
        FluidView {
            pos: &c.pos,
            vel: &c.vel,
            rho: &c.rho,
            mass: &c.mass,
            kind: &c.kind,
            p_over_rho2: pr,
            sound: cs,
            grid: &c.grid,
        }
    }

    fn eos_of(c: &Cluster) -> (Vec<f64>, Vec<f64>) {
        let tait = Tait::new(1000.0, 7.0, 20.0);
        (
            c.rho.iter().map(|&r| tait.pressure(r) / (r * r)).collect(),
            c.rho.iter().map(|&r| tait.sound_speed(r)).collect(),
        )
    }

    /// The vectorised pass (one division per pair, lane-wise sums) agrees with the plain
    /// scalar formulas to round-off, fluid and boundary particles alike.
    #[test]
    fn vectorised_pass_matches_the_scalar_reference() {
        let (dp, h) = (0.01, 0.013);
        let mut c = cluster(dp, h);
        for (k, kind) in c.kind.iter_mut().enumerate() {
            if k % 5 == 0 {
                *kind = Kind::Fixed;
            }
        }
        let (pr, cs) = eos_of(&c);
        let n = c.pos.len();
        fn check<K: Kernel>(c: &Cluster, view: FluidView<'_>, consts: PairConstants, n: usize) {
            let h = consts.h;
            let (mut fast, mut slow) = (Rates::default(), Rates::default());
            fast.resize(n);
            slow.resize(n);
            compute_rates(K::new(h), consts, view, n, &mut fast);
            reference::compute_rates(K::new(h), consts, view, n, &mut slow);
            let a_scale = slow.acc.iter().map(|a| a.norm()).fold(0.0, f64::max);
            let d_scale = slow.drho.iter().map(|d| d.abs()).fold(0.0, f64::max);
            let m_scale = slow.mu_max.iter().copied().fold(0.0, f64::max);
            assert!(a_scale > 0.0 && d_scale > 0.0 && m_scale > 0.0);
            for i in 0..n {
                let what = format!("particle {i} ({:?})", c.kind[i]);
                assert!(
                    (fast.acc[i] - slow.acc[i]).norm() <= 1e-12 * a_scale,
                    "{what}: acc {:?} vs {:?}",
                    fast.acc[i],
                    slow.acc[i]
                );
                assert!(
                    (fast.drho[i] - slow.drho[i]).abs() <= 1e-12 * d_scale,
                    "{what}: drho {} vs {}",
                    fast.drho[i],
                    slow.drho[i]
                );
                assert!(
                    (fast.mu_max[i] - slow.mu_max[i]).abs() <= 1e-12 * m_scale,
                    "{what}: mu {} vs {}",
                    fast.mu_max[i],
                    slow.mu_max[i]
                );
            }
        }
        for consts in [PairConstants::plain(h, 0.1, 9.81), with_options(h)] {
            check::<CubicSpline>(&c, view_of(&c, &pr, &cs), consts, n);
            check::<WendlandC2>(&c, view_of(&c, &pr, &cs), consts, n);
        }
    }

    /// Both options on: boundary pairs with a third of alpha, delta = 0.1.
    fn with_options(h: f64) -> PairConstants {
        PairConstants {
            alpha_boundary: 0.03,
            diffusion: DensityDiffusion::new(0.1, h, 20.0, 1000.0, 7.0, 9.81),
            ..PairConstants::plain(h, 0.1, 9.81)
        }
    }

    /// The density diffusion moves density between fluid particles without creating any:
    /// sum_i m_i D_i = 0; and it smooths: the densest particle loses density to its
    /// neighbours. Boundary particles take no part.
    #[test]
    fn density_diffusion_conserves_and_smooths() {
        let (dp, h) = (0.01, 0.013);
        let mut c = cluster(dp, h);
        c.kind[7] = Kind::Fixed;
        let (pr, cs) = eos_of(&c);
        let n = c.pos.len();
        let plain = PairConstants::plain(h, 0.1, 0.0);
        let diffusing = PairConstants {
            diffusion: DensityDiffusion::new(0.1, h, 20.0, 1000.0, 7.0, 0.0),
            ..plain
        };
        let (mut a, mut b) = (Rates::default(), Rates::default());
        a.resize(n);
        b.resize(n);
        compute_rates(CubicSpline::new(h), plain, view_of(&c, &pr, &cs), n, &mut a);
        compute_rates(
            CubicSpline::new(h),
            diffusing,
            view_of(&c, &pr, &cs),
            n,
            &mut b,
        );
        let d: Vec<f64> = (0..n).map(|i| b.drho[i] - a.drho[i]).collect();
        let net: f64 = (0..n).map(|i| c.mass[i] * d[i]).sum();
        let scale: f64 = (0..n).map(|i| (c.mass[i] * d[i]).abs()).sum();
        assert!(scale > 0.0);
        assert!(net.abs() < 1e-12 * scale, "net {net} vs scale {scale}");
        assert_eq!(d[7], 0.0, "a boundary particle gets no diffusion");
        let densest = (0..n)
            .filter(|&i| c.kind[i] == Kind::Fluid)
            .max_by(|&i, &j| c.rho[i].total_cmp(&c.rho[j]))
            .unwrap_or(0);
        assert!(d[densest] < 0.0, "the densest particle loses density");
        assert_eq!(a.acc, b.acc, "the diffusion touches density only");
    }

    /// More neighbours than one buffer holds (a compressed clump): the flush keeps every
    /// pair, against the scalar reference.
    #[test]
    fn buffer_flush_keeps_every_neighbour() {
        let (dp, h) = (0.004, 0.013);
        let c = cluster(dp, h);
        let (pr, cs) = eos_of(&c);
        let n = c.pos.len();
        let consts = PairConstants::plain(h, 0.1, 0.0);
        let view = view_of(&c, &pr, &cs);
        let (mut fast, mut slow) = (Rates::default(), Rates::default());
        fast.resize(n);
        slow.resize(n);
        compute_rates(CubicSpline::new(h), consts, view, n, &mut fast);
        reference::compute_rates(CubicSpline::new(h), consts, view, n, &mut slow);
        let scale = slow.drho.iter().map(|d| d.abs()).fold(0.0, f64::max);
        for i in 0..n {
            assert!((fast.drho[i] - slow.drho[i]).abs() <= 1e-12 * scale);
        }
    }

    /// The AVX2 build and the baseline build give the same bits.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn instruction_sets_agree_bit_for_bit() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let (dp, h) = (0.01, 0.013);
        let mut c = cluster(dp, h);
        c.kind[3] = Kind::Fixed;
        let (pr, cs) = eos_of(&c);
        let view = view_of(&c, &pr, &cs);
        let n = c.pos.len();
        for consts in [PairConstants::plain(h, 0.1, 9.81), with_options(h)] {
            if consts.extended() {
                same_bits::<true>(&view, consts, n);
            } else {
                same_bits::<false>(&view, consts, n);
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    fn same_bits<const X: bool>(view: &FluidView<'_>, consts: PairConstants, n: usize) {
        let k = CubicSpline::new(consts.h);
        let view = *view;
        let (mut a1, mut d1, mut m1) = (vec![Vec2::zeros(); n], vec![0.0; n], vec![0.0; n]);
        let (mut a2, mut d2, mut m2) = (a1.clone(), d1.clone(), m1.clone());
        rates_chunk::<CubicSpline, F4, X>(&k, &consts, &view, 0, &mut a1, &mut d1, &mut m1);
        // SAFETY: AVX2 support checked by the caller.
        unsafe { avx2::rates_chunk::<_, X>(&k, &consts, &view, 0, &mut a2, &mut d2, &mut m2) };
        let (mut a3, mut d3, mut m3) = (a1.clone(), d1.clone(), m1.clone());
        if best_simd() == Simd::Avx512 {
            // SAFETY: AVX-512F/VL support checked.
            unsafe {
                avx2::rates_chunk_avx512::<_, X>(&k, &consts, &view, 0, &mut a3, &mut d3, &mut m3)
            };
        } else {
            (a3, d3, m3) = (a2.clone(), d2.clone(), m2.clone());
        }
        for i in 0..n {
            assert_eq!(a1[i].x.to_bits(), a3[i].x.to_bits());
            assert_eq!(d1[i].to_bits(), d3[i].to_bits());
            assert_eq!(m1[i].to_bits(), m3[i].to_bits());
            assert_eq!(a1[i].x.to_bits(), a2[i].x.to_bits());
            assert_eq!(a1[i].y.to_bits(), a2[i].y.to_bits());
            assert_eq!(d1[i].to_bits(), d2[i].to_bits());
            assert_eq!(m1[i].to_bits(), m2[i].to_bits());
        }
    }

    /// Pairwise antisymmetric forces: total momentum change is zero, with viscosity too.
    #[test]
    fn momentum_is_conserved_pairwise() {
        let (dp, h) = (0.01, 0.013);
        let c = cluster(dp, h);
        for alpha in [0.0, 0.1] {
            for r in [
                rates_of::<CubicSpline>(&c, h, alpha),
                rates_of::<WendlandC2>(&c, h, alpha),
            ] {
                let total: Vec2 = r.acc.iter().zip(&c.mass).map(|(a, m)| a * *m).sum();
                let scale: f64 = r.acc.iter().zip(&c.mass).map(|(a, m)| a.norm() * m).sum();
                assert!(scale > 0.0);
                assert!(
                    total.norm() < 1e-12 * scale,
                    "net force {total:?} vs scale {scale}"
                );
            }
        }
    }

    /// Continuity against a direct double loop over all pairs.
    #[test]
    fn continuity_matches_a_brute_force_sum() {
        let (dp, h) = (0.01, 0.013);
        let c = cluster(dp, h);
        let r = rates_of::<CubicSpline>(&c, h, 0.0);
        let k = CubicSpline::new(h);
        for i in 0..c.pos.len() {
            let mut d = 0.0;
            for j in 0..c.pos.len() {
                let dx = c.pos[i] - c.pos[j];
                let f = k.grad_factor(dx.norm());
                d += c.mass[j] * (c.vel[i] - c.vel[j]).dot(&dx) * f;
            }
            assert!(
                (d - r.drho[i]).abs() < 1e-9 * (1.0 + d.abs()),
                "{i}: {d} vs {}",
                r.drho[i]
            );
        }
    }

    /// Two particles approaching each other: density rises, they push apart, viscosity adds.
    #[test]
    fn approaching_pair_compresses_and_repels() {
        let (dp, h) = (0.01, 0.013);
        let domain = Domain {
            x_min: -0.1,
            x_max: 0.1,
            z_min: -0.1,
            z_max: 0.1,
        };
        let pos = vec![Vec2::new(0.0, 0.0), Vec2::new(dp, 0.0)];
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        grid.build(&pos, &[false, false]);
        let c = Cluster {
            pos: grid.perm.iter().map(|&k| pos[k as usize]).collect(),
            vel: vec![Vec2::new(0.5, 0.0), Vec2::new(-0.5, 0.0)],
            rho: vec![1001.0; 2],
            mass: vec![0.1; 2],
            kind: vec![Kind::Fluid; 2],
            grid,
        };
        // make velocities point at each other whatever the sorted order
        let mut c = c;
        if c.pos[0].x > c.pos[1].x {
            c.vel.swap(0, 1);
        }
        let no_visc = rates_of::<CubicSpline>(&c, h, 0.0);
        let visc = rates_of::<CubicSpline>(&c, h, 0.1);
        assert!(no_visc.drho[0] > 0.0 && no_visc.drho[1] > 0.0);
        let left = if c.pos[0].x < c.pos[1].x { 0 } else { 1 };
        assert!(
            no_visc.acc[left].x < 0.0,
            "pressure pushes the left one left"
        );
        assert!(
            visc.acc[left].x < no_visc.acc[left].x,
            "viscosity resists approach"
        );
        assert!(no_visc.mu_max[0] > 0.0);
    }
}
