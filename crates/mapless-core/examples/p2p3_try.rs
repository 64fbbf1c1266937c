//! Scratch: 3-D point-target strategies on the point families (not a test; `p2p3_growth` is the
//! measurement). `cargo run --release --example p2p3_try -- [SEEDS]`.
use mapless_core::gen::generate;
use mapless_core::run::RunConfig;
use mapless_core::run3::run3;
use mapless_core::sensor::SensorKind;
use serde_json::{json, Map, Value};
fn main() {
    let seeds: u64 = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(12);
    let cases = vec![("cuboids-point", json!({})), ("cuboid-lattice", json!({"target": "point"})), ("cuboid-lattice", json!({"target": "corner"}))];
    for (fam, p) in cases {
        let params: Map<String, Value> = p.as_object().unwrap().clone();
        for st in ["point-to-point", "greedy", "bug2"] {
            for sensor in [SensorKind::Tactile, SensorKind::Vision] {
                let mut ok = 0;
                let mut fails = vec![];
                for seed in 0..seeds {
                    let n = [8.0, 13.0, 21.0, 34.0][(seed % 4) as usize];
                    let scene = generate(fam, n, seed, &params).unwrap();
                    let r = run3(&scene, &RunConfig { seed, ..RunConfig::new(st, sensor) }).unwrap();
                    if r.reached { ok += 1 } else { fails.push(format!("s{seed} n{n}: {}", r.reason)) }
                }
                println!("{fam} {p} {st} {sensor:?}: {ok}/{seeds}");
                for f in fails.iter().take(3) { println!("    {f}"); }
            }
        }
    }
}
