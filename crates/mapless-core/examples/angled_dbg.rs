use mapless_core::motion::Budget;
use mapless_core::robot::Robot;
use mapless_core::world::World;
use mapless_core::*;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let fam = &a[1];
    let n: f64 = a[2].parse().unwrap();
    let seed: u64 = a[3].parse().unwrap();
    let sensor = if a[4] == "v" { SensorKind::Vision } else { SensorKind::Tactile };
    let pm: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&std::env::var("P").unwrap_or("{}".into())).unwrap();
    let scene = gen::generate(fam, n, seed, &pm).unwrap();
    let mut w = World::new(&scene, sensor, Budget { max_distance: 1e7, max_motions: 5_000_000 }).unwrap();
    let (out, st) = { let mut r = Robot::new(&mut w); mapless_core::strategies::room_angled::navigate_stats(&mut r, 8.0) };
    println!("{:?} walked {} {:?}", out, w.walked(), st);
    let tr = w.trace(); if let Some(i) = tr.iter().position(|p| !p.is_finite()) { println!("first NaN at {i} of {}: before {:?}", tr.len(), &tr[i.saturating_sub(4)..(i+1).min(tr.len())]); }
    if a.len() > 5 { std::fs::write(&a[5], serde_json::to_string(&scene.to_value()).unwrap()).unwrap(); }
}
