//! A fixed-count loop over one core operation on the bench's still tank, for profilers
//! (`perf record`, `perf stat -e cycles:u`) where criterion's adaptive loop is in the way:
//!
//! `cargo run --release -p sphwave-core --example bench_loop -- forces 100000 2 50 [scheme]`
//! (operation: sort | forces | step | memory (the core's buffers one by one, after the
//! iterations' steps); particles; threads; iterations; the scheme's tank and
//! integrator, paper (the default here: cubic spline, h = 1.3 dp, symplectic) or low_damping
//! (Wendland C2, h = 2.5 dp, leapfrog); optionally the integrator in place of the scheme's,
//! symplectic or leapfrog, and h / dp in place of the scheme's, e.g.
//! `-- step 100000 2 40 low_damping leapfrog 2.0`).

#[path = "../benches/common/mod.rs"]
mod common;

use std::time::Instant;

/// User + system CPU time of the process (s), from /proc/self/stat on Linux (100 Hz ticks).
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map_or("forces", |s| s.as_str()).to_string();
    let arg = |k: usize, d: usize| args.get(k).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (n, threads, iters) = (arg(2, 100_000), arg(3, 2), arg(4, 20));
    let scheme = match args.get(5) {
        Some(name) => match sphwave_core::params::Scheme::parse(name) {
            Some(s) => s,
            None => panic!("unknown scheme {name:?}: paper or low_damping"),
        },
        None => sphwave_core::params::Scheme::Paper,
    };
    let integrator = match args.get(6).map(String::as_str) {
        None => scheme.settings().integrator,
        Some("symplectic") => sphwave_core::solver::Integrator::Symplectic,
        Some("leapfrog") => sphwave_core::solver::Integrator::Leapfrog,
        Some(other) => panic!("unknown integrator {other:?}: symplectic or leapfrog"),
    };
    let coef_h = args.get(7).map(|s| match s.parse::<f64>() {
        Ok(h) => h,
        Err(_) => panic!("h / dp must be a number, got {s:?}"),
    });
    let tank = common::StillTank::for_scheme_h(n, scheme, coef_h);
    let mut e = tank.engine_with(threads, integrator);
    for _ in 0..3 {
        e.step().expect("the still tank steps");
    }
    let c0 = cpu_seconds();
    let t0 = Instant::now();
    for _ in 0..iters {
        match what.as_str() {
            "sort" => e.sort_now(),
            "step" | "memory" => e.step().expect("the still tank steps"),
            _ => e.evaluate_rates(),
        }
    }
    let dt = t0.elapsed().as_secs_f64() / iters as f64;
    let cpu = match (c0, cpu_seconds()) {
        (Some(a), Some(b)) => format!("{:.3} ms", 1e3 * (b - a) / iters as f64),
        _ => "n/a".into(),
    };
    // FNV-1a over the state's bits in the caller's order: the same run on two builds
    // gives the same hash only if every bit agrees
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            hash = (hash ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    e.positions().iter().for_each(|p| (eat(p.x), eat(p.y)).1);
    e.velocities().iter().for_each(|v| (eat(v.x), eat(v.y)).1);
    e.densities().iter().for_each(|&r| eat(r));
    eat(e.time());
    println!("state hash {hash:016x} at t = {:.9e} s", e.time());
    if what == "memory" {
        for (name, bytes) in e.memory_breakdown() {
            if bytes > 0 {
                println!(
                    "{name:>14} {:8.2} bytes/particle",
                    bytes as f64 / tank.count() as f64
                );
            }
        }
    }
    println!(
        "{what}: {} particles, {threads} thread(s): {:.3} ms wall per call ({:.3} M particles/s), \
         CPU {cpu} per call, {:.1} bytes/particle",
        tank.count(),
        1e3 * dt,
        tank.count() as f64 / dt / 1e6,
        e.memory_bytes() as f64 / tank.count() as f64
    );
}
