//! Tait equation of state (docs/formulation.md, "Equation of state"; Monaghan 1994;
//! Batchelor 1967).
//!
//! ```text
//! P   = B ((rho / rho0)^gamma - 1),   B = c0^2 rho0 / gamma
//! c_i = c0 (rho_i / rho0)^((gamma - 1) / 2)
//! ```

/// The Tait law with its constants.
#[derive(Debug, Clone, Copy)]
pub struct Tait {
    /// Reference density rho0 (kg/m^3).
    pub rho0: f64,
    /// Exponent gamma (-).
    pub gamma: f64,
    /// Sound speed at rho0 (m/s).
    pub c0: f64,
    b: f64,
    inv_rho0: f64,
    /// gamma = 7 exactly: integer powers are faster and exact to the last bit on all threads.
    seven: bool,
}

impl Tait {
    /// Builds the law from rho0 (kg/m^3), gamma (-) and c0 (m/s).
    pub fn new(rho0: f64, gamma: f64, c0: f64) -> Self {
        Tait {
            rho0,
            gamma,
            c0,
            b: c0 * c0 * rho0 / gamma,
            inv_rho0: 1.0 / rho0,
            seven: gamma == 7.0,
        }
    }

    /// Stiffness B (Pa).
    pub fn b(&self) -> f64 {
        self.b
    }

    /// Pressure P(rho) (Pa).
    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        let x = rho * self.inv_rho0;
        let xg = if self.seven {
            let x2 = x * x;
            x2 * x2 * x2 * x
        } else {
            x.powf(self.gamma)
        };
        self.b * (xg - 1.0)
    }

    /// Particle sound speed c(rho) (m/s).
    #[inline]
    pub fn sound_speed(&self, rho: f64) -> f64 {
        let x = rho * self.inv_rho0;
        if self.seven {
            self.c0 * x * x * x
        } else {
            self.c0 * x.powf(0.5 * (self.gamma - 1.0))
        }
    }

    /// Density of still water at depth `depth` (m) below the free surface under gravity `g`:
    /// rho = rho0 (1 + rho0 g depth / B)^(1/gamma), the inverse of the law at P = rho0 g depth.
    pub fn hydrostatic_density(&self, depth: f64, g: f64) -> f64 {
        self.rho0 * (1.0 + self.rho0 * g * depth / self.b).powf(1.0 / self.gamma)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_pressure_at_rest_density() {
        let t = Tait::new(1000.0, 7.0, 30.0);
        assert_eq!(t.pressure(1000.0), 0.0);
        assert_eq!(t.sound_speed(1000.0), 30.0);
    }

    #[test]
    fn integer_power_matches_powf() {
        let fast = Tait::new(1000.0, 7.0, 30.0);
        let mut slow = fast;
        slow.seven = false;
        for rho in [950.0, 1000.0, 1003.7, 1050.0] {
            let (a, b) = (fast.pressure(rho), slow.pressure(rho));
            assert!((a - b).abs() <= 1e-12 * fast.b(), "{a} vs {b}");
            let (a, b) = (fast.sound_speed(rho), slow.sound_speed(rho));
            assert!((a - b).abs() <= 1e-12 * 30.0);
        }
    }

    #[test]
    fn linearised_sound_speed() {
        // dP/drho at rho0 = c0^2
        let t = Tait::new(1000.0, 7.0, 25.0);
        let e = 1e-4;
        let dpdrho = (t.pressure(1000.0 + e) - t.pressure(1000.0 - e)) / (2.0 * e);
        assert!((dpdrho - 625.0).abs() < 1e-5);
    }

    #[test]
    fn hydrostatic_density_inverts_the_law() {
        let t = Tait::new(1000.0, 7.0, 34.3);
        let rho = t.hydrostatic_density(0.3, 9.81);
        assert!((t.pressure(rho) - 1000.0 * 9.81 * 0.3).abs() < 1e-9);
    }
}
