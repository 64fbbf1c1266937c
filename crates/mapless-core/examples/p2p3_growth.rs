//! 3-D point-to-point (§7.2, Theorem 7.4) on `cuboids-point`: one JSON line per run with the
//! walked distance, |s − t| and the per-stage record (bench/experiments/p2p3_growth.py fits and
//! plots them). `cargo run --release --example p2p3_growth -- FAMILY PARAMS_JSON NS SEEDS SENSOR`
//! e.g. `... -- cuboids-point '{}' 16,32,64 5 tactile`.
use mapless_core::gen::generate;
use mapless_core::run::RunConfig;
use mapless_core::run3::run3;
use mapless_core::sensor::SensorKind;
use serde_json::{json, Map, Value};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let fam = a.get(1).map(|s| s.as_str()).unwrap_or("cuboids-point");
    let params: Map<String, Value> = serde_json::from_str(a.get(2).map(|s| s.as_str()).unwrap_or("{}")).unwrap();
    let ns: Vec<f64> = a.get(3).map(|s| s.as_str()).unwrap_or("16,32,64").split(',').map(|x| x.parse().unwrap()).collect();
    let seeds: u64 = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(5);
    let sensor = if a.get(5).map(|s| s.as_str()) == Some("vision") { SensorKind::Vision } else { SensorKind::Tactile };
    let strategy = a.get(6).map(|s| s.as_str()).unwrap_or("point-to-point");
    for &n in &ns {
        for seed in 0..seeds {
            let scene = generate(fam, n, seed, &params).unwrap();
            let t0 = std::time::Instant::now();
            let r = run3(&scene, &RunConfig { seed, ..RunConfig::new(strategy, sensor) }).unwrap();
            let s = &scene.start;
            let t = match &scene.target { mapless_core::scene::Target::Point(t) => t.clone(), _ => panic!("point target") };
            let d = ((t[0] - s[0]).powi(2) + (t[1] - s[1]).powi(2) + (t[2] - s[2]).powi(2)).sqrt();
            let l1 = (t[0] - s[0]).abs() + (t[1] - s[1]).abs() + (t[2] - s[2]).abs();
            println!("{}", json!({"n": n, "seed": seed, "obstacles": scene.obstacles.len(), "reached": r.reached, "reason": r.reason,
                "walked": r.walked, "dist": d, "l1": l1, "record": r.strategy_record, "secs": t0.elapsed().as_secs_f64()}));
        }
    }
}
