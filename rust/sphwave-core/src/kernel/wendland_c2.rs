//! Wendland (1995) C2 kernel, 2D, support 2h, as in DualSPHysics (docs/formulation.md,
//! "Kernels").
//!
//! With q = r/h and a_D = 7 / (4 pi h^2):
//!
//! ```text
//! W = a_D (1 - q/2)^4 (2q + 1)   0 <= q < 2,   0 beyond
//! ```

use super::{Kernel, Scales};
use crate::lanes::Lanes;

/// The Wendland C2 kernel with its constants precomputed.
#[derive(Debug, Clone, Copy)]
pub struct WendlandC2(Scales);

impl Kernel for WendlandC2 {
    fn new(h: f64) -> Self {
        WendlandC2(Scales::new(h, 7.0 / (4.0 * std::f64::consts::PI * h * h)))
    }

    #[inline]
    fn scales(&self) -> &Scales {
        &self.0
    }

    #[inline]
    fn w(&self, r: f64) -> f64 {
        let Some(q) = self.0.q(r) else {
            return 0.0;
        };
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            let t2 = t * t;
            self.0.a_d * t2 * t2 * (2.0 * q + 1.0)
        } else {
            0.0
        }
    }

    /// (1/r) dW/dr = -5 (a_D / h^2) (1 - q/2)^3.
    #[inline]
    fn grad_factor(&self, r: f64) -> f64 {
        let Some(q) = self.0.q(r) else {
            return 0.0;
        };
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            -5.0 * self.0.g_scale * t * t * t
        } else {
            0.0
        }
    }

    /// No division by r in this kernel: `inv_r` is unused.
    #[inline(always)]
    fn grad_factor_lanes<V: Lanes>(&self, r: V, _inv_r: V) -> V {
        let q = r * V::splat(self.0.inv_h);
        let t = V::splat(1.0) - V::splat(0.5) * q;
        V::splat(-5.0 * self.0.g_scale) * t * t * t
    }

    #[inline(always)]
    fn w_grad_lanes<V: Lanes>(&self, r: V) -> (V, V) {
        let q = r * V::splat(self.0.inv_h);
        let t = V::splat(1.0) - V::splat(0.5) * q;
        let t2 = t * t;
        let w = V::splat(self.0.a_d) * t2 * t2 * (V::splat(2.0) * q + V::splat(1.0));
        let g = V::splat(-5.0 * self.0.g_scale) * t * t * t;
        let (zero, two, s) = (V::splat(0.0), V::splat(2.0), V::splat(self.0.support));
        // zero from q >= 2 or r >= 2h on, as the plain functions
        let (w, g) = (q.lt_select(two, w, zero), q.lt_select(two, g, zero));
        (r.lt_select(s, w, zero), r.lt_select(s, g, zero))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::tests::*;

    /// Normalised over the plane, grad_factor the derivative of W, both zero from 2h on, and
    /// the branch-free gradient equal to the plain one.
    #[test]
    fn has_the_properties_of_a_kernel() {
        // W is a degree-5 polynomial in r on [0, 2h]: Gauss-Legendre is exact
        check_kernel::<WendlandC2>(&[0.013, 1.0]);
    }
}
