//! The lanes of the force pass and the instruction set they run on: [`Lane4`] (four f64 that
//! load from the particle arrays and compact neighbour indices), its plain build on
//! [`F4`] and the AVX2 build of `super::avx2`, and the choice between them at run time. All
//! builds give the same bits (see [`crate::lanes`]).

use super::{Packed, BUF};
use crate::lanes::{Lanes, F4};
use crate::Vec2;

/// Instruction sets the pass can run on (all give the same bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Simd {
    /// x86-64 baseline (SSE2) or any other architecture.
    Baseline,
    /// AVX2.
    Avx2,
    /// AVX-512F/VL available too (the pass runs its AVX2 build).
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

/// The best instruction set of this CPU.
pub(crate) fn best_simd() -> Simd {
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

/// The particle whose neighbours are being compacted: its index, its position and the
/// squared support radius.
#[derive(Clone, Copy)]
pub(super) struct Centre {
    pub(super) i: usize,
    pub(super) ri: Vec2,
    pub(super) support2: f64,
}

/// Four lanes that can be loaded from the particle arrays.
pub(super) trait Lane4: Lanes {
    /// Lanes from a function of the lane index.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// The four lanes.
    fn to_array(self) -> [f64; 4];
    /// The eight fields of [`Packed`] of the particles `js[0..4]`, one particle per lane.
    #[inline(always)]
    fn gather(pack: &[Packed], js: &[u32]) -> [Self; 8] {
        let r = [0, 1, 2, 3].map(|k| &pack[js[k] as usize].0);
        std::array::from_fn(|f| Self::from_fn(|k| r[k][f]))
    }
    /// Appends to `idx[cnt..]` the indices `j0 + k` of the four candidates `quad[k]` that lie
    /// within the support of the centre particle and whose bit k of `allow` is set, in
    /// order, the centre itself left out (its pair terms vanish; `OWN` false when the centre
    /// is not among them); returns the new count. Panics unless `cnt + 4 <= BUF`.
    #[inline(always)]
    fn compact4<const OWN: bool>(
        o: &Centre,
        quad: &[Vec2; 4],
        j0: usize,
        allow: u32,
        idx: &mut [u32; BUF],
        cnt: usize,
    ) -> usize {
        let Centre { i, ri, support2 } = *o;
        let out = &mut idx[cnt..cnt + 4];
        let mut n = 0;
        for (k, pj) in quad.iter().enumerate() {
            let dx = ri.x - pj.x;
            let dz = ri.y - pj.y;
            let r2 = dx * dx + dz * dz;
            out[n & 3] = (j0 + k) as u32;
            n += usize::from(r2 < support2 && (!OWN || j0 + k != i) && (allow >> k) & 1 == 1);
        }
        cnt + n
    }
    /// Compacts (as [`Lane4::compact4`], every candidate allowed) the whole quads of
    /// candidates `quads` (their first has index `j0`), eight at a time, while `idx` has room
    /// for them; returns the new count and the number of candidates consumed (at least four
    /// when `cnt + 8 <= BUF` and `quads` is not empty).
    #[inline(always)]
    fn compact_quads(
        o: &Centre,
        quads: &[Vec2],
        j0: usize,
        idx: &mut [u32; BUF],
        cnt: usize,
    ) -> (usize, usize) {
        let mut cnt = cnt;
        let mut used = 0;
        let mut octs = quads.chunks_exact(8);
        for oct in octs.by_ref() {
            let (Some(q0), Some(q1)) = (oct.first_chunk::<4>(), oct.last_chunk::<4>()) else {
                break;
            };
            if cnt + 8 > BUF {
                return (cnt, used);
            }
            let j = j0 + used;
            // the centre's own index lies in one range only: test for it once per eight
            if o.i.wrapping_sub(j) < 8 {
                cnt = Self::compact4::<true>(o, q0, j, 15, idx, cnt);
                cnt = Self::compact4::<true>(o, q1, j + 4, 15, idx, cnt);
            } else {
                cnt = Self::compact4::<false>(o, q0, j, 15, idx, cnt);
                cnt = Self::compact4::<false>(o, q1, j + 4, 15, idx, cnt);
            }
            used += 8;
        }
        if let Some(q) = octs.remainder().first_chunk::<4>() {
            if cnt + 4 <= BUF {
                cnt = Self::compact4::<true>(o, q, j0 + used, 15, idx, cnt);
                used += 4;
            }
        }
        (cnt, used)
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
