//! Smoothing kernels W(r, h) in 2D with support radius 2h.
//!
//! Each kernel gives its value `w(r)` and `grad_factor(r)` = (1/r) dW/dr, so that
//! grad_i W_ij = (r_i - r_j) * grad_factor(|r_i - r_j|); the factor stays finite at r = 0.

pub mod cubic_spline;
pub mod wendland_c2;

use crate::lanes::Lanes;

pub use cubic_spline::CubicSpline;
pub use wendland_c2::WendlandC2;

/// Which kernel the solver uses (the default is [`crate::params::KERNEL`]'s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KernelKind {
    /// Cubic spline of Monaghan & Lattanzio (1985), the paper's choice.
    CubicSpline,
    /// Wendland (1995) C2, as in DualSPHysics.
    WendlandC2,
}

impl KernelKind {
    /// The names of the kernels, in the order of the variants ([`KernelKind::name`]).
    pub const NAMES: [&'static str; 2] = ["cubic", "wendland"];

    /// The kernel's name: "cubic" or "wendland".
    pub const fn name(self) -> &'static str {
        match self {
            KernelKind::CubicSpline => Self::NAMES[0],
            KernelKind::WendlandC2 => Self::NAMES[1],
        }
    }

    /// Parses "cubic" / "cubic_spline" or "wendland" / "wendland_c2".
    pub fn parse(name: &str) -> Option<KernelKind> {
        match name.to_ascii_lowercase().as_str() {
            "cubic" | "cubic_spline" | "cubicspline" => Some(KernelKind::CubicSpline),
            "wendland" | "wendland_c2" | "wendlandc2" => Some(KernelKind::WendlandC2),
            _ => None,
        }
    }
}

/// Evaluates `$body` with `$k` bound to the kernel `$kind` (a [`KernelKind`]) at smoothing
/// length `$h`: the one place where the run-time choice of kernel becomes a kernel type, so
/// that every loop in `$body` is compiled for a concrete kernel.
///
/// ```text
/// with_kernel!(params.kernel, params.h, |k| compute_rates(k, c, inputs, &mut rates))
/// ```
macro_rules! with_kernel {
    ($kind:expr, $h:expr, |$k:ident| $body:expr) => {
        match $kind {
            $crate::kernel::KernelKind::CubicSpline => {
                let $k = <$crate::kernel::CubicSpline as $crate::kernel::Kernel>::new($h);
                $body
            }
            $crate::kernel::KernelKind::WendlandC2 => {
                let $k = <$crate::kernel::WendlandC2 as $crate::kernel::Kernel>::new($h);
                $body
            }
        }
    };
}
pub(crate) use with_kernel;

/// The constants a kernel precomputes from its smoothing length h.
#[derive(Debug, Clone, Copy)]
pub struct Scales {
    /// 1/h (1/m).
    pub inv_h: f64,
    /// The normalisation a_D (1/m^2).
    pub a_d: f64,
    /// a_D / h^2, the scale of (1/r) dW/dr (1/m^4).
    pub g_scale: f64,
    /// Support radius 2h (m).
    pub support: f64,
}

impl Scales {
    /// The constants for smoothing length `h` (m) and normalisation `a_d` (1/m^2).
    pub fn new(h: f64, a_d: f64) -> Self {
        Scales {
            inv_h: 1.0 / h,
            a_d,
            g_scale: a_d / (h * h),
            support: 2.0 * h,
        }
    }

    /// q = r / h inside the support (computed as r (1/h)), None from 2h on.
    #[inline(always)]
    pub fn q(&self, r: f64) -> Option<f64> {
        if r < self.support {
            Some(r * self.inv_h)
        } else {
            None
        }
    }
}

/// A radially symmetric 2D smoothing kernel of compact support.
pub trait Kernel: Copy + Send + Sync {
    /// Builds the kernel for smoothing length `h` (m).
    fn new(h: f64) -> Self;
    /// Its constants.
    fn scales(&self) -> &Scales;
    /// Support radius (m): W = 0 for r >= support.
    #[inline]
    fn support(&self) -> f64 {
        self.scales().support
    }
    /// Smoothing length h (m).
    #[inline]
    fn h(&self) -> f64 {
        0.5 * self.scales().support
    }
    /// W(r) (1/m^2).
    fn w(&self, r: f64) -> f64;
    /// (1/r) dW/dr (1/m^4); finite at r = 0.
    fn grad_factor(&self, r: f64) -> f64;
    /// (1/r) dW/dr for 0 <= r < support, lane-wise and without branches (for vectorised
    /// loops): the formula of [`Kernel::grad_factor`], where a division by r is needed
    /// taking `inv_r` = 1/r instead. `inv_r` must be 1/r wherever r >= h and finite below h.
    fn grad_factor_lanes<V: Lanes>(&self, r: V, inv_r: V) -> V;
    /// (W(r), (1/r) dW/dr) lane-wise, without branches, sharing q and its powers: for any
    /// r >= 0 the same bits as [`Kernel::w`] and [`Kernel::grad_factor`] (the same
    /// operations in the same order, the pieces and the support selected lane by lane).
    fn w_grad_lanes<V: Lanes>(&self, r: V) -> (V, V);
}

#[cfg(test)]
pub(crate) mod tests {
    use super::Kernel;

    /// The properties every kernel must have, at each smoothing length of `hs`: W integrates
    /// to 1 over the plane, grad_factor is (1/r) dW/dr, both vanish from 2h on, and the
    /// branch-free gradient agrees with the plain one.
    pub fn check_kernel<K: Kernel>(hs: &[f64]) {
        for &h in hs {
            let k = K::new(h);
            assert!((integral_polar(&k, h) - 1.0).abs() < 1e-12, "h = {h}");
            assert!(
                (integral_cartesian(&k, h / 400.0) - 1.0).abs() < 1e-6,
                "h = {h}"
            );
            check_gradient(&k, h);
            check_support(&k, h);
            check_inside(&k, h);
            check_w_grad_lanes(&k, h);
        }
    }

    /// [`Kernel::w_grad_lanes`] gives the bits of [`Kernel::w`] and [`Kernel::grad_factor`],
    /// inside the support, at its edge and beyond.
    pub fn check_w_grad_lanes<K: Kernel>(k: &K, h: f64) {
        let s = k.support();
        let edge = [s, s * (1.0 - 1e-16), s * (1.0 + 1e-16), 0.5 * s, 0.0];
        let radii = (0..2100).map(|i| i as f64 * 0.001 * h).chain(edge);
        for r in radii {
            let (w, g) = k.w_grad_lanes(r);
            assert_eq!(w.to_bits(), k.w(r).to_bits(), "W({r})");
            assert_eq!(g.to_bits(), k.grad_factor(r).to_bits(), "grad({r})");
        }
    }

    /// Midpoint-rule integral of W over a square grid of spacing `step` covering the support.
    pub fn integral_cartesian<K: Kernel>(k: &K, step: f64) -> f64 {
        let n = (k.support() / step).ceil() as i64 + 1;
        let mut sum = 0.0;
        for i in -n..n {
            for j in -n..n {
                let x = (i as f64 + 0.5) * step;
                let z = (j as f64 + 0.5) * step;
                sum += k.w((x * x + z * z).sqrt());
            }
        }
        sum * step * step
    }

    /// Gauss-Legendre (5 points) integral of 2 pi r W(r) over [0, h] and [h, 2h]; exact for
    /// piecewise polynomials of degree <= 9 with breaks at h.
    pub fn integral_polar<K: Kernel>(k: &K, h: f64) -> f64 {
        let nodes = [
            (0.0, 128.0 / 225.0),
            (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
            (0.906_179_845_938_664, 0.236_926_885_056_189_1),
        ];
        let mut total = 0.0;
        for (a, b) in [(0.0, h), (h, 2.0 * h)] {
            let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
            for (t, wt) in nodes {
                let r = mid + half * t;
                total += wt * half * 2.0 * std::f64::consts::PI * r * k.w(r);
            }
        }
        total
    }

    /// Checks grad_factor against a central difference of w, at many radii.
    pub fn check_gradient<K: Kernel>(k: &K, h: f64) {
        for i in 1..200 {
            let r = i as f64 * 0.01 * h;
            if (r - h).abs() < 1e-9 || (r - 2.0 * h).abs() < 1e-9 {
                continue;
            }
            let eps = 1e-6 * h;
            let numeric = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
            let analytic = k.grad_factor(r) * r;
            let scale = k.w(0.0) / h;
            assert!(
                (numeric - analytic).abs() < 1e-6 * scale,
                "r = {r}: numeric {numeric} vs analytic {analytic}"
            );
        }
    }

    /// The branch-free gradient agrees with [`Kernel::grad_factor`] inside the support.
    pub fn check_inside<K: Kernel>(k: &K, h: f64) {
        for i in 0..2000 {
            let r = i as f64 * 0.001 * h;
            let inv_r = 1.0 / r.max(h);
            let (a, b) = (k.grad_factor(r), k.grad_factor_lanes(r, inv_r));
            assert!(
                (a - b).abs() <= 1e-14 * a.abs().max(k.grad_factor(0.0).abs()),
                "r = {r}: {a} vs {b}"
            );
        }
    }

    /// W and its gradient vanish at and beyond 2h.
    pub fn check_support<K: Kernel>(k: &K, h: f64) {
        for r in [2.0 * h, 2.0 * h * (1.0 + 1e-12), 2.5 * h, 10.0 * h] {
            assert_eq!(k.w(r), 0.0, "W({r}) must be 0");
            assert_eq!(k.grad_factor(r), 0.0, "grad W({r}) must be 0");
        }
        assert!(k.w(2.0 * h * (1.0 - 1e-6)) >= 0.0);
    }
}
