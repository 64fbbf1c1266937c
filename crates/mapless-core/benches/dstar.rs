//! Benchmark of dstar-lite's replanning work (issue 17): vertices expanded by the first plan
//! and per replan (a replan follows each reveal under vision, each blocked move under tactile),
//! on the `rects-point` family. A plain main (harness = false) printing a Markdown table:
//!
//!     cargo bench -p mapless-core --bench dstar              # n = 16, 64, 256
//!     cargo bench -p mapless-core --bench dstar -- 16 64     # chosen n only
//!
//! Mean over seeds 0..3. "from scratch" is the first plan's count, what each replan would
//! cost a planner that starts over (the grid's first plan runs from the same start to the same
//! goal with less known, so it is a lower estimate of a fresh plan's work later on).

use mapless_core::motion::Budget;
use mapless_core::robot::Robot;
use mapless_core::strategies::dstar_lite::navigate_stats;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::Map;
use std::time::Instant;

fn main() {
    let mut ns: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    if ns.is_empty() {
        ns = vec![16.0, 64.0, 256.0];
    }
    println!("| version | sensor | n | seeds | reached | first plan: expanded | replans | expanded per replan | per replan / first plan | s per run |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (version, sensor) in [("grid", SensorKind::Vision), ("grid", SensorKind::Tactile), ("any-angle", SensorKind::Vision)] {
        for &n in &ns {
            let seeds = 3u64;
            let (mut reached, mut first, mut replans, mut rexp, mut secs) = (0, 0u64, 0u64, 0u64, 0.0);
            for seed in 0..seeds {
                let scene = gen::generate("rects-point", n, seed, &Map::new()).expect("scene");
                let mut w = World::new(&scene, sensor, Budget { max_distance: 1e3 * n, max_motions: 10_000_000 }).unwrap();
                let t = Instant::now();
                let (_, st) = navigate_stats(&mut Robot::new(&mut w), version == "any-angle", 1.0, 1.0);
                secs += t.elapsed().as_secs_f64();
                reached += w.reached() as u64;
                first += st.initial;
                replans += st.replans;
                rexp += st.replan_expanded;
            }
            let per = if replans > 0 { rexp as f64 / replans as f64 } else { 0.0 };
            let f = first as f64 / seeds as f64;
            println!(
                "| {version} | {} | {n} | {seeds} | {reached} | {f:.0} | {:.1} | {per:.1} | {:.3} | {:.3} |",
                sensor.name(),
                replans as f64 / seeds as f64,
                if f > 0.0 { per / f } else { 0.0 },
                secs / seeds as f64
            );
        }
    }
}
