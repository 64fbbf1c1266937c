//! Debug helper: `cargo run --example run_scene -- SCENE.json STRATEGY [vision|tactile]`
//! prints the run result as JSON.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("read scene");
    let scene = mapless_core::Scene::from_json(&text).expect("scene");
    let sensor = mapless_core::SensorKind::parse(a.get(3).map(|s| s.as_str()).unwrap_or("tactile")).unwrap();
    let r = mapless_core::run(&scene, &mapless_core::RunConfig::new(&a[2], sensor)).expect("run");
    println!("{}", serde_json::to_string(&r.to_value()).unwrap());
}
