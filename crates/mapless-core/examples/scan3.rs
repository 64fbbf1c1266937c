//! Debug helper: `cargo run --release --example scan3 -- FAMILY STRATEGY SENSOR SEEDS [k=v ...]`
//! runs a 3-D strategy on seeds 0..SEEDS of a family (n cycling 8, 13, 21, 34 like tests/property3.rs,
//! or the env list NS=a,b,...)
//! and prints each run that does not reach (with its n, seed, reason, walked/n).
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let sensor = mapless_core::SensorKind::parse(&a[3]).unwrap();
    let seeds: u64 = a[4].parse().unwrap();
    let mut params = serde_json::Map::new();
    for kv in a.iter().skip(5) {
        let (k, v) = kv.split_once('=').expect("k=v");
        let val = v.parse::<f64>().map(|x| serde_json::json!(x)).unwrap_or(serde_json::json!(v));
        params.insert(k.into(), val);
    }
    let (mut bad, mut worst) = (0, 0.0f64);
    let ns: Vec<f64> = std::env::var("NS")
        .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or(vec![8.0, 13.0, 21.0, 34.0]);
    for seed in 0..seeds {
        let n = ns[(seed % ns.len() as u64) as usize];
        let scene = mapless_core::gen::generate(&a[1], n, seed, &params).unwrap();
        let cfg = mapless_core::RunConfig::new(&a[2], sensor);
        let r = mapless_core::run3::run3(&scene, &cfg).expect("run");
        worst = worst.max(r.walked / n);
        if !r.reached {
            bad += 1;
            println!("n {n} seed {seed}: {} walked/n {:.1} motions {} contacts {}", r.reason, r.walked / n, r.motions, r.contacts);
        }
    }
    println!("{bad} of {seeds} not reached; worst walked/n {worst:.1}");
}
