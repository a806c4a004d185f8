//! The AVX2 build of the ghost-node pass on the shared register type [`V4`]
//! (`crate::lanes::avx2`, the force pass's too): its values exist here only inside
//! [`ghost`], which runs only once AVX2 support has been checked.
use std::arch::x86_64::*;

use super::ghost::{Quad, BUF};
use super::Walls;
use crate::kernel::Kernel;
use crate::lanes::avx2::{LANE_BITS, PACK, V4};
use crate::neighbours::CellGrid;
use crate::particles::ParticleView;
use crate::Vec2;

impl Quad for V4 {
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        V4::from_fn(f)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        V4::to_array(self)
    }
    #[inline(always)]
    fn load(a: &[f64; 4]) -> Self {
        V4(unsafe { _mm256_loadu_pd(a.as_ptr()) })
    }

    /// Two 128-bit loads per pair of points, interleaved (the lanes in the order of `js`).
    #[inline(always)]
    fn load_xz(p: &[Vec2], js: &[u32; 4]) -> (Self, Self) {
        // Vec2 is two contiguous f64 (x, z); the indexing checks the bounds
        let r = |k: usize| &p[js[k] as usize] as *const Vec2 as *const f64;
        unsafe {
            // a = (x0, z0, x2, z2), b = (x1, z1, x3, z3)
            let a = _mm256_loadu2_m128d(r(2), r(0));
            let b = _mm256_loadu2_m128d(r(3), r(1));
            (V4(_mm256_unpacklo_pd(a, b)), V4(_mm256_unpackhi_pd(a, b)))
        }
    }

    /// The squared distances of four candidates at once, then a table-driven left-pack of
    /// the indices inside the support (the same comparisons as the plain build).
    #[inline(always)]
    fn compact4(
        g: Vec2,
        s2: f64,
        quad: &[Vec2; 4],
        j0: usize,
        fluid: u32,
        idx: &mut [u32; BUF],
        cnt: usize,
    ) -> usize {
        let out = &mut idx[cnt..cnt + 4];
        unsafe {
            let p = quad.as_ptr() as *const f64;
            let p01 = _mm256_loadu_pd(p); // x0 z0 x1 z1
            let p23 = _mm256_loadu_pd(p.add(4)); // x2 z2 x3 z3
            let xs = _mm256_unpacklo_pd(p01, p23); // x0 x2 x1 x3
            let zs = _mm256_unpackhi_pd(p01, p23); // z0 z2 z1 z3
            let dx = _mm256_sub_pd(xs, _mm256_set1_pd(g.x));
            let dz = _mm256_sub_pd(zs, _mm256_set1_pd(g.y));
            let r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
            let inside = _mm256_cmp_pd::<_CMP_LT_OQ>(r2, _mm256_set1_pd(s2));
            // lanes hold offsets 0 2 1 3: `fluid` (by offset) reordered to match
            let m = _mm256_movemask_pd(inside) as usize & LANE_BITS[fluid as usize & 15];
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

/// [`super::ghost::ghost`] compiled for AVX2 (no-slip if `NS`).
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn ghost<K: Kernel, const NS: bool>(
    kernel: &K,
    v: &ParticleView<'_>,
    walls: &Walls<'_>,
    grid: &CellGrid,
    b: usize,
) -> (f64, Vec2) {
    super::ghost::ghost::<K, V4, NS>(kernel, v, walls, grid, b)
}
