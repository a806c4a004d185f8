//! What becomes of a fluid particle whose density leaves the health band [rho_min, rho_max]
//! rho0 (docs/formulation.md, "Health checks"): removed from the run as a particle that leaves
//! the domain is (DualSPHysics' RhopOut), or the run stopped by the health check. Re-exported
//! by [`super`].

use super::spec::{ParamSpec, Range, Value};

/// The fate of a fluid particle whose density leaves the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DensityOut {
    /// Checked at the end of every step: the particle becomes lost, as one that left the
    /// domain (counted in `n_lost`, logged); the run goes on.
    Remove,
    /// Left in the run: the health check between output intervals stops it.
    Stop,
}

impl DensityOut {
    /// The names of the choices, in the order of the variants ([`DensityOut::name`]).
    pub const NAMES: [&'static str; 2] = ["remove", "stop"];

    /// The choice's name: "remove" or "stop".
    pub const fn name(self) -> &'static str {
        match self {
            DensityOut::Remove => Self::NAMES[0],
            DensityOut::Stop => Self::NAMES[1],
        }
    }

    /// Parses a name of [`DensityOut::NAMES`] (any case).
    pub fn parse(name: &str) -> Option<DensityOut> {
        match name.to_ascii_lowercase().as_str() {
            "remove" => Some(DensityOut::Remove),
            "stop" => Some(DensityOut::Stop),
            _ => None,
        }
    }
}

/// The default (its name is the default of [`DENSITY_OUT`]).
pub(super) const DEFAULT_DENSITY_OUT: DensityOut = DensityOut::Remove;

/// What becomes of a fluid particle whose density leaves the band.
pub const DENSITY_OUT: ParamSpec = ParamSpec {
    name: "density_out",
    default: Value::Text(DEFAULT_DENSITY_OUT.name()),
    range: Range::ANY,
    choices: Some(&DensityOut::NAMES),
    unit: "-",
    doc: "A fluid particle whose density leaves [rho_min, rho_max] rho0: \"remove\" takes it \
          out of the run at the end of the step, as a particle that leaves the domain \
          (DualSPHysics' RhopOut); \"stop\" leaves it to the health check, which stops the run.",
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for name in DensityOut::NAMES {
            assert_eq!(DensityOut::parse(name).map(DensityOut::name), Some(name));
        }
        assert_eq!(DensityOut::parse("Remove"), Some(DensityOut::Remove));
        assert_eq!(DensityOut::parse("exclude"), None);
    }
}
