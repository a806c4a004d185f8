//! Particle state as a struct of arrays: one `Vec` per field, and the one view of them that
//! every pass reads ([`ParticleView`]) or writes ([`StateMut`]).

use crate::Vec2;

/// What a particle is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Kind {
    /// A fluid particle: moves under forces.
    Fluid = 0,
    /// A fixed dynamic boundary particle (Crespo et al. 2007): evolves density, never moves.
    Fixed = 1,
    /// A dynamic boundary particle moved by a prescribed law (the paddle).
    Moving = 2,
}

impl Kind {
    /// Decodes the integer code used across the binding (0, 1, 2).
    pub fn from_code(code: u8) -> Option<Kind> {
        match code {
            0 => Some(Kind::Fluid),
            1 => Some(Kind::Fixed),
            2 => Some(Kind::Moving),
            _ => None,
        }
    }
}

/// The caller's description of the initial particles, in the caller's order.
#[derive(Debug, Clone, Default)]
pub struct ParticleInit {
    /// Positions (m).
    pub pos: Vec<Vec2>,
    /// Velocities (m/s).
    pub vel: Vec<Vec2>,
    /// Masses (kg per metre of width in 2D).
    pub mass: Vec<f64>,
    /// Densities (kg/m^3).
    pub rho: Vec<f64>,
    /// Kinds.
    pub kind: Vec<Kind>,
    /// Motion group of each `Kind::Moving` particle (index into the engine's motions);
    /// ignored for the others.
    pub group: Vec<u32>,
}

/// A moving boundary particle's motion group and rest position at t = 0 (m); the prescribed
/// displacement adds to it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Rest {
    /// Motion group (index into the engine's motions).
    pub group: u32,
    /// Rest position (m).
    pub origin: Vec2,
}

/// The live particle state, kept sorted by cell. `id` maps back to the caller's order.
#[derive(Debug, Clone, Default)]
pub struct Particles {
    /// Positions (m).
    pub pos: Vec<Vec2>,
    /// Velocities (m/s).
    pub vel: Vec<Vec2>,
    /// Densities (kg/m^3).
    pub rho: Vec<f64>,
    /// Masses (kg/m).
    pub mass: Vec<f64>,
    /// Kinds.
    pub kind: Vec<Kind>,
    /// For a `Kind::Moving` particle, its entry in `moving`; for the others, the motion group
    /// the caller gave (unused, kept for the checkpoint).
    pub slot: Vec<u32>,
    /// Motion group and rest position of each moving particle, in the order they were given
    /// (the sort does not move this table; `slot` follows the particles).
    pub moving: Vec<Rest>,
    /// Index of the particle in the caller's order.
    pub id: Vec<u32>,
    /// True once the particle has left the domain; it is then excluded from everything.
    pub lost: Vec<bool>,
    /// Unit normal of a boundary particle's wall, into the fluid (mDBC; zero for fluid, and
    /// empty when the boundary scheme is DBC).
    pub normal: Vec<Vec2>,
    /// Distance of a boundary particle to its wall's interface (m; mDBC, as `normal`).
    pub wall_dist: Vec<f64>,
}

impl Particles {
    /// `slot` and `moving` for particles of kinds `kind`, motion groups `group` and rest
    /// positions `origin` (read for moving particles only): each moving particle gets the
    /// next entry of the table.
    pub fn moving_table(kind: &[Kind], group: &[u32], origin: &[Vec2]) -> (Vec<u32>, Vec<Rest>) {
        let mut moving = Vec::new();
        let slot = kind
            .iter()
            .zip(group.iter().zip(origin.iter()))
            .map(|(&k, (&group, &origin))| {
                if k == Kind::Moving {
                    moving.push(Rest { group, origin });
                    (moving.len() - 1) as u32
                } else {
                    group
                }
            })
            .collect();
        moving.shrink_to_fit();
        (slot, moving)
    }

    /// Motion group of particle `k`: its table entry's if it moves, else the caller's value.
    pub fn group(&self, k: usize) -> u32 {
        match self.kind[k] {
            Kind::Moving => self.moving[self.slot[k] as usize].group,
            _ => self.slot[k],
        }
    }

    /// Rest position of particle `k` (m) if it moves; zero for the others (not kept).
    pub fn origin(&self, k: usize) -> Vec2 {
        match self.kind[k] {
            Kind::Moving => self.moving[self.slot[k] as usize].origin,
            _ => Vec2::zeros(),
        }
    }

    /// Number of particles, lost ones included.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// A view of every field.
    pub fn view(&self) -> ParticleView<'_> {
        ParticleView {
            pos: &self.pos,
            vel: &self.vel,
            rho: &self.rho,
            mass: &self.mass,
            kind: &self.kind,
        }
    }
}

/// Read-only view of the particle state, all arrays of one length, in the engine's
/// cell-sorted order: what the force pass, the Shepard filter, the integrator and the
/// measurements read (the motion of moving particles is [`crate::motion::Prescribed`]).
#[derive(Debug, Clone, Copy)]
pub struct ParticleView<'a> {
    /// Positions (m).
    pub pos: &'a [Vec2],
    /// Velocities (m/s).
    pub vel: &'a [Vec2],
    /// Densities (kg/m^3).
    pub rho: &'a [f64],
    /// Masses (kg/m).
    pub mass: &'a [f64],
    /// Kinds.
    pub kind: &'a [Kind],
}

impl ParticleView<'_> {
    /// Every field cut to the length of the positions: in a loop, one bounds check of an
    /// index then covers all of its fields (a shorter field panics here, not mid-loop).
    #[inline(always)]
    pub fn cut(self) -> Self {
        let m = self.pos.len();
        ParticleView {
            pos: &self.pos[..m],
            vel: &self.vel[..m],
            rho: &self.rho[..m],
            mass: &self.mass[..m],
            kind: &self.kind[..m],
        }
    }
}

/// The fields a step writes (positions, velocities, densities), for the particles it moves.
#[derive(Debug)]
pub struct StateMut<'a> {
    /// Positions (m).
    pub pos: &'a mut [Vec2],
    /// Velocities (m/s).
    pub vel: &'a mut [Vec2],
    /// Densities (kg/m^3).
    pub rho: &'a mut [f64],
}
