//! The symmetric pair pass, the force pass: each pair is evaluated once, from one particle's
//! half stencil, and its reaction added to the other particle. The cell columns (strips, at
//! least the support wide) are coloured even / odd: a particle of cell (x, z) pairs with the
//! later particles of its own cell and those of cells (x + 1, z - 1), (x + 1, z), (x, z + 1)
//! and (x + 1, z + 1), so strip x writes strips x and x + 1 only. The cells are numbered
//! column by column, so a strip is one contiguous range of the sorted arrays and a particle's
//! half stencil two ranges (the rest of its cell with the cell above; the three cells of the
//! next column). All even strips run in parallel, then all odd ones, each strip serially in
//! sorted order, so that every particle's sums run in an order that does not depend on the
//! thread count. Strips, not rows: the product's tanks are long and shallow (a dozen metres
//! by a few supports deep), and two colours of a few rows each left two threads two or three
//! unequal tasks.
//!
//! A pair is (A, B) with A a fluid particle: for a fluid particle i, A = i and B = its later
//! half-stencil neighbour j (fluid or boundary); for a boundary particle i, A = its
//! half-stencil fluid neighbour j and B = i. A boundary B takes continuity only;
//! boundary-boundary pairs are skipped. The pair formulas are in `symmetric_pair`.

use rayon::prelude::*;

use super::simd::{Centre, Lane4, Simd};
use super::symmetric_pair::{gathered, hsum, own, terms, vmax, Side, Terms};
use super::{Pass, BUF, LANES};
use crate::kernel::Kernel;
use crate::particles::Kind;
use crate::Vec2;

/// The rates being summed, written through raw pointers by all the strips of one colour at
/// once: strip x writes only the particles of cell columns x and x + 1 (its own and their
/// half-stencil neighbours), so two strips of one colour, two or more columns apart, never
/// write one particle.
#[derive(Clone, Copy)]
pub(super) struct Out {
    acc: *mut Vec2,
    drho: *mut f64,
    n: usize,
}

// SAFETY: the strips that share an `Out` at one time write disjoint particles (see `Out`).
unsafe impl Send for Out {}
// SAFETY: as for `Send`.
unsafe impl Sync for Out {}

impl Out {
    /// Adds `a` and `d` to the rates of particle `j`.
    ///
    /// # Safety
    /// `j < n`, and no other thread reads or writes particle `j` meanwhile.
    #[inline(always)]
    unsafe fn add(&self, j: usize, a: Vec2, d: f64) {
        debug_assert!(j < self.n);
        // SAFETY: in bounds and exclusive (the caller's contract).
        unsafe {
            *self.acc.add(j) += a;
            *self.drho.add(j) += d;
        }
    }
}

/// Adds terms `t` of the particles `js` to their rates (momentum only where fluid).
#[inline(always)]
fn scatter<V: Lane4>(t: &Terms<V>, js: &[u32], coef: f64, out: Out) {
    let (ax, az, dr, dd) = (
        t.ax.to_array(),
        t.az.to_array(),
        t.drho.to_array(),
        t.ddt.to_array(),
    );
    // padding lanes (the particle itself) add exact zeros; boundary particles' momentum is
    // cleared at the end, their density diffusion is masked in the terms
    for k in 0..LANES {
        // SAFETY: js[k] is a half-stencil neighbour of the strip's particle (or the particle
        // itself): inside the grid, in the strip's columns (see `Out`).
        unsafe {
            out.add(
                js[k] as usize,
                Vec2::new(ax[k], az[k]),
                dr[k] + coef * dd[k],
            )
        };
    }
}

/// Rates of the pairs of strip `x` (the particles of cell column x in sorted order: cell by
/// cell upwards), added into `out`; returns max (c + mu) over the strip's pairs and its
/// particles' c. A particle of cell (x, z) pairs with its half stencil: the later particles
/// of its own cell and those of cell (x, z + 1) (one range of the column-major sort), and
/// those of cells (x + 1, z - 1), (x + 1, z) and (x + 1, z + 1) (another), all in columns x
/// and x + 1.
///
/// # Safety
/// `out` holds every particle of the grid, and no other thread reads or writes the
/// particles of columns x and x + 1 meanwhile.
#[inline(always)]
pub(super) unsafe fn strip<K: Kernel, V: Lane4, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    x: usize,
    out: Out,
) -> f64 {
    let g = pass.v.grid;
    let (ncx, ncz) = (g.ncx, g.ncz);
    let pos = pass.v.particles.pos;
    let kind = pass.v.particles.kind;
    let support2 = pass.kernel.support() * pass.kernel.support();
    let coef = if X { pass.c.diffusion.coef } else { 0.0 };
    let mut cm = V::splat(0.0);
    let mut cmax = 0.0f64;
    let mut idx = [0u32; BUF];
    // cells are numbered column by column (z fastest): (x, z) is x * ncz + z
    let cells = |x: usize, a: usize, b: usize| {
        (
            g.start[x * ncz + a] as usize,
            g.start[x * ncz + b + 1] as usize,
        )
    };
    for z in 0..ncz {
        let (a0, b0) = cells(x, z, z);
        // the rest of the own cell and the cell above: one range
        let (_, up_end) = cells(x, z, (z + 1).min(ncz - 1));
        // cells (x + 1, z - 1 ..= z + 1): one range
        let right = if x + 1 < ncx {
            cells(x + 1, z.saturating_sub(1), (z + 1).min(ncz - 1))
        } else {
            (0, 0)
        };
        for i in a0..b0 {
            let fluid = kind[i] == Kind::Fluid;
            let me = own::<K, V, X, S>(pass, i, fluid);
            let centre = Centre {
                i,
                ri: pos[i],
                support2,
            };
            let zero = V::splat(0.0);
            let mut s = Terms {
                ax: zero,
                az: zero,
                drho: zero,
                ddt: zero,
            };
            let mut cnt = 0usize;
            let mut w = Work {
                s: &mut s,
                cm: &mut cm,
                out,
            };
            for (ra, rb) in [(i + 1, up_end), right] {
                let mut j = ra;
                if rb <= ra {
                    continue;
                }
                let full = ra + (rb - ra) / 4 * 4;
                if fluid {
                    while j < full {
                        if cnt + 2 * LANES > BUF {
                            flush::<K, V, X, S>(
                                pass, i, fluid, &me, &mut idx, &mut cnt, false, &mut w, coef,
                            );
                        }
                        let (c, used) = V::compact_quads(&centre, &pos[j..full], j, &mut idx, cnt);
                        cnt = c;
                        j += used;
                    }
                } else {
                    while j < full {
                        if cnt + LANES > BUF {
                            flush::<K, V, X, S>(
                                pass, i, fluid, &me, &mut idx, &mut cnt, false, &mut w, coef,
                            );
                        }
                        let Some(quad) = pos[j..].first_chunk::<4>() else {
                            break;
                        };
                        let allow = fluid_bits(kind, j);
                        cnt = V::compact4::<false>(&centre, quad, j, allow, &mut idx, cnt);
                        j += 4;
                    }
                }
                if j == rb {
                    continue;
                }
                if let Some(quad) = pos.get(j..).and_then(<[Vec2]>::first_chunk::<4>) {
                    if cnt + LANES > BUF {
                        flush::<K, V, X, S>(
                            pass, i, fluid, &me, &mut idx, &mut cnt, false, &mut w, coef,
                        );
                    }
                    let mut allow = (1u32 << (rb - j)) - 1;
                    if !fluid {
                        allow &= fluid_bits(kind, j);
                    }
                    cnt = V::compact4::<false>(&centre, quad, j, allow, &mut idx, cnt);
                    continue;
                }
                for (j, pj) in (j..rb).zip(pos[j..rb].iter()) {
                    if cnt == BUF {
                        flush::<K, V, X, S>(
                            pass, i, fluid, &me, &mut idx, &mut cnt, false, &mut w, coef,
                        );
                    }
                    let r2 = (pos[i] - pj).norm_squared();
                    idx[cnt] = j as u32;
                    cnt += usize::from(r2 < support2 && (fluid || kind[j] == Kind::Fluid));
                }
            }
            if cnt > 0 {
                flush::<K, V, X, S>(pass, i, fluid, &me, &mut idx, &mut cnt, true, &mut w, coef);
            }
            let (a, d) = if fluid {
                (
                    Vec2::new(hsum(s.ax), hsum(s.az) - pass.c.gravity),
                    hsum(s.drho) + coef * hsum(s.ddt),
                )
            } else {
                (Vec2::zeros(), hsum(s.drho))
            };
            // SAFETY: i is the strip's own particle (see `Out`).
            unsafe { out.add(i, a, d) };
            let ci = me.c.to_array()[0];
            cmax = if ci.is_nan() || cmax.is_nan() {
                f64::NAN
            } else {
                cmax.max(ci)
            };
        }
    }
    let cm = cm.to_array();
    let m = cm.iter().fold(cmax, |a, &b| if b > a { b } else { a });
    if cmax.is_nan() {
        f64::NAN
    } else {
        m
    }
}

/// What a particle's blocks write: its lane sums, the strip's max (c + mu) lanes and the
/// rates.
struct Work<'a, V> {
    s: &'a mut Terms<V>,
    cm: &'a mut V,
    out: Out,
}

/// Evaluates the whole blocks of four buffered (all, padded with `i`, when `all`) and keeps
/// the rest at the front.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn flush<K: Kernel, V: Lane4, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    i: usize,
    fluid: bool,
    me: &Side<V>,
    idx: &mut [u32; BUF],
    cnt: &mut usize,
    all: bool,
    w: &mut Work<'_, V>,
    coef: f64,
) {
    let full = if all {
        let end = cnt.next_multiple_of(LANES);
        idx[*cnt..end].fill(i as u32);
        end
    } else {
        *cnt / LANES * LANES
    };
    for js in idx[..full].chunks_exact(LANES) {
        let other = gathered::<K, V, X, S>(pass, js);
        if fluid {
            let (ta, tb, ca, cb) = terms::<K, V, X, S>(pass, me, &other);
            let s = &mut *w.s;
            s.ax = s.ax + ta.ax;
            s.az = s.az + ta.az;
            s.drho = s.drho + ta.drho;
            s.ddt = s.ddt + ta.ddt;
            *w.cm = vmax(vmax(*w.cm, ca), cb);
            scatter(&tb, js, coef, w.out);
        } else {
            let (ta, tb, ca, cb) = terms::<K, V, X, S>(pass, &other, me);
            w.s.drho = w.s.drho + tb.drho;
            *w.cm = vmax(vmax(*w.cm, ca), cb);
            scatter(&ta, js, coef, w.out);
        }
    }
    if all {
        *cnt = 0;
    } else {
        idx.copy_within(full..*cnt, 0);
        *cnt -= full;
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

/// The symmetric pass over the first `n_active` particles (all the grid holds) into `acc`
/// and `drho`; returns the viscous time-step limit. The even cell columns (strips) run in
/// parallel, then the odd ones, each strip serially.
pub(super) fn compute<K: Kernel, const X: bool, const S: bool>(
    level: Simd,
    pass: &Pass<'_, K>,
    n_active: usize,
    acc: &mut [Vec2],
    drho: &mut [f64],
) -> f64 {
    let g = pass.v.grid;
    assert!(
        n_active == g.n_inside() && acc.len() >= n_active && drho.len() >= n_active,
        "the symmetric pass runs over every particle the grid holds"
    );
    acc[..n_active]
        .par_iter_mut()
        .for_each(|a| *a = Vec2::zeros());
    drho[..n_active].par_iter_mut().for_each(|d| *d = 0.0);
    let out = Out {
        acc: acc.as_mut_ptr(),
        drho: drho.as_mut_ptr(),
        n: n_active,
    };
    let ncx = g.ncx;
    let nan_max = |a: f64, b: f64| {
        if a.is_nan() || b.is_nan() {
            f64::NAN
        } else {
            a.max(b)
        }
    };
    let mut cmax = 0.0f64;
    for colour in [0usize, 1] {
        // strips colour, colour + 2, ...: two columns apart, they write disjoint particles
        let m = (0..(ncx + 1 - colour) / 2)
            .into_par_iter()
            .map(|k| strip_on::<K, X, S>(level, pass, colour + 2 * k, out))
            .reduce(|| 0.0, nan_max);
        cmax = nan_max(cmax, m);
    }
    // boundary particles take continuity only: the reactions added to their momentum cleared
    let kind = pass.v.particles.kind;
    acc[..n_active]
        .par_iter_mut()
        .zip(kind[..n_active].par_iter())
        .with_min_len(4096)
        .for_each(|(a, k)| {
            if *k != Kind::Fluid {
                *a = Vec2::zeros();
            }
        });
    pass.c.h / cmax
}

fn strip_on<K: Kernel, const X: bool, const S: bool>(
    level: Simd,
    pass: &Pass<'_, K>,
    x: usize,
    out: Out,
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if level != Simd::Baseline {
        // SAFETY: the CPU supports AVX2 (checked at run time by `simd_level`); `compute`
        // runs strips two columns apart at once (see `Out`).
        return unsafe { super::avx2::sym_strip::<K, X, S>(pass, x, out) };
    }
    let _ = level;
    // SAFETY: `compute` runs strips two columns apart at once (see `Out`).
    unsafe { self::strip::<K, crate::lanes::F4, X, S>(pass, x, out) }
}
