//! The state in and out: per-particle fields in the caller's order, and the complete
//! dynamic state for checkpoints ([`EngineState`]), restored only into an engine of the same
//! case.

use super::Engine;
use crate::error::{Result, SphError};
use crate::particles::{Kind, Particles};
use crate::solver::awas::AwasState;
use crate::solver::Integrator;
use crate::state::EngineState;
use crate::Vec2;

impl Engine {
    /// Copies a per-particle field into the caller's original order.
    fn in_caller_order<T: Copy + Default>(&self, field: &[T]) -> Vec<T> {
        let mut out = vec![T::default(); field.len()];
        for (k, &id) in self.p.id.iter().enumerate() {
            out[id as usize] = field[k];
        }
        out
    }

    /// A per-particle field (in the engine's order; empty stays empty) in the order of the
    /// caller's indices `ids`.
    fn reordered<T: Copy + Default>(&self, field: &[T], ids: &[u32]) -> Vec<T> {
        if field.is_empty() {
            return Vec::new();
        }
        let own = self.in_caller_order(field);
        ids.iter().map(|&id| own[id as usize]).collect()
    }

    /// Positions (m) in the caller's order.
    pub fn positions(&self) -> Vec<Vec2> {
        self.in_caller_order(&self.p.pos)
    }

    /// Velocities (m/s) in the caller's order.
    pub fn velocities(&self) -> Vec<Vec2> {
        self.in_caller_order(&self.p.vel)
    }

    /// Densities (kg/m^3) in the caller's order.
    pub fn densities(&self) -> Vec<f64> {
        self.in_caller_order(&self.p.rho)
    }

    /// Pressures (Pa) from the equation of state, in the caller's order.
    pub fn pressures(&self) -> Vec<f64> {
        let p: Vec<f64> = self.p.rho.iter().map(|&r| self.tait.pressure(r)).collect();
        self.in_caller_order(&p)
    }

    /// Masses (kg/m) in the caller's order.
    pub fn masses(&self) -> Vec<f64> {
        self.in_caller_order(&self.p.mass)
    }

    /// Kind codes (0 fluid, 1 fixed, 2 moving) in the caller's order.
    pub fn kinds(&self) -> Vec<u8> {
        let k: Vec<u8> = self.p.kind.iter().map(|&k| k as u8).collect();
        self.in_caller_order(&k)
    }

    /// Lost flags in the caller's order.
    pub fn lost(&self) -> Vec<bool> {
        self.in_caller_order(&self.p.lost)
    }

    /// The complete dynamic state, for a checkpoint (see [`EngineState`]).
    pub fn state(&self) -> EngineState {
        let (acc, drho, dt_next) = if self.kick.valid {
            // lost particles' entries are stale scratch: written as zeros
            let n = self.n_active();
            let mut acc = self.rates.acc.clone();
            let mut drho = self.rates.drho.clone();
            acc[n..].iter_mut().for_each(|a| *a = Vec2::zeros());
            drho[n..].iter_mut().for_each(|d| *d = 0.0);
            (acc, drho, self.kick.dt_next)
        } else {
            (Vec::new(), Vec::new(), 0.0)
        };
        EngineState {
            time: self.time,
            steps: self.steps,
            dt_last: self.dt_last,
            dt_min: self.dt_min,
            dt_max: self.dt_max,
            n_lost: self.n_lost as u64,
            pos: self.p.pos.clone(),
            vel: self.p.vel.clone(),
            rho: self.p.rho.clone(),
            mass: self.p.mass.clone(),
            kind: self.p.kind.iter().map(|&k| k as u8).collect(),
            group: (0..self.p.len()).map(|k| self.p.group(k)).collect(),
            origin: (0..self.p.len()).map(|k| self.p.origin(k)).collect(),
            id: self.p.id.clone(),
            lost: self.p.lost.clone(),
            acc,
            drho,
            dt_next,
            awas: self
                .awas
                .as_ref()
                .map_or_else(Vec::new, |r| r.state.to_vec(r.allpass.is_some())),
        }
    }

    /// Restores a state taken by [`Engine::state`] from an engine built for the same case
    /// (same particle count and kinds). Everything is checked before anything is replaced.
    /// The leapfrog's kept rates (`acc`, `drho`, `dt_next`) are restored when present (a
    /// restart then continues bit-identically); without them the next step evaluates them at
    /// the restored state, as a first step does. The symplectic integrator ignores them.
    pub fn set_state(&mut self, mut s: EngineState) -> Result<()> {
        let n = self.p.len();
        for (name, len) in [
            ("pos", s.pos.len()),
            ("vel", s.vel.len()),
            ("rho", s.rho.len()),
            ("mass", s.mass.len()),
            ("kind", s.kind.len()),
            ("group", s.group.len()),
            ("origin", s.origin.len()),
            ("id", s.id.len()),
            ("lost", s.lost.len()),
        ] {
            if len != n {
                return Err(SphError::invalid(
                    format!("state.{name}"),
                    format!("has length {len}, the engine has {n} particles"),
                ));
            }
        }
        let kept = !s.acc.is_empty() || !s.drho.is_empty();
        if kept && (s.acc.len() != n || s.drho.len() != n) {
            return Err(SphError::invalid(
                "state.acc",
                format!(
                    "acc and drho have lengths {} and {}: both 0 (no kept rates) or {n}",
                    s.acc.len(),
                    s.drho.len()
                ),
            ));
        }
        // NaN passes: it is what non-finite rates give, and the next step reports it
        if kept && s.dt_next <= 0.0 {
            return Err(SphError::invalid(
                "state.dt_next",
                format!("must be > 0 with kept rates, got {}", s.dt_next),
            ));
        }
        let delayed = self.awas.as_ref().is_some_and(|r| r.allpass.is_some());
        let awas = match (&self.awas, s.awas.as_slice()) {
            (None, []) => None,
            (Some(_), a) if AwasState::from_values(a, delayed).is_some() => {
                AwasState::from_values(a, delayed)
            }
            (on, a) => {
                let (state, need) = match (on.is_some(), delayed) {
                    (true, false) => ("on", "4 finite values"),
                    (true, true) => ("on, delayed,", "5 finite values"),
                    (false, _) => ("off", "none"),
                };
                return Err(SphError::invalid(
                    "state.awas",
                    format!(
                        "has {} value(s); this engine's active absorption is {state} and \
                         needs {need}: the checkpoint belongs to another case",
                        a.len()
                    ),
                ));
            }
        };
        let mut seen = vec![false; n];
        for &id in &s.id {
            let slot = seen.get_mut(id as usize).ok_or_else(|| {
                SphError::invalid("state.id", format!("index {id} out of range 0..{n}"))
            })?;
            if *slot {
                return Err(SphError::invalid("state.id", format!("index {id} repeats")));
            }
            *slot = true;
        }
        let mut kind = Vec::with_capacity(n);
        let own_kinds = self.kinds();
        for (k, (&code, &id)) in s.kind.iter().zip(s.id.iter()).enumerate() {
            let kd = Kind::from_code(code).ok_or_else(|| {
                SphError::invalid(
                    "state.kind",
                    format!("value {code} at {k} is not 0, 1 or 2"),
                )
            })?;
            if code != own_kinds[id as usize] {
                return Err(SphError::invalid(
                    "state.kind",
                    format!("particle {id} has kind {code} in the state but {} in this case: the checkpoint belongs to another case", own_kinds[id as usize]),
                ));
            }
            if kd == Kind::Moving && s.group[k] as usize >= self.motions.len() {
                return Err(SphError::invalid(
                    "state.group",
                    format!("group {} has no motion", s.group[k]),
                ));
            }
            kind.push(kd);
        }
        let scalars_ok = s.time.is_finite() && s.time >= 0.0 && s.dt_last.is_finite();
        if !scalars_ok {
            return Err(SphError::invalid(
                "state.time",
                format!("time {} / dt {} not valid", s.time, s.dt_last),
            ));
        }
        // the walls' geometry is the case's, not state: carried into the restored order
        let (slot, moving) = Particles::moving_table(&kind, &s.group, &s.origin);
        let normal = self.reordered(&self.p.normal, &s.id);
        let wall_dist = self.reordered(&self.p.wall_dist, &s.id);
        // the caller's vectors trimmed to n (the buffers the sort swaps them with hold n)
        s.pos.shrink_to_fit();
        s.vel.shrink_to_fit();
        s.rho.shrink_to_fit();
        s.mass.shrink_to_fit();
        s.id.shrink_to_fit();
        s.lost.shrink_to_fit();
        s.acc.shrink_to_fit();
        s.drho.shrink_to_fit();
        self.p = Particles {
            pos: s.pos,
            vel: s.vel,
            rho: s.rho,
            mass: s.mass,
            kind,
            slot,
            moving,
            id: s.id,
            lost: s.lost,
            normal,
            wall_dist,
        };
        self.time = s.time;
        self.steps = s.steps;
        self.dt_last = s.dt_last;
        self.dt_min = s.dt_min;
        self.dt_max = s.dt_max;
        self.n_lost = s.n_lost as usize;
        if let (Some(run), Some(state)) = (&mut self.awas, awas) {
            run.state = state;
        }
        let keeps = self.params.integrator == Integrator::Leapfrog;
        self.kick.valid = keeps && kept;
        if self.kick.valid {
            self.rates.acc = s.acc;
            self.rates.drho = s.drho;
            self.kick.dt_next = s.dt_next;
        }
        // rebuild the cell ranges for the restored order; a stable re-sort of a state that
        // was sorted at these positions leaves the order as it was
        self.with_pool(|e| e.sort());
        Ok(())
    }
}
