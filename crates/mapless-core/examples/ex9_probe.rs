//! scratch (ex9): time each angled-room long-bars run.
use mapless_core::motion::Budget;
use mapless_core::robot::Robot;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::json;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let from: u64 = a.get(1).map(|s| s.parse().unwrap()).unwrap_or(0);
    let to: u64 = a.get(2).map(|s| s.parse().unwrap()).unwrap_or(200);
    let maxm: u64 = a.get(3).map(|s| s.parse().unwrap()).unwrap_or(5_000_000);
    let p = json!({"aspect_max": 20.0, "size_max": 40.0}).as_object().unwrap().clone();
    let sizes = [20.0, 40.0];
    for seed in from..to {
        let half = sizes[(seed as usize) % 2];
        let scene = gen::generate("angled-room", half, seed, &p).unwrap();
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let n = scene.n();
            let t0 = std::time::Instant::now();
            let mut w = World::new(&scene, sensor, Budget { max_distance: 1e5 + 1e4 * n * n, max_motions: maxm }).unwrap();
            let (out, _st) = { let mut r = Robot::new(&mut w); mapless_core::strategies::room_angled::navigate_stats(&mut r, 8.0) };
            let el = t0.elapsed().as_secs_f64();
            if el > 0.2 || !w.reached() {
                println!("seed {seed} {sensor:?}: {el:.2}s motions {} trace {} walked {:.1} reached {} {}", w.motions(), w.trace().len(), w.walked(), w.reached(), out.reason());
            }
        }
    }
}
