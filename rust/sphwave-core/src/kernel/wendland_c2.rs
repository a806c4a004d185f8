//! Wendland (1995) C2 kernel, 2D, support 2h, as in DualSPHysics (docs/formulation.md,
//! "Kernels").
//!
//! With q = r/h and a_D = 7 / (4 pi h^2):
//!
//! ```text
//! W = a_D (1 - q/2)^4 (2q + 1)   0 <= q < 2,   0 beyond
//! ```

use super::Kernel;
use crate::lanes::Lanes;

/// The Wendland C2 kernel with its constants precomputed.
#[derive(Debug, Clone, Copy)]
pub struct WendlandC2 {
    inv_h: f64,
    a_d: f64,
    g_scale: f64,
    support: f64,
}

impl Kernel for WendlandC2 {
    fn new(h: f64) -> Self {
        let a_d = 7.0 / (4.0 * std::f64::consts::PI * h * h);
        WendlandC2 {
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
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            let t2 = t * t;
            self.a_d * t2 * t2 * (2.0 * q + 1.0)
        } else {
            0.0
        }
    }

    /// (1/r) dW/dr = -5 (a_D / h^2) (1 - q/2)^3.
    #[inline]
    fn grad_factor(&self, r: f64) -> f64 {
        if r >= self.support {
            return 0.0;
        }
        let q = r * self.inv_h;
        if q < 2.0 {
            let t = 1.0 - 0.5 * q;
            -5.0 * self.g_scale * t * t * t
        } else {
            0.0
        }
    }

    #[inline]
    fn h(&self) -> f64 {
        0.5 * self.support
    }

    /// No division by r in this kernel: `inv_r` is unused.
    #[inline(always)]
    fn grad_factor_lanes<V: Lanes>(&self, r: V, _inv_r: V) -> V {
        let q = r * V::splat(self.inv_h);
        let t = V::splat(1.0) - V::splat(0.5) * q;
        V::splat(-5.0 * self.g_scale) * t * t * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::tests::*;

    #[test]
    fn normalised_over_the_plane() {
        for h in [0.013, 1.0] {
            let k = WendlandC2::new(h);
            // degree-5 polynomial in r on [0, 2h]: Gauss-Legendre is exact
            assert!((integral_polar(&k, h) - 1.0).abs() < 1e-12);
            assert!((integral_cartesian(&k, h / 400.0) - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn gradient_matches_numerical_derivative() {
        let h = 0.02;
        check_gradient(&WendlandC2::new(h), h);
    }

    #[test]
    fn vanishes_at_and_beyond_two_h() {
        let h = 0.013;
        check_support(&WendlandC2::new(h), h);
    }

    #[test]
    fn branch_free_gradient_matches() {
        for h in [0.013, 1.0] {
            check_inside(&WendlandC2::new(h), h);
        }
    }
}
