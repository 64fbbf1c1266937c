//! Time one §9 run (issue 14's percept speed; BENCHMARKS.md "§9 percept"):
//!
//!     cargo run --release -p mapless-core --example sec9_time -- FAMILY N SEED STRATEGY [MAX_MOTIONS]
//!     cargo run --release -p mapless-core --example sec9_time -- MAP.map:SCEN.scen QUERY 0 STRATEGY [MAX_MOTIONS]
//!
//! FAMILY at n = N with seed SEED (a family of `mapless families`), or query QUERY of a MovingAI
//! map; runs STRATEGY (vision, run seed SEED) under its default budget, or with at most
//! MAX_MOTIONS motions (and no distance limit). Prints |V|, motions, walked, reached, the
//! reason, seconds and milliseconds per motion.
use mapless_core::gen::generate;
use mapless_core::motion::Budget;
use mapless_core::movingai::{grid_to_scene, load_map, load_scen};
use mapless_core::*;
use std::time::Instant;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let n: f64 = a[1].parse().unwrap();
    let seed: u64 = a[2].parse().unwrap();
    let scene = if let Some((m, s)) = a[0].split_once(':') {
        let grid = load_map(&std::fs::read_to_string(m).unwrap()).unwrap();
        let qs = load_scen(&std::fs::read_to_string(s).unwrap()).unwrap();
        grid_to_scene(&grid, &qs[n as usize])
    } else {
        generate(&a[0], n, seed, &serde_json::Map::new()).unwrap()
    };
    let mut cfg = RunConfig::new(&a[3], SensorKind::Vision);
    cfg.seed = seed;
    if let Some(m) = a.get(4) {
        cfg.budget = Some(Budget { max_distance: f64::INFINITY, max_motions: m.parse().unwrap() });
    }
    let verts: usize = scene.obstacles.iter().map(|o| o.outline().len()).sum();
    let t0 = Instant::now();
    let r = run(&scene, &cfg).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "{} n={n} seed={seed} {} |V|~{verts} motions={} walked={:.1} reached={} reason={} {:.3}s {:.3}ms/motion",
        a[0], a[3], r.motions, r.walked, r.reached, r.reason, dt, 1e3 * dt / r.motions.max(1) as f64
    );
}
