//! The AVX2 register of the pair loops, shared by the force pass (`solver::forces::avx2`)
//! and the mDBC ghost-node pass (`solver::mdbc::avx2`): `V4` holds one `__m256d`, with the
//! lane-wise arithmetic of [`Lanes`] (correctly rounded, never fused: the same bits as
//! [`super::F4`] and `f64`), and the tables of the four-candidate left-pack both passes use.
//!
//! Values of `V4` may exist only where AVX2 is available: each user creates them only inside
//! a function compiled with `#[target_feature(enable = "avx2")]` that runs once AVX2 support
//! has been checked at run time.
use std::arch::x86_64::*;
use std::ops::{Add, Div, Mul, Sub};

use super::Lanes;

/// Four f64 lanes in one AVX2 register (module doc: only where AVX2 is available).
#[derive(Clone, Copy)]
pub(crate) struct V4(pub(crate) __m256d);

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

impl V4 {
    /// Lanes from a function of the lane index (lane k = f(k)).
    #[inline(always)]
    pub(crate) fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let (a, b, c, d) = (f(0), f(1), f(2), f(3));
        // SAFETY: module doc.
        V4(unsafe { _mm256_set_pd(d, c, b, a) })
    }

    /// The four lanes.
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; 4] {
        let mut out = [0.0; 4];
        // SAFETY: module doc.
        unsafe { _mm256_storeu_pd(out.as_mut_ptr(), self.0) };
        out
    }
}

/// A mask of candidate offsets (bit k for offset k) as lane bits: after the unpack of four
/// (x, z) points the lanes hold the offsets 0 2 1 3.
pub(crate) const LANE_BITS: [usize; 16] = {
    let mut t = [0usize; 16];
    let mut a = 0;
    while a < 16 {
        t[a] = (a & 9) | ((a >> 2) & 1) << 1 | ((a >> 1) & 1) << 2;
        a += 1;
    }
    t
};

/// For each movemask of the lanes (offsets 0 2 1 3), the candidate offsets whose lane is set,
/// in increasing order, and how many there are.
pub(crate) const PACK: [([u32; 4], usize); 16] = {
    let lane_offset = [0u32, 2, 1, 3];
    let mut t = [([0u32; 4], 0usize); 16];
    let mut m = 0;
    while m < 16 {
        let mut n = 0;
        let mut off = 0;
        while off < 4 {
            // is candidate `off` set? its lane is the one whose offset is `off`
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
