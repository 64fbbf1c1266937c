//! `cargo run --release --example time_run -- N STRATEGY SENSOR`: time one run on
//! `gen::random_rects(N, 0.25, 1)`.
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let n: usize = a[1].parse().unwrap();
    let scene = mapless_core::gen::random_rects(n, 0.25, 1);
    let sensor = mapless_core::SensorKind::parse(&a[3]).unwrap();
    let t0 = std::time::Instant::now();
    let r = mapless_core::run(&scene, &mapless_core::RunConfig::new(&a[2], sensor)).unwrap();
    println!("n={n} {} {} reached={} walked={:.1} motions={} reveals={} {:.3}s", a[2], a[3], r.reached, r.walked, r.motions, r.reveals.len(), t0.elapsed().as_secs_f64());
}
