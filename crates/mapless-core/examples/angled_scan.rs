//! Scan seeds of a §6 family with room-angled under both sensors: failures, how many runs ran a
//! binary search or its endgame, the worst walked/n. `cargo run --release -p mapless-core --example
//! angled_scan -- FAMILY N SEEDS ASPECT_MAX SIZE_MAX DENSITY` (bench/, not CI).
use mapless_core::motion::Budget;
use mapless_core::robot::Robot;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::json;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let fam = &a[1];
    let n: f64 = a[2].parse().unwrap();
    let seeds: u64 = a[3].parse().unwrap();
    let mut p = serde_json::Map::new();
    p.insert("aspect_max".into(), json!(a[4].parse::<f64>().unwrap()));
    p.insert("size_max".into(), json!(a[5].parse::<f64>().unwrap()));
    p.insert("density".into(), json!(a[6].parse::<f64>().unwrap()));
    let (mut s, mut e, mut fails) = (0, 0, 0);
    let mut worst: f64 = 0.0;
    for seed in 0..seeds {
        let scene = gen::generate(fam, n, seed, &p).unwrap();
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let mut w = World::new(&scene, sensor, Budget { max_distance: 1e8, max_motions: 5_000_000 }).unwrap();
        let (out, st) = { let mut r = Robot::new(&mut w); mapless_core::strategies::room_angled::navigate_stats(&mut r, 8.0) };
        if !w.reached() { fails += 1; println!("FAIL seed {seed} {sensor:?}: {out:?}"); }
        if st.searches > 0 { s += 1; }
        if st.endgames > 0 { e += 1; if e < 4 { println!("endgame seed {seed} {sensor:?}"); } }
        worst = worst.max(w.walked() / n);
        }
    }
    println!("runs {} searches {s} endgames {e} fails {fails} worst walked/n {worst:.1}", 2 * seeds);
}
