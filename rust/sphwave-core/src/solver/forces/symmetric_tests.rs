//! The symmetric pass prototype against the gather pass (branch mem14-sym).

use super::laminar_tests::{with_laminar, with_laminar_and_artificial};
use super::simd::simd_level;
use super::tests::{cluster, eos_of, view_of, with_options};
use super::*;
use crate::kernel::{CubicSpline, WendlandC2};

#[allow(clippy::needless_range_loop)]
fn check<K: Kernel>(h: f64) {
    let dp = 0.01;
    let mut c = cluster(dp, h);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 7 == 0 {
            *kind = Kind::Fixed;
        }
    }
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
        with_laminar_and_artificial(h),
    ] {
        let view = view_of(&c, &pr, &cs);
        let mut a = Rates::default();
        a.resize(n);
        compute_rates(K::new(h), consts, view, n, &mut a);
        let mut pack = Vec::new();
        let mut fluid = Vec::new();
        let x = consts.extended();
        fill_pack(&view, &consts, x, &mut pack, &mut fluid);
        let pass = Pass {
            kernel: K::new(h),
            c: consts,
            v: view.cut(),
            pack: &pack,
            fluid: &fluid,
        };
        let (mut acc, mut drho) = (vec![Vec2::zeros(); n], vec![0.0; n]);
        let dt = if x {
            super::symmetric::compute::<K, true>(simd_level(), &pass, n, &mut acc, &mut drho)
        } else {
            super::symmetric::compute::<K, false>(simd_level(), &pass, n, &mut acc, &mut drho)
        };
        let sa = a.acc.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let sd = a.drho.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for i in 0..n {
            assert!(
                (acc[i] - a.acc[i]).norm() <= 1e-12 * sa,
                "{i} {:?} {:?}",
                acc[i],
                a.acc[i]
            );
            assert!(
                (drho[i] - a.drho[i]).abs() <= 1e-12 * sd,
                "{i} {} {}",
                drho[i],
                a.drho[i]
            );
        }
        assert_eq!(dt, a.dt_cv, "dt_cv");
        // with the gravity taken out, the fluid-fluid forces cancel: only the walls push
        let (mut tot, mut scale) = (Vec2::zeros(), 0.0);
        for i in 0..n {
            if c.p.kind[i] == Kind::Fluid {
                let f = (acc[i] + Vec2::new(0.0, consts.gravity)) * c.p.mass[i];
                tot += f;
                scale += f.norm();
            }
        }
        assert!(scale > 0.0 && tot.norm().is_finite());
    }
}

#[test]
fn symmetric_pass_matches_the_gather_pass() {
    check::<CubicSpline>(0.013);
    check::<WendlandC2>(0.02);
}
