//! mDBC: first-order consistency at the boundary particles, the hydrostatic extrapolation,
//! the fallbacks and the no-slip velocity.

use super::*;
use crate::eos::Tait;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::params::Domain;

const DP: f64 = 0.02;
const NX: usize = 30;
const NZ: usize = 10;
const LAYERS: usize = 3;

/// A fluid block (NX x NZ cells of side DP above z = 0) over LAYERS bed rows, rotated by
/// `theta` about the origin: (positions, kinds, normals, distances).
fn bed(theta: f64) -> (Vec<Vec2>, Vec<Kind>, Vec<Vec2>, Vec<f64>) {
    block(theta, NZ)
}

/// [`bed`] with `nz` fluid rows.
fn block(theta: f64, nz: usize) -> (Vec<Vec2>, Vec<Kind>, Vec<Vec2>, Vec<f64>) {
    let (s, c) = theta.sin_cos();
    let rot = |x: f64, z: f64| Vec2::new(c * x - s * z, s * x + c * z);
    let normal = rot(0.0, 1.0);
    let (mut pos, mut kind, mut nrm, mut dist) = (vec![], vec![], vec![], vec![]);
    for i in 0..NX {
        let x = (i as f64 + 0.5) * DP;
        for j in 0..nz {
            pos.push(rot(x, (j as f64 + 0.5) * DP));
            kind.push(Kind::Fluid);
            nrm.push(Vec2::zeros());
            dist.push(0.0);
        }
        for k in 1..=LAYERS {
            let d = (k as f64 - 0.5) * DP;
            pos.push(rot(x, -d));
            kind.push(Kind::Fixed);
            nrm.push(normal);
            dist.push(d);
        }
    }
    (pos, kind, nrm, dist)
}

/// The Tait law of the tests (rho0 = 1000 kg/m^3, gamma 7, c0 = 20 m/s).
fn tait() -> Tait {
    Tait::new(1000.0, 7.0, 20.0)
}

/// The pass's result in the engine's (sorted) order: positions, kinds, wall distances,
/// boundary densities and velocities.
struct Out {
    pos: Vec<Vec2>,
    kind: Vec<Kind>,
    dist: Vec<f64>,
    rho: Vec<f64>,
    vel: Vec<Vec2>,
}

/// Sorts the geometry `(positions, kinds, normals, distances)` by the kernel's grid and runs
/// the pass with each particle's (density, mass, velocity) from `fields(position, kind)`.
fn pass<K: Kernel>(
    kernel: K,
    geometry: (Vec<Vec2>, Vec<Kind>, Vec<Vec2>, Vec<f64>),
    fields: impl Fn(Vec2, Kind) -> (f64, f64, Vec2),
    no_slip: bool,
) -> Out {
    let (pos, kind, nrm, dist) = geometry;
    let domain = Domain {
        x_min: -1.0,
        x_max: 1.0,
        z_min: -1.0,
        z_max: 1.0,
    };
    let mut grid = CellGrid::new(&domain, kernel.support());
    let n = pos.len();
    grid.build(&pos, &vec![false; n]);
    let sorted = |k: &u32| *k as usize;
    let p: Vec<Vec2> = grid.perm.iter().map(|k| pos[sorted(k)]).collect();
    let kd: Vec<Kind> = grid.perm.iter().map(|k| kind[sorted(k)]).collect();
    let nr: Vec<Vec2> = grid.perm.iter().map(|k| nrm[sorted(k)]).collect();
    let ds: Vec<f64> = grid.perm.iter().map(|k| dist[sorted(k)]).collect();
    let f: Vec<(f64, f64, Vec2)> = p.iter().zip(&kd).map(|(&x, &k)| fields(x, k)).collect();
    let rho: Vec<f64> = f.iter().map(|f| f.0).collect();
    let mass: Vec<f64> = f.iter().map(|f| f.1).collect();
    let vel: Vec<Vec2> = f.iter().map(|f| f.2).collect();
    let view = ParticleView {
        pos: &p,
        vel: &vel,
        rho: &rho,
        mass: &mass,
        kind: &kd,
    };
    let walls = Walls {
        normal: &nr,
        dist: &ds,
        rho0: 1000.0,
        no_slip,
        gravity: 9.81,
        tait: tait(),
    };
    let (mut ro, mut vo) = (vec![0.0; n], vec![Vec2::zeros(); n]);
    mdbc_boundary(kernel, view, walls, &grid, n, &mut ro, &mut vo);
    Out {
        pos: p,
        kind: kd,
        dist: ds,
        rho: ro,
        vel: vo,
    }
}

/// Runs the pass on [`bed`] with density rho(position) in the fluid and velocity
/// vel(position) in the fluid (boundary particles at rest, rho0; masses rho DP^2):
/// (positions, kinds, rho out, velocity out), in the engine's order.
#[allow(clippy::type_complexity)]
fn run<K: Kernel>(
    kernel: K,
    theta: f64,
    rho_of: impl Fn(Vec2) -> f64,
    vel_of: impl Fn(Vec2) -> Vec2,
    no_slip: bool,
) -> (Vec<Vec2>, Vec<Kind>, Vec<f64>, Vec<Vec2>) {
    let fields = |x: Vec2, k: Kind| {
        if k == Kind::Fluid {
            let rho = rho_of(x);
            (rho, rho * DP * DP, vel_of(x))
        } else {
            (1000.0, 1000.0 * DP * DP, Vec2::zeros())
        }
    };
    let out = pass(kernel, bed(theta), fields, no_slip);
    (out.pos, out.kind, out.rho, out.vel)
}

/// Boundary particles away from the block's ends (in the unrotated frame: 4h from them).
fn inner(p: Vec2, theta: f64, h: f64) -> bool {
    let (s, c) = theta.sin_cos();
    let x = c * p.x + s * p.y;
    x > 4.0 * h && x < NX as f64 * DP - 4.0 * h
}

/// A density linear in x and z in the fluid is reproduced exactly at every boundary
/// particle, on a horizontal and on a tilted bed, for both kernels.
#[test]
fn linear_density_is_reproduced_at_the_boundary() {
    let lin = |x: Vec2| 1010.0 + 40.0 * x.x - 150.0 * x.y;
    for theta in [0.0, 0.3] {
        for (name, out) in [
            (
                "cubic",
                run(
                    CubicSpline::new(1.3 * DP),
                    theta,
                    lin,
                    |_| Vec2::zeros(),
                    true,
                ),
            ),
            (
                "wendland",
                run(
                    WendlandC2::new(2.0 * DP),
                    theta,
                    lin,
                    |_| Vec2::zeros(),
                    true,
                ),
            ),
        ] {
            let (p, kd, ro, _) = out;
            let mut checked = 0;
            for i in 0..p.len() {
                if kd[i] != Kind::Fluid {
                    let want = lin(p[i]);
                    assert!(
                        (ro[i] - want).abs() < 1e-9 * want,
                        "{name}, theta {theta}: rho_b {} at {:?}, linear field {want}",
                        ro[i],
                        p[i]
                    );
                    checked += 1;
                }
            }
            assert_eq!(checked, NX * LAYERS);
        }
    }
}

/// Hydrostatic fluid over a flat bed: the boundary densities are the hydrostatic profile
/// continued below the bed, up to the second-order remainder of a linear fit over the ghost
/// distance 2 d_b and the kernel support 2h, |rho''| ((2 d_b)^2 + (2h)^2) / 2: the Tait profile
/// is slightly curved (measured errors 0.0016, 0.0062 and 0.017 kg/m^3 at the three layers,
/// against 0.5 kg/m^3 from one layer to the next, which a missing extrapolation would miss).
#[test]
fn hydrostatic_fluid_gives_the_hydrostatic_boundary_density() {
    let tait = tait();
    let top = NZ as f64 * DP;
    let hydro = |x: Vec2| tait.hydrostatic_density(top - x.y, 9.81);
    let h = 1.3 * DP;
    let (p, kd, ro, _) = run(CubicSpline::new(h), 0.0, hydro, |_| Vec2::zeros(), true);
    let layer_change = hydro(Vec2::new(0.0, -DP)) - hydro(Vec2::zeros());
    assert!(layer_change > 0.4, "{layer_change}");
    let mut checked = 0;
    for i in 0..p.len() {
        if kd[i] != Kind::Fluid && inner(p[i], 0.0, h) {
            let z = p[i].y;
            let e = 1e-3;
            let curv = (hydro(Vec2::new(0.0, z + e)) - 2.0 * hydro(p[i])
                + hydro(Vec2::new(0.0, z - e)))
                / (e * e);
            let remainder = 0.5 * curv.abs() * ((2.0 * z).powi(2) + (2.0 * h).powi(2));
            let err = ro[i] - hydro(p[i]);
            assert!(
                err.abs() < remainder && err.abs() < 0.05 * layer_change,
                "z = {z}: rho_b {} vs hydrostatic {} (Taylor remainder {remainder})",
                ro[i],
                hydro(p[i])
            );
            checked += 1;
        }
    }
    assert!(checked > 10 * LAYERS, "{checked}");
}

/// No-slip: a linear shear flow u = a z over the bed at rest gives each boundary particle
/// exactly v_b = 2 v_w - u(r_g) = -a z_g = a z_b (the ghost node at z_g = -z_b); with the
/// wall's velocity (mdbc_slip) it keeps its own (zero).
#[test]
fn no_slip_velocity_is_mirrored_through_the_interface() {
    let rho = |_: Vec2| 1000.0;
    let shear = |x: Vec2| Vec2::new(0.5 * x.y, 0.0);
    let h = 1.3 * DP;
    let (p, kd, _, vo) = run(CubicSpline::new(h), 0.0, rho, shear, true);
    for i in 0..p.len() {
        if kd[i] != Kind::Fluid {
            // ghost at z_g = -z_b (interface at z = 0): v_b = -u(z_g) = 0.5 z_b
            let want = 0.5 * p[i].y;
            assert!((vo[i].x - want).abs() < 1e-12, "{} vs {want}", vo[i].x);
            assert!(vo[i].y.abs() < 1e-12);
        }
    }
    let (_, kd, _, vo) = run(CubicSpline::new(h), 0.0, rho, shear, false);
    for i in 0..kd.len() {
        if kd[i] != Kind::Fluid {
            assert_eq!(vo[i], Vec2::zeros());
        }
    }
}

/// One row of fluid over the bed: every ghost node's neighbours lie on one line, A is
/// singular and the Shepard value is taken, extrapolated to the boundary particle with the
/// hydrostatic gradient, rho_b = rho_g (1 + g (z_g - z_b) / c(rho_g)^2), z_g - z_b = 2 d_b
/// cos(theta): on a flat bed, on a 45-degree beach (the contact line's case: without the
/// gradient the wall there had the surface's zero pressure and the water sank into it), and
/// unchanged (rho_g) on a vertical wall.
#[test]
fn shepard_fallback_extrapolates_hydrostatically() {
    let tait = tait();
    let h = 1.3 * DP;
    let kernel = CubicSpline::new(h);
    let rho_f = 1000.5;
    for theta in [
        0.0,
        std::f64::consts::FRAC_PI_4,
        std::f64::consts::FRAC_PI_2,
    ] {
        let fields = |_: Vec2, _: Kind| (rho_f, rho_f * DP * DP, Vec2::zeros());
        let out = pass(kernel, block(theta, 1), fields, false);
        let (p, kd, ds, ro, n) = (&out.pos, &out.kind, &out.dist, &out.rho, out.pos.len());
        let c = tait.sound_speed(rho_f);
        let mut checked = 0;
        for i in 0..n {
            // the first two layers (the third's ghost is out of the row's reach)
            if kd[i] != Kind::Fluid && inner(p[i], theta, h) && ds[i] < 2.0 * DP {
                let want = rho_f * (1.0 + 9.81 * 2.0 * ds[i] * theta.cos() / (c * c));
                assert!(
                    (ro[i] - want).abs() < 1e-9,
                    "theta {theta}, d_b {}: {} vs {want}",
                    ds[i],
                    ro[i]
                );
                checked += 1;
            }
        }
        assert!(checked > 20, "{checked}");
    }
}

/// A boundary particle whose ghost node has no fluid neighbour gets rho0; densities below
/// rho0 are floored there; fluid particles keep their values.
#[test]
fn fallbacks_and_floor() {
    let low = |_: Vec2| 990.0;
    let h = 1.3 * DP;
    let (p, kd, ro, _) = run(CubicSpline::new(h), 0.0, low, |_| Vec2::zeros(), true);
    for i in 0..p.len() {
        if kd[i] == Kind::Fluid {
            assert_eq!(ro[i], 990.0);
        } else {
            assert_eq!(ro[i], 1000.0);
        }
    }
    // the deepest layer's ghost (2.5 dp + 2.5 dp above it) still sees fluid; move the ghost
    // far away by an outward normal: no neighbour, rho0
    let (pos, kind, mut nrm, dist) = bed(0.0);
    for k in nrm.iter_mut() {
        *k = -*k;
    }
    let fields = |_: Vec2, k: Kind| {
        let rho = if k == Kind::Fluid { 1020.0 } else { 1005.0 };
        (rho, 1000.0 * DP * DP, Vec2::new(0.1, 0.0))
    };
    let out = pass(CubicSpline::new(h), (pos, kind, nrm, dist), fields, true);
    let (p, kd, ro, vo, n) = (&out.pos, &out.kind, &out.rho, &out.vel, out.pos.len());
    for i in 0..n {
        if kd[i] != Kind::Fluid && p[i].y < -1.4 * DP {
            assert_eq!(ro[i], 1000.0, "z = {}", p[i].y);
            assert_eq!(vo[i], Vec2::new(0.1, 0.0));
        }
    }
}
