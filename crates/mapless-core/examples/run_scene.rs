//! Debug helper: `cargo run --example run_scene -- SCENE.json STRATEGY [vision|tactile] [k=v ...]`
//! prints the run result as JSON.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("read scene");
    let scene = mapless_core::Scene::from_json(&text).expect("scene");
    let sensor = mapless_core::SensorKind::parse(a.get(3).map(|s| s.as_str()).unwrap_or("tactile")).unwrap();
    let mut cfg = mapless_core::RunConfig::new(&a[2], sensor);
    for kv in a.iter().skip(4) {
        let (k, v) = kv.split_once('=').expect("k=v");
        cfg.params.insert(k.into(), serde_json::json!(v));
    }
    let r = mapless_core::run(&scene, &cfg).expect("run");
    println!("{}", serde_json::to_string(&r.to_value()).unwrap());
}
