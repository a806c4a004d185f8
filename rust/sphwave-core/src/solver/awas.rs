//! Active wave absorption at the piston (AWAS; docs/formulation.md, "Active absorption"):
//! the paddle's velocity corrected in the time domain from the free surface measured in
//! front of it, after Schaffer & Klopman (2000), J. Waterway Port Coastal Ocean Eng. 126(2),
//! 88-97, as in DualSPHysics' AWAS (Altomare et al. 2017, Coastal Eng. 127, 37-54):
//!
//! ```text
//! eta_R   = eta_measured - eta_target             (the wave coming back, m)
//! U_c     = -G (eta_R - m) - X_c / tau             (the correction's velocity, m/s)
//! dX_c/dt = U_c,   dm/dt = (eta_R - m) / tau        (its displacement, m; the drift filter, m)
//! U_p     = U_law(t) + U_c,   X_p = X_law(t) + X_c
//! ```
//!
//! The gain G (s-1, [`GainKind`], setting `awas_gain`): a piston moving at U makes, far from
//! it, a linear wave of elevation eta = (m1(kd) / omega) U in phase with U, m1 the piston's
//! height-to-stroke ratio ([`piston_transfer`]); moving at -(omega / m1(kd)) eta_R it cancels
//! the wave eta_R that a still paddle would re-reflect, so that it leaves the tank. "matched"
//! takes G = omega / m1(kd) at the wave train's frequency ([`matched_gain`]: the paddle law's
//! component of largest target elevation, [`crate::motion::Motion::target_wave`]), exact for
//! a regular train; "shallow" the long-wave limit G = sqrt(g/d) (m1 -> kd, omega ->
//! k sqrt(g d)) of DualSPHysics' AWAS, 13 % above omega / m1 at kd = 1.04. A gain a times
//! the matched one re-reflects (1 - a) / (1 + a) of the wave coming back.
//!
//! Delay compensation (setting `awas_delay`, off by default): the wave coming back passes
//! the gauge, D in front of the paddle, D / c before it reaches the paddle, a phase lead k D
//! (0.52 rad at kd = 1, d/dp = 10, D = 2 h) that makes even the matched gain send back
//! i e^(-i kD) tan(kD / 2) of it. On, eta_R - m goes through the first-order all-pass
//! y = 2 z - x, (tau_a / 2) dz/dt = x - z, of unit gain and phase lag 2 atan(omega tau_a / 2),
//! tuned by [`allpass_time`] to lag k D at the paddle law's main component; z is advanced
//! exactly over each step and is part of the state.
//!
//! eta_target is the elevation the generation law implies at the gauge (linear theory,
//! [`crate::motion::Motion::target_elevation`]), so that the correction vanishes when
//! nothing comes back.
//!
//! Drift control (DualSPHysics limits the stroke and pulls the paddle back when it wanders):
//! here two first-order filters of one time constant tau (`awas_drift_time`). m, a running
//! mean of eta_R, is taken off before the gain, so that a steady offset of the measurement
//! (the gauge's kernel reading of the surface, a mean set-down) does not make the paddle
//! walk at G times it; m starts at the first reading, so that still water's offset
//! is calibrated out at once. The leak -X_c / tau pulls the correction's displacement back
//! to zero. Both act as a high-pass of cut-off 1 / (2 pi tau): at omega tau = 60 (a period
//! of tau / 10) they change the correction by 1/60 in phase, 1/7000 in amplitude.
//!
//! Stroke limit ([`limit`], setting `awas_max_drift`): the filters bound the walk only
//! softly (a slow eta_R near 1 / tau moves X_c by up to G tau / 2 times it), so U_c is also
//! brought smoothly to 0 as |X_c| nears the limit L, from L / 2 on, and capped once the step
//! is known so that |X_c| never passes L; below L / 2 nothing changes.
//!
//! The update is explicit: U_c is computed from the state at the start of a step and held
//! over it (the paddle's displacement stays the exact integral of its velocity). The state
//! (X_c, U_c, m) is the engine's, and part of its checkpoint.

mod limit;

pub use limit::{cap_to_limit, limited_velocity, LIMIT_ONSET};

/// The gain of the correction (setting `awas_gain`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GainKind {
    /// omega / m1(kd) at the wave train's frequency ([`matched_gain`]).
    Matched,
    /// sqrt(g / d), the long-wave limit (DualSPHysics' AWAS).
    Shallow,
}

impl GainKind {
    /// The names of the choices, in the table's order (the default first).
    pub const NAMES: [&'static str; 2] = ["matched", "shallow"];

    /// The setting's name of this gain.
    pub const fn name(self) -> &'static str {
        match self {
            GainKind::Matched => Self::NAMES[0],
            GainKind::Shallow => Self::NAMES[1],
        }
    }

    /// The gain of a name of [`GainKind::NAMES`] (any case).
    pub fn parse(name: &str) -> Option<GainKind> {
        match name.to_ascii_lowercase().as_str() {
            "matched" => Some(GainKind::Matched),
            "shallow" => Some(GainKind::Shallow),
            _ => None,
        }
    }
}

/// The piston's height-to-stroke ratio m1(kd) = H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd)
/// (1) for the dimensionless depth kd > 0 (Biesel & Suquet 1951; Dean & Dalrymple 1991, ch. 6),
/// written as 2 sinh^2 kd / (sinh kd cosh kd + kd) (no cancellation at small kd) and as
/// 2 tanh kd past kd = 20 (no overflow; kd / (sinh kd cosh kd) < 1e-16 there). The formula's
/// one home: the Python side computes its strokes with it through the binding
/// (`sphwave.physics.wavemaker.piston_transfer`), the core its matched gain.
pub fn piston_transfer(kd: f64) -> f64 {
    if kd <= 20.0 {
        let (s, c) = (kd.sinh(), kd.cosh());
        2.0 * s * s / (s * c + kd)
    } else {
        2.0 * kd.tanh()
    }
}

/// G = omega / m1(kd) (s-1): the velocity over the elevation of the wave a piston makes at
/// the angular frequency omega (rad/s) and wave number k (rad/m) in depth d (m); it tends to
/// sqrt(g/d) as kd -> 0 and to omega / 2 in deep water.
pub fn matched_gain(omega: f64, k: f64, depth: f64) -> f64 {
    omega / piston_transfer(k * depth)
}

/// The settings of [`crate::params::SolverParams`]: `awas`, `awas_gain`, `awas_delay`, `awas_depth`,
/// `awas_still_level`, `awas_gauge_distance`, `awas_drift_time` and `awas_max_drift`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AwasSettings {
    /// Whether the paddle (motion group 0) absorbs.
    pub on: bool,
    /// The correction's gain.
    pub gain: GainKind,
    /// Whether eta_R is delayed by the gauge's lead k D ([`allpass_time`]).
    pub delay: bool,
    /// Still-water depth d in front of the paddle (m).
    pub depth: f64,
    /// z of the still-water surface (m): the gauge's eta is its reading minus this.
    pub still_level: f64,
    /// Distance of the gauge in front of the paddle's face, in units of h (1).
    pub gauge_distance: f64,
    /// Time constant tau of the drift filters (s).
    pub drift_time: f64,
    /// The limit L of |X_c| (m; 0: none): [`limited_velocity`], [`cap_to_limit`].
    pub max_drift: f64,
    /// Whether eta_target includes the piston's near field (`awas_target = "full"`,
    /// [`crate::motion::near_field`]).
    pub near_field: bool,
}

impl AwasSettings {
    /// The gain sqrt(g / d) (s-1) of the shallow-water correction for gravity `g` (m s-2).
    pub fn shallow_gain(&self, gravity: f64) -> f64 {
        (gravity / self.depth).sqrt()
    }

    /// The gain G (s-1) for gravity `g` (m s-2) and the wave train's (omega (rad/s), k
    /// (rad/m)), which "matched" needs (None: no gain).
    pub fn gain_for(&self, gravity: f64, wave: Option<(f64, f64)>) -> Option<f64> {
        match self.gain {
            GainKind::Shallow => Some(self.shallow_gain(gravity)),
            GainKind::Matched => {
                let (omega, k) = wave?;
                let g = matched_gain(omega, k, self.depth);
                (g.is_finite() && g > 0.0).then_some(g)
            }
        }
    }
}

/// The controller's state: what the engine keeps from step to step and checkpoints.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AwasState {
    /// The correction's displacement X_c (m).
    pub displacement: f64,
    /// The correction's velocity U_c over the current (or last) step (m/s).
    pub velocity: f64,
    /// The running mean m of eta_R (m).
    pub mean: f64,
    /// Whether m has been set from a first reading.
    pub calibrated: bool,
    /// The delay compensation's low-pass z of eta_R - m (m; 0 without it).
    pub lag: f64,
    /// eta_R - m read at the start of the current step (m); not state between steps.
    reading: f64,
}

impl AwasState {
    /// The state as the four numbers of a checkpoint: X_c, U_c, m, calibrated (0 or 1).
    pub fn to_array(self) -> [f64; 4] {
        [
            self.displacement,
            self.velocity,
            self.mean,
            f64::from(u8::from(self.calibrated)),
        ]
    }

    /// The state from [`AwasState::to_array`]'s numbers.
    pub fn from_array(a: [f64; 4]) -> AwasState {
        AwasState {
            displacement: a[0],
            velocity: a[1],
            mean: a[2],
            calibrated: a[3] != 0.0,
            lag: 0.0,
            reading: 0.0,
        }
    }

    /// The checkpoint's numbers: [`AwasState::to_array`]'s, and z when the delay
    /// compensation is on (`delayed`).
    pub fn to_vec(self, delayed: bool) -> Vec<f64> {
        let mut v = self.to_array().to_vec();
        if delayed {
            v.push(self.lag);
        }
        v
    }

    /// The state from [`AwasState::to_vec`]'s numbers (4, or 5 when `delayed`, all but the
    /// flag finite); None otherwise.
    pub fn from_values(a: &[f64], delayed: bool) -> Option<AwasState> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match (a, delayed) {
            (&[x, u, m, c], false) if finite(&a[..3]) => Some(Self::from_array([x, u, m, c])),
            (&[x, u, m, c, z], true) if finite(&a[..3]) && z.is_finite() => Some(AwasState {
                lag: z,
                ..Self::from_array([x, u, m, c])
            }),
            _ => None,
        }
    }

    /// Sets U_c for the step about to be taken (and returns it) from the gauge's
    /// eta_measured and the law's eta_target (m), with the gain G (s-1), tau (s) and the
    /// delay compensation's time constant tau_a (s, [`allpass_time`]) if on; the first call
    /// sets m to that reading's eta_R.
    pub fn start_step(
        &mut self,
        eta_measured: f64,
        eta_target: f64,
        gain: f64,
        tau: f64,
        allpass: Option<f64>,
    ) -> f64 {
        let reflected = eta_measured - eta_target;
        if !self.calibrated {
            self.mean = reflected;
            self.calibrated = true;
        }
        self.reading = reflected - self.mean;
        let signal = match allpass {
            Some(_) => 2.0 * self.lag - self.reading,
            None => self.reading,
        };
        self.velocity = correction_velocity(signal, self.displacement, gain, tau);
        self.velocity
    }

    /// Bounds the U_c just set for the stroke limit `limit` (m, 0: none;
    /// [`limited_velocity`]); unchanged while |X_c| <= limit / 2.
    pub fn limit(&mut self, limit: f64) {
        self.velocity = limited_velocity(self.velocity, self.displacement, limit);
    }

    /// Caps U_c so that the step of `dt` (s) about to be taken ends with |X_c| at most
    /// `limit` (m, 0: none; [`cap_to_limit`]).
    pub fn cap(&mut self, limit: f64, dt: f64) {
        self.velocity = cap_to_limit(self.velocity, self.displacement, limit, dt);
    }

    /// The correction's displacement s (s) into the step (m): X_c + s U_c.
    #[inline]
    pub fn displacement_at(&self, s: f64) -> f64 {
        self.displacement + s * self.velocity
    }

    /// Ends a step of dt (s): X_c += dt U_c, m += dt (eta_R - m) / tau, and with the delay
    /// compensation (tau_a, s) z relaxed exactly towards eta_R - m over dt.
    pub fn end_step(&mut self, dt: f64, tau: f64, allpass: Option<f64>) {
        self.displacement += dt * self.velocity;
        self.mean += dt / tau * self.reading;
        if let Some(tau_a) = allpass {
            self.lag += (self.reading - self.lag) * -(-2.0 * dt / tau_a).exp_m1();
        }
    }
}

/// The time constant tau_a = (2 / omega) tan(k D / 2) (s) of the first-order all-pass
/// (2 z - x, tau_a / 2 dz/dt = x - z) that delays eta_R by the phase k D at omega (rad/s),
/// D (m) the gauge's distance in front of the paddle, k (rad/m) the wave number: the wave
/// coming back passes the gauge D / c before it reaches the paddle. None unless
/// 0 < k D < pi.
pub fn allpass_time(omega: f64, k: f64, distance: f64) -> Option<f64> {
    let phase = k * distance;
    let t = 2.0 / omega * (0.5 * phase).tan();
    (phase > 0.0 && phase < std::f64::consts::PI && t.is_finite() && t > 0.0).then_some(t)
}

/// U_c = -gain eta - x_c / tau (m/s): the correction's velocity for the wave eta (m) coming
/// back (drift filter applied), the correction's displacement x_c (m), the gain G
/// (s-1) and the drift time tau (s). Zero when nothing comes back and nothing has drifted.
#[inline]
pub fn correction_velocity(eta: f64, displacement: f64, gain: f64, tau: f64) -> f64 {
    -gain * eta - displacement / tau
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAIN: f64 = 7.0;
    const TAU: f64 = 10.0;

    #[test]
    fn the_correction_is_zero_when_the_surface_is_the_target() {
        let mut s = AwasState::default();
        for i in 0..1000 {
            let t = i as f64 * 1e-3;
            let eta = 0.02 * (6.0 * t).cos();
            assert_eq!(s.start_step(eta, eta, GAIN, TAU, None), 0.0);
            s.end_step(1e-3, TAU, None);
        }
        assert_eq!(s.to_array(), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(correction_velocity(0.0, 0.0, GAIN, TAU), 0.0);
    }

    #[test]
    fn a_wave_coming_back_moves_the_paddle_with_it() {
        // calibrated on still water, then 1 cm more than the target: U_c = -G 0.01
        let mut s = AwasState::default();
        s.start_step(0.0, 0.0, GAIN, TAU, None);
        s.end_step(1e-3, TAU, None);
        assert_eq!(s.start_step(0.01, 0.0, GAIN, TAU, None), -GAIN * 0.01);
        s.end_step(0.5, TAU, None);
        assert_eq!(s.displacement, -GAIN * 0.01 * 0.5);
        assert_eq!(s.displacement_at(0.0), s.displacement);
        // the leak pulls the displacement back, the mean follows the reading
        let u = s.start_step(0.01, 0.01, GAIN, TAU, None);
        assert!((u - (GAIN * 0.01 * 0.5 / TAU + GAIN * 0.01 * 0.5 / TAU)).abs() < 1e-15);
        assert!(s.mean > 0.0);
    }

    #[test]
    fn a_steady_offset_is_filtered_out() {
        // still water read 2 mm high from the start: no motion at all
        let mut s = AwasState::default();
        for _ in 0..100 {
            assert_eq!(s.start_step(0.002, 0.0, GAIN, TAU, None), 0.0);
            s.end_step(1e-2, TAU, None);
        }
        // an offset that appears later decays with tau and leaves the paddle near rest
        let mut s = AwasState::default();
        s.start_step(0.0, 0.0, GAIN, TAU, None);
        s.end_step(1e-2, TAU, None);
        for _ in 0..20_000 {
            s.start_step(0.002, 0.0, GAIN, TAU, None);
            s.end_step(1e-2, TAU, None);
        }
        assert!((s.mean - 0.002).abs() < 1e-4, "{}", s.mean);
        assert!(s.displacement.abs() < 2e-3, "{}", s.displacement);
    }

    /// m1(kd) written as the textbook's 2 (cosh 2kd - 1) / (sinh 2kd + 2kd).
    fn m1_textbook(kd: f64) -> f64 {
        2.0 * ((2.0 * kd).cosh() - 1.0) / ((2.0 * kd).sinh() + 2.0 * kd)
    }

    #[test]
    fn the_matched_gain_is_omega_over_the_piston_transfer() {
        let d = 0.2;
        for kd in [0.05, 0.3, 0.6, 1.0, 1.6, 3.0, 8.0, 19.9] {
            let (k, omega) = (kd / d, 5.0 + kd);
            let want = omega / m1_textbook(kd);
            let got = matched_gain(omega, k, d);
            assert!((got / want - 1.0).abs() < 1e-12, "kd {kd}: {got} vs {want}");
        }
        // the Python side's piston_transfer at the benches' wave (T = 1 s, d = 0.2 m)
        let k = 5.182568147220003;
        assert!((piston_transfer(k * d) - 1.0150561467316694).abs() < 1e-14);
        let omega = 2.0 * std::f64::consts::PI;
        assert!((matched_gain(omega, k, d) - 6.18998794048).abs() < 1e-9);
        // deep water: m1 -> 2, past kd = 20 too (no overflow)
        assert!((piston_transfer(25.0) - 2.0).abs() < 1e-15);
        assert!((piston_transfer(400.0) - 2.0).abs() < 1e-15);
        // long waves: omega = k sqrt(g d) (1 - (kd)^2 / 6) gives the shallow gain sqrt(g/d)
        let (g, kd) = (9.81, 1e-3);
        let k = kd / d;
        let omega = (g * k * kd.tanh()).sqrt();
        let s = AwasSettings {
            gain: GainKind::Shallow,
            depth: d,
            ..crate::params::SolverParams::default().awas
        };
        assert!((matched_gain(omega, k, d) / s.shallow_gain(g) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn the_settings_pick_their_gain() {
        let base = AwasSettings {
            depth: 0.2,
            ..crate::params::SolverParams::default().awas
        };
        let shallow = AwasSettings {
            gain: GainKind::Shallow,
            ..base
        };
        let matched = AwasSettings {
            gain: GainKind::Matched,
            ..base
        };
        let wave = Some((2.0 * std::f64::consts::PI, 5.182568147220003));
        assert_eq!(shallow.gain_for(9.81, None), Some((9.81f64 / 0.2).sqrt()));
        assert_eq!(shallow.gain_for(9.81, wave), Some((9.81f64 / 0.2).sqrt()));
        let g = matched.gain_for(9.81, wave).unwrap_or(0.0);
        assert!((g - 6.18998794048).abs() < 1e-9, "{g}");
        assert_eq!(matched.gain_for(9.81, None), None);
        assert_eq!(matched.gain_for(9.81, Some((1.0, 0.0))), None);
        for kind in [GainKind::Matched, GainKind::Shallow] {
            assert_eq!(GainKind::parse(kind.name()), Some(kind));
        }
        assert_eq!(GainKind::parse("MATCHED"), Some(GainKind::Matched));
        assert_eq!(GainKind::parse("ideal"), None);
    }

    #[test]
    fn the_delay_compensation_delays_by_the_gauges_phase() {
        // x = sin(omega t) through the all-pass: after the transient, sin(omega t - k D)
        let (omega, k, distance) = (2.0 * std::f64::consts::PI, 5.18, 0.1);
        let tau_a = allpass_time(omega, k, distance).unwrap_or(f64::NAN);
        assert!((tau_a - 2.0 / omega * (0.259f64).tan()).abs() < 1e-15);
        let (dt, mut s) = (1e-4, AwasState::default());
        s.start_step(0.0, 0.0, 1.0, 1e6, Some(tau_a));
        s.end_step(dt, 1e6, Some(tau_a));
        let mut worst: f64 = 0.0;
        for i in 1..40_000 {
            let t = i as f64 * dt;
            // the gain 1 and no drift: U_c = -(2 z - x)
            let u = s.start_step((omega * t).sin(), 0.0, 1.0, 1e12, Some(tau_a));
            if t > 1.0 {
                let want = (omega * t - k * distance).sin();
                worst = worst.max((-u - want).abs());
            }
            s.end_step(dt, 1e12, Some(tau_a));
        }
        assert!(worst < 2e-3, "{worst}");
        // out of range: no phase, or half a wavelength and more
        assert_eq!(allpass_time(omega, 0.0, distance), None);
        assert_eq!(allpass_time(omega, 40.0, distance), None);
        // off, the reading goes straight to the gain and z stays 0
        let mut s = AwasState::default();
        s.start_step(0.0, 0.0, GAIN, TAU, None);
        s.end_step(1e-3, TAU, None);
        assert_eq!(s.start_step(0.01, 0.0, GAIN, TAU, None), -GAIN * 0.01);
        assert_eq!(s.lag, 0.0);
    }

    #[test]
    fn the_state_round_trips_through_its_array() {
        let mut s = AwasState::default();
        s.start_step(0.003, 0.001, GAIN, TAU, None);
        s.end_step(0.01, TAU, None);
        s.start_step(0.004, 0.001, GAIN, TAU, None);
        let back = AwasState::from_array(s.to_array());
        assert_eq!(back.to_array(), s.to_array());
        s.lag = 0.25;
        for delayed in [false, true] {
            let v = s.to_vec(delayed);
            assert_eq!(v.len(), 4 + usize::from(delayed));
            let back = AwasState::from_values(&v, delayed).unwrap_or_default();
            assert_eq!(back.to_vec(delayed), v);
            assert_eq!(AwasState::from_values(&v, !delayed), None);
        }
        assert_eq!(
            AwasState::from_values(&[f64::NAN, 0.0, 0.0, 1.0], false),
            None
        );
    }
}
