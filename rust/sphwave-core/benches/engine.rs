//! Criterion benches of the core (issues 5 and 14): neighbour grid build + sort, one force
//! evaluation with each kernel (the paper's cubic spline at h = 1.3 dp, the default scheme's
//! Wendland C2 at h = 2.5 dp; the latter also under each mDBC variant, ghost-node pass
//! included), the mDBC ghost-node pass alone on the latter's tank, one full step of each
//! integrator with each (symplectic: two evaluations; leapfrog: one) and the free surface at
//! 100 gauges, on a still tank of about
//! 10k, 100k and 1M particles, on 1 and 2 threads. Throughput is in particles (particle-steps
//! for the step; gauges for the gauge bench). The sort and gauge benches run on the paper's
//! tank only (they do not depend on the kernel's cost).
//!
//! `cargo bench -p sphwave-core --bench engine [-- filter]`; `SPHWAVE_BENCH_SIZES=10000,100000`
//! restricts the sizes.

mod common;

use std::time::Duration;

use common::StillTank;
use criterion::{BenchmarkId, Criterion, Throughput};
use sphwave_core::eos::Tait;
use sphwave_core::kernel::{Kernel, KernelKind, WendlandC2};
use sphwave_core::neighbours::CellGrid;
use sphwave_core::params::Scheme;
use sphwave_core::particles::ParticleView;
use sphwave_core::solver::mdbc::{self, BoundaryKind, Walls};
use sphwave_core::{Integrator, Kind, Vec2};

/// The label of a scheme's kernel in the bench names.
fn kernel_label(scheme: Scheme) -> &'static str {
    match scheme {
        Scheme::Paper => "cubic_h1.3",
        Scheme::LowDamping => "wendland_h2.5",
    }
}

fn sizes() -> Vec<usize> {
    std::env::var("SPHWAVE_BENCH_SIZES")
        .ok()
        .map(|s| s.split(',').filter_map(|t| t.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![10_000, 100_000, 1_000_000])
}

fn tune(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>, n: usize) {
    let big = n >= 500_000;
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(if big { 1500 } else { 500 }))
        .measurement_time(Duration::from_secs(if big { 6 } else { 3 }));
}

fn benches(c: &mut Criterion) {
    for n in sizes() {
        for scheme in Scheme::ALL {
            kernel_benches(c, n, scheme);
        }
        gauge_and_sort_benches(c, n);
    }
}

/// One force evaluation and one step of each integrator on the tank of `scheme`.
fn kernel_benches(c: &mut Criterion, n: usize, scheme: Scheme) {
    let tank = StillTank::for_scheme(n, scheme);
    let count = tank.count();
    let label = format!("{}k", (count + 500) / 1000);
    let kernel = kernel_label(scheme);
    for threads in [1usize, 2] {
        let id = |name: &str| BenchmarkId::new(name, format!("{label}/{threads}t"));
        let mut e = tank.engine(threads);
        // a few steps so the state is not the perfect lattice
        for _ in 0..3 {
            e.step().expect("the still tank steps");
        }
        if threads == 2 {
            eprintln!(
                "{label} ({kernel}): {count} particles, dp = {:.3e} m, core buffers {:.1} \
                 bytes/particle",
                tank.dp(),
                e.memory_bytes() as f64 / count as f64
            );
        }
        let mut g = c.benchmark_group("forces");
        tune(&mut g, count);
        g.throughput(Throughput::Elements(count as u64));
        let name = format!("one_evaluation_{kernel}");
        g.bench_function(id(&name), |b| b.iter(|| e.evaluate_rates()));
        if scheme == Scheme::LowDamping {
            // the same evaluation with the ghost-node pass of each mDBC variant before it
            for boundary in [BoundaryKind::MdbcSlip, BoundaryKind::Mdbc] {
                let mut e = tank.engine_boundary(threads, boundary);
                for _ in 0..3 {
                    e.step().expect("the still tank steps");
                }
                let name = format!("one_evaluation_{kernel}_{}", boundary.name());
                g.bench_function(id(&name), |b| b.iter(|| e.evaluate_rates()));
            }
        }
        g.finish();
        if scheme == Scheme::LowDamping {
            ghost_pass_bench(c, &tank, &label, threads);
        }

        for integrator in [Integrator::Symplectic, Integrator::Leapfrog] {
            let mut e = tank.engine_with(threads, integrator);
            for _ in 0..3 {
                e.step().expect("the still tank steps");
            }
            let mut g = c.benchmark_group("step");
            tune(&mut g, count);
            g.throughput(Throughput::Elements(count as u64));
            let name = format!("{}_step_{kernel}", integrator.name());
            g.bench_function(id(&name), |b| {
                b.iter(|| e.step().expect("the still tank steps"))
            });
            g.finish();
        }
    }
}

/// The mDBC ghost-node pass alone (no-slip variant, `mdbc::mdbc_boundary`) on the initial
/// particles of `tank` (the default scheme's), sorted by the grid once; throughput in
/// boundary particles.
fn ghost_pass_bench(c: &mut Criterion, tank: &StillTank, label: &str, threads: usize) {
    let params = tank.params(threads);
    assert_eq!(
        params.kernel,
        KernelKind::WendlandC2,
        "the default scheme's kernel"
    );
    let kernel = WendlandC2::new(params.h);
    let init = tank.particles();
    let geometry = tank.walls(&init);
    let n = init.pos.len();
    let mut grid = CellGrid::new(&params.domain, kernel.support());
    grid.build(&init.pos, &vec![false; n]);
    fn sorted<T: Copy>(perm: &[u32], v: &[T]) -> Vec<T> {
        perm.iter().map(|&k| v[k as usize]).collect()
    }
    let perm = grid.perm.clone();
    let (pos, vel) = (sorted(&perm, &init.pos), sorted(&perm, &init.vel));
    let (rho, mass) = (sorted(&perm, &init.rho), sorted(&perm, &init.mass));
    let kind = sorted(&perm, &init.kind);
    let (normal, dist) = (
        sorted(&perm, &geometry.normal),
        sorted(&perm, &geometry.dist),
    );
    let walls = Walls {
        normal: &normal,
        dist: &dist,
        rho0: params.rho0,
        no_slip: true,
        gravity: params.gravity,
        tait: Tait::new(params.rho0, params.gamma, params.c0),
    };
    let view = ParticleView {
        pos: &pos,
        vel: &vel,
        rho: &rho,
        mass: &mass,
        kind: &kind,
    };
    let boundary = kind.iter().filter(|&&k| k != Kind::Fluid).count();
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(p) => p,
        Err(e) => panic!("bench thread pool: {e}"),
    };
    let (mut rho_out, mut vel_out) = (vec![0.0; n], vec![Vec2::zeros(); n]);
    let mut g = c.benchmark_group("ghost");
    tune(&mut g, n);
    g.throughput(Throughput::Elements(boundary as u64));
    let id = BenchmarkId::new(
        "ghost_pass_wendland_h2.5_mdbc",
        format!("{label}/{threads}t"),
    );
    g.bench_function(id, |b| {
        b.iter(|| {
            pool.install(|| {
                mdbc::mdbc_boundary(kernel, view, walls, &grid, n, &mut rho_out, &mut vel_out)
            })
        })
    });
    g.finish();
}

/// The sort and the gauges on the paper's tank.
fn gauge_and_sort_benches(c: &mut Criterion, n: usize) {
    let tank = StillTank::with_particles(n);
    let count = tank.count();
    let label = format!("{}k", (count + 500) / 1000);
    for threads in [1usize, 2] {
        let mut e = tank.engine(threads);
        for _ in 0..3 {
            e.step().expect("the still tank steps");
        }
        let id = |name: &str| BenchmarkId::new(name, format!("{label}/{threads}t"));

        let mut g = c.benchmark_group("sort");
        tune(&mut g, count);
        g.throughput(Throughput::Elements(count as u64));
        g.bench_function(id("grid_build_and_sort"), |b| b.iter(|| e.sort_now()));
        g.finish();

        let (xs, z_min) = tank.gauges(100);
        let points: Vec<_> = xs
            .iter()
            .map(|&x| sphwave_core::Vec2::new(x, 0.5 * common::DEPTH))
            .collect();
        let mut g = c.benchmark_group("gauges");
        tune(&mut g, count);
        g.throughput(Throughput::Elements(100));
        // sorted once by the first call: these time the measurement alone
        g.bench_function(id("free_surface_100"), |b| {
            b.iter(|| e.free_surface(&xs, &z_min, 1.2 * common::DEPTH))
        });
        g.bench_function(id("interpolate_100"), |b| b.iter(|| e.interpolate(&points)));
        g.finish();
    }
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c);
    c.final_summary();
}
