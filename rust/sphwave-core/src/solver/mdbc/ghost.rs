//! The ghost-node pass of one boundary particle: its fluid neighbours compacted into a small
//! stack buffer, the sums of the module doc's system over them four at a time, and the
//! solution. Written once over [`Quad`] (four f64 lanes): the plain build on [`F4`] and the
//! AVX2 build of `super::avx2` give the same bits (see [`crate::lanes`]).
//!
//! Order of the sums: the neighbours in sorted order (the three column ranges of
//! [`CellGrid::ranges_around`] one after the other), the k-th of them summed into lane
//! k mod 4, the lanes combined as (l0 + l1) + (l2 + l3). It depends only on the sorted
//! particles: bit-identical for any thread count and either build.

use super::{Walls, DET_MIN};
use crate::kernel::Kernel;
use crate::lanes::{Lanes, F4};
use crate::neighbours::CellGrid;
use crate::particles::{Kind, ParticleView};
use crate::Vec2;

/// Neighbour indices buffered per flush of the compaction (a multiple of 4).
pub(super) const BUF: usize = 64;

/// The sums of the module doc's system at one ghost node: A (row-major), sum m [W, Gx, Gz],
/// sum V vx [W, Gx, Gz], sum V vz [W, Gx, Gz], and the number of fluid neighbours in the
/// support.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Sums {
    pub(super) a: [f64; 9],
    pub(super) m: [f64; 3],
    pub(super) u: [f64; 3],
    pub(super) w: [f64; 3],
    pub(super) count: usize,
}

/// Four lanes that load from the particle arrays and compact neighbour indices.
pub(super) trait Quad: Lanes {
    /// Lanes from a function of the lane index.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// The four lanes.
    fn to_array(self) -> [f64; 4];
    /// Lanes from an array.
    fn load(a: &[f64; 4]) -> Self;
    /// The x and z of the points `p[js[k]]`, one per lane.
    #[inline(always)]
    fn load_xz(p: &[Vec2], js: &[u32; 4]) -> (Self, Self) {
        let r = [0, 1, 2, 3].map(|k| p[js[k] as usize]);
        (Self::from_fn(|k| r[k].x), Self::from_fn(|k| r[k].y))
    }
    /// Appends to `idx[cnt..]` the indices `j0 + k` of the four candidates `quad[k]` within
    /// the support of the ghost node `g` (squared distance below `s2`) whose bit k of
    /// `fluid` is set, in order; returns the new count. Panics unless `cnt + 4 <= BUF`.
    #[inline(always)]
    fn compact4(
        g: Vec2,
        s2: f64,
        quad: &[Vec2; 4],
        j0: usize,
        fluid: u32,
        idx: &mut [u32; BUF],
        cnt: usize,
    ) -> usize {
        let out = &mut idx[cnt..cnt + 4];
        let mut n = 0;
        for (k, p) in quad.iter().enumerate() {
            let (dx, dz) = (p.x - g.x, p.y - g.y);
            out[n & 3] = (j0 + k) as u32;
            n += usize::from(dx * dx + dz * dz < s2 && (fluid >> k) & 1 == 1);
        }
        cnt + n
    }
}

impl Quad for F4 {
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        F4::from_fn(f)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        self.0
    }
    #[inline(always)]
    fn load(a: &[f64; 4]) -> Self {
        F4(*a)
    }
}

/// Bit k set when `kind[k]` is fluid (code 0; the others are 1 and 2): each byte's low
/// bit or'ed with its next one, the four low bits gathered by one multiplication.
#[inline(always)]
pub(super) fn fluid_bits(kind: &[Kind; 4]) -> u32 {
    let x = u32::from_le_bytes([kind[0] as u8, kind[1] as u8, kind[2] as u8, kind[3] as u8]);
    let solid = (x | x >> 1) & 0x0101_0101;
    !(solid.wrapping_mul(0x0102_0408) >> 24) & 15
}

/// The sums in lanes (lane k: the neighbours k, k + 4, ... of the compacted sequence).
struct Acc<V> {
    a: [V; 9],
    m: [V; 3],
    u: [V; 3],
    w: [V; 3],
}

impl<V: Quad> Acc<V> {
    /// Adds the pair terms of the fluid neighbours `js` of the ghost node `g` (the velocity
    /// sums only if `NS`, no-slip), only those of the lanes where `keep` is 1 (elsewhere
    /// their mass, hence V_j, is multiplied by zero).
    #[inline(always)]
    fn add<K: Kernel, const NS: bool>(
        &mut self,
        kernel: &K,
        v: &ParticleView<'_>,
        g: Vec2,
        js: &[u32; 4],
        keep: V,
    ) {
        let (x, z) = V::load_xz(v.pos, js);
        let (vx, vz) = V::load_xz(v.vel, js);
        let mass = V::from_fn(|k| v.mass[js[k] as usize]);
        let mass = mass * keep;
        let rho = V::from_fn(|k| v.rho[js[k] as usize]);
        let (gx, gz) = (V::splat(g.x), V::splat(g.y));
        let (dx, dz) = (x - gx, z - gz);
        let (wk, f) = kernel.w_grad_lanes((dx * dx + dz * dz).sqrt());
        // W and G = grad_g W = (r_g - r_j) (1/r) dW/dr
        let row = [wk, (gx - x) * f, (gz - z) * f];
        let vol = mass / rho;
        for (k, &e) in row.iter().enumerate() {
            let ve = vol * e;
            self.a[3 * k] = self.a[3 * k] + ve;
            self.a[3 * k + 1] = self.a[3 * k + 1] + ve * dx;
            self.a[3 * k + 2] = self.a[3 * k + 2] + ve * dz;
            self.m[k] = self.m[k] + mass * e;
            if NS {
                self.u[k] = self.u[k] + ve * vx;
                self.w[k] = self.w[k] + ve * vz;
            }
        }
    }
}

/// The weights of the lanes of a quad with 0, 1, 2, 3 and 4 neighbours in it.
const KEEP: [[f64; 4]; 5] = [
    [0.0; 4],
    [1.0, 0.0, 0.0, 0.0],
    [1.0, 1.0, 0.0, 0.0],
    [1.0, 1.0, 1.0, 0.0],
    [1.0; 4],
];

/// The lanes' sum, in a fixed order.
#[inline(always)]
fn hsum<V: Quad>(x: V) -> f64 {
    let l = x.to_array();
    (l[0] + l[1]) + (l[2] + l[3])
}

/// The sums over the fluid neighbours of the ghost node `g` (the particles of `v` sorted by
/// `grid`).
#[inline(always)]
pub(super) fn sums<K: Kernel, V: Quad, const NS: bool>(
    kernel: &K,
    v: &ParticleView<'_>,
    grid: &CellGrid,
    g: Vec2,
) -> Sums {
    // every field as long as the positions, visibly: one bounds check per index and quad
    let v = &v.cut();
    let s2 = kernel.support() * kernel.support();
    let zero = V::splat(0.0);
    let mut acc = Acc {
        a: [zero; 9],
        m: [zero; 3],
        u: [zero; 3],
        w: [zero; 3],
    };
    let ranges = grid.ranges_around(&g);
    let (mut r, mut j) = (0, ranges[0].0);
    let mut idx = [0u32; BUF];
    let (mut cnt, mut count) = (0usize, 0usize);
    loop {
        // compact until the buffer is full or the candidates run out
        while r < 3 {
            let hi = ranges[r].1;
            while j + 4 <= hi && cnt + 4 <= BUF {
                let (q, kq) = (&v.pos[j..j + 4], &v.kind[j..j + 4]);
                if let (Some(q), Some(kq)) = (q.first_chunk::<4>(), kq.first_chunk::<4>()) {
                    cnt = V::compact4(g, s2, q, j, fluid_bits(kq), &mut idx, cnt);
                }
                j += 4;
            }
            while j < hi && cnt < BUF {
                let (p, t) = (v.pos[j], v.kind[j]);
                let (dx, dz) = (p.x - g.x, p.y - g.y);
                idx[cnt] = j as u32;
                cnt += usize::from(dx * dx + dz * dz < s2 && t == Kind::Fluid);
                j += 1;
            }
            if j < hi {
                break;
            }
            r += 1;
            j = if r < 3 { ranges[r].0 } else { 0 };
        }
        let done = r == 3;
        // whole quads; at the end the last one too, padded with the first neighbour
        let full = if done { (cnt + 3) & !3 } else { cnt & !3 };
        let first = idx[0];
        idx[cnt..full].fill(first);
        for (q, js) in idx[..full].chunks_exact(4).enumerate() {
            if let Some(js) = js.first_chunk::<4>() {
                let keep = V::load(&KEEP[(cnt - 4 * q).min(4)]);
                acc.add::<K, NS>(kernel, v, g, js, keep);
            }
        }
        if done {
            count += cnt;
            break;
        }
        count += full;
        idx.copy_within(full..cnt, 0);
        cnt -= full;
    }
    // (plain loops: array::map is not always inlined, and would leave the AVX2 build)
    let mut s = Sums {
        count,
        ..Sums::default()
    };
    for k in 0..9 {
        s.a[k] = hsum(acc.a[k]);
    }
    for k in 0..3 {
        (s.m[k], s.u[k], s.w[k]) = (hsum(acc.m[k]), hsum(acc.u[k]), hsum(acc.w[k]));
    }
    s
}

/// The ghost-node values of boundary particle `b`: (rho_b, v_b).
#[inline(always)]
pub(super) fn ghost<K: Kernel, V: Quad, const NS: bool>(
    kernel: &K,
    v: &ParticleView<'_>,
    walls: &Walls<'_>,
    grid: &CellGrid,
    b: usize,
) -> (f64, Vec2) {
    let (rb, vw) = (v.pos[b], v.vel[b]);
    let rg = rb + walls.normal[b] * (2.0 * walls.dist[b]);
    solve(&sums::<K, V, NS>(kernel, v, grid, rg), rb, rg, vw, walls)
}

/// The cofactors c of A's first column (row-major `a`) and det A = sum_k a[3k] c[k]: row 0
/// of A^-1 is c / det.
#[inline(always)]
pub(super) fn first_column_cofactors(a: &[f64; 9]) -> ([f64; 3], f64) {
    let c0 = a[4] * a[8] - a[5] * a[7];
    let c1 = a[2] * a[7] - a[1] * a[8];
    let c2 = a[1] * a[5] - a[2] * a[4];
    ([c0, c1, c2], a[0] * c0 + a[3] * c1 + a[6] * c2)
}

/// (rho_b, v_b) from the sums `s` at the ghost node `rg` of the boundary particle at `rb`
/// whose wall moves at `vw`: the first-order solution, or the Shepard fallback, or rho0
/// with no fluid neighbour (the module doc).
pub(super) fn solve(s: &Sums, rb: Vec2, rg: Vec2, vw: Vec2, walls: &Walls<'_>) -> (f64, Vec2) {
    if s.count == 0 {
        return (walls.rho0, vw);
    }
    let (a, m, u, w) = (&s.a, s.m, s.u, s.w);
    let ([c0, c1, c2], det) = first_column_cofactors(a);
    let (rho_b, vg) = if det.abs() >= DET_MIN {
        let inv = 1.0 / det;
        // rows 1 and 2 of A^-1 (the gradient) from the remaining cofactors
        let r1 = [
            a[5] * a[6] - a[3] * a[8],
            a[0] * a[8] - a[2] * a[6],
            a[2] * a[3] - a[0] * a[5],
        ];
        let r2 = [
            a[3] * a[7] - a[4] * a[6],
            a[1] * a[6] - a[0] * a[7],
            a[0] * a[4] - a[1] * a[3],
        ];
        let dot = |r: [f64; 3], b: [f64; 3]| (r[0] * b[0] + r[1] * b[1]) + r[2] * b[2];
        let row0 = [c0, c1, c2];
        let rho_g = dot(row0, m) * inv;
        let grad = Vec2::new(dot(r1, m) * inv, dot(r2, m) * inv);
        let vg = Vec2::new(dot(row0, u) * inv, dot(row0, w) * inv);
        (rho_g + (rb - rg).dot(&grad), vg)
    } else {
        // Shepard: sum m W / sum V W, and the velocity normalised alike; the density
        // extrapolated to r_b with the hydrostatic gradient
        let inv = 1.0 / a[0];
        let rho_g = m[0] * inv;
        let c = walls.tait.sound_speed(rho_g);
        let drho_dz = -rho_g * walls.gravity / (c * c);
        (
            rho_g + (rb.y - rg.y) * drho_dz,
            Vec2::new(u[0] * inv, w[0] * inv),
        )
    };
    let vb = if walls.no_slip { vw * 2.0 - vg } else { vw };
    (rho_b.max(walls.rho0), vb)
}
