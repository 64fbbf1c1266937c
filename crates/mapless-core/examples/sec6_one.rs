//! Debug helper: `cargo run --release --example sec6_one -- FAMILY HALF SEED vision|tactile [d1 d2 | rand]`
//! (or `-- SCENE.json squeeze|sealed SEED vision|tactile [d1 d2 | rand]`)
//! runs room-angled excluded=(d1, d2) (default (π/5, π/4)) or room-randomized on one generated
//! scene and prints whether it reached and why it stopped.
use mapless_core::strategies::room_angled::{navigate_excluded, Excluded, Policy};
use mapless_core::*;
use mapless_core::robot::Robot;
use mapless_core::motion::Budget;
use mapless_core::world::World;
use rand::SeedableRng;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (scene, seed, sensor, a) = if a[1].ends_with(".json") {
        // SCENE.json squeeze|sealed SEED vision|tactile [d1 d2 | rand]
        let mut scene = Scene::from_json(&std::fs::read_to_string(&a[1]).unwrap()).unwrap();
        scene.touching = if a[2] == "sealed" { mapless_core::scene::Touching::Sealed } else { mapless_core::scene::Touching::Squeeze };
        (scene, a[3].parse::<u64>().unwrap(), SensorKind::parse(&a[4]).unwrap(), a.clone())
    } else {
        let half: f64 = a[2].parse().unwrap();
        let seed: u64 = a[3].parse().unwrap();
        (gen::generate(&a[1], half, seed, &serde_json::Map::new()).unwrap(), seed, SensorKind::parse(&a[4]).unwrap(), a.clone())
    };
    let n = scene.n();
    let mut w = World::new(&scene, sensor, Budget { max_distance: 1e6 + 1e5 * n * n, max_motions: 5_000_000 }).unwrap();
    let (out, st) = {
        let mut r = Robot::new(&mut w);
        if a.get(5).map(|s| s.as_str()) == Some("rand") {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            { let (o, s, _) = mapless_core::strategies::room_randomized::navigate_stats(&mut r, 8.0, &mut rng); (o, s) }
        } else {
            let (d1, d2) = match (a.get(5), a.get(6)) {
                (Some(x), Some(y)) => (x.parse().unwrap(), y.parse().unwrap()),
                _ => (std::f64::consts::PI / 5.0, std::f64::consts::PI / 4.0),
            };
            navigate_excluded(&mut r, 8.0, Excluded::new(d1, d2), Policy::Refuse)
        }
    };
    println!("reached {} walked {:.3} reason {} endgames {}", w.reached(), w.walked(), out.reason(), st.endgames);
}
