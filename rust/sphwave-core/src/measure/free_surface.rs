//! Free-surface elevation at a gauge (docs/formulation.md, "Measurements"): along the
//! vertical line at x, the highest z where the fluid fraction is >= 0.5.
//!
//! The line is scanned downward from `z_max` in steps of dp/4 (finer than the kernel's
//! variation), then the crossing is refined by bisection to 1e-6 dp. An isolated particle
//! reaches a fraction of at most m/rho W(0) = 1/(0.7 pi coef_h^2) < 0.5 for coef_h >= 0.85,
//! so single spray drops do not register.

use rayon::prelude::*;

use super::interpolate::fraction_at;
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::ParticleView;
use crate::Vec2;

/// Highest z in `[z_min[g], z_max]` on the line x = `xs[g]` with fraction >= 0.5, for every
/// gauge g; NaN where the whole line is below 0.5 (a dry gauge). `v` must be sorted by
/// `grid`.
pub fn free_surface<K: Kernel>(
    kernel: K,
    v: ParticleView<'_>,
    grid: &CellGrid,
    xs: &[f64],
    z_min: &[f64],
    z_max: f64,
    dp: f64,
) -> Vec<f64> {
    xs.par_iter()
        .zip(z_min.par_iter())
        .map(|(&x, &z_lo)| surface_at(&kernel, v, grid, x, z_lo, z_max, dp))
        .collect()
}

/// [`free_surface`] at one gauge x (m), searched in `[z_lo, z_max]`, without allocating: what
/// the engine's active absorption reads every step.
pub fn surface_at<K: Kernel>(
    kernel: &K,
    v: ParticleView<'_>,
    grid: &CellGrid,
    x: f64,
    z_lo: f64,
    z_max: f64,
    dp: f64,
) -> f64 {
    let step = 0.25 * dp;
    // fluid lies inside the domain: farther than the support from it the fraction is 0, so
    // the search is clipped to the domain grown by the support (the answer is unchanged, and
    // a search asked for far outside ends at once instead of stepping for ever)
    let d = grid.domain();
    let s = kernel.support();
    let f = |z: f64| fraction_at(kernel, &v, grid, &Vec2::new(x, z));
    if f(z_max) >= 0.5 {
        return z_max;
    }
    let z_lo = z_lo.max(d.z_min - s);
    let mut hi = z_max.min(d.z_max + s);
    if x < d.x_min - s || x > d.x_max + s || hi < z_lo {
        return f64::NAN;
    }
    loop {
        let lo = (hi - step).max(z_lo);
        if f(lo) >= 0.5 {
            // bisection between lo (wet) and hi (dry)
            let (mut wet, mut dry) = (lo, hi);
            while dry - wet > 1e-6 * dp {
                let mid = 0.5 * (wet + dry);
                if mid <= wet || mid >= dry {
                    break; // no representable point left between them
                }
                if f(mid) >= 0.5 {
                    wet = mid;
                } else {
                    dry = mid;
                }
            }
            return wet;
        }
        if lo <= z_lo {
            return f64::NAN;
        }
        hi = lo;
    }
}
