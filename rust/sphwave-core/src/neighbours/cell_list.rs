//! Cell-linked list (docs/formulation.md, "Neighbour search"; Monaghan & Lattanzio 1985;
//! Dominguez et al. 2011 for the sorted layout).
//!
//! The domain is cut into square cells of side >= the kernel support 2h, numbered column by
//! column (z fastest: cell (x, z) is x * ncz + z). A stable counting sort puts particles in
//! cell order, so that the particles of three neighbouring cells of a column form one
//! contiguous range: a particle gathers from three ranges (columns x-1, x, x+1), and a strip
//! of columns is one contiguous range (the symmetric force pass's unit of work). Column by
//! column, not row by row: the product's tanks are long and shallow. Particles outside the
//! domain go to one extra cell at the end and are never visited. The sort is a pure function of the positions and the previous order,
//! so results do not depend on the thread count.

use rayon::prelude::*;

use crate::params::Domain;
use crate::Vec2;

/// Geometry of the grid: the domain cut into `ncx x ncz` cells of side >= the support.
#[derive(Debug, Clone, Copy)]
struct Lattice {
    domain: Domain,
    inv_dx: f64,
    inv_dz: f64,
    ncx: usize,
    ncz: usize,
}

impl Lattice {
    /// Cell index of a point inside the domain, or `ncx * ncz` outside it (or NaN).
    #[inline]
    fn cell_of(&self, p: &Vec2) -> u32 {
        if !self.domain.contains(p.x, p.y) {
            return (self.ncx * self.ncz) as u32;
        }
        let cx = (((p.x - self.domain.x_min) * self.inv_dx) as usize).min(self.ncx - 1);
        let cz = (((p.y - self.domain.z_min) * self.inv_dz) as usize).min(self.ncz - 1);
        (cx * self.ncz + cz) as u32
    }
}

/// The grid and the cell ranges of the current sort.
#[derive(Debug, Clone)]
pub struct CellGrid {
    lat: Lattice,
    /// Cells along x.
    pub ncx: usize,
    /// Cells along z.
    pub ncz: usize,
    /// `start[c]..start[c + 1]` are the particles of cell c, for c in 0..=ncx*ncz (the last
    /// one holds the particles outside the domain). A sorted particle's cell is found from
    /// these ([`CellGrid::cell_index`], [`CellGrid::cell_after`]): none is stored per particle.
    pub start: Vec<u32>,
    counts: Vec<u32>,
    /// Sorting permutation: new index k holds old particle `perm[k]`.
    pub perm: Vec<u32>,
}

impl CellGrid {
    /// A grid over `domain` with cells of side at least `support` (m).
    pub fn new(domain: &Domain, support: f64) -> Self {
        let ncx = (((domain.x_max - domain.x_min) / support).floor() as usize).max(1);
        let ncz = (((domain.z_max - domain.z_min) / support).floor() as usize).max(1);
        // cells are at least `support` wide: each axis is split into whole cells
        let ncells = ncx * ncz;
        CellGrid {
            lat: Lattice {
                domain: *domain,
                inv_dx: ncx as f64 / (domain.x_max - domain.x_min),
                inv_dz: ncz as f64 / (domain.z_max - domain.z_min),
                ncx,
                ncz,
            },
            ncx,
            ncz,
            start: vec![0; ncells + 2],
            counts: vec![0; ncells + 1],
            perm: Vec::new(),
        }
    }

    /// The domain the grid covers.
    pub fn domain(&self) -> Domain {
        self.lat.domain
    }

    /// Bytes held by the grid's buffers (sum of `Vec` capacities).
    pub fn memory_bytes(&self) -> usize {
        self.memory_breakdown().iter().map(|(_, b)| b).sum()
    }

    /// [`CellGrid::memory_bytes`] buffer by buffer: (name, bytes).
    pub fn memory_breakdown(&self) -> [(&'static str, usize); 3] {
        [
            ("grid.start", 4 * self.start.capacity()),
            ("grid.counts", 4 * self.counts.capacity()),
            ("grid.perm", 4 * self.perm.capacity()),
        ]
    }

    /// Number of cells inside the domain (the "outside" cell excluded).
    pub fn n_cells(&self) -> usize {
        self.ncx * self.ncz
    }

    /// Cell index of a point, or `n_cells()` when outside the domain (or NaN).
    #[inline]
    pub fn cell_of(&self, p: &Vec2) -> u32 {
        self.lat.cell_of(p)
    }

    /// Number of particles in cells inside the domain (they come first after a sort).
    pub fn n_inside(&self) -> usize {
        self.start[self.n_cells()] as usize
    }

    /// The cell of sorted particle `i` (`n_cells()` for the particles outside), by bisection
    /// of the cell starts.
    pub fn cell_index(&self, i: usize) -> u32 {
        let cells = &self.start[..=self.n_cells()];
        (cells.partition_point(|&s| s as usize <= i).max(1) - 1) as u32
    }

    /// The cell of sorted particle `i`, from the cell `c` of a particle sorted before it (or
    /// of `i` itself): steps over the empty cells between.
    #[inline(always)]
    pub fn cell_after(&self, c: u32, i: usize) -> u32 {
        let mut c = c as usize;
        while c < self.n_cells() && self.start[c + 1] as usize <= i {
            c += 1;
        }
        c as u32
    }

    /// [`CellGrid::build_with`], with a scratch buffer of its own (allocated for the call).
    pub fn build(&mut self, pos: &[Vec2], exclude: &[bool]) {
        self.build_with(pos, exclude, &mut Vec::new());
    }

    /// Computes each particle's cell (particles flagged in `exclude` go outside) into
    /// `cells` (a scratch; it grows to the particle count once) and the stable counting-sort
    /// permutation into `perm`; fills `start`. Does not move data: apply `perm` to every
    /// field with [`permute`].
    pub fn build_with(&mut self, pos: &[Vec2], exclude: &[bool], cells: &mut Vec<u32>) {
        let n = pos.len();
        let outside = self.n_cells() as u32;
        cells.resize(n, 0);
        self.perm.resize(n, 0);
        let lat = self.lat;
        cells
            .par_iter_mut()
            .zip(pos.par_iter())
            .zip(exclude.par_iter())
            .with_min_len(4096)
            .for_each(|((c, p), &ex)| *c = if ex { outside } else { lat.cell_of(p) });
        self.counts.iter_mut().for_each(|c| *c = 0);
        for &c in cells.iter() {
            self.counts[c as usize] += 1;
        }
        let mut acc = 0u32;
        for (s, &c) in self.start.iter_mut().zip(self.counts.iter()) {
            *s = acc;
            acc += c;
        }
        let last = self.start.len() - 1;
        self.start[last] = acc;
        // scatter: reuse counts as running offsets
        for (k, s) in self.counts.iter_mut().enumerate() {
            *s = self.start[k];
        }
        for (i, &c) in cells.iter().enumerate() {
            let slot = &mut self.counts[c as usize];
            self.perm[*slot as usize] = i as u32;
            *slot += 1;
        }
    }

    /// The three contiguous particle ranges (columns x-1, x, x+1, each three cells tall) that
    /// hold every particle within one cell of cell `c`. Empty ranges for columns off the grid.
    #[inline]
    pub fn neighbour_ranges(&self, c: u32) -> [(usize, usize); 3] {
        let c = c as usize;
        let cx = c / self.ncz;
        let cz = c % self.ncz;
        let lo = cz.saturating_sub(1);
        let hi = (cz + 1).min(self.ncz - 1);
        let mut out = [(0usize, 0usize); 3];
        for (k, dx) in [-1i64, 0, 1].iter().enumerate() {
            let col = cx as i64 + dx;
            if col >= 0 && (col as usize) < self.ncx {
                let base = col as usize * self.ncz;
                out[k] = (
                    self.start[base + lo] as usize,
                    self.start[base + hi + 1] as usize,
                );
            }
        }
        out
    }

    /// Ranges around an arbitrary point (for interpolation); empty when outside the grid
    /// by more than one cell.
    #[inline]
    pub fn ranges_around(&self, p: &Vec2) -> [(usize, usize); 3] {
        let d = &self.lat.domain;
        let fx = ((p.x - d.x_min) * self.lat.inv_dx).floor();
        let fz = ((p.y - d.z_min) * self.lat.inv_dz).floor();
        let mut out = [(0usize, 0usize); 3];
        if !(fx.is_finite() && fz.is_finite()) {
            return out;
        }
        let (ncx, ncz) = (self.ncx as f64, self.ncz as f64);
        if fx < -1.0 || fz < -1.0 || fx > ncx || fz > ncz {
            return out;
        }
        let lo = (fz - 1.0).max(0.0) as usize;
        let hi = (fz + 1.0).min(ncz - 1.0);
        if hi < lo as f64 {
            return out;
        }
        let hi = hi as usize;
        for (k, dx) in [-1.0, 0.0, 1.0].iter().enumerate() {
            let col = fx + dx;
            if col >= 0.0 && col < ncx {
                let base = col as usize * self.ncz;
                out[k] = (
                    self.start[base + lo] as usize,
                    self.start[base + hi + 1] as usize,
                );
            }
        }
        out
    }
}

/// Reorders `field` by `perm` (`new[k] = old[perm[k]]`) using `scratch` of the same length,
/// in parallel; no allocation once `scratch` has grown to size.
pub fn permute<T: Copy + Send + Sync>(field: &mut Vec<T>, scratch: &mut Vec<T>, perm: &[u32]) {
    if scratch.len() != field.len() {
        scratch.clear();
        scratch.extend_from_slice(field);
    }
    scratch
        .par_iter_mut()
        .zip(perm.par_iter())
        .for_each(|(s, &k)| *s = field[k as usize]);
    std::mem::swap(field, scratch);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    /// Tiny deterministic generator (xorshift) so the test needs no crate.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn pairs_by_grid(pos: &[Vec2], domain: &Domain, radius: f64) -> BTreeSet<(u32, u32)> {
        let mut grid = CellGrid::new(domain, radius);
        let exclude = vec![false; pos.len()];
        grid.build(pos, &exclude);
        let mut sorted = pos.to_vec();
        let mut scratch = Vec::new();
        permute(&mut sorted, &mut scratch, &grid.perm);
        let mut out = BTreeSet::new();
        for i in 0..grid.n_inside() {
            for (a, b) in grid.neighbour_ranges(grid.cell_index(i)) {
                for j in a..b {
                    if i != j && (sorted[i] - sorted[j]).norm_squared() < radius * radius {
                        out.insert((grid.perm[i], grid.perm[j]));
                    }
                }
            }
        }
        out
    }

    fn pairs_brute(pos: &[Vec2], domain: &Domain, radius: f64) -> BTreeSet<(u32, u32)> {
        let mut out = BTreeSet::new();
        for i in 0..pos.len() {
            for j in 0..pos.len() {
                let inside = |p: &Vec2| domain.contains(p.x, p.y);
                if i != j
                    && inside(&pos[i])
                    && inside(&pos[j])
                    && (pos[i] - pos[j]).norm_squared() < radius * radius
                {
                    out.insert((i as u32, j as u32));
                }
            }
        }
        out
    }

    #[test]
    fn matches_brute_force_on_random_sets() {
        let domain = Domain {
            x_min: -0.3,
            x_max: 1.0,
            z_min: 0.0,
            z_max: 0.7,
        };
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for (trial, radius) in [0.05, 0.1, 0.13, 0.7].iter().enumerate() {
            let mut pos = Vec::new();
            // random points, some outside the domain
            for _ in 0..600 {
                pos.push(Vec2::new(-0.5 + 1.8 * rng.next(), -0.2 + 1.1 * rng.next()));
            }
            // points exactly on cell edges and on the domain's edges
            let grid = CellGrid::new(&domain, *radius);
            let (cx, cz) = (1.0 / grid.lat.inv_dx, 1.0 / grid.lat.inv_dz);
            for k in 0..=grid.ncx {
                for m in 0..=grid.ncz {
                    pos.push(Vec2::new(
                        domain.x_min + k as f64 * cx,
                        domain.z_min + m as f64 * cz,
                    ));
                }
            }
            pos.push(Vec2::new(domain.x_max, 0.3));
            pos.push(Vec2::new(0.2, domain.z_max));
            pos.push(Vec2::new(f64::NAN, 0.3));
            let a = pairs_by_grid(&pos, &domain, *radius);
            let b = pairs_brute(&pos, &domain, *radius);
            assert!(!b.is_empty(), "trial {trial} has no pairs");
            assert_eq!(a, b, "trial {trial}, radius {radius}");
        }
    }

    #[test]
    fn sort_is_stable_and_outside_goes_last() {
        let domain = Domain {
            x_min: 0.0,
            x_max: 1.0,
            z_min: 0.0,
            z_max: 1.0,
        };
        let pos = vec![
            Vec2::new(0.9, 0.9),
            Vec2::new(2.0, 0.5),
            Vec2::new(0.1, 0.1),
            Vec2::new(0.15, 0.12),
        ];
        let mut grid = CellGrid::new(&domain, 0.25);
        grid.build(&pos, &[false, false, false, true]);
        assert_eq!(grid.perm, vec![2, 0, 1, 3]);
        assert_eq!(grid.n_inside(), 2);
        // cells 0 and 15 of 16 (empty ones between), then the outside cell
        let cells = [0, 15, 16, 16];
        for (i, &c) in cells.iter().enumerate() {
            assert_eq!(grid.cell_index(i), c, "particle {i}");
            assert_eq!(grid.cell_after(0, i), c, "particle {i}");
        }
    }
}
