//! tangent-bug (Kamon, Rivlin and Rimon) by name on its paper's cases: a local minimum, R = 0,
//! R large; and on the random property scenes, under several ranges: reaches every target (the
//! squeeze scenes are connected), a clean trace, never shorter than d(S).
mod common;
use common::scenes::random_scene;
use mapless_core::motion::Budget;
use mapless_core::optimum::optimum;
use mapless_core::robot::Robot;
use mapless_core::strategies::tangent_bug::{navigate_stats, TangentStats};
use mapless_core::world::{World, WorldOptions};
use mapless_core::*;

fn scene(start: [f64; 2], target: [f64; 2], obstacles: &str) -> Scene {
    Scene::from_json(&format!(
        r#"{{"format": "mapless/scene@1", "name": "tb", "dim": 2, "start": {start:?},
            "target": {{"kind": "point", "at": {target:?}}}, "obstacles": [{obstacles}]}}"#
    ))
    .unwrap()
}

fn run_tb(s: &Scene, r: f64) -> (bool, String, f64, Vec<(f64, f64)>, TangentStats, Vec<usize>) {
    let opts = WorldOptions { vision_range: Some(r), ..Default::default() };
    let mut w = World::with_options(s, SensorKind::Vision, Budget { max_distance: 1e5, max_motions: 100_000 }, opts).unwrap();
    let (out, st) = navigate_stats(&mut Robot::new(&mut w));
    let first_reveal = w.reveals().iter().map(|r| r.trace_index).collect();
    (w.reached(), out.reason(), w.walked(), w.trace().iter().map(|p| (p.x, p.y)).collect(), st, first_reveal)
}

/// A cup open towards the start, the target behind its bottom: heading straight in is a local
/// minimum of the distance to the target; TangentBug must follow the boundary out of it.
const CUP: &str = r#"{"kind": "polygon", "vertices": [[4, -4], [8, -4], [8, 4], [4, 4], [4, 3], [7, 3], [7, -3], [4, -3]]}"#;

#[test]
fn tangent_bug_local_minimum_cup() {
    let s = scene([5.0, 0.0], [12.0, 0.0], CUP);
    let d = optimum(&s).unwrap().length;
    for r in [0.0, 1.5, 100.0, f64::INFINITY] {
        let (reached, reason, walked, trace, st, _) = run_tb(&s, r);
        assert!(reached, "R = {r}: {reason}");
        assert!(common::penetration(&s, &trace, 1e-9).is_none(), "R = {r}");
        assert!(st.follows >= 1, "R = {r}: the cup's bottom is a local minimum ({st:?})");
        assert!(walked >= d * (1.0 - 1e-9), "R = {r}");
        assert!(walked <= 3.0 * d, "R = {r}: walked {walked} vs d {d}");
    }
}

#[test]
fn tangent_bug_range_zero_is_touch_only() {
    // R = 0: nothing is known before the first contact; it walks like a bug, into the box and
    // round it.
    let s = scene([0.0, 0.0], [10.0, 0.0], r#"{"kind": "rect", "min": [4, -1], "max": [5, 2]}"#);
    let (reached, reason, walked, trace, st, reveals) = run_tb(&s, 0.0);
    assert!(reached, "{reason}");
    assert_eq!(trace[1], (4.0, 0.0), "straight to the box");
    assert_eq!(reveals, vec![1], "revealed when touched, not before");
    assert!(st.follows == 1, "{st:?}");
    // Down the shorter way (1), across (1), up to the m-line's level and on: 4 + 1 + 1 + √(25+1).
    assert!((walked - (4.0 + 1.0 + 1.0 + 26f64.sqrt())).abs() < 1e-9, "walked {walked}");
}

#[test]
fn tangent_bug_range_large_walks_the_tangent_graph() {
    // R large on convex obstacles in the open: the local tangent graph is the global one near
    // the robot, and TangentBug walks the shortest path round a single box exactly.
    let s = scene([0.0, 0.0], [10.0, 0.0], r#"{"kind": "rect", "min": [4, -1], "max": [5, 2]}"#);
    let d = optimum(&s).unwrap().length;
    let (reached, reason, walked, _, st, _) = run_tb(&s, 1000.0);
    assert!(reached, "{reason}");
    assert!((walked - d).abs() <= 1e-9 * d, "walked {walked}, d(S) {d}");
    assert_eq!(st.follows, 0, "no local minimum round a box in the open");
    // And never worse than R = 0 on the same box.
    let (_, _, w0, _, _, _) = run_tb(&s, 0.0);
    assert!(walked <= w0);
}

#[test]
fn tangent_bug_random_scenes_reach_under_every_range() {
    let mut runs = 0;
    let mut walked = [0.0f64; 4];
    for seed in 0..600u64 {
        let s = random_scene(seed);
        if s.obstacles.iter().any(|o| o.is_segment()) {
            continue; // zero-width walls have no interior; see below
        }
        let d = optimum(&s).unwrap().length;
        for (k, r) in [0.0, 2.0, 10.0, f64::INFINITY].into_iter().enumerate() {
            let (reached, reason, w, trace, _, _) = run_tb(&s, r);
            runs += 1;
            assert!(reached, "seed {seed} R = {r}: {reason}\n{}", s.to_json());
            assert!(common::penetration(&s, &trace, 1e-9).is_none(), "seed {seed} R = {r}");
            assert!(w >= d * (1.0 - 1e-9), "seed {seed} R = {r}");
            walked[k] += w / d;
        }
    }
    eprintln!("{runs} runs; mean walked/d(S) at R = 0, 2, 10, inf: {:?}", walked.map(|x| x / (runs / 4) as f64));
    assert!(runs >= 200);
}
