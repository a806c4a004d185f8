//! Prescribed motions of boundary particle groups.
//!
//! A moving boundary particle sits at `origin + displacement(t)` with velocity `velocity(t)`.
//! The loop knows only this trait, so new wave-maker laws plug in without touching it.

pub mod goring;
pub mod guizien_barthelemy;
pub mod harmonic_piston;
pub mod near_field;
pub mod tabulated;

use crate::particles::Rest;
use crate::Vec2;

/// A rigid translation prescribed as a function of time. Implementations must be pure
/// functions of `t` (no hidden state), so that runs are reproducible and restartable.
pub trait Motion: Send + Sync + std::fmt::Debug {
    /// Displacement from the rest position at time `t` (s), in m.
    fn displacement(&self, t: f64) -> Vec2;
    /// Velocity at time `t` (s), in m/s.
    fn velocity(&self, t: f64) -> Vec2;
    /// The free-surface elevation (m) above still water that the law is designed to make at
    /// time `t` (s) and distance `x` (m) in front of the paddle's face at rest, by linear
    /// theory: the target of active absorption ([`crate::solver::awas`]). None (the default)
    /// for a law that states none; such a law cannot absorb.
    fn target_elevation(&self, _t: f64, _x: f64) -> Option<f64> {
        None
    }
    /// (omega (rad/s), k (rad/m)) of the target's main component, at which the absorption's
    /// "matched" gain is taken ([`crate::solver::awas::matched_gain`]); None (the default)
    /// for a law that states no target.
    fn target_wave(&self) -> Option<(f64, f64)> {
        None
    }
    /// The law's displacement with each component's amplitude times `gain(omega_i)`
    /// (omega_i in rad/s): the surface of the piston's near field in front of it, by linear
    /// theory, for `gain` = [`near_field::near_field_gain`] at the gauge (active absorption's
    /// `awas_target = "full"`). None (the default) for a law that states no target.
    fn near_field(&self, _gain: &dyn Fn(f64) -> f64) -> Option<harmonic_piston::HarmonicPiston> {
        None
    }
}

/// A boundary group that never moves (useful for tests and still tanks).
#[derive(Debug, Clone, Copy, Default)]
pub struct Still;

impl Motion for Still {
    fn displacement(&self, _t: f64) -> Vec2 {
        Vec2::zeros()
    }
    fn velocity(&self, _t: f64) -> Vec2 {
        Vec2::zeros()
    }
}

/// Where the moving boundary particles are at one instant: each particle's motion group and
/// rest position, and the (displacement, velocity) of every group at that time.
#[derive(Debug, Clone, Copy)]
pub struct Prescribed<'a> {
    /// Entry in `moving` of each particle (meaningful for `Kind::Moving`).
    pub slot: &'a [u32],
    /// Motion group and rest position of each moving particle.
    pub moving: &'a [Rest],
    /// (displacement (m), velocity (m/s)) of each group.
    pub motion: &'a [(Vec2, Vec2)],
}

impl Prescribed<'_> {
    /// Position origin_i + displacement(t) (m) and velocity (m/s) of moving particle `i`.
    #[inline]
    pub fn place(&self, i: usize) -> (Vec2, Vec2) {
        let rest = self.moving[self.slot[i] as usize];
        let (d, u) = self.motion[rest.group as usize];
        (rest.origin + d, u)
    }
}
