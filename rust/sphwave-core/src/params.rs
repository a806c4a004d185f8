//! Every solver setting in one struct, each documented with its default and unit
//! (after rapier's `IntegrationParameters`).

use crate::error::{Result, SphError};
use crate::kernel::KernelKind;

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

/// Solver parameters of the WCSPH loop.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverParams {
    /// Initial particle spacing dp (m). No default that fits every case: 0.01.
    pub dp: f64,
    /// Smoothing length h (m); kernels have support 2h. Default 1.3 dp = 0.013.
    pub h: f64,
    /// Reference density rho0 (kg/m^3). Default 1000.
    pub rho0: f64,
    /// Tait exponent gamma (-). Default 7.
    pub gamma: f64,
    /// Numerical speed of sound c0 at rho0 (m/s). Default 20 sqrt(g 0.3 m) = 34.3.
    pub c0: f64,
    /// Gravitational acceleration g (m/s^2), acting along -z. Default 9.81.
    pub gravity: f64,
    /// Monaghan (1992) artificial viscosity coefficient alpha (-). Default 0.01.
    pub alpha: f64,
    /// Factor on alpha for fluid-boundary pairs (-), in [0, 10]: the viscous stress that
    /// walls, bed and paddle exert (DualSPHysics' ViscoBoundFactor); 0 lets fluid slip along
    /// them without viscous drag. Default 1 (the paper's scheme: every pair alike).
    pub alpha_boundary_factor: f64,
    /// Density diffusion coefficient delta (-), in [0, 1] (delta-SPH, Molteni & Colagrossi
    /// 2009, with Fourtakas et al. 2019's hydrostatic correction; see
    /// [`crate::solver::density_diffusion`]); 0.1 is the usual value. Default 0 (off).
    pub delta: f64,
    /// Courant number of the variable time step (-), in (0, 1]. Default 0.2.
    pub cfl: f64,
    /// Apply the Shepard density filter every this many steps; 0 turns it off. Default 30.
    pub shepard_every: u32,
    /// Smoothing kernel. Default cubic spline.
    pub kernel: KernelKind,
    /// Box outside which particles are flagged lost (m). Default [-1, 11] x [-1, 2].
    pub domain: Domain,
    /// Time-step floor (s): a CFL step below it stops the run as a blow-up. Default 1e-9.
    pub dt_floor: f64,
    /// Worker threads; 0 means all cores. Default 0. Results do not depend on it.
    pub threads: usize,
}

impl Default for SolverParams {
    fn default() -> Self {
        let dp = 0.01;
        SolverParams {
            dp,
            h: 1.3 * dp,
            rho0: 1000.0,
            gamma: 7.0,
            c0: 20.0 * (9.81_f64 * 0.3).sqrt(),
            gravity: 9.81,
            alpha: 0.01,
            alpha_boundary_factor: 1.0,
            delta: 0.0,
            cfl: 0.2,
            shepard_every: 30,
            kernel: KernelKind::CubicSpline,
            domain: Domain {
                x_min: -1.0,
                x_max: 11.0,
                z_min: -1.0,
                z_max: 2.0,
            },
            dt_floor: 1e-9,
            threads: 0,
        }
    }
}

fn positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SphError::invalid(
            name,
            format!("must be a finite number > 0, got {value}"),
        ))
    }
}

/// `value` must be finite and lie in the closed interval [lo, hi].
fn within(name: &str, value: f64, lo: f64, hi: f64) -> Result<()> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(SphError::invalid(
            name,
            format!("must lie in [{lo}, {hi}], got {value}"),
        ))
    }
}

impl SolverParams {
    /// Checks every setting against its allowed range.
    pub fn validate(&self) -> Result<()> {
        positive("dp", self.dp)?;
        positive("h", self.h)?;
        if self.h < 0.5 * self.dp || self.h > 4.0 * self.dp {
            return Err(SphError::invalid(
                "h",
                format!(
                    "must lie in [0.5 dp, 4 dp] = [{}, {}] m, got {}",
                    0.5 * self.dp,
                    4.0 * self.dp,
                    self.h
                ),
            ));
        }
        positive("rho0", self.rho0)?;
        positive("gamma", self.gamma)?;
        positive("c0", self.c0)?;
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return Err(SphError::invalid(
                "gravity",
                format!("must be finite and >= 0, got {}", self.gravity),
            ));
        }
        within("alpha", self.alpha, 0.0, 10.0)?;
        within(
            "alpha_boundary_factor",
            self.alpha_boundary_factor,
            0.0,
            10.0,
        )?;
        within("delta", self.delta, 0.0, 1.0)?;
        if !(self.cfl.is_finite() && self.cfl > 0.0 && self.cfl <= 1.0) {
            return Err(SphError::invalid(
                "cfl",
                format!("must lie in (0, 1], got {}", self.cfl),
            ));
        }
        positive("dt_floor", self.dt_floor)?;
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
        if self.threads > 1024 {
            return Err(SphError::invalid(
                "threads",
                format!(
                    "must lie in [0, 1024] (0 = all cores), got {}",
                    self.threads
                ),
            ));
        }
        Ok(())
    }

    /// Tait stiffness B = c0^2 rho0 / gamma (Pa).
    pub fn tait_b(&self) -> f64 {
        self.c0 * self.c0 * self.rho0 / self.gamma
    }
}
