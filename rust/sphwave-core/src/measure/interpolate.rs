//! Kernel interpolation at arbitrary points over fluid particles (docs/formulation.md,
//! "Measurements"; Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, 543-574):
//!
//! ```text
//! fraction(x) = sum_j (m_j / rho_j) W(x - x_j)
//! f(x)        = sum_j (m_j / rho_j) f_j W(x - x_j) / fraction(x)   (Shepard-normalised)
//! ```
//!
//! `fraction` is 1 inside the water and falls to 0 across the free surface; velocity and
//! pressure are normalised so that they stay meaningful next to it (NaN where fraction = 0).

use rayon::prelude::*;

use crate::eos::Tait;
use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, ParticleView};
use crate::Vec2;

/// Interpolated fields at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Fluid fraction (-).
    pub fraction: f64,
    /// Velocity (m/s), NaN where dry.
    pub vel: Vec2,
    /// Pressure (Pa), NaN where dry.
    pub pressure: f64,
}

/// Calls `add(j, w_j)` for every fluid particle j within the support of `p`, with
/// w_j = (m_j / rho_j) W(p - x_j), in the grid's order.
#[inline(always)]
fn each_fluid_neighbour<K: Kernel>(
    kernel: &K,
    v: &ParticleView<'_>,
    grid: &CellGrid,
    p: &Vec2,
    mut add: impl FnMut(usize, f64),
) {
    let s2 = kernel.support() * kernel.support();
    for (a, b) in grid.ranges_around(p) {
        for j in a..b {
            if v.kind[j] != Kind::Fluid {
                continue;
            }
            let r2 = (p - v.pos[j]).norm_squared();
            if r2 < s2 {
                add(j, v.mass[j] / v.rho[j] * kernel.w(r2.sqrt()));
            }
        }
    }
}

/// Fluid fraction alone at `p` (the inner loop of the free-surface search).
pub fn fraction_at<K: Kernel>(kernel: &K, v: &ParticleView<'_>, grid: &CellGrid, p: &Vec2) -> f64 {
    let mut f = 0.0;
    each_fluid_neighbour(kernel, v, grid, p, |_, w| f += w);
    f
}

fn sample_at<K: Kernel>(
    kernel: &K,
    v: &ParticleView<'_>,
    eos: &Tait,
    grid: &CellGrid,
    p: &Vec2,
) -> Sample {
    let (mut f, mut vel, mut pr) = (0.0, Vec2::zeros(), 0.0);
    each_fluid_neighbour(kernel, v, grid, p, |j, w| {
        f += w;
        vel += v.vel[j] * w;
        pr += eos.pressure(v.rho[j]) * w;
    });
    if f > 0.0 {
        Sample {
            fraction: f,
            vel: vel / f,
            pressure: pr / f,
        }
    } else {
        Sample {
            fraction: 0.0,
            vel: Vec2::new(f64::NAN, f64::NAN),
            pressure: f64::NAN,
        }
    }
}

/// Interpolates at every point, in parallel (in blocks of at least 128 points: a point is
/// well under a microsecond of work, too little to hand to another thread alone).
/// `v` must be sorted by `grid`; `eos` gives the pressure.
pub fn interpolate<K: Kernel>(
    kernel: K,
    v: ParticleView<'_>,
    eos: Tait,
    grid: &CellGrid,
    points: &[Vec2],
) -> Vec<Sample> {
    points
        .par_iter()
        .with_min_len(128)
        .map(|p| sample_at(&kernel, &v, &eos, grid, p))
        .collect()
}
