//! Rayleigh-type piston law of Guizien & Barthelemy (2002), "Accuracy of solitary wave
//! generation by a piston wave maker", J. Hydraulic Res. 40(3), 321-331 (docs/formulation.md,
//! "Wave makers").
//!
//! The paddle follows the depth-averaged velocity of the solitary wave, dX/dt = c eta/(d + eta),
//! as in Goring (1978), but with Rayleigh's (1876) solitary wave in place of Boussinesq's:
//!
//! ```text
//! eta = H sech^2(kappa (x - c t)),  kappa = sqrt(3H / (4 d^2 (d + H))),  c = sqrt(g (d + H))
//! X_p(t) = (H / (kappa d)) [tanh(kappa (c t - X_p - lambda)) + tanh(kappa lambda)],
//! lambda = 3.8 / kappa,  stroke S = 2H/(kappa d) = sqrt(16 H (d + H) / 3)
//! ```
//!
//! The stroke is longer than Goring's by sqrt(1 + H/d), which is what keeps the generated
//! amplitude closer to the target at large H/d.

use super::goring::GoringPiston;
use super::Motion;
use crate::error::Result;
use crate::Vec2;

/// The Rayleigh-type piston for a target wave height H in depth d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayleighPiston(GoringPiston);

impl RayleighPiston {
    /// Builds the law; H and d must be finite and positive, g finite and > 0.
    pub fn new(wave_height: f64, depth: f64, gravity: f64) -> Result<Self> {
        // reuse the argument checks of the Goring law
        GoringPiston::new(wave_height, depth, gravity)?;
        let kappa = (3.0 * wave_height / (4.0 * depth * depth * (depth + wave_height))).sqrt();
        Ok(RayleighPiston(GoringPiston::with_wave_number(
            wave_height,
            depth,
            gravity,
            kappa,
        )))
    }

    /// Rayleigh's wave number kappa (1/m).
    pub fn wave_number(&self) -> f64 {
        self.0.wave_number()
    }
    /// Stroke sqrt(16 H (d + H) / 3) (m).
    pub fn stroke(&self) -> f64 {
        self.0.stroke()
    }
    /// Duration of the motion, about 2 (3.8 + H/d) / (kappa c) (s).
    pub fn duration(&self) -> f64 {
        self.0.duration()
    }
    /// Paddle position (m).
    pub fn position(&self, t: f64) -> f64 {
        self.0.position(t)
    }
    /// Paddle velocity (m/s).
    pub fn speed(&self, t: f64) -> f64 {
        self.0.speed(t)
    }
}

impl Motion for RayleighPiston {
    fn displacement(&self, t: f64) -> Vec2 {
        self.0.displacement(t)
    }
    fn velocity(&self, t: f64) -> Vec2 {
        self.0.velocity(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stroke_is_sqrt_16h_d_plus_h_over_3() {
        for hd in [0.1, 0.5, 0.7] {
            let (h, d) = (hd * 0.3, 0.3);
            let p = RayleighPiston::new(h, d, 9.81).unwrap();
            assert!((p.stroke() - (16.0 * h * (d + h) / 3.0).sqrt()).abs() < 1e-14);
            let g = GoringPiston::new(h, d, 9.81).unwrap();
            assert!((p.stroke() / g.stroke() - (1.0 + hd).sqrt()).abs() < 1e-12);
        }
    }

    /// The trajectory obeys dX/dt = c eta(X, t) / (d + eta(X, t)) with Rayleigh's eta.
    #[test]
    fn paddle_moves_with_the_depth_averaged_velocity() {
        let (h, d, g) = (0.15, 0.3, 9.81);
        let p = RayleighPiston::new(h, d, g).unwrap();
        let kappa = (3.0 * h / (4.0 * d * d * (d + h))).sqrt();
        let c = (g * (d + h)).sqrt();
        let lambda = 3.8 / kappa;
        for i in 1..100 {
            let t = i as f64 * 0.01 * p.duration();
            let x = p.position(t);
            let eta = h / (kappa * (c * t - x - lambda)).cosh().powi(2);
            let u = c * eta / (d + eta);
            assert!((p.speed(t) - u).abs() < 1e-12 * c, "t {t}");
            let e = 1e-6;
            let numeric = (p.position(t + e) - p.position(t - e)) / (2.0 * e);
            assert!((numeric - u).abs() < 1e-6 * c);
        }
    }
}
