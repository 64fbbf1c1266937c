//! `cargo run --release --example optimum3_path SCENE.json`: the 3-D bracket and its upper path.
fn main() {
    let path = std::env::args().nth(1).expect("usage: optimum3_path SCENE.json");
    let scene = mapless_core::Scene::from_json(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let o = mapless_core::optimum3::optimum3(&scene).unwrap();
    println!("lower {} upper {} gap {} rounds {} cells {}", o.lower, o.upper, o.gap(), o.stats.rounds, o.stats.cells);
    for p in &o.path {
        println!("{:?}", p);
    }
}
