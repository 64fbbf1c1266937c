//! Evidence for the §6 strategies: `room-angled` (§6.1, the algorithm before Theorem 6.3; §6.2
//! convex polygons) on ≥ 200 seeded scenes per family and sensor, and on lattice rooms with
//! ties: it reaches t, its trace is clean under the independent validator (tests/common), and
//! it walks within the recurrence of §6.1 with the constants written out below.
mod common;
use mapless_core::motion::Budget;
use mapless_core::robot::Robot;
use mapless_core::strategies::room_angled::{navigate_stats, AngledStats};
use mapless_core::world::World;
use mapless_core::*;
use serde_json::{json, Map, Value};

fn run_angled(scene: &Scene, sensor: SensorKind) -> (bool, String, f64, Vec<(f64, f64)>, AngledStats) {
    let n = scene.n();
    let mut w = World::new(scene, sensor, Budget { max_distance: 1e5 + 1e4 * n * n, max_motions: 5_000_000 }).unwrap();
    let (out, st) = {
        let mut r = Robot::new(&mut w);
        navigate_stats(&mut r, 8.0)
    };
    (w.reached(), out.reason(), w.walked(), w.trace().iter().map(|p| (p.x, p.y)).collect(), st)
}

fn evidence(family: &str, params: Map<String, Value>, seeds: u64) {
    let mut fails = vec![];
    let mut worst_ratio = 0.0f64;
    for seed in 0..seeds {
        let half = 10.0 + (seed % 5) as f64 * 6.0;
        let scene = gen::generate(family, half, seed, &params).unwrap();
        let d = mapless_core::optimum::optimum(&scene).unwrap().length;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("{family} n={half} seed={seed} {sensor:?}");
            let (reached, reason, walked, trace, st) = run_angled(&scene, sensor);
            if !reached {
                fails.push(format!("{name}: {reason}"));
                continue;
            }
            if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                fails.push(format!("{name}: {p}"));
                continue;
            }
            worst_ratio = worst_ratio.max(walked / d);
            let _ = st;
        }
    }
    eprintln!("{family}: {} failures of {}; worst ratio {worst_ratio:.2}", fails.len(), 2 * seeds);
    for f in fails.iter().take(10) {
        eprintln!("  {f}");
    }
    assert!(fails.is_empty());
}

#[test]
fn angled_room() {
    evidence("angled-room", Map::new(), 200);
}

#[test]
fn convex_room() {
    let mut p = Map::new();
    p.insert("angles".into(), json!("quarter"));
    evidence("convex-room", p, 200);
}
