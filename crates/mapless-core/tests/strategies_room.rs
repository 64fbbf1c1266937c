//! Evidence for `room-find` (§3, Algorithm Oriented-Room-Find, Theorems 3.1 and 3.2; tactile
//! §5): on ≥ 200 seeded rooms per start placement, version and sensor it reaches t, never
//! penetrates an obstacle, and walks within the bound of the section's proof.
mod common;
use common::bounds::*;
use mapless_core::strategies::room_find::Version;
use mapless_core::*;
use serde_json::{json, Map};

const SEEDS: u64 = 200;
fn evidence(start: &str, version: Version) {
    let mut params = Map::new();
    params.insert("start".into(), json!(start));
    evidence_on("rects-room", params, start, version);
}

fn evidence_on(family: &str, params: Map<String, serde_json::Value>, start: &str, version: Version) {
    let mut worst = 0.0f64;
    let mut worst_ratio = 0.0f64;
    let mut worst_parts = [0.0f64; 3];
    for seed in 0..SEEDS {
        let half = 12.0 + (seed % 6) as f64 * 7.0; // room half-side n: 12, 19, 26, ...
        let scene = gen::generate(family, half, seed, &params).unwrap();
        let d = mapless_core::optimum::optimum(&scene).unwrap().length;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("{family} {start} {version:?} n={half} seed={seed} {sensor:?}");
            let (reached, reason, walked, trace, st) = run_room(&scene, sensor, version);
            assert!(reached, "{name}: {reason}");
            if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                panic!("{name}: {p}");
            }
            // Walking to the corner first (Theorem 3.1's remark) costs at most 6n in [0,2n]².
            let to_corner = if start == "corner" { 0.0 } else { 6.0 * half };
            let tactile = sensor == SensorKind::Tactile;
            let f = check_iterations(&name, &st, version, tactile);
            for k in 0..3 {
                worst_parts[k] = worst_parts[k].max(f[k]);
            }
            let (big_n, n) = (st.n_long, st.n_short);
            let bound = room_bound(version, big_n, n, tactile) + to_corner;
            assert!(walked <= bound, "{name}: walked {walked} > bound {bound} ({st:?})");
            assert!(d >= half * 2f64.sqrt() * (1.0 - 1e-9) || start != "corner", "{name}: d(S) = {d} < n√2");
            worst = worst.max(walked / bound);
            worst_ratio = worst_ratio.max(walked / d);
        }
    }
    eprintln!(
        "{family} {start} {version:?}: {} runs; worst walked/bound = {worst:.4}; worst ratio R/d = {worst_ratio:.2}; \
         worst iterations/(2⌈n/m⌉+1) = {:.3}, Steps 2+3/(n+2N) = {:.3}, Step 1/bound = {:.3}",
        2 * SEEDS,
        worst_parts[0],
        worst_parts[1],
        worst_parts[2]
    );
}

#[test]
fn room_find_nonrecursive_corner() {
    evidence("corner", Version::NonRecursive);
}

#[test]
fn room_find_recursive_corner() {
    evidence("corner", Version::Recursive);
}

/// The comb of tall bars (many iterations, long greedy paths), both versions.
#[test]
fn room_find_comb() {
    evidence_on("room-comb", Map::new(), "corner", Version::Recursive);
    evidence_on("room-comb", Map::new(), "corner", Version::NonRecursive);
}

/// The comb at the sizes of the README's head-to-head, where the exactness bugs of session 2
/// showed (a greedy path meeting the old monotone path a rounding error off its line): both
/// versions reach t, never penetrate, and keep the proof's per-iteration bounds.
#[test]
fn room_find_comb_large_n() {
    for n in [4096.0, 16384.0] {
        for seed in 0..2 {
            let scene = gen::generate("room-comb", n, seed, &Map::new()).unwrap();
            for version in [Version::Recursive, Version::NonRecursive] {
                let name = format!("room-comb n={n} seed={seed} {version:?}");
                let (reached, reason, walked, trace, st) = run_room(&scene, SensorKind::Tactile, version);
                assert!(reached, "{name}: {reason}");
                if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                    panic!("{name}: {p}");
                }
                let _ = check_iterations(&name, &st, version, true);
                let b = room_bound(version, st.n_long, st.n_short, true);
                assert!(walked <= b, "{name}: walked {walked} > {b}");
            }
        }
    }
}

#[test]
fn room_find_start_on_boundary() {
    evidence("boundary", Version::Recursive);
    evidence("boundary", Version::NonRecursive);
}

#[test]
fn room_find_start_inside() {
    evidence("inside", Version::Recursive);
}

/// The recursion is exercised: at n large enough the recursive version makes recursive calls
/// and reaches base cases.
#[test]
fn room_find_recursion_happens() {
    let scene = gen::generate("rects-room", 300.0, 1, &Map::new()).unwrap();
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let (reached, reason, walked, trace, st) = run_room(&scene, sensor, Version::Recursive);
        assert!(reached, "{reason}");
        assert!(common::penetration(&scene, &trace, 1e-9).is_none());
        assert!(st.max_depth >= 1 && st.base_cases > 0, "{st:?}");
        eprintln!("n=300 {sensor:?}: walked {walked:.0}, {st:?}");
    }
}

#[test]
fn room_find_refuses_scenes_outside_its_model() {
    // No bounds: not a room; a triangle in the room: not an oriented rectangle. Either is
    // refused before any motion, naming the precondition (issue 9: one outcome, not "reached
    // or a precondition reason").
    let s = gen::generate("rects-point", 20.0, 0, &Map::new()).unwrap();
    let tri = Scene::from_json(
        r#"{"format":"mapless/scene@1","name":"tri","dim":2,"start":[0,0],"target":{"kind":"point","at":[10,10]},
        "bounds":{"min":[0,0],"max":[20,20]},
        "obstacles":[{"kind":"polygon","vertices":[[3,2],[17,2],[10,9]]}]}"#,
    )
    .unwrap();
    for (scene, pre) in [(&s, "precondition room "), (&tri, "precondition oriented-rectangles ")] {
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            match run(scene, &RunConfig::new("room-find", sensor)) {
                Err(Error::Unsupported(m)) => assert!(m.contains(pre), "{m}"),
                other => panic!("{sensor:?}: expected UnsupportedError naming {pre:?}, got {other:?}"),
            }
        }
    }
}

/// Rectangular rooms (§3 end, Theorem 3.2): [0, 2rn] × [0, 2n], t = (rn, n), r = N/n in [1, 4];
/// the paper's T(n, r) = O(r·n·2^√(3 log n)), here against c·r·n·2^√(3 log n) with c = 16(2 + √2)
/// (tactile 13c) for the recursive version.
#[test]
fn room_find_rectangular_rooms() {
    let mut worst = 0.0f64;
    for seed in 0..SEEDS {
        let half = 10.0 + (seed % 5) as f64 * 6.0;
        let ratio = 1.0 + (seed % 7) as f64 * 0.5;
        let mut params = Map::new();
        params.insert("ratio".into(), json!(ratio));
        // Half the rooms turned on their side (taller than wide): the frame is swapped.
        let scene = gen::generate("rects-room", half, seed, &params).unwrap();
        let scene = if seed % 2 == 1 { transpose(&scene) } else { scene };
        for version in [Version::Recursive, Version::NonRecursive] {
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                let name = format!("rect room r={ratio} n={half} seed={seed} {version:?} {sensor:?}");
                let (reached, reason, walked, trace, _st) = run_room(&scene, sensor, version);
                assert!(reached, "{name}: {reason}");
                if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                    panic!("{name}: {p}");
                }
                let tactile = sensor == SensorKind::Tactile;
                let _ = check_iterations(&name, &_st, version, tactile);
                let (big_n, n) = (_st.n_long, _st.n_short);
                let b = room_bound(version, big_n, n, tactile);
                assert!(walked <= b, "{name}: walked {walked} > {b}");
                worst = worst.max(walked / b);
            }
        }
    }
    eprintln!("rectangular rooms: worst walked/bound {worst:.4}");
}

/// The scene mirrored in the diagonal (x ↔ y).
fn transpose(s: &Scene) -> Scene {
    let mut t = s.clone();
    t.start = vec![s.start[1], s.start[0]];
    if let Target::Point(p) = &s.target {
        t.target = Target::Point(vec![p[1], p[0]]);
    }
    if let Some((a, b)) = &s.bounds {
        t.bounds = Some((vec![a[1], a[0]], vec![b[1], b[0]]));
    }
    t.obstacles = s
        .obstacles
        .iter()
        .map(|o| match &o.shape {
            Shape::Rect { min, max } => Obstacle::new(Shape::Rect { min: mapless_core::p2(min.y, min.x), max: mapless_core::p2(max.y, max.x) }),
            _ => o.clone(),
        })
        .collect();
    t.validate().unwrap();
    t
}
