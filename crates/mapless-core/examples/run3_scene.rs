//! Debug helper: `cargo run --release --example run3_scene -- SCENE3.json STRATEGY [vision|tactile] [TAIL]`
//! runs a 3-D strategy and prints the outcome, walked, motions, contacts and the last TAIL trace points.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("read scene");
    let scene = mapless_core::Scene::from_json(&text).expect("scene");
    let sensor = mapless_core::SensorKind::parse(a.get(3).map(|s| s.as_str()).unwrap_or("tactile")).unwrap();
    let tail: usize = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(0);
    let cfg = mapless_core::RunConfig::new(&a[2], sensor);
    let r = mapless_core::run3::run3(&scene, &cfg).expect("run");
    println!(
        "reached {} reason {} walked {:.3} motions {} contacts {} trace {}",
        r.reached,
        r.reason,
        r.walked,
        r.motions,
        r.contacts,
        r.trace.len()
    );
    let k = r.trace.len().saturating_sub(tail);
    for (i, p) in r.trace.iter().enumerate().skip(k) {
        println!("{i} {:.6} {:.6} {:.6}", p.x, p.y, p.z);
    }
}
