//! The table entries of the scheme options of issue 13: the laminar viscosity of Lo & Shao
//! (2002) as an alternative to Monaghan's artificial one (docs/formulation.md, "Artificial
//! viscosity"), the particle shifting of Lind et al. (2012) with its free-surface treatment
//! (docs/formulation.md, "Particle shifting"), and the named schemes: the default
//! "low_damping" one (whose settings are the table's defaults) and the paper's (cubic spline
//! at h = 1.3 dp, artificial viscosity, Shepard every 30 steps), selectable by one name
//! (docs/formulation.md, "Options"). Re-exported by [`super`].

use super::spec::{ParamSpec, Range, Value};
use super::{SolverParams, CFL, COEF_H, DEFAULT_INTEGRATOR, DEFAULT_KERNEL, DELTA, SHEPARD_EVERY};
use crate::kernel::KernelKind;
use crate::solver::Integrator;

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
pub(super) const DEFAULT_VISCOSITY: Viscosity = Viscosity::Laminar;

/// Viscous term of the momentum equation.
pub const VISCOSITY: ParamSpec = ParamSpec {
    name: "viscosity",
    default: Value::Text(DEFAULT_VISCOSITY.name()),
    range: Range::ANY,
    choices: Some(&Viscosity::NAMES),
    unit: "-",
    doc: "Viscous term of the momentum equation: Monaghan's (1992) artificial viscosity \
          (coefficient alpha) or the laminar viscosity of Lo & Shao (2002) (kinematic \
          viscosity nu; alpha is then unused, laminar_alpha adds an artificial term).",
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
/// Artificial viscosity coefficient added to the laminar term.
pub const LAMINAR_ALPHA: ParamSpec = ParamSpec {
    name: "laminar_alpha",
    default: Value::Float(0.0),
    range: Range::closed(0.0, 1.0),
    choices: None,
    unit: "1",
    doc: "Coefficient of Monaghan's (1992) artificial viscosity added to the laminar term \
          (viscosity = \"laminar\" only; 0 is off, the laminar term alone): fluid-boundary \
          pairs take laminar_alpha times alpha_boundary_factor.",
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

/// A named bundle of the settings that make a scheme: kernel, h / dp, viscous term, density
/// diffusion, Shepard filter, time integrator and Courant number. A caller's own value of any of them wins over its scheme's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// The default: Wendland C2 at h = 2.5 dp, the laminar viscosity of Lo & Shao (2002),
    /// delta-SPH 0.1, no Shepard filter, the leapfrog at CFL 0.3; its settings are the table's
    /// defaults. The leapfrog at 0.3 gives the symplectic integrator's crests at CFL 0.2 within
    /// 0.06 % with a third of the force evaluations (benches/RESULTS.md, "Integrators"). At
    /// d/dp = 30 an exact solitary wave of H/d = 0.3, 0.5 and 0.6 loses 0.37, 0.26 and 0.04 % of
    /// its height over 20 depths, where h = 2 dp lost 2.3, 2.6 and 3.9 %
    /// (benches/validation/propagation.py; docs/validation.md).
    LowDamping,
    /// The seed paper's scheme: cubic spline at h = 1.3 dp, Monaghan's artificial viscosity
    /// (alpha), no density diffusion, the Shepard filter every 30 steps, the symplectic
    /// integrator at CFL 0.2.
    Paper,
}

/// The settings a [`Scheme`] fixes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchemeSettings {
    /// Smoothing kernel.
    pub kernel: KernelKind,
    /// Smoothing length over particle spacing, h = coef_h dp (1).
    pub coef_h: f64,
    /// Viscous term.
    pub viscosity: Viscosity,
    /// Density diffusion coefficient delta (1).
    pub delta: f64,
    /// Steps between Shepard density filters, 0 off (steps).
    pub shepard_every: u32,
    /// Time integrator.
    pub integrator: Integrator,
    /// Courant number of the variable time step (1).
    pub cfl: f64,
}

impl Default for Scheme {
    fn default() -> Scheme {
        DEFAULT_SCHEME
    }
}

impl Scheme {
    /// Every scheme, in the order of [`Scheme::NAMES`].
    pub const ALL: [Scheme; 2] = [Scheme::LowDamping, Scheme::Paper];
    /// The names of the choices, in the order of the variants ([`Scheme::name`]).
    pub const NAMES: [&'static str; 2] = ["low_damping", "paper"];

    /// The choice's name: "low_damping" or "paper".
    pub const fn name(self) -> &'static str {
        match self {
            Scheme::LowDamping => Self::NAMES[0],
            Scheme::Paper => Self::NAMES[1],
        }
    }

    /// Parses a name of [`Scheme::NAMES`] (any case).
    pub fn parse(name: &str) -> Option<Scheme> {
        match name.to_ascii_lowercase().as_str() {
            "low_damping" => Some(Scheme::LowDamping),
            "paper" => Some(Scheme::Paper),
            _ => None,
        }
    }

    /// The settings of the scheme (the default one's are the table's defaults).
    pub fn settings(self) -> SchemeSettings {
        match self {
            Scheme::LowDamping => SchemeSettings {
                kernel: DEFAULT_KERNEL,
                coef_h: COEF_H.default_f64(),
                viscosity: DEFAULT_VISCOSITY,
                delta: DELTA.default_f64(),
                shepard_every: SHEPARD_EVERY.default_f64() as u32,
                integrator: DEFAULT_INTEGRATOR,
                cfl: CFL.default_f64(),
            },
            Scheme::Paper => SchemeSettings {
                kernel: KernelKind::CubicSpline,
                coef_h: 1.3,
                viscosity: Viscosity::Artificial,
                delta: 0.0,
                shepard_every: 30,
                integrator: Integrator::Symplectic,
                cfl: 0.2,
            },
        }
    }

    /// The scheme's settings as (table name, value) pairs, in the table's order (what the
    /// Python binding exports as `sphwave._core.SCHEMES`).
    pub fn values(self) -> [(&'static str, Value); 7] {
        let s = self.settings();
        [
            ("coef_h", Value::Float(s.coef_h)),
            ("viscosity", Value::Text(s.viscosity.name())),
            ("delta", Value::Float(s.delta)),
            ("shepard_every", Value::Int(u64::from(s.shepard_every))),
            ("kernel", Value::Text(s.kernel.name())),
            ("integrator", Value::Text(s.integrator.name())),
            ("cfl", Value::Float(s.cfl)),
        ]
    }
}

/// The default scheme (its name is the default of [`SCHEME`]).
pub(super) const DEFAULT_SCHEME: Scheme = Scheme::LowDamping;

/// Named scheme.
pub const SCHEME: ParamSpec = ParamSpec {
    name: "scheme",
    default: Value::Text(DEFAULT_SCHEME.name()),
    range: Range::ANY,
    choices: Some(&Scheme::NAMES),
    unit: "-",
    doc: "Named scheme, the defaults of kernel, coef_h, viscosity, delta, shepard_every, \
          integrator and cfl: low_damping (Wendland C2 at h = 2.5 dp, laminar viscosity, \
          delta-SPH 0.1, no Shepard filter, leapfrog at CFL 0.3) or paper (the seed paper's \
          cubic spline at h = 1.3 dp, artificial viscosity, no diffusion, Shepard every 30 \
          steps, symplectic at CFL 0.2).",
};

impl SolverParams {
    /// The default parameters with the settings of `scheme` (h = its coef_h times the
    /// default dp).
    pub fn for_scheme(scheme: Scheme) -> SolverParams {
        let d = SolverParams::default();
        let s = scheme.settings();
        SolverParams {
            h: s.coef_h * d.dp,
            kernel: s.kernel,
            viscosity: s.viscosity,
            delta: s.delta,
            shepard_every: s.shepard_every,
            integrator: s.integrator,
            cfl: s.cfl,
            ..d
        }
    }
}
