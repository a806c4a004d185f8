//! The choice of time integrator (docs/formulation.md, "Time integration"): the symplectic
//! position-Verlet predictor-corrector of [`super::symplectic`] (two force evaluations per
//! step) or the kick-drift-kick leapfrog of [`super::leapfrog`] (one).

/// Time integrator of the step loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Symplectic position Verlet, predictor-corrector (Leimkuhler et al. 1996; DualSPHysics'
    /// Symplectic): two force evaluations per step, the paper's scheme.
    Symplectic,
    /// Kick-drift-kick leapfrog (velocity Verlet; Monaghan 2005, Rep. Prog. Phys. 68, 1703,
    /// section 8): one force evaluation per step, the acceleration of the step's end kept
    /// for the next step's first kick.
    Leapfrog,
}

impl Integrator {
    /// The integrators' names, in the order of the variants ([`Integrator::name`]).
    pub const NAMES: [&'static str; 2] = ["symplectic", "leapfrog"];

    /// The integrator's name: "symplectic" or "leapfrog".
    pub const fn name(self) -> &'static str {
        match self {
            Integrator::Symplectic => Self::NAMES[0],
            Integrator::Leapfrog => Self::NAMES[1],
        }
    }

    /// Parses "symplectic" or "leapfrog" (any case).
    pub fn parse(name: &str) -> Option<Integrator> {
        match name.to_ascii_lowercase().as_str() {
            "symplectic" => Some(Integrator::Symplectic),
            "leapfrog" => Some(Integrator::Leapfrog),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for name in Integrator::NAMES {
            assert_eq!(Integrator::parse(name).map(Integrator::name), Some(name));
        }
        assert_eq!(Integrator::parse("LeapFrog"), Some(Integrator::Leapfrog));
        assert_eq!(Integrator::parse("euler"), None);
    }
}
