//! Tests of the particle shifting: a disordered lattice becomes more uniform, a flat free
//! surface stays flat, the shift stays within its cap and needs motion.

use super::*;
use crate::kernel::CubicSpline;
use crate::params::Domain;

/// A fluid block of `nx` x `nz` particles at spacing dp, jittered by `jitter` dp (the top
/// row only along x), moving at 1 m/s along x; density rho0, mass rho0 dp^2.
struct Block {
    pos: Vec<Vec2>,
    vel: Vec<Vec2>,
    rho: Vec<f64>,
    mass: Vec<f64>,
    kind: Vec<Kind>,
    dp: f64,
    nz: usize,
}

fn block(nx: usize, nz: usize, dp: f64, jitter: f64) -> Block {
    let mut seed = 4242u64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut pos = Vec::new();
    for i in 0..nx {
        for j in 0..nz {
            let dz = if j + 1 == nz { 0.0 } else { jitter * rnd() };
            pos.push(Vec2::new(
                (i as f64 + jitter * rnd()) * dp,
                (j as f64 + dz) * dp,
            ));
        }
    }
    let n = pos.len();
    Block {
        pos,
        vel: vec![Vec2::new(1.0, 0.0); n],
        rho: vec![1000.0; n],
        mass: vec![1000.0 * dp * dp; n],
        kind: vec![Kind::Fluid; n],
        dp,
        nz,
    }
}

impl Block {
    /// `steps` shifting passes (the grid rebuilt and the particles sorted before each) with
    /// coefficient 2, dt = 0.05 dp / |v| and surface threshold `tau`.
    fn shift(&mut self, steps: usize, tau: f64) {
        let (dp, h) = (self.dp, 1.3 * self.dp);
        let n = self.pos.len();
        let domain = Domain {
            x_min: -5.0 * dp,
            x_max: 100.0 * dp,
            z_min: -5.0 * dp,
            z_max: 100.0 * dp,
        };
        let mut grid = CellGrid::new(&domain, 2.0 * h);
        let mut buf = ShiftBuffers::new(n);
        let c = ShiftConstants {
            coef: 2.0,
            threshold: tau,
            h,
            dp,
            dt: 0.05 * dp,
        };
        for _ in 0..steps {
            grid.build(&self.pos, &vec![false; n]);
            let perm = grid.perm.clone();
            self.pos = perm.iter().map(|&k| self.pos[k as usize]).collect();
            let s = ShiftState {
                pos: &mut self.pos,
                vel: &self.vel,
                rho: &self.rho,
                mass: &self.mass,
                kind: &self.kind,
            };
            shift_particles(CubicSpline::new(h), &c, s, &grid, n, &mut buf);
        }
    }

    /// The spread (standard deviation over mean) of the nearest-neighbour distances of
    /// the particles more than 3 dp inside the block.
    fn spread(&self) -> f64 {
        let dp = self.dp;
        let (xmax, zmax) = self
            .pos
            .iter()
            .fold((0.0f64, 0.0f64), |(a, b), p| (a.max(p.x), b.max(p.y)));
        let inner: Vec<f64> = self
            .pos
            .iter()
            .filter(|p| p.x > 3.0 * dp && p.y > 3.0 * dp && p.x < xmax - 3.0 * dp)
            .filter(|p| p.y < zmax - 3.0 * dp)
            .map(|p| {
                self.pos
                    .iter()
                    .map(|q| (p - q).norm())
                    .filter(|&d| d > 0.0)
                    .fold(f64::INFINITY, f64::min)
            })
            .collect();
        let mean = inner.iter().sum::<f64>() / inner.len() as f64;
        let var = inner.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / inner.len() as f64;
        var.sqrt() / mean
    }

    /// The root mean square of h |grad C| over the particles more than 3 dp inside the block
    /// (0 on a perfect lattice), by a double loop.
    fn grad_c_rms(&self) -> f64 {
        let (dp, h) = (self.dp, 1.3 * self.dp);
        let k = CubicSpline::new(h);
        let (xmax, zmax) = self
            .pos
            .iter()
            .fold((0.0f64, 0.0f64), |(a, b), p| (a.max(p.x), b.max(p.y)));
        let inner: Vec<f64> = self
            .pos
            .iter()
            .filter(|p| p.x > 3.0 * dp && p.y > 3.0 * dp && p.x < xmax - 3.0 * dp)
            .filter(|p| p.y < zmax - 3.0 * dp)
            .map(|p| {
                let g: Vec2 = self
                    .pos
                    .iter()
                    .map(|q| p - q)
                    .filter(|r| r.norm() < 2.0 * h)
                    .map(|r| r * (dp * dp * k.grad_factor(r.norm())))
                    .sum();
                (g * h).norm_squared()
            })
            .collect();
        (inner.iter().sum::<f64>() / inner.len() as f64).sqrt()
    }

    /// The top row's heights (m) more than 4 dp from the block's sides (its corners are
    /// not a flat surface): the particles initially in it are those with z above
    /// (nz - 1.5) dp.
    fn top(&self) -> Vec<f64> {
        let (cut, dp) = ((self.nz as f64 - 1.5) * self.dp, self.dp);
        let xmax = self.pos.iter().fold(0.0f64, |a, p| a.max(p.x));
        self.pos
            .iter()
            .filter(|p| p.y > cut && p.x > 4.0 * dp && p.x < xmax - 4.0 * dp)
            .map(|p| p.y)
            .collect()
    }
}

/// A jittered lattice becomes more uniform: the root mean square of grad C, which the
/// shifting diffuses away, falls by more than two thirds, and the spread of the
/// nearest-neighbour distances by more than a third (an amorphous arrangement, not the
/// lattice, is what it tends to).
#[test]
fn shifting_makes_a_disordered_lattice_uniform() {
    let mut b = block(20, 20, 0.01, 0.4);
    let (spread, grad) = (b.spread(), b.grad_c_rms());
    b.shift(100, 1.5);
    let (spread_after, grad_after) = (b.spread(), b.grad_c_rms());
    assert!(spread > 0.1 && grad > 0.01, "{spread} {grad}");
    assert!(grad_after < grad / 3.0, "grad C {grad} -> {grad_after}");
    assert!(
        spread_after < 0.65 * spread,
        "spread {spread} -> {spread_after}"
    );
}

/// A flat free surface stays flat: its particles move along it, not out through it (by less
/// than 0.02 dp over 40 passes), while without the surface treatment they rise.
#[test]
fn flat_surface_stays_flat() {
    let dp = 0.01;
    let z_top = 11.0 * dp;
    let mut b = block(30, 12, dp, 0.3);
    let before = b.top().len();
    b.shift(40, 1.5);
    let top = b.top();
    assert!(
        before > 15 && top.len() >= before - 1,
        "the top row keeps its particles"
    );
    let worst = top.iter().map(|z| (z - z_top).abs()).fold(0.0, f64::max);
    assert!(worst < 0.02 * dp, "the surface moved {} dp", worst / dp);
    let mut plain = block(30, 12, dp, 0.3);
    plain.shift(40, 0.0);
    let rise = plain.top().iter().map(|z| z - z_top).fold(0.0, f64::max);
    assert!(
        rise > 0.1 * dp,
        "without the treatment it rises {} dp",
        rise / dp
    );
}

/// Each shift is capped at 0.1 dp and vanishes for particles at rest.
#[test]
fn shift_is_capped_and_needs_motion() {
    let mut b = block(12, 12, 0.01, 0.4);
    let start = b.pos.clone();
    b.vel.iter_mut().for_each(|v| *v = Vec2::zeros());
    b.shift(1, 1.5);
    let moved_at_rest = b
        .pos
        .iter()
        .map(|p| {
            start
                .iter()
                .map(|q| (p - q).norm())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    assert_eq!(moved_at_rest, 0.0, "particles at rest do not shift");
    let start = b.pos.clone();
    b.vel.iter_mut().for_each(|v| *v = Vec2::new(1e3, 0.0));
    b.shift(1, 1.5);
    let mut moved = 0.0f64;
    for p in &b.pos {
        let d = start
            .iter()
            .map(|q| (p - q).norm())
            .fold(f64::INFINITY, f64::min);
        moved = moved.max(d);
    }
    assert!(
        moved > 0.05 * b.dp && moved <= 0.1 * b.dp * (1.0 + 1e-12),
        "{moved}"
    );
}
