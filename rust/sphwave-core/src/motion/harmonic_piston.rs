//! A piston moving as a ramped sum of sinusoids: regular, second-order and irregular waves
//! from linear wave-maker theory (docs/formulation.md, "Wave makers").
//!
//! ```text
//! X_p(t) = r(t) S(t),          S(t) = sum_i a_i sin(omega_i t + phi_i)
//! U_p(t) = r'(t) S(t) + r(t) sum_i a_i omega_i cos(omega_i t + phi_i)
//! r(t)   = (1 - cos(pi t / T_r)) / 2 for 0 < t < T_r, 0 before, 1 after
//! ```
//!
//! a_i (m) are the stroke amplitudes (half strokes), omega_i (rad/s) the angular frequencies
//! and phi_i (rad) the phases; the caller computes them (from the piston transfer function,
//! a spectrum, Madsen's second-order term: `sphwave.physics.wavemaker`). The half-cosine ramp
//! r over T_r (s) starts the paddle at rest: X_p(0) = U_p(0) = 0, and U_p is continuous
//! (r'(0) = r'(T_r) = 0). U_p is the exact derivative of X_p.
//!
//! Optionally the law states the wave it makes, for active absorption
//! ([`HarmonicPiston::with_target`]): one elevation amplitude e_i (m) and wave number k_i
//! (rad/m) per component, the progressive wave of linear theory
//! eta_T(t, x) = r(t) sum_i e_i cos(omega_i t + phi_i - k_i x), in phase with the stroke's
//! velocity at the face (x = 0); the caller computes e_i = (H/S)(k_i d) a_i from the transfer
//! function (and the bound harmonic of Madsen's second-order term). Its near field, the
//! evanescent modes in phase with the displacement ([`super::near_field`]), is
//! [`Motion::near_field`]: the stroke with each a_i scaled by the modes' sum at the gauge.

use super::Motion;
use crate::error::{Result, SphError};
use crate::Vec2;

/// A piston moving as r(t) sum_i a_i sin(omega_i t + phi_i).
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicPiston {
    amplitudes: Vec<f64>,
    frequencies: Vec<f64>,
    phases: Vec<f64>,
    ramp: f64,
    /// (e_i (m), k_i (rad/m)) of the target wave, empty when the law states none.
    target: Vec<(f64, f64)>,
}

fn check_all(name: &str, values: &[f64], ok: impl Fn(f64) -> bool, rule: &str) -> Result<()> {
    match values.iter().position(|&v| !ok(v)) {
        None => Ok(()),
        Some(i) => Err(SphError::invalid(
            name,
            format!("{name}[{i}] must be {rule}, got {}", values[i]),
        )),
    }
}

impl HarmonicPiston {
    /// Builds the motion: one amplitude a_i (m, finite), angular frequency omega_i (rad/s,
    /// finite, > 0) and phase phi_i (rad, finite) per component (at least one, all three lists
    /// of the same length), and the ramp duration T_r (s, finite, > 0).
    pub fn new(
        amplitudes: Vec<f64>,
        frequencies: Vec<f64>,
        phases: Vec<f64>,
        ramp: f64,
    ) -> Result<Self> {
        let n = amplitudes.len();
        if n == 0 || frequencies.len() != n || phases.len() != n {
            return Err(SphError::invalid(
                "amplitudes",
                format!(
                    "amplitudes, frequencies and phases must be non-empty lists of the same \
                     length, got {n}, {} and {}",
                    frequencies.len(),
                    phases.len()
                ),
            ));
        }
        check_all(
            "amplitudes",
            &amplitudes,
            f64::is_finite,
            "a finite number (m)",
        )?;
        check_all(
            "frequencies",
            &frequencies,
            |w| w.is_finite() && w > 0.0,
            "a finite number > 0 (rad/s)",
        )?;
        check_all("phases", &phases, f64::is_finite, "a finite number (rad)")?;
        if !(ramp.is_finite() && ramp > 0.0) {
            return Err(SphError::invalid(
                "ramp",
                format!("must be a finite number > 0 (s), got {ramp}"),
            ));
        }
        Ok(HarmonicPiston {
            amplitudes,
            frequencies,
            phases,
            ramp,
            target: Vec::new(),
        })
    }

    /// The law with its target wave: one elevation amplitude e_i (m, finite) and wave number
    /// k_i (rad/m, finite, >= 0) per component, as many as the components.
    pub fn with_target(mut self, elevations: Vec<f64>, wave_numbers: Vec<f64>) -> Result<Self> {
        let n = self.amplitudes.len();
        if elevations.len() != n || wave_numbers.len() != n {
            return Err(SphError::invalid(
                "elevations",
                format!(
                    "elevations and wave_numbers must have one entry per component ({n}), got \
                     {} and {}",
                    elevations.len(),
                    wave_numbers.len()
                ),
            ));
        }
        check_all(
            "elevations",
            &elevations,
            f64::is_finite,
            "a finite number (m)",
        )?;
        check_all(
            "wave_numbers",
            &wave_numbers,
            |k| k.is_finite() && k >= 0.0,
            "a finite number >= 0 (rad/m)",
        )?;
        self.target = elevations.into_iter().zip(wave_numbers).collect();
        Ok(self)
    }

    /// Ramp duration T_r (s).
    pub fn ramp(&self) -> f64 {
        self.ramp
    }

    /// r(t) and r'(t) (1/s) of the half-cosine ramp.
    fn ramp_at(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 {
            (0.0, 0.0)
        } else if t >= self.ramp {
            (1.0, 0.0)
        } else {
            let a = std::f64::consts::PI * t / self.ramp;
            (
                0.5 * (1.0 - a.cos()),
                0.5 * std::f64::consts::PI / self.ramp * a.sin(),
            )
        }
    }

    /// (sum a_i sin(omega_i t + phi_i) (m), sum a_i omega_i cos(omega_i t + phi_i) (m/s)).
    fn sums(&self, t: f64) -> (f64, f64) {
        let mut s = 0.0;
        let mut ds = 0.0;
        for ((&a, &w), &p) in self
            .amplitudes
            .iter()
            .zip(&self.frequencies)
            .zip(&self.phases)
        {
            let (sin, cos) = (w * t + p).sin_cos();
            s += a * sin;
            ds += a * w * cos;
        }
        (s, ds)
    }

    /// Paddle displacement X_p(t) (m); 0 for t <= 0 or a non-finite t.
    pub fn position(&self, t: f64) -> f64 {
        if !(t.is_finite() && t > 0.0) {
            return 0.0;
        }
        let (r, _) = self.ramp_at(t);
        r * self.sums(t).0
    }

    /// Paddle velocity U_p(t) = dX_p/dt (m/s); 0 for t <= 0 or a non-finite t.
    pub fn speed(&self, t: f64) -> f64 {
        if !(t.is_finite() && t > 0.0) {
            return 0.0;
        }
        let (r, dr) = self.ramp_at(t);
        let (s, ds) = self.sums(t);
        dr * s + r * ds
    }
}

impl Motion for HarmonicPiston {
    fn displacement(&self, t: f64) -> Vec2 {
        Vec2::new(self.position(t), 0.0)
    }
    fn velocity(&self, t: f64) -> Vec2 {
        Vec2::new(self.speed(t), 0.0)
    }
    /// r(t) sum_i e_i cos(omega_i t + phi_i - k_i x); 0 for t <= 0 or a non-finite t.
    fn target_elevation(&self, t: f64, x: f64) -> Option<f64> {
        if self.target.is_empty() {
            return None;
        }
        if !(t.is_finite() && t > 0.0) {
            return Some(0.0);
        }
        let (r, _) = self.ramp_at(t);
        let mut eta = 0.0;
        for ((&w, &p), &(e, k)) in self.frequencies.iter().zip(&self.phases).zip(&self.target) {
            eta += e * (w * t + p - k * x).cos();
        }
        Some(r * eta)
    }
    /// The component of largest |e_i| (the first of equals): a regular train's first
    /// harmonic, the component nearest an irregular sea's spectral peak.
    fn target_wave(&self) -> Option<(f64, f64)> {
        let mut best: Option<(f64, f64, f64)> = None;
        for (&w, &(e, k)) in self.frequencies.iter().zip(&self.target) {
            if best.is_none_or(|(b, _, _)| e.abs() > b) {
                best = Some((e.abs(), w, k));
            }
        }
        best.map(|(_, w, k)| (w, k))
    }
    /// r(t) sum_i a_i gain(omega_i) sin(omega_i t + phi_i): the same ramp, frequencies and
    /// phases, no target; None when the law states none or a scaled amplitude is not finite.
    fn near_field(&self, gain: &dyn Fn(f64) -> f64) -> Option<HarmonicPiston> {
        if self.target.is_empty() {
            return None;
        }
        let amplitudes = self
            .amplitudes
            .iter()
            .zip(&self.frequencies)
            .map(|(&a, &w)| a * gain(w))
            .collect();
        HarmonicPiston::new(
            amplitudes,
            self.frequencies.clone(),
            self.phases.clone(),
            self.ramp,
        )
        .ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A regular wave with its second harmonic (T = 1.2 s) and a third, incommensurate
    /// component, ramped over two periods.
    fn piston() -> HarmonicPiston {
        let w = 2.0 * std::f64::consts::PI / 1.2;
        HarmonicPiston::new(
            vec![0.03, 0.004, -0.01],
            vec![w, 2.0 * w, 1.37 * w],
            vec![0.3, 0.6, -2.0],
            2.4,
        )
        .unwrap()
    }

    #[test]
    fn starts_at_rest() {
        let p = piston();
        assert_eq!(p.position(0.0), 0.0);
        assert_eq!(p.speed(0.0), 0.0);
        assert_eq!(p.position(-1.0), 0.0);
        // continuous at t = 0+: X = O(t^2), U = O(t)
        let t = 1e-6;
        assert!(p.position(t).abs() < 1e-12, "{}", p.position(t));
        assert!(p.speed(t).abs() < 1e-6, "{}", p.speed(t));
    }

    #[test]
    fn displacement_is_the_integral_of_velocity() {
        // Simpson's rule on U_p from 0 to t against X_p(t), through and after the ramp
        let p = piston();
        let n = 20_000;
        let end = 6.0;
        let h = end / n as f64;
        let mut integral = 0.0;
        for i in 0..n {
            let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
            integral += h / 6.0 * (p.speed(a) + 4.0 * p.speed(0.5 * (a + b)) + p.speed(b));
            if (i + 1) % 1000 == 0 {
                assert!(
                    (integral - p.position(b)).abs() < 1e-12,
                    "t {b}: {integral} vs {}",
                    p.position(b)
                );
            }
        }
    }

    #[test]
    fn velocity_is_the_derivative_of_displacement() {
        let p = piston();
        for i in 1..600 {
            let t = i as f64 * 0.01;
            let e = 1e-6;
            let numeric = (p.position(t + e) - p.position(t - e)) / (2.0 * e);
            assert!(
                (numeric - p.speed(t)).abs() < 1e-8,
                "t {t}: {numeric} vs {}",
                p.speed(t)
            );
        }
    }

    #[test]
    fn after_the_ramp_it_is_the_plain_sum() {
        let p = piston();
        let t = 7.3;
        let w = 2.0 * std::f64::consts::PI / 1.2;
        let x = 0.03 * (w * t + 0.3).sin() + 0.004 * (2.0 * w * t + 0.6).sin()
            - 0.01 * (1.37 * w * t - 2.0).sin();
        assert!((p.position(t) - x).abs() < 1e-15);
        // halfway through the ramp the motion is half the sum
        let half = 1.2;
        let (s, _) = p.sums(half);
        assert!((p.position(half) - 0.5 * s).abs() < 1e-15);
    }

    #[test]
    fn the_target_is_the_ramped_progressive_wave_in_phase_with_the_velocity() {
        let p = piston();
        assert_eq!(p.target_elevation(3.0, 0.0), None);
        let w = 2.0 * std::f64::consts::PI / 1.2;
        let e = [0.02, 0.001, -0.005];
        let k = [3.0, 9.0, 4.0];
        let p = piston().with_target(e.to_vec(), k.to_vec()).unwrap();
        assert_eq!(p.target_elevation(0.0, 0.1), Some(0.0));
        let (t, x) = (7.3, 0.4);
        let want = 0.02 * (w * t + 0.3 - 3.0 * x).cos()
            + 0.001 * (2.0 * w * t + 0.6 - 9.0 * x).cos()
            - 0.005 * (1.37 * w * t - 2.0 - 4.0 * x).cos();
        let got = p.target_elevation(t, x).unwrap();
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        // at the face, each component peaks with its velocity a_i omega_i cos(...)
        let single = HarmonicPiston::new(vec![0.03], vec![w], vec![0.3], 2.4)
            .unwrap()
            .with_target(vec![0.025], vec![3.0])
            .unwrap();
        for i in 0..50 {
            let t = 3.0 + i as f64 * 0.05;
            let ratio = single.target_elevation(t, 0.0).unwrap() / single.speed(t);
            if single.speed(t).abs() > 1e-3 {
                assert!((ratio - 0.025 / (0.03 * w)).abs() < 1e-9, "{ratio}");
            }
        }
        // halfway through the ramp, half the wave
        let full = 0.025 * (w * 1.2 + 0.3).cos();
        assert!((single.target_elevation(1.2, 0.0).unwrap() - 0.5 * full).abs() < 1e-15);
        assert!(piston().with_target(vec![0.1], vec![1.0]).is_err());
        let err = piston()
            .with_target(e.to_vec(), vec![1.0, -1.0, 1.0])
            .unwrap_err()
            .to_string();
        assert!(err.contains("wave_numbers[1]"), "{err}");
    }

    #[test]
    fn the_target_wave_is_the_component_of_largest_elevation() {
        let w = 2.0 * std::f64::consts::PI / 1.2;
        assert_eq!(piston().target_wave(), None);
        let p = piston()
            .with_target(vec![0.02, 0.001, -0.005], vec![3.0, 9.0, 4.0])
            .unwrap();
        assert_eq!(p.target_wave(), Some((w, 3.0)));
        let p = piston()
            .with_target(vec![0.001, -0.03, 0.03], vec![3.0, 9.0, 4.0])
            .unwrap();
        assert_eq!(p.target_wave(), Some((2.0 * w, 9.0)));
    }

    #[test]
    fn the_near_field_is_the_stroke_scaled_per_frequency() {
        assert!(piston().near_field(&|_| 1.0).is_none());
        let p = piston()
            .with_target(vec![0.02, 0.001, -0.005], vec![3.0, 9.0, 4.0])
            .unwrap();
        let w = 2.0 * std::f64::consts::PI / 1.2;
        // a gain of the frequency alone: 0.1 at w, 0.02 at 2w, 0.05 at 1.37w
        let gain = |omega: f64| {
            if omega == w {
                0.1
            } else if omega == 2.0 * w {
                0.02
            } else {
                0.05
            }
        };
        let near = p.near_field(&gain).unwrap();
        assert_eq!(near.target_elevation(3.0, 0.0), None);
        for t in [0.0, 0.7, 1.2, 3.3, 7.3] {
            let (r, _) = p.ramp_at(t);
            let want = r
                * (0.1 * 0.03 * (w * t + 0.3).sin() + 0.02 * 0.004 * (2.0 * w * t + 0.6).sin()
                    - 0.05 * 0.01 * (1.37 * w * t - 2.0).sin());
            assert!((near.position(t) - want).abs() < 1e-16, "t {t}");
        }
        assert!(p.near_field(&|_| f64::NAN).is_none());
    }

    #[test]
    fn rejects_bad_parameters() {
        let w = vec![1.0];
        assert!(HarmonicPiston::new(vec![], vec![], vec![], 1.0).is_err());
        assert!(HarmonicPiston::new(vec![0.1], vec![1.0, 2.0], vec![0.0], 1.0).is_err());
        assert!(HarmonicPiston::new(vec![f64::NAN], w.clone(), vec![0.0], 1.0).is_err());
        assert!(HarmonicPiston::new(vec![0.1], vec![0.0], vec![0.0], 1.0).is_err());
        assert!(HarmonicPiston::new(vec![0.1], w.clone(), vec![f64::INFINITY], 1.0).is_err());
        assert!(HarmonicPiston::new(vec![0.1], w.clone(), vec![0.0], 0.0).is_err());
        let err = HarmonicPiston::new(vec![0.1, 0.2], vec![1.0, -1.0], vec![0.0, 0.0], 1.0)
            .unwrap_err()
            .to_string();
        assert!(err.contains("frequencies[1]"), "{err}");
    }
}
