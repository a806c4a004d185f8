//! The AVX2 build of the force pass on the shared register type [`V4`]
//! (`crate::lanes::avx2`): its values exist here only inside [`sym_strip`], which runs only
//! once AVX2 support has been checked.
use std::arch::x86_64::*;

use super::simd::{Centre, Lane4};
use super::{Packed, Pass, BUF};
use crate::kernel::Kernel;
use crate::lanes::avx2::{LANE_BITS, PACK, V4};
use crate::lanes::Lanes;
use crate::Vec2;

impl Lane4 for V4 {
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        V4::from_fn(f)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        V4::to_array(self)
    }

    /// Two 128-bit loads per particle and field pair, merged and interleaved (the lanes in
    /// the order of `js`, as the plain build).
    #[inline(always)]
    fn gather(pack: &[Packed], js: &[u32]) -> [Self; 8] {
        let r = [0, 1, 2, 3].map(|k| pack[js[k] as usize].0.as_ptr());
        let mut out = [V4::splat(0.0); 8];
        for f in [0, 2, 4, 6] {
            // a = (r0 f, r0 f+1, r2 f, r2 f+1), b = the same of r1 and r3
            unsafe {
                let a = _mm256_loadu2_m128d(r[2].add(f), r[0].add(f));
                let b = _mm256_loadu2_m128d(r[3].add(f), r[1].add(f));
                out[f] = V4(_mm256_unpacklo_pd(a, b));
                out[f + 1] = V4(_mm256_unpackhi_pd(a, b));
            }
        }
        out
    }

    /// The squared distances of four candidates at once, then a table-driven left-pack
    /// of the indices inside the support (the same comparisons as the scalar code).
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
        unsafe {
            // Vec2 is two contiguous f64 (x, z): four of them are 8 doubles
            let p = quad.as_ptr() as *const f64;
            let p01 = _mm256_loadu_pd(p); // x0 z0 x1 z1
            let p23 = _mm256_loadu_pd(p.add(4)); // x2 z2 x3 z3
            let xs = _mm256_unpacklo_pd(p01, p23); // x0 x2 x1 x3
            let zs = _mm256_unpackhi_pd(p01, p23); // z0 z2 z1 z3
            let dx = _mm256_sub_pd(_mm256_set1_pd(ri.x), xs);
            let dz = _mm256_sub_pd(_mm256_set1_pd(ri.y), zs);
            let r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
            let inside = _mm256_cmp_pd::<_CMP_LT_OQ>(r2, _mm256_set1_pd(support2));
            // lanes hold offsets 0 2 1 3: `allow` (by offset) reordered to match
            let mut m = _mm256_movemask_pd(inside) as usize & LANE_BITS[allow as usize & 15];
            // the particle itself: clear its lane
            let own = i.wrapping_sub(j0);
            if OWN && own < 4 {
                m &= !(1 << [0usize, 2, 1, 3][own]);
            }
            let (offsets, n) = PACK[m];
            let ids = _mm_add_epi32(
                _mm_set1_epi32(j0 as i32),
                _mm_loadu_si128(offsets.as_ptr() as *const __m128i),
            );
            _mm_storeu_si128(out.as_mut_ptr() as *mut __m128i, ids);
            cnt + n
        }
    }
}

/// [`super::symmetric::strip`] compiled for AVX2.
///
/// # Safety
/// The CPU must support AVX2, and the call meet [`super::symmetric::strip`]'s contract.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn sym_strip<K: Kernel, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    x: usize,
    out: super::symmetric::Out,
) -> f64 {
    // SAFETY: the caller's contract.
    unsafe { super::symmetric::strip::<K, V4, X, S>(pass, x, out) }
}
