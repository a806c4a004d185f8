//! The pair formulas of the force pass, the only home of its arithmetic: both sides' terms
//! of one pair, four pairs at a time (one per lane): continuity, momentum with the artificial
//! viscosity or the laminar one, the viscous time-step term and the density diffusion
//! summand (docs/formulation.md, "Continuity", "Momentum", "Artificial viscosity", "Density
//! diffusion", "Time step"; Monaghan 1992; Lo & Shao 2002; Molteni & Colagrossi 2009). The
//! symmetric pass (`symmetric`) evaluates each pair once and adds side B's terms to the
//! other particle; `reference` is the independent scalar form the tests compare against.

use super::simd::Lane4;
use super::Pass;
use crate::kernel::Kernel;
use crate::lanes::Lanes;

/// One side of a pair, lane-wise; `fl` 1 for fluid, 0 for boundary; (`sx`, `sz`) its
/// [`super::ForceInputs::slip`] (zero unless the pass is built with it, `S`).
#[derive(Clone, Copy)]
pub(super) struct Side<V> {
    pub(super) x: V,
    pub(super) z: V,
    pub(super) vx: V,
    pub(super) vz: V,
    pub(super) m: V,
    pub(super) rho: V,
    pub(super) pr: V,
    pub(super) c: V,
    pub(super) fl: V,
    pub(super) sx: V,
    pub(super) sz: V,
}

/// Lane-wise rates one side gets from its pairs.
#[derive(Clone, Copy)]
pub(super) struct Terms<V> {
    pub(super) ax: V,
    pub(super) az: V,
    pub(super) drho: V,
    pub(super) ddt: V,
}

#[inline(always)]
pub(super) fn own<K, V: Lane4, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    i: usize,
    fluid: bool,
) -> Side<V> {
    let [x, z, vx, vz, m, rho, pr, c] = pass.pack[i].0;
    let c = if X && pass.c.laminar_only() {
        pass.v.eos.sound(i, rho)
    } else {
        c
    };
    let s = if S {
        pass.v.slip[i]
    } else {
        crate::Vec2::zeros()
    };
    Side {
        x: V::splat(x),
        z: V::splat(z),
        vx: V::splat(vx),
        vz: V::splat(vz),
        m: V::splat(m),
        rho: V::splat(rho),
        pr: V::splat(pr),
        c: V::splat(c),
        fl: V::splat(f64::from(u8::from(fluid))),
        sx: V::splat(s.x),
        sz: V::splat(s.y),
    }
}

#[inline(always)]
pub(super) fn gathered<K, V: Lane4, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    js: &[u32],
) -> Side<V> {
    let [x, z, vx, vz, m, rho, pr, c] = V::gather(pass.pack, js);
    let (c, fl) = if !X {
        // the paper's terms tell no fluid from boundary
        (c, V::splat(0.0))
    } else if pass.c.laminar_only() {
        // the record's last slot is the fluid flag: the sound speed from the density
        let rs = rho.to_array();
        (V::from_fn(|k| pass.v.eos.sound(js[k] as usize, rs[k])), c)
    } else {
        let fluid = &pass.fluid[..pass.pack.len()];
        (c, V::from_fn(|k| fluid[js[k] as usize]))
    };
    let (sx, sz) = if S {
        let slip = &pass.v.slip[..pass.pack.len()];
        (
            V::from_fn(|k| slip[js[k] as usize].x),
            V::from_fn(|k| slip[js[k] as usize].y),
        )
    } else {
        (V::splat(0.0), V::splat(0.0))
    };
    Side {
        x,
        z,
        vx,
        vz,
        m,
        rho,
        pr,
        c,
        fl,
        sx,
        sz,
    }
}

/// The terms of A (fluid) and B (fluid or boundary: `b.fl` 1 or 0, read with the options
/// only), and (c_A + mu, c_B + mu) for the viscous time-step limit.
///
/// One division per pair: with r_c = max(r, h), e = r^2 + eta^2 and s = rho_A + rho_B,
/// inv = 1 / (r_c e s) gives 1/r = e s inv (needed for r >= h only), mu = h v.r / e =
/// h v.r r_c s inv and Pi = -alpha cbar mu / rhobar = -alpha (c_A + c_B) h v.r r_c inv.
/// With the options (`X`), alpha is alpha_b for a boundary B, and the density diffusion
/// summand uses V = 2 m / s = 2 m r_c e inv (fluid pairs only: both sides masked by the
/// fluid flags); the laminar viscosity (options only) replaces Pi by the Lo & Shao (2002)
/// term 4 nu_AB m f r^2 / (s e) v_AB, with 1 / (s e) = r_c inv and nu_AB nu_b for a
/// boundary B, and keeps Pi when the constants carry an artificial coefficient beside it
/// (`laminar_alpha`). B's terms are A's with the masses swapped and the sign of the
/// momentum (and the diffusion) flipped: each pair's reaction is exactly opposite. A
/// boundary B takes only its continuity term (its momentum is cleared by the pass). With a
/// slip (`S`, with the options only; mDBC no-slip) the records carry B's viscous velocity
/// and continuity reads v_A - v_B + s_B (A is fluid: s_A = 0), the wall's velocity.
#[inline(always)]
pub(super) fn terms<K: Kernel, V: Lane4, const X: bool, const S: bool>(
    pass: &Pass<'_, K>,
    a: &Side<V>,
    b: &Side<V>,
) -> (Terms<V>, Terms<V>, V, V) {
    let c = &pass.c;
    let zero = V::splat(0.0);
    let h = V::splat(c.h);
    let dx = a.x - b.x;
    let dz = a.z - b.z;
    let r2 = dx * dx + dz * dz;
    let r = r2.sqrt();
    let r_c = h.lt_select(r, r, h);
    let e = r2 + V::splat(c.eta2);
    let (dvx, dvz) = (a.vx - b.vx, a.vz - b.vz);
    let vdotr = dvx * dx + dvz * dz;
    let rsum = a.rho + b.rho;
    let inv = V::splat(1.0) / (r_c * e * rsum);
    let f = pass.kernel.grad_factor_lanes(r, e * rsum * inv);
    let vf = if S {
        (vdotr + (b.sx * dx + b.sz * dz)) * f
    } else {
        vdotr * f
    };
    let hv = h * vdotr;
    let mu = (hv * (r_c * rsum * inv)).abs();
    let mut ta = Terms {
        ax: zero,
        az: zero,
        drho: b.m * vf,
        ddt: zero,
    };
    let mut tb = Terms {
        ax: zero,
        az: zero,
        drho: a.m * vf,
        ddt: zero,
    };
    let coef = if X {
        let d = &c.diffusion;
        if d.is_on() {
            let grad = V::splat(d.grad_a) + V::splat(d.grad_b) * rsum;
            let dynamic = (b.rho - a.rho) - grad * dz;
            let k = dynamic * f * (V::splat(2.0) * (r_c * e * inv));
            ta.ddt = b.fl * b.m * k;
            tb.ddt = a.fl * (zero - a.m * k) * b.fl;
        }
        if c.laminar {
            let nu = V::splat(c.nu_boundary) + b.fl * V::splat(c.nu - c.nu_boundary);
            let lam = V::splat(4.0) * nu * f * r2 * (r_c * inv);
            let (la, lb) = (b.m * lam, a.m * lam);
            ta.ax = la * dvx;
            ta.az = la * dvz;
            tb.ax = zero - lb * dvx;
            tb.az = zero - lb * dvz;
        }
        if c.laminar_only() {
            zero
        } else {
            V::splat(-c.alpha_boundary) - b.fl * V::splat(c.alpha - c.alpha_boundary)
        }
    } else {
        V::splat(-c.alpha)
    };
    let visc = if X && c.laminar_only() {
        zero
    } else {
        let raw = coef * (a.c + b.c) * hv * (r_c * inv);
        vdotr.lt_select(zero, raw, zero)
    };
    let x = (a.pr + b.pr + visc) * f;
    let (sa, sb) = (b.m * x, a.m * x);
    ta.ax = ta.ax - sa * dx;
    ta.az = ta.az - sa * dz;
    tb.ax = tb.ax + sb * dx;
    tb.az = tb.az + sb * dz;
    (ta, tb, a.c + mu, b.c + mu)
}

/// The lanes' sum in a fixed order.
#[inline(always)]
pub(super) fn hsum<V: Lane4>(x: V) -> f64 {
    let x = x.to_array();
    (x[0] + x[1]) + (x[2] + x[3])
}

/// Lane-wise max: `b` where `a < b`, else `a` (a NaN in `b` is left out, as `f64::max` of
/// the scalar reference leaves it out).
#[inline(always)]
pub(super) fn vmax<V: Lanes>(a: V, b: V) -> V {
    a.lt_select(b, b, a)
}
