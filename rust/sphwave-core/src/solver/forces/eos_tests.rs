//! The equation of state evaluated inside the pass ([`Eos::Tait`]) against the same law
//! given per particle ([`Eos::Given`], what the engine passed before).

use super::laminar_tests::{with_laminar, with_laminar_and_artificial};
use super::tests::{cluster, eos_of, view_of, with_options};
use super::*;
use crate::kernel::WendlandC2;

/// Same bits for every rate, and for the viscous time-step limit, whether the pass evaluates
/// the Tait law itself or is given its values.
#[test]
fn eos_in_the_pass_gives_the_same_bits() {
    let (dp, h) = (0.01, 0.013);
    let mut c = cluster(dp, h);
    for (k, kind) in c.p.kind.iter_mut().enumerate() {
        if k % 7 == 0 {
            *kind = Kind::Fixed;
        }
    }
    let (pr, cs) = eos_of(&c);
    let n = c.p.pos.len();
    let tait = Tait::new(1000.0, 7.0, 20.0);
    for consts in [
        PairConstants::plain(h, 0.1, 9.81),
        with_options(h),
        with_laminar(h),
        with_laminar_and_artificial(h),
    ] {
        let given = view_of(&c, &pr, &cs);
        let inner = ForceInputs {
            eos: Eos::Tait(tait),
            ..given
        };
        let (mut a, mut b) = (Rates::default(), Rates::default());
        a.resize(n);
        b.resize(n);
        compute_rates(WendlandC2::new(h), consts, given, &mut a);
        compute_rates(WendlandC2::new(h), consts, inner, &mut b);
        for i in 0..n {
            assert_eq!(a.acc[i].x.to_bits(), b.acc[i].x.to_bits(), "{i}");
            assert_eq!(a.acc[i].y.to_bits(), b.acc[i].y.to_bits(), "{i}");
            assert_eq!(a.drho[i].to_bits(), b.drho[i].to_bits(), "{i}");
        }
        assert!(a.dt_cv.is_finite() && a.dt_cv < h / 20.0, "{}", a.dt_cv);
        assert_eq!(a.dt_cv.to_bits(), b.dt_cv.to_bits());
    }
}
