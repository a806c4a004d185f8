//! Cubic spline kernel of Monaghan & Lattanzio (1985), 2D (docs/formulation.md, "Kernels").
//!
//! With q = r/h and a_D = 10 / (7 pi h^2) (the paper's 10/(pi h^2) is a typo):
//!
//! ```text
//! W = a_D (1 - 1.5 q^2 + 0.75 q^3)   0 <= q < 1
//!   = a_D 0.25 (2 - q)^3             1 <= q < 2
//!   = 0                              q >= 2
//! ```

use super::Kernel;
use crate::lanes::Lanes;

/// The cubic spline with its constants precomputed.
#[derive(Debug, Clone, Copy)]
pub struct CubicSpline {
    inv_h: f64,
    a_d: f64,
    /// a_D / h^2, the scale of (1/r) dW/dr.
    g_scale: f64,
    support: f64,
}

impl Kernel for CubicSpline {
    fn new(h: f64) -> Self {
        let a_d = 10.0 / (7.0 * std::f64::consts::PI * h * h);
        CubicSpline {
            inv_h: 1.0 / h,
            a_d,
            g_scale: a_d / (h * h),
            support: 2.0 * h,
        }
    }

    #[inline]
    fn support(&self) -> f64 {
        self.support
    }

    #[inline]
    fn w(&self, r: f64) -> f64 {
        if r >= self.support {
            return 0.0;
        }
        let q = r * self.inv_h;
        if q < 1.0 {
            self.a_d * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            self.a_d * 0.25 * t * t * t
        } else {
            0.0
        }
    }

    /// (1/r) dW/dr = (a_D / h^2) (-3 + 2.25 q) for q < 1, -(a_D / h^2) 0.75 (2 - q)^2 / q
    /// for 1 <= q < 2.
    #[inline]
    fn grad_factor(&self, r: f64) -> f64 {
        if r >= self.support {
            return 0.0;
        }
        let q = r * self.inv_h;
        if q < 1.0 {
            self.g_scale * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            -self.g_scale * 0.75 * t * t / q
        } else {
            0.0
        }
    }

    #[inline]
    fn h(&self) -> f64 {
        0.5 * self.support
    }

    /// Both pieces evaluated, one selected; 1/q = h inv_r in the outer one (q >= 1).
    #[inline(always)]
    fn grad_factor_lanes<V: Lanes>(&self, r: V, inv_r: V) -> V {
        let q = r * V::splat(self.inv_h);
        let inner = V::splat(self.g_scale) * (V::splat(-3.0) + V::splat(2.25) * q);
        let t = V::splat(2.0) - q;
        let outer = V::splat(-self.g_scale * 0.75) * t * t * (V::splat(0.5 * self.support) * inv_r);
        q.lt_select(V::splat(1.0), inner, outer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::tests::*;

    #[test]
    fn normalised_over_the_plane() {
        for h in [0.013, 1.0, 3.7] {
            let k = CubicSpline::new(h);
            assert!((integral_polar(&k, h) - 1.0).abs() < 1e-12);
            assert!((integral_cartesian(&k, h / 400.0) - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn gradient_matches_numerical_derivative() {
        let h = 0.02;
        check_gradient(&CubicSpline::new(h), h);
    }

    #[test]
    fn vanishes_at_and_beyond_two_h() {
        let h = 0.013;
        check_support(&CubicSpline::new(h), h);
    }

    #[test]
    fn branch_free_gradient_matches() {
        for h in [0.013, 1.0] {
            check_inside(&CubicSpline::new(h), h);
        }
    }

    #[test]
    fn value_at_origin_is_a_d() {
        let h = 0.5;
        let k = CubicSpline::new(h);
        let a_d = 10.0 / (7.0 * std::f64::consts::PI * h * h);
        assert!((k.w(0.0) - a_d).abs() < 1e-15 * a_d);
    }
}
