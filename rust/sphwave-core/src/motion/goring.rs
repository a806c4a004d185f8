//! Goring (1978) first-order piston law for a solitary wave (docs/formulation.md, "Wave
//! makers"; the paper's eq. 22-23, corrected).
//!
//! With k = sqrt(3H / (4 d^3)) (1/m), c = sqrt(g (d + H)), lambda = 3.8 / k:
//!
//! ```text
//! X_p(t)  = (H / (k d)) [tanh(theta) + tanh(k lambda)],  theta = k (c t - X_p(t) - lambda)
//! dX_p/dt = (c H / d) / (cosh^2(theta) + H / d)
//! ```
//!
//! X_p is implicit; f(X) = X - A [tanh(k (c t - X - lambda)) + tanh(k lambda)] has
//! f' = 1 + A k sech^2 >= 1, so the root is unique and Newton's method converges from any
//! start. Stroke S = 2H/(kd) = sqrt(16 H d / 3); the motion lasts about 2 (3.8 + H/d)/(k c).

use super::Motion;
use crate::error::{Result, SphError};
use crate::Vec2;

/// The Goring piston for a target wave height H in depth d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoringPiston {
    /// Target wave height H (m).
    pub wave_height: f64,
    /// Still-water depth d (m).
    pub depth: f64,
    /// Gravity g (m/s^2).
    pub gravity: f64,
    k: f64,
    c: f64,
    lambda: f64,
    amp: f64,
}

impl GoringPiston {
    /// Builds the law; H and d must be finite and positive, g finite and >= 0.
    pub fn new(wave_height: f64, depth: f64, gravity: f64) -> Result<Self> {
        if !(wave_height.is_finite() && wave_height > 0.0) {
            return Err(SphError::invalid(
                "wave_height",
                format!("must be a finite number > 0 (m), got {wave_height}"),
            ));
        }
        if !(depth.is_finite() && depth > 0.0) {
            return Err(SphError::invalid(
                "depth",
                format!("must be a finite number > 0 (m), got {depth}"),
            ));
        }
        if !(gravity.is_finite() && gravity > 0.0) {
            return Err(SphError::invalid(
                "gravity",
                format!("must be a finite number > 0 (m/s^2), got {gravity}"),
            ));
        }
        let k = (3.0 * wave_height / (4.0 * depth.powi(3))).sqrt();
        Ok(Self::with_wave_number(wave_height, depth, gravity, k))
    }

    /// The same piston law for another solitary-wave theory's wave number `k` (1/m): the
    /// trajectory integrates dX/dt = c eta / (d + eta) with eta = H sech^2(k (c t - X - lambda)),
    /// whatever k is. Inputs are assumed checked.
    pub(crate) fn with_wave_number(wave_height: f64, depth: f64, gravity: f64, k: f64) -> Self {
        let c = (gravity * (depth + wave_height)).sqrt();
        GoringPiston {
            wave_height,
            depth,
            gravity,
            k,
            c,
            lambda: 3.8 / k,
            amp: wave_height / (k * depth),
        }
    }

    /// Wave number k = sqrt(3H / (4 d^3)) (1/m).
    pub fn wave_number(&self) -> f64 {
        self.k
    }

    /// Celerity c = sqrt(g (d + H)) (m/s).
    pub fn celerity(&self) -> f64 {
        self.c
    }

    /// Total stroke S = 2H/(kd) (m): sqrt(16 H d / 3) for Goring's k.
    pub fn stroke(&self) -> f64 {
        2.0 * self.amp
    }

    /// Approximate duration of the motion T = 2 (3.8 + H/d) / (k c) (s).
    pub fn duration(&self) -> f64 {
        2.0 * (3.8 + self.wave_height / self.depth) / (self.k * self.c)
    }

    fn residual(&self, t: f64, x: f64) -> (f64, f64) {
        let theta = self.k * (self.c * t - x - self.lambda);
        let th = theta.tanh();
        let f = x - self.amp * (th + (self.k * self.lambda).tanh());
        let df = 1.0 + self.amp * self.k * (1.0 - th * th);
        (f, df)
    }

    /// Paddle position X_p(t) (m), the root of the implicit law to machine precision.
    /// X_p(t) = 0 for t <= 0.
    pub fn position(&self, t: f64) -> f64 {
        if t <= 0.0 || !t.is_finite() {
            return 0.0;
        }
        // The root lies in [0, S]; start from the explicit approximation X = A[tanh(k(ct-λ)) + tanh(kλ)] clipped.
        let stroke = self.stroke();
        let mut x = (self.amp
            * ((self.k * (self.c * t - self.lambda)).tanh() + (self.k * self.lambda).tanh()))
        .clamp(0.0, stroke);
        for _ in 0..60 {
            let (f, df) = self.residual(t, x);
            let step = f / df;
            x -= step;
            if step.abs() <= 1e-16 * stroke.max(x.abs()) {
                break;
            }
        }
        x
    }

    /// Paddle velocity dX_p/dt (m/s) in closed form.
    pub fn speed(&self, t: f64) -> f64 {
        if t < 0.0 || !t.is_finite() {
            return 0.0;
        }
        let x = self.position(t);
        let theta = self.k * (self.c * t - x - self.lambda);
        let ch = theta.cosh();
        let hd = self.wave_height / self.depth;
        (self.c * hd) / (ch * ch + hd)
    }

    /// Residual of the implicit equation at (t, X): zero for the exact root.
    pub fn implicit_residual(&self, t: f64, x: f64) -> f64 {
        self.residual(t, x).0
    }
}

impl Motion for GoringPiston {
    fn displacement(&self, t: f64) -> Vec2 {
        Vec2::new(self.position(t), 0.0)
    }
    fn velocity(&self, t: f64) -> Vec2 {
        Vec2::new(self.speed(t), 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper(hd: f64) -> GoringPiston {
        GoringPiston::new(hd * 0.3, 0.3, 9.81).unwrap()
    }

    #[test]
    fn position_satisfies_the_implicit_equation() {
        for hd in [0.1, 0.3, 0.7, 2.0] {
            let p = paper(hd);
            for i in 0..400 {
                let t = i as f64 * 0.01 * p.duration();
                let x = p.position(t);
                assert!(
                    p.implicit_residual(t, x).abs() < 1e-12,
                    "H/d {hd} t {t}: residual {}",
                    p.implicit_residual(t, x)
                );
            }
        }
    }

    #[test]
    fn speed_matches_numerical_derivative() {
        for hd in [0.1, 0.5, 0.794] {
            let p = paper(hd);
            let umax = p.speed(p.duration() / 2.0);
            for i in 1..200 {
                let t = i as f64 * 0.005 * p.duration();
                let e = 1e-6;
                let numeric = (p.position(t + e) - p.position(t - e)) / (2.0 * e);
                assert!(
                    (numeric - p.speed(t)).abs() < 1e-6 * umax,
                    "H/d {hd}, t {t}: {numeric} vs {}",
                    p.speed(t)
                );
            }
        }
    }

    #[test]
    fn stroke_is_sqrt_16hd_over_3() {
        for hd in [0.1, 0.4, 0.7] {
            let p = paper(hd);
            let h = hd * 0.3;
            let expected = (16.0 * h * 0.3 / 3.0).sqrt();
            assert!((p.stroke() - expected).abs() < 1e-14);
            // the paddle travels the whole stroke: X_p(0) = 0, X_p(long after) -> S (to within
            // the tanh(k lambda) = tanh(3.8) start offset, 1 - tanh(3.8) = 1e-3)
            let end = p.position(3.0 * p.duration());
            assert!(
                (end - expected).abs() < 1.1e-3 * expected,
                "{end} vs {expected}"
            );
        }
        assert_eq!(paper(0.3).position(0.0), 0.0);
    }

    #[test]
    fn table1_wavelength_row() {
        // Ghadimi et al. (2012) Table 1, third row: 2 pi / k (m). The paper truncates to three
        // decimals (6.8829 is printed 6.882), so compare the truncated value exactly.
        let row = [6.882, 4.866, 3.973, 3.441, 3.078, 2.809, 2.601];
        for (i, expected) in row.iter().enumerate() {
            let p = paper(0.1 * (i + 1) as f64);
            let l = 2.0 * std::f64::consts::PI / p.wave_number();
            let truncated = (l * 1000.0).floor() / 1000.0;
            assert!(
                (truncated - expected).abs() < 1e-9,
                "H/d {}: {l}",
                0.1 * (i + 1) as f64
            );
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(GoringPiston::new(0.0, 0.3, 9.81).is_err());
        assert!(GoringPiston::new(0.1, f64::NAN, 9.81).is_err());
        assert!(GoringPiston::new(0.1, 0.3, -1.0).is_err());
    }
}
