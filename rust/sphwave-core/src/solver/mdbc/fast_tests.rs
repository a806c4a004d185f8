//! The fast ghost-node pass against the plain scalar reference (`reference`), on a tank
//! that exercises the first-order branch, the Shepard fallback and the no-fluid case, for
//! both kernels and both variants; the plain and AVX2 builds, and any thread count, give
//! the same bits.

use super::reference::{self, Branch};
use super::*;
use crate::kernel::{CubicSpline, WendlandC2};
use crate::params::Domain;

const DP: f64 = 0.02;

/// A small deterministic generator (numbers in [0, 1)).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The case, sorted by its grid: particles and walls' geometry.
struct Case {
    grid: CellGrid,
    pos: Vec<Vec2>,
    vel: Vec<Vec2>,
    rho: Vec<f64>,
    mass: Vec<f64>,
    kind: Vec<Kind>,
    normal: Vec<Vec2>,
    dist: Vec<f64>,
}

/// A jittered block of fluid 8 dp deep on x in [0, 0.4] m, a film of one row (jittered in x
/// only: collinear, A singular) on [0.4, 0.8] m, over a bed of three layers, with a left
/// wall of three layers up to 0.5 m (its upper ghost nodes see no fluid); fluid densities
/// and velocities random.
fn case(support: f64) -> Case {
    let mut rng = Lcg(7);
    let (mut pos, mut kind, mut normal, mut dist) = (vec![], vec![], vec![], vec![]);
    let mut push = |p: Vec2, k: Kind, n: Vec2, d: f64| {
        pos.push(p);
        kind.push(k);
        normal.push(n);
        dist.push(d);
    };
    for i in 0..40 {
        let x = (i as f64 + 0.5) * DP;
        let rows = if i < 20 { 8 } else { 1 };
        for j in 0..rows {
            let jx = (rng.next() - 0.5) * 0.4 * DP;
            let jz = if i < 20 {
                (rng.next() - 0.5) * 0.4 * DP
            } else {
                0.0
            };
            let p = Vec2::new(x + jx, (j as f64 + 0.5) * DP + jz);
            push(p, Kind::Fluid, Vec2::zeros(), 0.0);
        }
    }
    for l in 1..=3 {
        let d = (l as f64 - 0.5) * DP;
        for i in -3..45 {
            let p = Vec2::new((i as f64 + 0.5) * DP, -d);
            push(p, Kind::Fixed, Vec2::new(0.0, 1.0), d);
        }
        for j in 0..25 {
            let p = Vec2::new(-d, (j as f64 + 0.5) * DP);
            push(p, Kind::Moving, Vec2::new(1.0, 0.0), d);
        }
    }
    let n = pos.len();
    let domain = Domain {
        x_min: -0.3,
        x_max: 1.1,
        z_min: -0.3,
        z_max: 0.7,
    };
    let mut grid = CellGrid::new(&domain, support);
    grid.build(&pos, &vec![false; n]);
    let perm = grid.perm.clone();
    let sorted = |v: &[Vec2]| -> Vec<Vec2> { perm.iter().map(|&k| v[k as usize]).collect() };
    let (pos, normal) = (sorted(&pos), sorted(&normal));
    let kind: Vec<Kind> = perm.iter().map(|&k| kind[k as usize]).collect();
    let dist: Vec<f64> = perm.iter().map(|&k| dist[k as usize]).collect();
    let rho: Vec<f64> = (0..n).map(|_| 995.0 + 15.0 * rng.next()).collect();
    let mass: Vec<f64> = (0..n)
        .map(|_| 1000.0 * DP * DP * (0.98 + 0.04 * rng.next()))
        .collect();
    let vel: Vec<Vec2> = (0..n)
        .map(|_| Vec2::new(rng.next() - 0.5, 0.4 * (rng.next() - 0.5)))
        .collect();
    Case {
        grid,
        pos,
        vel,
        rho,
        mass,
        kind,
        normal,
        dist,
    }
}

impl Case {
    fn view(&self) -> ParticleView<'_> {
        ParticleView {
            pos: &self.pos,
            vel: &self.vel,
            rho: &self.rho,
            mass: &self.mass,
            kind: &self.kind,
        }
    }

    fn walls(&self, no_slip: bool) -> Walls<'_> {
        Walls {
            normal: &self.normal,
            dist: &self.dist,
            rho0: 1000.0,
            no_slip,
            gravity: 9.81,
            tait: Tait::new(1000.0, 7.0, 20.0),
        }
    }

    /// The pass on `level` with `threads` threads: (rho, vel) of every particle.
    fn run<K: Kernel>(&self, k: K, level: Simd, no_slip: bool, threads: usize) -> Out {
        let n = self.pos.len();
        let (mut rho, mut vel) = (vec![0.0; n], vec![Vec2::zeros(); n]);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a test thread pool");
        let (v, walls, grid) = (self.view(), self.walls(no_slip), &self.grid);
        pool.install(|| mdbc_boundary_on(level, k, v, walls, grid, n, &mut rho, &mut vel));
        (rho, vel)
    }
}

type Out = (Vec<f64>, Vec<Vec2>);

/// The bits of an output, for exact comparisons.
fn bits(o: &Out) -> Vec<[u64; 3]> {
    o.0.iter()
        .zip(&o.1)
        .map(|(r, v)| [r.to_bits(), v.x.to_bits(), v.y.to_bits()])
        .collect()
}

/// The fast pass equals the scalar reference, on every particle. Not bitwise: the lanes
/// sum the same pair terms (the kernel's lane form gives the bits of `w` and
/// `grad_factor`, `kernel::tests::check_w_grad_lanes`) in another order, which moves each
/// of A's sums of ~30-80 terms by a few ulps of the sum of the terms' magnitudes (about
/// 1e-14 relative); the cofactor solution amplifies that by A's condition (|det A| >=
/// DET_MIN = 1e-3 for entries of order 1). Tolerances 1e-12 relative on rho_b and 1e-12
/// m/s on v_b (velocities of order 0.5 m/s) leave a margin of 100 over the worst measured
/// (1.0e-14 and 1.2e-15); a broken term (a wrong sign, a missed neighbour) is of order 1e-3
/// or more.
fn check_against_reference<K: Kernel>(kernel: K, name: &str) {
    let c = case(kernel.support());
    for no_slip in [true, false] {
        let (rho, vel) = c.run(kernel, simd_level(), no_slip, 1);
        let (view, walls) = (c.view().cut(), c.walls(no_slip));
        let mut seen = [0usize; 3];
        let (mut worst_rho, mut worst_v) = (0.0f64, 0.0f64);
        for b in 0..c.pos.len() {
            if c.kind[b] == Kind::Fluid {
                assert_eq!(rho[b].to_bits(), c.rho[b].to_bits());
                assert_eq!(vel[b], c.vel[b]);
                continue;
            }
            let (r, v, branch) = reference::ghost(&kernel, &view, &walls, &c.grid, b);
            seen[branch as usize] += 1;
            let (dr, dv) = ((rho[b] - r).abs() / r, (vel[b] - v).norm());
            (worst_rho, worst_v) = (worst_rho.max(dr), worst_v.max(dv));
            assert!(
                dr <= 1e-12 && dv <= 1e-12,
                "{name}, no-slip {no_slip}, {branch:?} at {:?}: rho {} vs {r}, v {:?} vs {v:?}",
                c.pos[b],
                rho[b],
                vel[b]
            );
            if branch == Branch::NoFluid {
                assert_eq!((rho[b], vel[b]), (r, v));
            }
        }
        let [none, first, shepard] = seen;
        assert!(
            none >= 10 && first >= 50 && shepard >= 10,
            "{name}: branches no fluid {none}, first order {first}, Shepard {shepard}"
        );
        eprintln!("{name}, no-slip {no_slip}: {seen:?}, worst {worst_rho:.1e} {worst_v:.1e}");
    }
}

#[test]
fn fast_pass_matches_the_scalar_reference_cubic() {
    check_against_reference(CubicSpline::new(1.3 * DP), "cubic");
}

#[test]
fn fast_pass_matches_the_scalar_reference_wendland() {
    check_against_reference(WendlandC2::new(2.5 * DP), "wendland");
}

/// The plain and AVX2 builds (where the CPU has it), on 1 and 3 threads, give the same
/// bits.
#[test]
fn builds_and_thread_counts_give_the_same_bits() {
    fn check<K: Kernel>(kernel: K) {
        let c = case(kernel.support());
        for no_slip in [true, false] {
            let want = bits(&c.run(kernel, Simd::Baseline, no_slip, 1));
            for (level, threads) in [(Simd::Baseline, 3), (Simd::Avx2, 1), (Simd::Avx2, 3)] {
                let got = bits(&c.run(kernel, level, no_slip, threads));
                assert!(got == want, "{level:?} on {threads} threads");
            }
        }
    }
    check(CubicSpline::new(1.3 * DP));
    check(WendlandC2::new(2.5 * DP));
}

/// The fluid mask of four kinds, for every combination of the three kinds.
#[test]
fn fluid_bits_flags_the_fluid_candidates() {
    let kinds = [Kind::Fluid, Kind::Fixed, Kind::Moving];
    for c in 0..81 {
        let q: [Kind; 4] = std::array::from_fn(|k| kinds[c / 3usize.pow(k as u32) % 3]);
        let want = (0..4).fold(0, |m, k| m | u32::from(q[k] == Kind::Fluid) << k);
        assert_eq!(super::ghost::fluid_bits(&q), want, "{q:?}");
    }
}
