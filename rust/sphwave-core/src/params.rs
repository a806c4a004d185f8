//! Every setting of the solver in one place (docs/formulation.md, "Options"): the table of
//! defaults, ranges and units ([`specs`]), the [`SolverParams`] the engine runs with, each
//! field documented "(default: ..., unit)" after rapier's `IntegrationParameters`, and the
//! [`HealthLimits`] of the checks between output intervals (docs/formulation.md, "Health
//! checks"; the density band of those checks is the engine's, [`SolverParams::rho_min`] and
//! [`SolverParams::rho_max`]). `impl Default` and `validate` read the same table, and the
//! Python binding exports it as `sphwave._core.PARAMETERS`: no default or range is written
//! anywhere else.

mod absorption;
mod density_out;
mod scheme;
mod settings;
mod spec;
#[cfg(test)]
mod tests;

use std::sync::LazyLock;

pub use absorption::{
    awas_refused, parse_awas, parse_awas_gain, parse_awas_target, AWAS, AWAS_DELAY, AWAS_DEPTH,
    AWAS_DRIFT_TIME, AWAS_GAIN, AWAS_GAUGE_DISTANCE, AWAS_MAX_DRIFT, AWAS_NAMES, AWAS_STILL_LEVEL,
    AWAS_TARGET, AWAS_TARGET_NAMES, DAMPING_STRENGTH, DAMPING_X0, DAMPING_X1,
};
pub use density_out::{DensityOut, DENSITY_OUT};
pub use scheme::{
    Scheme, SchemeSettings, Viscosity, LAMINAR_ALPHA, NU, SCHEME, SHIFTING,
    SHIFTING_SURFACE_THRESHOLD, VISCOSITY,
};
pub use settings::*;
pub use spec::{short, ParamSpec, Range, Value};

use crate::error::{Result, SphError};
use crate::kernel::KernelKind;
use crate::solver::awas::AwasSettings;
use crate::solver::damping_zone::DampingZone;
use crate::solver::mdbc::BoundaryKind;
use crate::solver::Integrator;

/// The whole table, in a fixed order: the solver's settings (with `coef_h` and `coef_sound`,
/// from which the caller computes h and c0), then the health limits.
pub fn specs() -> &'static [ParamSpec] {
    static TABLE: LazyLock<[ParamSpec; 41]> = LazyLock::new(|| {
        [
            SCHEME,
            COEF_H,
            COEF_SOUND,
            DP,
            H,
            *C0,
            RHO0,
            GAMMA,
            GRAVITY,
            ALPHA,
            ALPHA_BOUNDARY_FACTOR,
            VISCOSITY,
            NU,
            LAMINAR_ALPHA,
            DELTA,
            CFL,
            SHEPARD_EVERY,
            SHIFTING,
            SHIFTING_SURFACE_THRESHOLD,
            KERNEL,
            BOUNDARY,
            INTEGRATOR,
            DAMPING_X0,
            DAMPING_X1,
            DAMPING_STRENGTH,
            AWAS,
            AWAS_GAIN,
            AWAS_DELAY,
            AWAS_DEPTH,
            AWAS_STILL_LEVEL,
            AWAS_GAUGE_DISTANCE,
            AWAS_DRIFT_TIME,
            AWAS_MAX_DRIFT,
            AWAS_TARGET,
            THREADS,
            DT_FLOOR,
            RHO_MIN,
            RHO_MAX,
            DENSITY_OUT,
            MAX_LOST_FRACTION,
            DT_FLOOR_FRACTION,
        ]
    });
    &*TABLE
}

/// Axis-aligned box outside which particles are flagged lost (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain {
    /// Left edge x_min (m).
    pub x_min: f64,
    /// Right edge x_max (m).
    pub x_max: f64,
    /// Bottom edge z_min (m).
    pub z_min: f64,
    /// Top edge z_max (m).
    pub z_max: f64,
}

impl Domain {
    /// True when (x, z) lies inside `[x_min, x_max) x [z_min, z_max)`; false for NaN.
    #[inline]
    pub fn contains(&self, x: f64, z: f64) -> bool {
        x >= self.x_min && x < self.x_max && z >= self.z_min && z < self.z_max
    }
}

/// Solver parameters of the WCSPH loop (the ranges and defaults of [`specs`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SolverParams {
    /// Initial particle spacing dp, > 0; no default fits every case (default: 0.01, m).
    pub dp: f64,
    /// Smoothing length h, > 0, with h / dp = coef_h in [0.5, 3]; kernels have support 2h
    /// (the low_damping scheme's; the paper's is 1.3 dp) (default: 2.5 dp = 0.025, m).
    pub h: f64,
    /// Reference density rho0, > 0 (default: 1000, kg m-3).
    pub rho0: f64,
    /// Tait exponent gamma, > 0 (default: 7, 1).
    pub gamma: f64,
    /// Numerical speed of sound c0 at rho0, > 0; a caller sets coef_sound sqrt(g d), the
    /// default is that of the paper's tank, 10 sqrt(9.81 * 0.3) (default: 17.16, m s-1).
    pub c0: f64,
    /// Gravitational acceleration g, >= 0, acting along -z (default: 9.81, m s-2).
    pub gravity: f64,
    /// Monaghan (1992) artificial viscosity coefficient alpha, in [0, 1] (default: 0.01, 1).
    pub alpha: f64,
    /// Factor on alpha for fluid-boundary pairs, in [0, 10]: the viscous stress that walls,
    /// bed and paddle exert (DualSPHysics' ViscoBoundFactor); 0 lets fluid slip along them
    /// without viscous drag; 1 is the paper's scheme, every pair alike (default: 1, 1).
    pub alpha_boundary_factor: f64,
    /// Viscous term, "artificial" (Monaghan 1992, coefficient `alpha`) or "laminar" (Lo &
    /// Shao 2002, kinematic viscosity `nu`) (the paper's scheme: "artificial")
    /// (default: "laminar", -).
    pub viscosity: Viscosity,
    /// Kinematic viscosity nu of the laminar term, in [0, 1]; fluid-boundary pairs take
    /// nu alpha_boundary_factor (default: 1e-6, m2 s-1).
    pub nu: f64,
    /// Coefficient of the artificial viscosity (Monaghan 1992) added to the laminar term,
    /// in [0, 1] (viscosity "laminar" only; 0 off); fluid-boundary pairs take
    /// laminar_alpha alpha_boundary_factor (default: 0, 1).
    pub laminar_alpha: f64,
    /// Density diffusion coefficient delta, in [0, 1] (delta-SPH, Molteni & Colagrossi 2009,
    /// with Fourtakas et al. 2019's hydrostatic correction; see
    /// [`crate::solver::density_diffusion`]); 0.1 is the usual value, 0 is off
    /// (the paper's scheme: 0) (default: 0.1, 1).
    pub delta: f64,
    /// Courant number of the variable time step, in [0.01, 1] (default: 0.3, 1).
    pub cfl: f64,
    /// Apply the Shepard density filter every this many steps, an integer in [0, 1e9];
    /// 0 turns it off (the paper's scheme: 30) (default: 0, steps).
    pub shepard_every: u32,
    /// Particle shifting coefficient A, in [0, 10]; 0 is off, 2 the usual value (see
    /// [`crate::solver::shifting`]) (default: 0, 1).
    pub shifting: f64,
    /// Divergence of position below which a fluid particle is at the free surface, for the
    /// shifting, in [0, 2] (default: 1.5, 1).
    pub shifting_surface_threshold: f64,
    /// Smoothing kernel, "cubic" (cubic spline) or "wendland" (Wendland C2)
    /// (the paper's scheme: "cubic") (default: "wendland", -).
    pub kernel: KernelKind,
    /// Boundary scheme, "dbc", "mdbc" (no-slip) or "mdbc_slip"; mDBC needs each boundary
    /// particle's wall normal and distance ([`crate::solver::mdbc`]) (default: "dbc", -).
    pub boundary: BoundaryKind,
    /// Time integrator, "symplectic" (position Verlet, two force evaluations per step) or
    /// "leapfrog" (kick-drift-kick, one) (default: "leapfrog", -).
    pub integrator: Integrator,
    /// Damping zone of Altomare et al. (2017) ([`crate::solver::damping_zone`]): fluid
    /// velocities relaxed as v <- v max(0, 1 - dt beta f(x)) at the end of every step, f
    /// rising quadratically from 0 at `x0` to 1 at `x1` (m, finite); off while x0 = x1 or
    /// beta = 0 (default: off, x0 = 0 m, x1 = 0 m; strength beta in [0, 1000], 10 s-1).
    pub damping: DampingZone,
    /// Active absorption at the paddle, motion group 0 ([`crate::solver::awas`]), "off" or
    /// "on": its velocity corrected by -G (eta_measured - eta_target) from the surface
    /// read `awas_gauge_distance` h in front of its face (the face dp/2 in front of its
    /// foremost particle at rest), G by `awas_gain`, "matched" (omega / m1(kd) at the law's
    /// main component) or "shallow" (sqrt(g/d)), the reading delayed by the gauge's lead
    /// when `awas_delay` is "on" (or "off"), eta from the still-water z
    /// `awas_still_level` (m, finite), d = `awas_depth` (m, > 0), drift filters of time
    /// constant `awas_drift_time` (s, in [0.01, 1e6]), the correction's displacement limited
    /// to `awas_max_drift` (m, in [0, 10], 0: no limit); the gauge distance in [0.5, 1000];
    /// eta_target the law's progressive wave, with its near field when `awas_target` is "full"
    /// (or "progressive")
    /// (default: "off", awas_gain "matched", awas_delay "off", awas_depth 0.3 m, awas_still_level 0.3 m,
    /// awas_gauge_distance 2 1, awas_drift_time 10 s, awas_max_drift 0.1 m, awas_target "progressive").
    pub awas: AwasSettings,
    /// Box outside which particles are flagged lost; finite, with at most 2e8 cells of size
    /// 2h. Every case sets its own (default: [-1, 11] x [-1, 2], m).
    pub domain: Domain,
    /// Time-step floor, > 0: a CFL step below it stops the run as a blow-up
    /// (default: 1e-9, s).
    pub dt_floor: f64,
    /// Lowest fluid density, as a fraction of rho0, in (0, 1) (the band holds rho0): the lower
    /// edge of the engine's one density band, of the removal and of the stop alike (see
    /// `density_out`) (default: 0.8, 1).
    pub rho_min: f64,
    /// Highest fluid density, as a fraction of rho0, > 1 (so above `rho_min`): above it a
    /// fluid particle leaves the band (see `density_out`) (default: 1.3, 1).
    pub rho_max: f64,
    /// A fluid particle whose density leaves [rho_min, rho_max] rho0: "remove" takes it out
    /// of the run at the end of the step, as a particle that leaves the domain (counted in
    /// [`crate::Engine::n_lost`], logged); "stop" leaves it in, for the health check
    /// ([`crate::Engine::check_health`], with this same band) to stop the run
    /// (default: "remove", -).
    pub density_out: DensityOut,
    /// Worker threads, an integer in [0, 1024]; 0 means all cores. Results do not depend
    /// on it (default: 0, count).
    pub threads: usize,
}

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            dp: DP.default_f64(),
            h: H.default_f64(),
            rho0: RHO0.default_f64(),
            gamma: GAMMA.default_f64(),
            c0: C0.default_f64(),
            gravity: GRAVITY.default_f64(),
            alpha: ALPHA.default_f64(),
            alpha_boundary_factor: ALPHA_BOUNDARY_FACTOR.default_f64(),
            viscosity: scheme::DEFAULT_VISCOSITY,
            nu: NU.default_f64(),
            laminar_alpha: LAMINAR_ALPHA.default_f64(),
            delta: DELTA.default_f64(),
            cfl: CFL.default_f64(),
            shepard_every: SHEPARD_EVERY.default_f64() as u32,
            shifting: SHIFTING.default_f64(),
            shifting_surface_threshold: SHIFTING_SURFACE_THRESHOLD.default_f64(),
            kernel: DEFAULT_KERNEL,
            boundary: BoundaryKind::Dbc,
            integrator: DEFAULT_INTEGRATOR,
            damping: absorption::default_zone(),
            awas: absorption::default_awas(),
            domain: Domain {
                x_min: -1.0,
                x_max: 11.0,
                z_min: -1.0,
                z_max: 2.0,
            },
            dt_floor: DT_FLOOR.default_f64(),
            rho_min: RHO_MIN.default_f64(),
            rho_max: RHO_MAX.default_f64(),
            density_out: density_out::DEFAULT_DENSITY_OUT,
            threads: THREADS.default_f64() as usize,
        }
    }
}

impl SolverParams {
    /// Checks every setting against its allowed range ([`specs`]); the error names the first
    /// setting out of range and the range.
    pub fn validate(&self) -> Result<()> {
        DP.check(self.dp)?;
        H.check(self.h)?;
        // h against coef_h's bounds times dp (not h / dp against the bounds: h = 3 dp, as a
        // caller computes it, must pass even where (3 dp) / dp rounds above 3)
        let r = COEF_H.range;
        let scaled = Range {
            min: r.min.map(|lo| lo * self.dp),
            max: r.max.map(|hi| hi * self.dp),
            ..r
        };
        if !scaled.contains(self.h) {
            return Err(SphError::invalid(
                "h",
                format!(
                    "is {} dp; h / dp (coef_h) must be {}, i.e. h {} m at dp = {} m",
                    short(self.h / self.dp),
                    r.describe(),
                    scaled.interval(),
                    self.dp
                ),
            ));
        }
        RHO0.check(self.rho0)?;
        GAMMA.check(self.gamma)?;
        C0.check(self.c0)?;
        GRAVITY.check(self.gravity)?;
        ALPHA.check(self.alpha)?;
        ALPHA_BOUNDARY_FACTOR.check(self.alpha_boundary_factor)?;
        NU.check(self.nu)?;
        LAMINAR_ALPHA.check(self.laminar_alpha)?;
        DELTA.check(self.delta)?;
        CFL.check(self.cfl)?;
        SHEPARD_EVERY.check(f64::from(self.shepard_every))?;
        SHIFTING.check(self.shifting)?;
        SHIFTING_SURFACE_THRESHOLD.check(self.shifting_surface_threshold)?;
        DT_FLOOR.check(self.dt_floor)?;
        absorption::check(&self.damping)?;
        absorption::check_awas(&self.awas)?;
        let d = &self.domain;
        let all_finite = [d.x_min, d.x_max, d.z_min, d.z_max]
            .iter()
            .all(|v| v.is_finite());
        if !all_finite || d.x_max <= d.x_min || d.z_max <= d.z_min {
            return Err(SphError::invalid(
                "domain",
                format!(
                    "must be finite with x_min < x_max and z_min < z_max, got ({}, {}, {}, {})",
                    d.x_min, d.x_max, d.z_min, d.z_max
                ),
            ));
        }
        let cells = ((d.x_max - d.x_min) / (2.0 * self.h)).ceil()
            * ((d.z_max - d.z_min) / (2.0 * self.h)).ceil();
        if cells > 2.0e8 {
            return Err(SphError::invalid(
                "domain",
                format!("has {cells:.3e} cells of size 2h; at most 2e8 are allowed: shrink it"),
            ));
        }
        check_band(self.rho_min, self.rho_max)?;
        THREADS.check(self.threads as f64)?;
        Ok(())
    }

    /// Tait stiffness B = c0^2 rho0 / gamma (Pa).
    pub fn tait_b(&self) -> f64 {
        self.c0 * self.c0 * self.rho0 / self.gamma
    }
}

/// The density band [rho_min, rho_max] (fractions of rho0): rho_min in (0, 1) and rho_max
/// above 1 (their ranges), so the band holds rho0 and rho_max is above rho_min.
fn check_band(rho_min: f64, rho_max: f64) -> Result<()> {
    RHO_MIN.check(rho_min)?;
    RHO_MAX.check(rho_max)
}

/// Limits of the health checks between output intervals ([`crate::Engine::check_health`];
/// docs/formulation.md, "Health checks") other than the density band, which is the engine's
/// own ([`SolverParams::rho_min`], [`SolverParams::rho_max`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HealthLimits {
    /// Largest fraction of the fluid particles that may leave the domain, in [0, 1]
    /// (default: 0.05, 1).
    pub max_lost_fraction: f64,
    /// The time-step floor over the nominal step cfl h / c0, > 0: see
    /// [`HealthLimits::dt_floor`] (default: 0.001, 1).
    pub dt_floor_fraction: f64,
}

impl Default for HealthLimits {
    fn default() -> Self {
        HealthLimits {
            max_lost_fraction: MAX_LOST_FRACTION.default_f64(),
            dt_floor_fraction: DT_FLOOR_FRACTION.default_f64(),
        }
    }
}

impl HealthLimits {
    /// Checks every limit against its allowed range ([`specs`]).
    pub fn validate(&self) -> Result<()> {
        MAX_LOST_FRACTION.check(self.max_lost_fraction)?;
        DT_FLOOR_FRACTION.check(self.dt_floor_fraction)
    }

    /// The time-step floor (s) for `params`: dt_floor_fraction cfl h / c0 (what `simulate`
    /// passes as [`SolverParams::dt_floor`]; the flow would then be a thousand times faster
    /// than sound at the default).
    pub fn dt_floor(&self, params: &SolverParams) -> f64 {
        self.dt_floor_fraction * params.cfl * params.h / params.c0
    }
}
