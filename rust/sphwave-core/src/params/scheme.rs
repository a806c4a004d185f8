//! The table entries of the scheme options of issue 13: the laminar viscosity of Lo & Shao
//! (2002) as an alternative to Monaghan's artificial one (docs/formulation.md, "Artificial
//! viscosity"), and the particle shifting of Lind et al. (2012) with its free-surface
//! treatment (docs/formulation.md, "Particle shifting"). Re-exported by [`super`].

use super::spec::{ParamSpec, Range, Value};

/// The viscous term of the momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Viscosity {
    /// Monaghan (1992) artificial viscosity, coefficient [`ALPHA`](super::ALPHA).
    Artificial,
    /// Laminar viscosity of Lo & Shao (2002), kinematic viscosity [`NU`].
    Laminar,
}

impl Viscosity {
    /// The names of the choices, in the order of the variants ([`Viscosity::name`]).
    pub const NAMES: [&'static str; 2] = ["artificial", "laminar"];

    /// The choice's name: "artificial" or "laminar".
    pub const fn name(self) -> &'static str {
        match self {
            Viscosity::Artificial => Self::NAMES[0],
            Viscosity::Laminar => Self::NAMES[1],
        }
    }

    /// Parses a name of [`Viscosity::NAMES`] (any case).
    pub fn parse(name: &str) -> Option<Viscosity> {
        match name.to_ascii_lowercase().as_str() {
            "artificial" => Some(Viscosity::Artificial),
            "laminar" => Some(Viscosity::Laminar),
            _ => None,
        }
    }
}

/// The default viscous term (its name is the default of [`VISCOSITY`]).
pub(super) const DEFAULT_VISCOSITY: Viscosity = Viscosity::Artificial;

/// Viscous term of the momentum equation.
pub const VISCOSITY: ParamSpec = ParamSpec {
    name: "viscosity",
    default: Value::Text(DEFAULT_VISCOSITY.name()),
    range: Range::ANY,
    choices: Some(&Viscosity::NAMES),
    unit: "-",
    doc: "Viscous term of the momentum equation: Monaghan's (1992) artificial viscosity \
          (coefficient alpha) or the laminar viscosity of Lo & Shao (2002) (kinematic \
          viscosity nu; alpha is then unused).",
};
/// Kinematic viscosity nu of the laminar term.
pub const NU: ParamSpec = ParamSpec {
    name: "nu",
    default: Value::Float(1e-6),
    range: Range::closed(0.0, 1.0),
    choices: None,
    unit: "m2 s-1",
    doc: "Kinematic viscosity of the laminar viscosity (viscosity = \"laminar\" only; water \
          at 20 C is 1e-6); fluid-boundary pairs take nu times alpha_boundary_factor.",
};
/// Particle shifting coefficient A.
pub const SHIFTING: ParamSpec = ParamSpec {
    name: "shifting",
    default: Value::Float(0.0),
    range: Range::closed(0.0, 10.0),
    choices: None,
    unit: "1",
    doc: "Particle shifting coefficient A of delta r = -A h |v| dt grad C (Lind et al. 2012 \
          in the form of Skillen et al. 2013, as in DualSPHysics): 0 is off, 2 the usual \
          value; shifting is tangential only at and near the free surface.",
};
/// Free-surface threshold of the shifting on the divergence of position.
pub const SHIFTING_SURFACE_THRESHOLD: ParamSpec = ParamSpec {
    name: "shifting_surface_threshold",
    default: Value::Float(1.5),
    range: Range::closed(0.0, 2.0),
    choices: None,
    unit: "1",
    doc: "Particle shifting: a fluid particle whose divergence of position is below this \
          value (2 inside the fluid in 2D) is at the free surface (Lind et al. 2012; \
          DualSPHysics uses 1.5 in 2D).",
};
