//! Density diffusion, "delta-SPH" (docs/formulation.md, "Density diffusion"; Molteni &
//! Colagrossi 2009), with the hydrostatic correction of Fourtakas et al. (2019): an option (off by default) that damps the
//! particle-scale density noise of weakly compressible SPH in place of the Shepard filter.
//!
//! For a fluid particle i, summed over its fluid neighbours j (boundary pairs are left out,
//! as in Fourtakas et al.'s scheme and DualSPHysics' "DDT type 2"):
//!
//! ```text
//! D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j
//! psi_ij = 2 (rho_ji - rho_ji^H) (r_j - r_i) / |r_i - r_j|^2,   rho_ji = rho_j - rho_i
//! rho_ji^H = G_ij (z_i - z_j)                                  (the hydrostatic part)
//! ```
//!
//! so that still water in hydrostatic balance has no diffusion at all (Molteni & Colagrossi's
//! uncorrected term diffuses the hydrostatic density gradient and makes the water creep).
//! With grad_i W_ij = F_ij (r_i - r_j) (F = W'(r)/r < 0), psi_ij . grad_i W_ij is
//! -2 (rho_ji - rho_ji^H) F_ij. sphwave's discrete choices, both exact for still water:
//!
//! - V_j = 2 m_j / (rho_i + rho_j), the pair's mean volume (instead of m_j / rho_j): the pair
//!   term is then antisymmetric, so sum_i m_i D_i = 0 exactly (the diffusion moves density
//!   between particles and never creates it), and it needs no division beyond the one the
//!   force pass already makes;
//! - G_ij = (rho g / c^2) at the pair's mean density rhobar, the local hydrostatic gradient
//!   d rho / d(-z) of the Tait fluid, linearised: G = (rho0 g / c0^2) (1 + (2 - gamma)
//!   (rhobar / rho0 - 1)). Fourtakas et al. use rho0 g / c0^2 (its value at the surface),
//!   which is about (gamma - 2) g d / c0^2 = 5 % off at the bed with c0 = 10 sqrt(g d).
//!
//! delta = 0.1 is the usual value (Molteni & Colagrossi 2009; DualSPHysics' default).

/// The constants of the density diffusion term (all zero when it is off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DensityDiffusion {
    /// -2 delta h c0 (m^2/s): the factor of sum_j (rho_ji - rho_ji^H) F_ij V_j in D_i.
    pub coef: f64,
    /// G_ij = `grad_a` + `grad_b` (rho_i + rho_j): the constant part (kg/m^4) ...
    pub grad_a: f64,
    /// ... and the slope (1/m) of the linearised hydrostatic density gradient.
    pub grad_b: f64,
}

impl DensityDiffusion {
    /// The term off: D_i = 0.
    pub const OFF: DensityDiffusion = DensityDiffusion {
        coef: 0.0,
        grad_a: 0.0,
        grad_b: 0.0,
    };

    /// The term with coefficient `delta` (-) for smoothing length `h` (m), sound speed `c0`
    /// (m/s), reference density `rho0` (kg/m^3), Tait exponent `gamma` (-) and `gravity`
    /// (m/s^2, along -z).
    pub fn new(delta: f64, h: f64, c0: f64, rho0: f64, gamma: f64, gravity: f64) -> Self {
        if delta == 0.0 {
            return Self::OFF;
        }
        let g0 = rho0 * gravity / (c0 * c0);
        DensityDiffusion {
            coef: -2.0 * delta * h * c0,
            // g0 (1 + (2 - gamma) (rsum / (2 rho0) - 1))
            grad_a: g0 * (gamma - 1.0),
            grad_b: g0 * (2.0 - gamma) / (2.0 * rho0),
        }
    }

    /// Whether the term is on.
    #[inline(always)]
    pub fn is_on(&self) -> bool {
        self.coef != 0.0
    }

    /// The summand of fluid pair (i, j) before the factor [`Self::coef`]:
    /// (rho_j - rho_i - G_ij (z_i - z_j)) F_ij 2 m_j / (rho_i + rho_j), with `dz` = z_i - z_j
    /// (m), `f` = F_ij (1/m^4 in 2D) and `m_j` (kg/m). The plain form the vectorised pass is
    /// tested against.
    #[inline(always)]
    pub fn pair(&self, rho_i: f64, rho_j: f64, dz: f64, f: f64, m_j: f64) -> f64 {
        let rsum = rho_i + rho_j;
        let dynamic = (rho_j - rho_i) - (self.grad_a + self.grad_b * rsum) * dz;
        dynamic * f * (2.0 * m_j / rsum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eos::Tait;

    /// G_ij is the Tait fluid's hydrostatic gradient rho g / c^2 at the mean density, to
    /// second order in (rho - rho0) / rho0.
    #[test]
    fn gradient_is_the_local_hydrostatic_one() {
        let (rho0, gamma, g, c0) = (1000.0, 7.0, 9.81, 17.0);
        let d = DensityDiffusion::new(0.1, 0.013, c0, rho0, gamma, g);
        let tait = Tait::new(rho0, gamma, c0);
        for rho in [1000.0, 1002.0, 1005.0, 1010.0] {
            let c = tait.sound_speed(rho);
            let exact = rho * g / (c * c);
            let lin = d.grad_a + d.grad_b * 2.0 * rho;
            let x = (rho - rho0) / rho0;
            assert!(
                (lin - exact).abs() <= (30.0 * x * x + 1e-12) * exact,
                "{rho}: {lin} vs {exact}"
            );
        }
    }

    /// A hydrostatic pair (densities differing by G dz) gives no diffusion; a denser
    /// neighbour at the same height feeds density in (F < 0); the term is antisymmetric
    /// with equal masses.
    #[test]
    fn still_water_gives_nothing_and_excess_density_flows_down_its_gradient() {
        let d = DensityDiffusion::new(0.1, 0.013, 17.0, 1000.0, 7.0, 9.81);
        let (rho_i, dz) = (1003.0, 0.01);
        // hydrostatic: rho_j - rho_i = G(rhobar) dz, solved by fixed point
        let mut rho_j = rho_i;
        for _ in 0..50 {
            rho_j = rho_i + (d.grad_a + d.grad_b * (rho_i + rho_j)) * dz;
        }
        assert!(d.pair(rho_i, rho_j, dz, -1.0e6, 0.1).abs() < 1e-9);
        let f = -1.0e6;
        assert!(d.coef * d.pair(1000.0, 1001.0, 0.0, f, 0.1) > 0.0);
        let ij = d.pair(1000.0, 1001.0, 0.002, f, 0.1);
        let ji = d.pair(1001.0, 1000.0, -0.002, f, 0.1);
        assert!((ij + ji).abs() <= 1e-12 * ij.abs());
        assert_eq!(
            DensityDiffusion::new(0.0, 0.013, 17.0, 1000.0, 7.0, 9.81),
            DensityDiffusion::OFF
        );
    }
}
