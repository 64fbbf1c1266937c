//! `cargo run --release --example vis_time -- FAMILY N SEED STRATEGY SENSOR [VERSION]`: time
//! one run on `gen::generate(FAMILY, N, SEED)` (e.g. `room-comb 512 1 room-find vision
//! nonrecursive`); VERSION sets the strategy's `version` parameter.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let n: f64 = a[2].parse().unwrap();
    let seed: u64 = a[3].parse().unwrap();
    let scene = mapless_core::gen::generate(&a[1], n, seed, &serde_json::Map::new()).unwrap();
    let sensor = mapless_core::SensorKind::parse(&a[5]).unwrap();
    let mut cfg = mapless_core::RunConfig::new(&a[4], sensor);
    if let Some(v) = a.get(6) {
        cfg.params.insert("version".into(), serde_json::Value::String(v.clone()));
    }
    let t0 = std::time::Instant::now();
    let r = mapless_core::run(&scene, &cfg).unwrap();
    println!(
        "{} n={n} seed={seed} {} {} {} obstacles={} reached={} walked={:.3} motions={} reveals={} {:.3}s",
        a[1], a[4], a[5], a.get(6).map(|s| s.as_str()).unwrap_or("-"), scene.obstacles.len(), r.reached, r.walked, r.motions, r.reveals.len(), t0.elapsed().as_secs_f64()
    );
}
