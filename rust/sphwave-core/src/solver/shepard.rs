//! Shepard density filter (docs/formulation.md, "Density filter"; zeroth-order kernel
//! correction, Panizzo 2004, Crespo 2008; the paper's eq. 7 with its normalisation restored):
//!
//! ```text
//! rho_i <- sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij
//! ```
//!
//! over all neighbours j of fluid particle i, i itself included. Boundary densities are left
//! to the continuity equation.

use rayon::prelude::*;

use crate::kernel::Kernel;
use crate::neighbours::CellGrid;
use crate::particles::{Kind, ParticleView};

/// Writes the filtered density of each of the first `n` particles of `v` (sorted by `grid`)
/// into `out` (boundary particles keep their density).
pub fn shepard_filter<K: Kernel>(
    kernel: K,
    v: ParticleView<'_>,
    grid: &CellGrid,
    n: usize,
    out: &mut [f64],
) {
    let ParticleView {
        pos,
        rho,
        mass,
        kind,
        ..
    } = v;
    let support2 = kernel.support() * kernel.support();
    out[..n]
        .par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(k, chunk)| {
            let mut cell = grid.cell_index(k * CHUNK);
            for (i, o) in (k * CHUNK..).zip(chunk.iter_mut()) {
                cell = grid.cell_after(cell, i);
                if kind[i] != Kind::Fluid {
                    *o = rho[i];
                    continue;
                }
                let mut num = 0.0;
                let mut den = 0.0;
                for (a, b) in grid.neighbour_ranges(cell) {
                    for j in a..b {
                        let r2 = (pos[i] - pos[j]).norm_squared();
                        if r2 < support2 {
                            let w = mass[j] * kernel.w(r2.sqrt());
                            num += w;
                            den += w / rho[j];
                        }
                    }
                }
                *o = num / den;
            }
        });
}

/// Particles per parallel work item (they share the walk over the cells).
const CHUNK: usize = 256;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::CubicSpline;
    use crate::params::Domain;
    use crate::Vec2;

    fn lattice(n: usize, dp: f64) -> Vec<Vec2> {
        let mut v = Vec::new();
        for i in 0..n {
            for j in 0..n {
                v.push(Vec2::new((i as f64 + 0.5) * dp, (j as f64 + 0.5) * dp));
            }
        }
        v
    }

    fn filtered(pos: &[Vec2], rho: &[f64], dp: f64) -> Vec<f64> {
        let h = 1.3 * dp;
        let domain = Domain {
            x_min: -dp,
            x_max: 1.0,
            z_min: -dp,
            z_max: 1.0,
        };
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        let n = pos.len();
        grid.build(pos, &vec![false; n]);
        // lattice built in cell order is not guaranteed: apply the permutation
        let p: Vec<Vec2> = grid.perm.iter().map(|&k| pos[k as usize]).collect();
        let r: Vec<f64> = grid.perm.iter().map(|&k| rho[k as usize]).collect();
        let m = vec![1000.0 * dp * dp; n];
        let kind = vec![Kind::Fluid; n];
        let vel = vec![Vec2::zeros(); n];
        let view = ParticleView {
            pos: &p,
            vel: &vel,
            rho: &r,
            mass: &m,
            kind: &kind,
        };
        let mut out = vec![0.0; n];
        shepard_filter(CubicSpline::new(h), view, &grid, n, &mut out);
        let mut back = vec![0.0; n];
        for (k, &id) in grid.perm.iter().enumerate() {
            back[id as usize] = out[k];
        }
        back
    }

    #[test]
    fn constant_density_is_a_fixed_point() {
        let dp = 0.02;
        let pos = lattice(12, dp);
        let rho = vec![1012.5; pos.len()];
        for r in filtered(&pos, &rho, dp) {
            assert!((r - 1012.5).abs() < 1e-10, "{r}");
        }
    }

    #[test]
    fn filtered_density_is_a_local_weighted_mean() {
        let dp = 0.02;
        let pos = lattice(12, dp);
        let rho: Vec<f64> = (0..pos.len())
            .map(|i| 1000.0 + 20.0 * ((i * 7919) % 13) as f64 / 13.0)
            .collect();
        let out = filtered(&pos, &rho, dp);
        let (lo, hi) = (1000.0, 1020.0);
        let spread_in: f64 = rho.iter().map(|r| (r - 1010.0).powi(2)).sum();
        let spread_out: f64 = out.iter().map(|r| (r - 1010.0).powi(2)).sum();
        for r in &out {
            assert!(*r >= lo - 1e-9 && *r <= hi + 1e-9);
        }
        // smoothing reduces the noise
        assert!(spread_out < 0.5 * spread_in, "{spread_out} vs {spread_in}");
    }
}
