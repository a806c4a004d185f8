//! Variable time step (docs/formulation.md, "Time step"; Monaghan & Kos 1999, J. Waterway
//! Port Coastal Ocean Eng. 125(3), 145-154, as in DualSPHysics):
//!
//! ```text
//! dt    = CFL min(dt_f, dt_cv)
//! dt_f  = min_i sqrt(h / |f_i|)                      over fluid particles
//! dt_cv = min_i h / (c_i + max_j |h v_ij . r_ij / (r_ij^2 + eta^2)|)
//! ```
//!
//! With the laminar viscosity, the step is also kept below the viscous diffusion limit of
//! Morris, Fox & Zhu (1997), J. Comput. Phys. 136, 214-226: dt <= 0.125 h^2 / nu
//! ([`laminar_limit`]). DualSPHysics has no such term: it binds only for nu above
//! 0.125 c h / cfl (0.3 m2/s at h = 0.03 m, c = 17 m/s), never for water (1e-6 m2/s).
//!
//! Minimum is exact and associative, so the parallel reduction is thread-count independent.
//! A non-finite rate anywhere makes the result NaN, which the engine reports as a blow-up.

use rayon::prelude::*;

use crate::particles::Kind;
use crate::solver::Rates;

/// The smaller of `a` and `b`, NaN if either is: exact, associative and commutative, so a
/// reduction by it does not depend on its order.
#[inline(always)]
pub(crate) fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.min(b)
    }
}

/// The CFL step for the first `n` particles (s), the `n` of the force pass that wrote
/// `rates` (its dt_cv, [`Rates::dt_cv`], is that pass's); NaN if any rate is non-finite.
pub fn cfl_step(rates: &Rates, kind: &[Kind], h: f64, cfl: f64, n: usize) -> f64 {
    let dt_f = (0..n)
        .into_par_iter()
        .with_min_len(1024)
        .map(|i| {
            let acc = rates.acc[i].norm();
            let dt_f = if kind[i] == Kind::Fluid {
                if acc.is_finite() {
                    (h / acc).sqrt()
                } else {
                    f64::NAN
                }
            } else {
                f64::INFINITY
            };
            if rates.drho[i].is_finite() {
                dt_f
            } else {
                f64::NAN
            }
        })
        .reduce(|| f64::INFINITY, nan_min);
    cfl * nan_min(dt_f, rates.dt_cv)
}

/// `dt` (the CFL step) kept below the viscous diffusion limit 0.125 h^2 / nu of Morris et
/// al. (1997); NaN stays NaN, nu = 0 sets no limit.
pub fn laminar_limit(dt: f64, h: f64, nu: f64) -> f64 {
    let limit = 0.125 * h * h / nu;
    if dt.is_nan() || dt <= limit {
        dt
    } else {
        limit
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vec2;

    #[test]
    fn picks_the_smaller_limit() {
        let mut r = Rates::default();
        r.resize(2);
        r.acc[0] = Vec2::new(0.0, -9.81);
        let kind = [Kind::Fluid, Kind::Fixed];
        let h = 0.013;
        // sound speeds 30 m/s, mu 0 and 5 m/s: the pass's dt_cv is h / 35
        r.dt_cv = (h / 30.0f64).min(h / 35.0);
        let dt = cfl_step(&r, &kind, h, 0.2, 2);
        let expected = 0.2 * (h / 9.81f64).sqrt().min(h / 30.0).min(h / 35.0);
        assert_eq!(dt, expected);
        assert_eq!(laminar_limit(dt, h, 1e-6), dt);
        assert_eq!(laminar_limit(dt, h, 1.0), 0.125 * h * h);
        assert_eq!(laminar_limit(dt, h, 0.0), dt);
        assert!(laminar_limit(f64::NAN, h, 1.0).is_nan());
        r.acc[0].x = f64::NAN;
        assert!(cfl_step(&r, &kind, h, 0.2, 2).is_nan());
        r.acc[0].x = 0.0;
        r.dt_cv = f64::NAN;
        assert!(cfl_step(&r, &kind, h, 0.2, 2).is_nan());
    }
}
