//! The gather of the force pass: each particle collects the indices of its neighbours
//! inside the support into a stack buffer and hands them to the pair terms four at a time
//! (one neighbour per lane), then sums its lanes in a fixed order.

use super::pair_terms::{self, Own, Sums};
use super::simd::{Centre, Lane4};
use super::{Pass, RatesMut, BUF, LANES};
use crate::kernel::Kernel;
use crate::particles::Kind;
use crate::solver::timestep::nan_min;
use crate::Vec2;

/// Rates of particles `first..first + acc.len()`; returns their viscous time-step limit,
/// min_i h / (c_i + max_j |mu_ij|) (NaN if any is), in the particles' order.
#[inline(always)]
pub(super) fn rates_chunk<K: Kernel, V: Lane4, const X: bool>(
    pass: &Pass<'_, K>,
    first: usize,
    mut out: RatesMut<'_>,
) -> f64 {
    // every field cut to the length of the positions: one bounds check per neighbour index
    // then covers all of its fields (a shorter field panics here, not mid-loop)
    let pass = &Pass {
        v: pass.v.cut(),
        ..*pass
    };
    let (kernel, v) = (&pass.kernel, &pass.v);
    let support2 = kernel.support() * kernel.support();
    // particles of one cell share their candidate ranges
    let mut cell = v.grid.cell_index(first);
    let mut ranges = v.grid.neighbour_ranges(cell);
    let mut dt_cv = f64::INFINITY;
    for (k, (a, d)) in out.acc.iter_mut().zip(out.drho.iter_mut()).enumerate() {
        let i = first + k;
        let c = v.grid.cell_after(cell, i);
        if c != cell {
            cell = c;
            ranges = v.grid.neighbour_ranges(cell);
        }
        let (ai, di, mi) = particle_rates::<K, V, X>(pass, i, &ranges, support2);
        *a = ai;
        *d = di;
        if let Some(m) = out.mu_max.as_deref_mut().and_then(|m| m.get_mut(k)) {
            *m = mi;
        }
        dt_cv = nan_min(dt_cv, pass.c.h / (pass.sound::<X>(i) + mi));
    }
    dt_cv
}

/// Rates of particle `i`: compacts the indices of its neighbours inside the support (for a
/// boundary particle, its fluid neighbours only) into a stack buffer, evaluating the pair
/// terms each time the buffer fills and at the end; the tail is padded to whole lanes with
/// `i` itself, whose pair terms vanish exactly.
#[inline(always)]
fn particle_rates<K: Kernel, V: Lane4, const X: bool>(
    pass: &Pass<'_, K>,
    i: usize,
    ranges: &[(usize, usize); 3],
    support2: f64,
) -> (Vec2, f64, f64) {
    let Pass { c, v, .. } = pass;
    let fluid = v.particles.kind[i] == Kind::Fluid;
    // the particle's own fields from its record (the same bits as the arrays; its last
    // slot, the fluid flag with the laminar viscosity alone, is then not read)
    let ri = v.particles.pos[i];
    let [x, z, vx, vz, _, rho, pr, cs] = pass.pack[i].0;
    let own = Own {
        x: V::splat(x),
        z: V::splat(z),
        vx: V::splat(vx),
        vz: V::splat(vz),
        rho: V::splat(rho),
        pr: V::splat(pr),
        c: V::splat(cs),
    };
    let zero = V::splat(0.0);
    let mut s = Sums {
        ax: zero,
        az: zero,
        drho: zero,
        mu: zero,
        ddt: zero,
    };
    let centre = Centre { i, ri, support2 };
    let (pos, kind) = (v.particles.pos, v.particles.kind);
    let mut idx = [0u32; BUF];
    let mut cnt = 0usize;
    for &(a, b) in ranges {
        // four candidates at a time (a boundary particle keeps its fluid neighbours only)
        let mut j = a;
        if fluid {
            let full = a + (b - a) / 4 * 4;
            while j < full {
                if cnt + 2 * LANES > BUF {
                    flush::<K, V, X>(pass, &own, fluid, &mut idx, &mut cnt, &mut s);
                }
                let (c, used) = V::compact_quads(&centre, &pos[j..full], j, &mut idx, cnt);
                cnt = c;
                j += used;
            }
        } else {
            for (quad, kq) in pos[a..b].chunks_exact(4).zip(kind[a..b].chunks_exact(4)) {
                let Some(quad) = quad.first_chunk::<4>() else {
                    break;
                };
                if cnt + LANES > BUF {
                    flush::<K, V, X>(pass, &own, fluid, &mut idx, &mut cnt, &mut s);
                }
                cnt = V::compact4::<true>(&centre, quad, j, fluid_bits(kq, 0), &mut idx, cnt);
                j += 4;
            }
        }
        if j == b {
            continue;
        }
        // the last one to three: four candidates read, those past `b` masked off
        if let Some(quad) = pos.get(j..).and_then(<[Vec2]>::first_chunk::<4>) {
            if cnt + LANES > BUF {
                flush::<K, V, X>(pass, &own, fluid, &mut idx, &mut cnt, &mut s);
            }
            let mut allow = (1u32 << (b - j)) - 1;
            if !fluid {
                allow &= fluid_bits(kind, j);
            }
            cnt = V::compact4::<true>(&centre, quad, j, allow, &mut idx, cnt);
            continue;
        }
        // the arrays end within four candidates: one at a time
        for (j, pj) in (j..b).zip(pos[j..b].iter()) {
            if cnt == BUF {
                flush::<K, V, X>(pass, &own, fluid, &mut idx, &mut cnt, &mut s);
            }
            let dx = ri.x - pj.x;
            let dz = ri.y - pj.y;
            let r2 = dx * dx + dz * dz;
            idx[cnt & (BUF - 1)] = j as u32;
            cnt += usize::from(r2 < support2 && j != i && (fluid || kind[j] == Kind::Fluid));
        }
    }
    if cnt > 0 {
        let end = cnt.next_multiple_of(LANES);
        idx[cnt..end].fill(i as u32);
        eval_block::<K, V, X>(pass, &own, fluid, &idx[..end], &mut s);
    }
    let sum = |x: V| {
        let x = x.to_array();
        (x[0] + x[1]) + (x[2] + x[3])
    };
    let mu = s.mu.to_array();
    let mx = |a: f64, b: f64| if b > a { b } else { a };
    let mu = mx(mx(mu[0], mu[1]), mx(mu[2], mu[3]));
    if fluid {
        let drho = if X && c.diffusion.is_on() {
            sum(s.drho) + c.diffusion.coef * sum(s.ddt)
        } else {
            sum(s.drho)
        };
        (Vec2::new(sum(s.ax), sum(s.az) - c.gravity), drho, mu)
    } else {
        (Vec2::zeros(), sum(s.drho), mu)
    }
}

/// Bit k set when particle `j + k` is fluid (k < 4).
#[inline(always)]
fn fluid_bits(kind: &[Kind], j: usize) -> u32 {
    kind.iter()
        .skip(j)
        .take(4)
        .enumerate()
        .fold(0, |m, (k, &kd)| m | u32::from(kd == Kind::Fluid) << k)
}

/// Evaluates the whole lanes buffered so far and keeps the rest at the front: entry n of the
/// particle's neighbour sequence always lands in lane n % LANES, wherever flushes fall.
#[inline(always)]
fn flush<K: Kernel, V: Lane4, const X: bool>(
    pass: &Pass<'_, K>,
    own: &Own<V>,
    fluid: bool,
    idx: &mut [u32; BUF],
    cnt: &mut usize,
    s: &mut Sums<V>,
) {
    let full = *cnt / LANES * LANES;
    eval_block::<K, V, X>(pass, own, fluid, &idx[..full], s);
    idx.copy_within(full..*cnt, 0);
    *cnt -= full;
}

#[inline(always)]
fn eval_block<K: Kernel, V: Lane4, const X: bool>(
    pass: &Pass<'_, K>,
    own: &Own<V>,
    fluid: bool,
    idx: &[u32],
    s: &mut Sums<V>,
) {
    for js in idx.chunks_exact(LANES) {
        if fluid {
            pair_terms::fluid_lanes::<K, V, X>(pass, own, js, s);
        } else {
            pair_terms::boundary_lanes(pass, own, js, s);
        }
    }
}
