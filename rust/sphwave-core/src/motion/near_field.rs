//! The piston's near field: the evanescent modes of linear wave-maker theory (Havelock 1929,
//! Phil. Mag. 8, 569-576; Dean & Dalrymple 1991, Water Wave Mechanics for Engineers and
//! Scientists, ch. 6; docs/formulation.md, "Wave makers"), the part of the surface next to a
//! piston that active absorption's target may include (setting `awas_target`).
//!
//! A piston moving as X = a sin(omega t + phi) in depth d imposes u(0, z, t) = a omega
//! cos(omega t + phi), uniform in z. With s = z + d (0 at the bed, d at the still surface),
//! the depth profiles cosh(k s) of the progressive wave (omega^2 = g k tanh kd) and
//! cos(k_n s) of the evanescent modes (omega^2 = -g k_n tan(k_n d), n = 1, 2, ...) are
//! orthogonal on [0, d], and 1 = c_0 cosh(k s) + sum_n c_n cos(k_n s) with
//!
//! ```text
//! c_0 = 4 sinh kd / (2 kd + sinh 2kd),      c_n = 4 sin(k_n d) / (2 k_n d + sin 2 k_n d)
//! ```
//!
//! (each the profile's integral over its square's). The velocity field is
//! u = a omega [c_0 cosh(k s) cos(omega t + phi - k x) + sum_n c_n cos(k_n s) e^(-k_n x)
//! cos(omega t + phi)], and the kinematic surface condition d eta / dt = w(z = 0) = -d/dx of
//! the depth-integrated u gives the surface, mode by mode:
//!
//! ```text
//! eta_0 = a m1(kd) cos(omega t + phi - k x),   m1 = c_0 sinh kd = 4 sinh^2 kd / (2 kd + sinh 2kd)
//! eta_n = a m_n e^(-k_n x) sin(omega t + phi), m_n = c_n sin(k_n d) = 4 sin^2(k_n d) / (2 k_n d + sin 2 k_n d)
//! ```
//!
//! The progressive wave is in phase with the paddle's velocity at the face, the evanescent
//! modes with its displacement (in quadrature), each m_n > 0: the water stands up in front of
//! the face while the paddle is forward. k_n d lies in ((n - 1/2) pi, n pi), where
//! y tan y = -omega^2 d / g has exactly one root ([`evanescent_depth`]); m_n falls as n^-3
//! and e^(-k_n x) by at least e^(-pi x / (2 d)) from one mode to the next, so a gauge x > 0 in
//! front of the face sums them to [`NEAR_FIELD_TOLERANCE`] ([`near_field_gain`]). The
//! progressive term's one home is [`crate::solver::awas::piston_transfer`].

use std::f64::consts::{FRAC_PI_2, PI};

/// Relative accuracy of [`near_field_gain`]'s sum: the modes are summed until a bound on the
/// rest is below this times the first mode's term (1e-8; m_1 e^(-k_1 x) is itself at most
/// a few % of m1 at a gauge a few dp in front of the face).
pub const NEAR_FIELD_TOLERANCE: f64 = 1e-8;

/// At most this many modes are summed (reached only for a gauge within about 1e-4 d of the
/// face, whose sum is then short of the tolerance).
pub const MAX_MODES: usize = 100_000;

/// y_n = k_n d (1) of the n-th evanescent mode (n >= 1) for nu = omega^2 d / g > 0: the root
/// of y tan y = -nu in ((n - 1/2) pi, n pi), by bisection on t = y - n pi in (-pi/2, 0),
/// where (n pi + t) tan t + nu rises from -inf to nu (its derivative tan t + y sec^2 t > 0
/// for y > 1/2), to the last bit.
pub fn evanescent_depth(nu: f64, n: usize) -> f64 {
    let base = n as f64 * PI;
    let f = |t: f64| (base + t) * t.tan() + nu;
    let (mut lo, mut hi) = (-FRAC_PI_2, 0.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    base + 0.5 * (lo + hi)
}

/// c_n = 4 sin y / (2 y + sin 2y) (1), y = k_n d: the n-th evanescent mode's part of a
/// uniform velocity profile, u = ... + c_n cos(k_n (z + d)) at the face.
pub fn evanescent_profile(y: f64) -> f64 {
    4.0 * y.sin() / (2.0 * y + (2.0 * y).sin())
}

/// m_n = c_n sin y = 4 sin^2 y / (2 y + sin 2y) (1), y = k_n d: the n-th evanescent mode's
/// surface elevation at the face per stroke amplitude, in phase with the displacement.
pub fn evanescent_transfer(y: f64) -> f64 {
    evanescent_profile(y) * y.sin()
}

/// sum_n m_n e^(-k_n x) (1): the near field's surface elevation x (m, > 0) in front of the
/// face of a piston moving at omega (rad/s, > 0) in depth d (m, > 0) under gravity g
/// (m s-2, > 0), per unit of its displacement and in phase with it. Summed until the bound
/// term_n q / (1 - q), q = e^(-pi x / (2 d)), on the remaining modes (each at most the last
/// term times q^j: m_n falls and k_n d gains more than pi/2 per mode) is below
/// [`NEAR_FIELD_TOLERANCE`] times the first term, or [`MAX_MODES`] modes. 0 for any
/// argument outside those ranges.
pub fn near_field_gain(omega: f64, depth: f64, gravity: f64, x: f64) -> f64 {
    let ok = |v: f64| v.is_finite() && v > 0.0;
    if !(ok(omega) && ok(depth) && ok(gravity) && ok(x)) {
        return 0.0;
    }
    let nu = omega * omega * depth / gravity;
    let q = (-FRAC_PI_2 * x / depth).exp();
    let tail = q / (1.0 - q);
    let mut sum = 0.0;
    let mut first = 0.0;
    for n in 1..=MAX_MODES {
        let y = evanescent_depth(nu, n);
        let term = evanescent_transfer(y) * (-y * x / depth).exp();
        sum += term;
        if n == 1 {
            first = term;
        }
        if term * tail <= NEAR_FIELD_TOLERANCE * first {
            break;
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::awas::piston_transfer;

    /// c_0 = 4 sinh kd / (2 kd + sinh 2kd) (1): the progressive wave's part of a uniform
    /// velocity profile, u = c_0 cosh(k (z + d)) + ... at the face; written out here, apart
    /// from [`piston_transfer`] (m1 = c_0 sinh kd), so that the tests check one against the
    /// other.
    fn progressive_profile(kd: f64) -> f64 {
        4.0 * kd.sinh() / (2.0 * kd + (2.0 * kd).sinh())
    }

    /// The benches' wave: T = 1 s in d = 0.2 m, g = 9.81 (kd = 1.0378).
    const D: f64 = 0.2;
    const G: f64 = 9.81;
    fn omega() -> f64 {
        2.0 * PI
    }
    /// k of omega^2 = g k tanh(k d) by Newton.
    fn progressive_k(omega: f64) -> f64 {
        let mut k = omega * omega / G;
        for _ in 0..100 {
            let f = G * k * (k * D).tanh() - omega * omega;
            let df = G * (k * D).tanh() + G * k * D / (k * D).cosh().powi(2);
            k -= f / df;
        }
        k
    }

    #[test]
    fn the_roots_solve_the_dispersion_relation_in_their_brackets() {
        for nu in [1e-3, 0.2, 0.8065, 5.0, 80.0] {
            for n in [1, 2, 3, 10, 1000] {
                let y = evanescent_depth(nu, n);
                let lo = (n as f64 - 0.5) * PI;
                assert!(y > lo && y < n as f64 * PI, "nu {nu} n {n}: {y}");
                // omega^2 = -g k_n tan(k_n d), i.e. y tan y = -nu
                // (tan y at y ~ 3000 is good to about y ulp(1))
                let r = y * y.tan() + nu;
                assert!(
                    r.abs() < 1e-12 * y * (1.0 + nu),
                    "nu {nu} n {n}: residual {r}"
                );
            }
        }
        // the benches' modes (nu = 0.8049): k_n d = 2.867995, 6.153118 (scipy's brentq),
        // m_n = 0.0559898, 0.0055846
        let nu = omega() * omega() * D / G;
        for (n, y, m) in [
            (1, 2.8679949034, 0.0559898312),
            (2, 6.1531184358, 0.0055845859),
        ] {
            assert!((evanescent_depth(nu, n) - y).abs() < 1e-9);
            assert!((evanescent_transfer(evanescent_depth(nu, n)) - m).abs() < 1e-9);
        }
    }

    /// The modal sum of the face's velocity profile at s = z + d, with `modes` modes.
    fn profile(s: f64, modes: usize) -> f64 {
        let omega = omega();
        let kd = progressive_k(omega) * D;
        let nu = omega * omega * D / G;
        let mut u = progressive_profile(kd) * (kd * s / D).cosh();
        for n in 1..=modes {
            let y = evanescent_depth(nu, n);
            u += evanescent_profile(y) * (y * s / D).cos();
        }
        u
    }

    #[test]
    fn the_modes_sum_to_the_pistons_uniform_velocity_at_the_face() {
        // without the evanescent modes the profile c_0 cosh(k s) is 18 % low at the bed and
        // 31 % high at the surface
        assert!(
            (profile(0.0, 0) - 0.8237).abs() < 1e-4,
            "{}",
            profile(0.0, 0)
        );
        assert!((profile(D, 0) - 1.3072).abs() < 1e-4, "{}", profile(D, 0));
        // with them it is uniform: the error falls as 1/N (c_n ~ n^-2), 8e-5 with 2,000 modes
        for i in 0..=20 {
            let s = D * i as f64 / 20.0;
            let u = profile(s, 2000);
            assert!((u - 1.0).abs() < 2e-4, "s {s}: {u}");
        }
        // the depth-integrated flux: c_0 sinh(kd) / k + sum c_n sin(k_n d) / k_n = d
        let omega = omega();
        let kd = progressive_k(omega) * D;
        let nu = omega * omega * D / G;
        let mut flux = progressive_profile(kd) * kd.sinh() / kd;
        for n in 1..=2000 {
            let y = evanescent_depth(nu, n);
            flux += evanescent_profile(y) * y.sin() / y;
        }
        assert!((flux - 1.0).abs() < 1e-9, "flux / (U d) = {flux}");
    }

    #[test]
    fn the_surface_follows_from_the_depth_integrated_flux() {
        // d eta / dt = -d/dx (integral of u over the depth), u from the profile
        // coefficients, by quadrature and a central difference: the progressive term is
        // m1 (the piston transfer function) in phase with the velocity, each evanescent
        // one m_n > 0 in phase with the displacement a sin(omega t)
        let omega = omega();
        let k = progressive_k(omega);
        let nu = omega * omega * D / G;
        let (a, x, e) = (0.02, 0.05, 1e-5);
        // flux amplitude per (a omega) of a profile f(s) e^(-kx) integrated by Simpson
        let integral = |f: &dyn Fn(f64) -> f64| {
            let m = 2000;
            let h = D / m as f64;
            (0..m)
                .map(|i| {
                    let (s0, s1) = (i as f64 * h, (i + 1) as f64 * h);
                    h / 6.0 * (f(s0) + 4.0 * f(0.5 * (s0 + s1)) + f(s1))
                })
                .sum::<f64>()
        };
        // progressive: Q = a omega Q0 cos(omega t - k x); eta = a omega k Q0 / omega cos(...)
        let q0 = integral(&|s| progressive_profile(k * D) * (k * s).cosh());
        assert!((a * k * q0 - a * piston_transfer(k * D)).abs() < 1e-12);
        for n in [1, 2, 5] {
            let y = evanescent_depth(nu, n);
            let kn = y / D;
            let flux = |x: f64| {
                a * omega * integral(&|s| evanescent_profile(y) * (kn * s).cos()) * (-kn * x).exp()
            };
            // Q = flux(x) cos(omega t): d eta/dt = -dQ/dx cos(omega t) -> eta = -Q'/omega sin
            let eta = -(flux(x + e) - flux(x - e)) / (2.0 * e) / omega;
            let want = a * evanescent_transfer(y) * (-kn * x).exp();
            assert!(evanescent_transfer(y) > 0.0);
            assert!(
                (eta - want).abs() < 1e-7 * want.abs().max(1e-6),
                "n {n}: {eta} vs {want}"
            );
        }
    }

    #[test]
    fn the_near_field_decays_as_the_first_mode_and_vanishes_far_from_the_paddle() {
        let omega = omega();
        let nu = omega * omega * D / G;
        let k1 = evanescent_depth(nu, 1) / D;
        let m_1 = evanescent_transfer(evanescent_depth(nu, 1));
        // at the benches' gauges (2 h = 0.1, 0.05, 0.025 m): m_1 e^(-k_1 x) and a little more
        for x in [0.1, 0.05, 0.025] {
            let g = near_field_gain(omega, D, G, x);
            let first = m_1 * (-k1 * x).exp();
            assert!(g > first && g < 1.2 * first, "x {x}: {g} vs {first}");
        }
        // away from the face (4 d) the sum is the first mode alone: ratio e^(-k_1 dx) (the
        // second mode adds m_2 / m_1 e^(-(k_2 - k_1) x) = 2e-7 there)
        let (x, dx) = (0.8, 0.05);
        let ratio = near_field_gain(omega, D, G, x + dx) / near_field_gain(omega, D, G, x);
        assert!((ratio - (-k1 * dx).exp()).abs() < 1e-6, "{ratio}");
        // far from the paddle (5 d) it is below 1e-6 of the progressive wave's m1
        assert!(
            near_field_gain(omega, D, G, 5.0 * D)
                < 1e-6 * piston_transfer(progressive_k(omega) * D)
        );
        // the sum reached its tolerance: more modes change it by less
        let x = 0.025;
        let mut full = 0.0;
        for n in 1..=20_000 {
            let y = evanescent_depth(nu, n);
            full += evanescent_transfer(y) * (-y * x / D).exp();
        }
        let g = near_field_gain(omega, D, G, x);
        assert!((g - full).abs() < 1e-8 * g, "{g} vs {full}");
        assert_eq!(near_field_gain(omega, D, G, 0.0), 0.0);
        assert_eq!(near_field_gain(-1.0, D, G, 0.1), 0.0);
        assert_eq!(near_field_gain(omega, D, f64::NAN, 0.1), 0.0);
    }
}
