//! dstar-lite (Koenig and Likhachev) under the freespace assumption: both versions, both
//! sensors, on named cases and on the random property scenes.
mod common;
use common::scenes::random_scene;
use mapless_core::optimum::optimum;
use mapless_core::*;
use serde_json::json;

fn cfg(sensor: SensorKind, version: &str, cell: f64) -> RunConfig {
    let mut c = RunConfig::new("dstar-lite", sensor);
    c.params.insert("version".into(), json!(version));
    c.params.insert("cell".into(), json!(cell));
    c
}

fn wall_scene() -> Scene {
    Scene::from_json(
        r#"{"format": "mapless/scene@1", "name": "box", "dim": 2, "start": [0, 0],
            "target": {"kind": "point", "at": [20, 0.5]}, "obstacles": [{"kind": "rect", "min": [8, -6], "max": [9, 5]}]}"#,
    )
    .unwrap()
}

#[test]
fn dstar_grid_goes_round_a_wall_under_both_sensors() {
    let s = wall_scene();
    let d = optimum(&s).unwrap().length;
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        for cell in [1.0, 0.5] {
            let r = run(&s, &cfg(sensor, "grid", cell)).unwrap();
            assert!(r.reached, "{sensor:?} cell {cell}: {}", r.reason);
            assert!(common::penetration(&s, &common::tuples(&r), 1e-9).is_none());
            assert!(r.walked >= d * (1.0 - 1e-9));
            if sensor == SensorKind::Vision {
                // Known from the first look: an 8-connected path, within the octile factor
                // (1.0824) of d(S) plus a cell at each end.
                assert!(r.walked <= 1.0824 * d + 4.0 * cell, "cell {cell}: walked {} vs d {d}", r.walked);
            }
        }
    }
}

#[test]
fn dstar_grid_tactile_replans_at_each_blocked_edge() {
    use mapless_core::motion::Budget;
    use mapless_core::robot::Robot;
    use mapless_core::strategies::dstar_lite::navigate_stats;
    use mapless_core::world::World;
    let s = wall_scene();
    let mut w = World::new(&s, SensorKind::Tactile, Budget { max_distance: 1e5, max_motions: 100_000 }).unwrap();
    let (out, st) = navigate_stats(&mut Robot::new(&mut w), false, 1.0, 1.0);
    assert!(w.reached(), "{}", out.reason());
    assert!(st.replans >= 1 && st.replans as u64 == w.contacts(), "one replan per contact: {st:?}, contacts {}", w.contacts());
    assert!(st.initial > 0 && st.replan_expanded > 0, "{st:?}");
}

#[test]
fn dstar_any_angle_vision_walks_the_known_tangent_graph() {
    let s = wall_scene();
    let d = optimum(&s).unwrap().length;
    let r = run(&s, &cfg(SensorKind::Vision, "any-angle", 1.0)).unwrap();
    assert!(r.reached, "{}", r.reason);
    assert!((r.walked - d).abs() <= 1e-9 * d, "walked {} vs d(S) {d}", r.walked);
    let t = run(&s, &cfg(SensorKind::Tactile, "any-angle", 1.0)).unwrap();
    assert!(!t.reached && t.reason.contains("needs vision"), "{}", t.reason);
}

#[test]
fn dstar_random_scenes() {
    let (mut runs, mut reached) = (0, [0usize; 3]);
    for seed in 0..150u64 {
        let s = random_scene(seed);
        let d = optimum(&s).unwrap().length;
        for (k, (sensor, version)) in
            [(SensorKind::Vision, "any-angle"), (SensorKind::Vision, "grid"), (SensorKind::Tactile, "grid")].into_iter().enumerate()
        {
            let r = run(&s, &cfg(sensor, version, 0.5)).unwrap();
            runs += 1;
            assert!(common::penetration(&s, &common::tuples(&r), 1e-9).is_none(), "seed {seed} {version} {sensor:?}");
            if r.reached {
                reached[k] += 1;
                assert!(r.walked >= d * (1.0 - 1e-9));
            } else {
                assert!(r.reason.starts_with("failed") || r.reason.starts_with("budget"), "seed {seed}: {}", r.reason);
            }
            if version == "any-angle" {
                // Every squeeze scene is connected, and the known obstacles' shortest path
                // only improves with what is seen.
                assert!(r.reached, "seed {seed} any-angle: {}\n{}", r.reason, s.to_json());
            }
        }
    }
    eprintln!("{runs} runs; reached (any-angle vision, grid vision, grid tactile) of 150 each: {reached:?}");
}
