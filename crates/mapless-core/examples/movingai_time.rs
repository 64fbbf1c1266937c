//! Time the exact optimum on every query of a MovingAI map.
//!
//!     cargo run --release -p mapless-core --example movingai_time -- MAP.map SCEN.scen [K]
//!
//! Prints per-query lines (first K, default 5) and a summary: queries, obstacles after
//! merging, total / mean / max seconds.

use mapless_core::movingai::{grid_to_scene, load_map, load_scen};
use mapless_core::optimum::optimum;
use std::time::Instant;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let grid = load_map(&std::fs::read_to_string(&a[0]).unwrap()).unwrap();
    let qs = load_scen(&std::fs::read_to_string(&a[1]).unwrap()).unwrap();
    let k: usize = a.get(2).map(|s| s.parse().unwrap()).unwrap_or(5);
    let (mut total, mut max, mut nobs) = (0.0f64, 0.0f64, 0);
    for (i, q) in qs.iter().enumerate() {
        let s = grid_to_scene(&grid, q);
        nobs = s.obstacles.len();
        let t = Instant::now();
        let o = optimum(&s).unwrap();
        let dt = t.elapsed().as_secs_f64();
        total += dt;
        max = max.max(dt);
        if i < k {
            println!("query {i}: ({},{})->({},{}) d = {:.9} ({:?}) in {dt:.4} s", q.sx, q.sy, q.gx, q.gy, o.length, o.kind);
        }
    }
    println!("{} queries, {nobs} obstacles, total {total:.3} s, mean {:.4} s, max {max:.4} s", qs.len(), total / qs.len() as f64);
}
