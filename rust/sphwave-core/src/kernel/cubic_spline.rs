//! Cubic spline kernel of Monaghan & Lattanzio (1985), 2D (docs/formulation.md, "Kernels").
//!
//! With q = r/h and a_D = 10 / (7 pi h^2) (the paper's 10/(pi h^2) is a typo):
//!
//! ```text
//! W = a_D (1 - 1.5 q^2 + 0.75 q^3)   0 <= q < 1
//!   = a_D 0.25 (2 - q)^3             1 <= q < 2
//!   = 0                              q >= 2
//! ```

use super::{Kernel, Scales};
use crate::lanes::Lanes;

/// The cubic spline with its constants precomputed.
#[derive(Debug, Clone, Copy)]
pub struct CubicSpline(Scales);

impl Kernel for CubicSpline {
    fn new(h: f64) -> Self {
        CubicSpline(Scales::new(h, 10.0 / (7.0 * std::f64::consts::PI * h * h)))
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
        if q < 1.0 {
            self.0.a_d * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            self.0.a_d * 0.25 * t * t * t
        } else {
            0.0
        }
    }

    /// (1/r) dW/dr = (a_D / h^2) (-3 + 2.25 q) for q < 1, -(a_D / h^2) 0.75 (2 - q)^2 / q
    /// for 1 <= q < 2.
    #[inline]
    fn grad_factor(&self, r: f64) -> f64 {
        let Some(q) = self.0.q(r) else {
            return 0.0;
        };
        if q < 1.0 {
            self.0.g_scale * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            -self.0.g_scale * 0.75 * t * t / q
        } else {
            0.0
        }
    }

    /// Both pieces evaluated, one selected; 1/q = h inv_r in the outer one (q >= 1).
    #[inline(always)]
    fn grad_factor_lanes<V: Lanes>(&self, r: V, inv_r: V) -> V {
        let q = r * V::splat(self.0.inv_h);
        let inner = V::splat(self.0.g_scale) * (V::splat(-3.0) + V::splat(2.25) * q);
        let t = V::splat(2.0) - q;
        let outer =
            V::splat(-self.0.g_scale * 0.75) * t * t * (V::splat(0.5 * self.0.support) * inv_r);
        q.lt_select(V::splat(1.0), inner, outer)
    }

    /// Both pieces evaluated, one selected; the outer gradient divides by q (not finite at
    /// q = 0, where the inner piece is selected).
    #[inline(always)]
    fn w_grad_lanes<V: Lanes>(&self, r: V) -> (V, V) {
        let q = r * V::splat(self.0.inv_h);
        let (one, two) = (V::splat(1.0), V::splat(2.0));
        let w_in =
            V::splat(self.0.a_d) * (one - V::splat(1.5) * q * q + V::splat(0.75) * q * q * q);
        let g_in = V::splat(self.0.g_scale) * (V::splat(-3.0) + V::splat(2.25) * q);
        let t = two - q;
        let w_out = V::splat(self.0.a_d * 0.25) * t * t * t;
        let g_out = V::splat(-self.0.g_scale * 0.75) * t * t / q;
        let (w, g) = (q.lt_select(one, w_in, w_out), q.lt_select(one, g_in, g_out));
        // zero from q >= 2 or r >= 2h on, as the plain functions
        let (zero, s) = (V::splat(0.0), V::splat(self.0.support));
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
        check_kernel::<CubicSpline>(&[0.013, 1.0, 3.7]);
    }

    #[test]
    fn value_at_origin_is_a_d() {
        let h = 0.5;
        let k = CubicSpline::new(h);
        let a_d = 10.0 / (7.0 * std::f64::consts::PI * h * h);
        assert!((k.w(0.0) - a_d).abs() < 1e-15 * a_d);
    }
}
