//! The solver's settings, one [`ParamSpec`] each (default, range, unit, meaning), in the
//! order of [`super::specs`]: the numerics (kernel, smoothing, sound speed, viscosity, filters,
//! integrator, boundaries), then threads and the health limits. The scheme's settings and the
//! damping zone's have their own files (`scheme.rs`, `absorption.rs`).

use std::sync::LazyLock;

use super::spec::{ParamSpec, Range, Value};
use crate::kernel::KernelKind;
use crate::solver::mdbc::BoundaryKind;
use crate::solver::Integrator;

/// Smoothing length over particle spacing, h = coef_h dp: the core checks h / dp.
pub const COEF_H: ParamSpec = ParamSpec {
    name: "coef_h",
    default: Value::Float(2.5),
    range: Range::closed(0.5, 3.0),
    choices: None,
    unit: "1",
    doc: "Smoothing length over particle spacing, h = coef_h dp (the core checks h / dp).",
};
/// Sound speed over the shallow-water speed, c0 = coef_sound sqrt(g d): the caller computes
/// c0 from it; the core's default c0 uses it.
pub const COEF_SOUND: ParamSpec = ParamSpec {
    name: "coef_sound",
    default: Value::Float(10.0),
    range: Range::closed(2.0, 100.0),
    choices: None,
    unit: "1",
    doc: "Numerical sound speed over the shallow-water speed, c0 = coef_sound sqrt(g d), d the \
          still-water depth (the caller computes c0).",
};
/// Initial particle spacing dp.
pub const DP: ParamSpec = ParamSpec {
    name: "dp",
    default: Value::Float(0.01),
    range: Range::POSITIVE,
    choices: None,
    unit: "m",
    doc: "Initial particle spacing (every case sets its own; the default suits the paper's \
          0.3 m deep tank).",
};
/// Smoothing length h.
pub const H: ParamSpec = ParamSpec {
    name: "h",
    default: Value::Float(COEF_H.default_f64() * DP.default_f64()),
    range: Range::POSITIVE,
    choices: None,
    unit: "m",
    doc: "Smoothing length, the kernels' support being 2h; h / dp must lie in the range of \
          coef_h.",
};
/// Depth of the paper's tank (m), on which the default sound speed is based.
pub const PAPER_DEPTH: f64 = 0.3;
/// Numerical speed of sound c0 at rho0 (a static: its default needs a square root).
pub static C0: LazyLock<ParamSpec> = LazyLock::new(|| ParamSpec {
    name: "c0",
    default: Value::Float(COEF_SOUND.default_f64() * (GRAVITY.default_f64() * PAPER_DEPTH).sqrt()),
    range: Range::POSITIVE,
    choices: None,
    unit: "m s-1",
    doc: "Numerical speed of sound at rho0; the default is coef_sound sqrt(g d) for the \
          paper's tank, d = 0.3 m.",
});
/// Reference density rho0.
pub const RHO0: ParamSpec = ParamSpec {
    name: "rho0",
    default: Value::Float(1000.0),
    range: Range::POSITIVE,
    choices: None,
    unit: "kg m-3",
    doc: "Reference density of the Tait equation of state.",
};
/// Tait exponent gamma.
pub const GAMMA: ParamSpec = ParamSpec {
    name: "gamma",
    default: Value::Float(7.0),
    range: Range::POSITIVE,
    choices: None,
    unit: "1",
    doc: "Exponent of the Tait equation of state.",
};
/// Gravitational acceleration g.
pub const GRAVITY: ParamSpec = ParamSpec {
    name: "gravity",
    default: Value::Float(9.81),
    range: Range::NON_NEGATIVE,
    choices: None,
    unit: "m s-2",
    doc: "Gravitational acceleration, along -z.",
};
/// Artificial viscosity coefficient alpha.
pub const ALPHA: ParamSpec = ParamSpec {
    name: "alpha",
    default: Value::Float(0.01),
    range: Range::closed(0.0, 1.0),
    choices: None,
    unit: "1",
    doc: "Artificial viscosity coefficient of Monaghan (1992).",
};
/// Factor on alpha for fluid-boundary pairs.
pub const ALPHA_BOUNDARY_FACTOR: ParamSpec = ParamSpec {
    name: "alpha_boundary_factor",
    default: Value::Float(1.0),
    range: Range::closed(0.0, 10.0),
    choices: None,
    unit: "1",
    doc: "Factor on alpha for fluid-boundary pairs (DualSPHysics' ViscoBoundFactor): 1 is the \
          paper's scheme, 0 lets fluid slip along walls, bed and paddle.",
};
/// Density diffusion coefficient delta.
pub const DELTA: ParamSpec = ParamSpec {
    name: "delta",
    default: Value::Float(0.1),
    range: Range::closed(0.0, 1.0),
    choices: None,
    unit: "1",
    doc: "Density diffusion coefficient of delta-SPH (Molteni & Colagrossi 2009, with the \
          hydrostatic correction of Fourtakas et al. 2019): 0 is off, 0.1 the usual value.",
};
/// Courant number of the variable time step.
pub const CFL: ParamSpec = ParamSpec {
    name: "cfl",
    default: Value::Float(0.3),
    range: Range::closed(0.01, 1.0),
    choices: None,
    unit: "1",
    doc: "Courant number of the variable time step (the default scheme's 0.3 with the \
          leapfrog; the paper's scheme takes 0.2 with the symplectic integrator).",
};
/// Steps between Shepard density filters.
pub const SHEPARD_EVERY: ParamSpec = ParamSpec {
    name: "shepard_every",
    default: Value::Int(0),
    range: Range::integers(0, 1_000_000_000),
    choices: None,
    unit: "steps",
    doc: "Steps between Shepard density filters of the fluid; 0 turns the filter off.",
};
/// The default kernel (its name is the default of [`KERNEL`]).
pub(super) const DEFAULT_KERNEL: KernelKind = KernelKind::WendlandC2;
/// Smoothing kernel.
pub const KERNEL: ParamSpec = ParamSpec {
    name: "kernel",
    default: Value::Text(DEFAULT_KERNEL.name()),
    range: Range::ANY,
    choices: Some(&KernelKind::NAMES),
    unit: "-",
    doc: "Smoothing kernel: cubic spline (Monaghan & Lattanzio 1985) or Wendland (1995) C2.",
};
/// Boundary scheme.
pub const BOUNDARY: ParamSpec = ParamSpec {
    name: "boundary",
    default: Value::Text(BoundaryKind::Dbc.name()),
    range: Range::ANY,
    choices: Some(&BoundaryKind::NAMES),
    unit: "-",
    doc: "Boundary particles: dbc (density by continuity, Crespo et al. 2007), mdbc (density \
          from a mirrored ghost node, English et al. 2022, no-slip velocity) or mdbc_slip \
          (the same density, the wall's own velocity).",
};
/// The default integrator (its name is the default of [`INTEGRATOR`]).
pub(super) const DEFAULT_INTEGRATOR: Integrator = Integrator::Leapfrog;
/// Time integrator.
pub const INTEGRATOR: ParamSpec = ParamSpec {
    name: "integrator",
    default: Value::Text(DEFAULT_INTEGRATOR.name()),
    range: Range::ANY,
    choices: Some(&Integrator::NAMES),
    unit: "-",
    doc: "Time integrator: symplectic position Verlet (two force evaluations per step) or \
          kick-drift-kick leapfrog (one).",
};
/// Worker threads.
pub const THREADS: ParamSpec = ParamSpec {
    name: "threads",
    default: Value::Int(0),
    range: Range::integers(0, 1024),
    choices: None,
    unit: "count",
    doc: "Worker threads, 0 for all cores; results do not depend on it.",
};
/// Time-step floor.
pub const DT_FLOOR: ParamSpec = ParamSpec {
    name: "dt_floor",
    default: Value::Float(1e-9),
    range: Range::POSITIVE,
    choices: None,
    unit: "s",
    doc: "Time step below which the run stops as a blow-up.",
};
/// The density band's lower end: lowest fluid density over rho0.
pub const RHO_MIN: ParamSpec = ParamSpec {
    name: "rho_min",
    default: Value::Float(0.8),
    range: Range {
        min: Some(0.0),
        max: Some(1.0),
        ..Range::ANY
    },
    choices: None,
    unit: "1",
    doc: "Lowest fluid density of the band, as a fraction of rho0, below 1 (the band holds \
          still water's surface density rho0) and at most every initial fluid density (checked \
          when the engine is built): a fluid particle below it is removed (density_out remove) \
          or stops the run at the health check (stop).",
};
/// The density band's upper end: highest fluid density over rho0.
pub const RHO_MAX: ParamSpec = ParamSpec {
    name: "rho_max",
    default: Value::Float(1.3),
    range: Range {
        min: Some(1.0),
        ..Range::ANY
    },
    choices: None,
    unit: "1",
    doc: "Highest fluid density of the band, as a fraction of rho0, above 1 and at least every \
          initial fluid density (checked when the engine is built): a fluid particle above it is \
          removed (density_out remove) or stops the run at the health check (stop).",
};
/// Health check: largest lost fraction of the fluid.
pub const MAX_LOST_FRACTION: ParamSpec = ParamSpec {
    name: "max_lost_fraction",
    default: Value::Float(0.05),
    range: Range::closed(0.0, 1.0),
    choices: None,
    unit: "1",
    doc: "Health check: largest fraction of the fluid particles that may leave the domain.",
};
/// Time-step floor over the nominal step cfl h / c0.
pub const DT_FLOOR_FRACTION: ParamSpec = ParamSpec {
    name: "dt_floor_fraction",
    default: Value::Float(1e-3),
    range: Range::POSITIVE,
    choices: None,
    unit: "1",
    doc: "The time-step floor as a fraction of the nominal step cfl h / c0: a caller sets \
          dt_floor = dt_floor_fraction cfl h / c0.",
};
