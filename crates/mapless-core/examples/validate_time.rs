//! Time `Scene::from_json` (parse + validate) of a scene file: `cargo run --release --example
//! validate_time -- FILE`. BENCHMARKS.md, "Validation".
fn main() {
    let path = std::env::args().nth(1).expect("usage: validate_time FILE");
    let text = std::fs::read_to_string(&path).expect("read");
    let t = std::time::Instant::now();
    let r = mapless_core::Scene::from_json(&text);
    println!("{path}: {:?} in {:.3} s", r.map(|s| s.obstacles.len()), t.elapsed().as_secs_f64());
}
