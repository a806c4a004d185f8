//! The stroke limit of the correction (setting `awas_max_drift`; docs/formulation.md,
//! "Active absorption", "Drift control"): |X_c| bounded by the limit L, as DualSPHysics'
//! AWAS bounds its paddle's stroke, but smoothly and without any state of its own.
//!
//! ```text
//! xi    = (|X_c| / L - 1/2) / (1/2)                   (0 at half the limit, 1 at the limit)
//! U_c  <- U_c s(xi),  s = (1 - xi)^2 (1 + 2 xi)       when U_c moves X_c away from 0
//! ```
//!
//! s is 1 with zero slope at xi = 0 and 0 with zero slope at xi = 1 (the smoothstep's
//! complement), 1 below and 0 beyond; a velocity towards 0 is left as it is. So below half
//! the limit the correction is unchanged bit for bit; above it the outward velocity falls
//! smoothly and continuously in X_c and in U_c (s applies only to an outward U_c, which
//! passes 0 where the rule changes). X_c then approaches L at a rate falling as (L - |X_c|)^2
//! and never reaches it with steps of dt |U_c| < L / 2.25 (the largest of s / (1 - xi),
//! 9/8, at xi = 1/4); [`cap_to_limit`], applied once the step's dt is known, makes
//! sure of it for any step. Both leave U_c held over the step, so that the paddle's
//! displacement stays the exact integral of its velocity. L = 0 is no limit.

/// Where the limit starts to act, as a fraction of it.
pub const LIMIT_ONSET: f64 = 0.5;

/// The correction's velocity `velocity` (m/s) bounded for its displacement `displacement`
/// (m) and the limit `limit` (m, 0: none): unchanged, bit for bit, while |X_c| <= L / 2
/// or when it moves X_c towards 0; smoothly brought to 0 at |X_c| = L otherwise.
#[inline]
pub fn limited_velocity(velocity: f64, displacement: f64, limit: f64) -> f64 {
    if limit <= 0.0 || velocity * displacement <= 0.0 {
        return velocity;
    }
    let xi = (displacement.abs() / limit - LIMIT_ONSET) / (1.0 - LIMIT_ONSET);
    if xi <= 0.0 {
        velocity
    } else if xi >= 1.0 {
        0.0
    } else {
        velocity * (1.0 - xi) * (1.0 - xi) * (1.0 + 2.0 * xi)
    }
}

/// The velocity (m/s) held over a step of `dt` (s) from the displacement `displacement` (m):
/// `velocity` itself unless it would take |X_c| past `limit` (m, 0: none) within the step,
/// then the velocity that ends the step at the limit (to round-off). [`limited_velocity`]
/// keeps a step from coming near this unless dt |U_c| > L / 2.25.
#[inline]
pub fn cap_to_limit(velocity: f64, displacement: f64, limit: f64, dt: f64) -> f64 {
    // from X_c = 0 either way is away from it
    if limit <= 0.0 || velocity * displacement < 0.0 || dt.is_nan() || dt <= 0.0 {
        return velocity;
    }
    let room = (limit - displacement.abs()).max(0.0);
    if dt * velocity.abs() <= room {
        velocity
    } else {
        velocity.signum() * room / dt
    }
}

#[cfg(test)]
mod tests {
    use super::super::AwasState;
    use super::*;

    const GAIN: f64 = 7.0;
    const TAU: f64 = 10.0;
    const LIMIT: f64 = 0.05;

    /// Runs the controller over `steps` steps of `dt` with the reading `eta(t)` (target 0),
    /// calibrated on still water first; returns the largest |X_c| seen and the velocities.
    fn run(
        limit: f64,
        dt: f64,
        steps: usize,
        eta: impl Fn(f64) -> f64,
    ) -> (f64, Vec<f64>, AwasState) {
        let mut s = AwasState::default();
        s.start_step(0.0, 0.0, GAIN, TAU, None);
        s.end_step(dt, TAU, None);
        let (mut worst, mut velocities) = (0.0f64, Vec::with_capacity(steps));
        for i in 1..=steps {
            s.start_step(eta(i as f64 * dt), 0.0, GAIN, TAU, None);
            s.limit(limit);
            s.cap(limit, dt);
            velocities.push(s.velocity);
            s.end_step(dt, TAU, None);
            worst = worst.max(s.displacement.abs());
        }
        (worst, velocities, s)
    }

    #[test]
    fn a_steady_or_slow_offset_cannot_pass_the_limit() {
        // unlimited, a 5 mm offset from t = 0+ walks the paddle by G b tau / e = 13 cm
        let (free, _, _) = run(0.0, 1e-2, 10_000, |_| 0.005);
        assert!(free > 0.12, "{free}");
        // limited to 5 cm: held below it, and approaching it without a jump
        let (held, u, s) = run(LIMIT, 1e-2, 10_000, |_| 0.005);
        assert!(held < LIMIT && held > 0.9 * LIMIT, "{held}");
        let jump = u
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        assert!(jump < 0.05 * GAIN * 0.005, "{jump}");
        // and let go: the leak brings it back
        assert!(s.displacement.abs() < held);
        // a slow swing near 1 / tau, and one that steps every 2 s by 1 cm, either sign
        for eta in [
            Box::new(|t: f64| 0.01 * (0.1 * t).sin()) as Box<dyn Fn(f64) -> f64>,
            Box::new(|t: f64| {
                if (t / 2.0) as u64 % 2 == 0 {
                    0.01
                } else {
                    -0.01
                }
            }),
        ] {
            let (free, _, _) = run(0.0, 1e-3, 60_000, &eta);
            let (held, _, _) = run(LIMIT, 1e-3, 60_000, &eta);
            assert!(free > LIMIT && held < LIMIT, "{free} {held}");
        }
        // a step far too long for the smooth limit alone: the cap ends it at the limit
        let (held, _, _) = run(LIMIT, 2.0, 200, |_| 0.05);
        assert!(held <= LIMIT * (1.0 + 1e-15), "{held}");
    }

    #[test]
    fn below_the_limit_the_correction_is_unchanged() {
        // a wave coming back of 1 cm at 1 s: X_c within +-1.2 cm, below half of 5 cm
        let eta = |t: f64| 0.01 * (2.0 * std::f64::consts::PI * t).sin();
        let (free, u_free, s_free) = run(0.0, 1e-3, 30_000, eta);
        let (held, u_held, s_held) = run(LIMIT, 1e-3, 30_000, eta);
        assert!(free < LIMIT_ONSET * LIMIT, "{free}");
        assert_eq!(free, held);
        assert_eq!(u_free, u_held);
        assert_eq!(s_free.to_array(), s_held.to_array());
        // inward velocities are never touched, and L = 0 is no limit
        assert_eq!(limited_velocity(-0.3, 0.049, LIMIT), -0.3);
        assert_eq!(limited_velocity(0.3, -0.06, LIMIT), 0.3);
        assert_eq!(limited_velocity(0.3, 0.06, 0.0), 0.3);
        assert_eq!(cap_to_limit(0.3, 0.049, 0.0, 1.0), 0.3);
        // continuous at both ends of the band, zero beyond it
        assert_eq!(limited_velocity(0.3, 0.025, LIMIT), 0.3);
        assert!((limited_velocity(0.3, 0.025 + 1e-9, LIMIT) - 0.3).abs() < 1e-12);
        assert!(limited_velocity(0.3, LIMIT - 1e-9, LIMIT) < 1e-12);
        assert_eq!(limited_velocity(0.3, LIMIT, LIMIT), 0.0);
        assert_eq!(limited_velocity(-0.3, -0.07, LIMIT), 0.0);
    }
}
