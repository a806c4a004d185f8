//! Candidate and neighbour-pair counts of the force pass on the bench's still tank, for
//! reading callgrind's instruction counts per pair (benches/RESULTS.md, "Force pass cost per
//! pair"):
//!
//! `cargo run --release -p sphwave-core --example pair_stats -- 20000 [scheme]`
//!
//! Counts what a gather over the full stencil examines (the force pass's form before the
//! symmetric pair pass, which takes each pair once from a half stencil): for each particle,
//! the candidates of its 3x3 cell stencil (cells of side >= 2h), and those inside the support
//! (a boundary particle keeps its fluid neighbours only). Also the counts a grid of cells of side >= h
//! with a 5x5 stencil would give (same neighbours, fewer candidates).

#[path = "../benches/common/mod.rs"]
mod common;

use sphwave_core::neighbours::CellGrid;
use sphwave_core::{Kind, Vec2};

/// (candidates, pairs inside the support) over all particles, cells of side >= `cell` and a
/// stencil reaching `reach` cells on each side.
fn counts(pos: &[Vec2], kind: &[Kind], grid: &CellGrid, reach: i64, support: f64) -> (u64, u64) {
    let (mut cand, mut pairs) = (0u64, 0u64);
    let (ncx, ncz) = (grid.ncx as i64, grid.ncz as i64);
    for i in 0..grid.n_inside() {
        let c = grid.cell_index(i) as i64;
        let (cx, cz) = (c % ncx, c / ncx);
        let lo = (cx - reach).max(0);
        let hi = (cx + reach).min(ncx - 1);
        for row in (cz - reach)..=(cz + reach) {
            if row < 0 || row >= ncz {
                continue;
            }
            let a = grid.start[(row * ncx + lo) as usize] as usize;
            let b = grid.start[(row * ncx + hi + 1) as usize] as usize;
            cand += (b - a) as u64;
            for j in a..b {
                let d = pos[i] - pos[j];
                let keep = kind[i] == Kind::Fluid || kind[j] == Kind::Fluid;
                if j != i && keep && d.norm_squared() < support * support {
                    pairs += 1;
                }
            }
        }
    }
    (cand, pairs)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20_000);
    let scheme = match args.get(2) {
        Some(name) => match sphwave_core::params::Scheme::parse(name) {
            Some(s) => s,
            None => panic!("unknown scheme {name:?}: paper or low_damping"),
        },
        None => sphwave_core::params::Scheme::Paper,
    };
    let tank = common::StillTank::for_scheme(n, scheme);
    let params = tank.params(1);
    let init = tank.particles();
    let support = 2.0 * params.h;
    let exclude = vec![false; init.pos.len()];
    for (label, cell, reach) in [("3x3 of 2h", support, 1), ("5x5 of h", 0.5 * support, 2)] {
        let mut grid = CellGrid::new(&params.domain, cell);
        grid.build(&init.pos, &exclude);
        let pos: Vec<Vec2> = grid.perm.iter().map(|&k| init.pos[k as usize]).collect();
        let kind: Vec<Kind> = grid.perm.iter().map(|&k| init.kind[k as usize]).collect();
        let (cand, pairs) = counts(&pos, &kind, &grid, reach, support);
        let np = tank.count() as f64;
        println!(
            "{label}: {} particles, {:.2} candidates and {:.2} pairs per particle, hit rate {:.1} %",
            tank.count(),
            cand as f64 / np,
            pairs as f64 / np,
            100.0 * pairs as f64 / cand as f64
        );
    }
}
