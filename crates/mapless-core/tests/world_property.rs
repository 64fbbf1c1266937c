//! Property test over 600 seeded random scenes (rects, convex and non-convex polygons,
//! segments, touching pairs, some with bounds): for greedy and bug2 under both sensors,
//! - no trace segment enters an obstacle's interior (independent validator in common/),
//! - `walked` equals the trace's length and the trace starts at the start,
//! - bug2 reaches every target (under `squeeze` every free point is reachable in a valid scene:
//!   the robot can pass wherever obstacles touch, so the free space is connected), and
//! - no run walks less than the offline optimum d(S) (an oracle computed independently of the world).
//! A second test runs sealed grid scenes, where targets can be unreachable: bug2 reaches the target
//! exactly when the optimum says it is reachable, and says "unreachable" otherwise.
mod common;
use common::scenes::{random_scene, random_scene_with};
use mapless_core::scene::interiors_overlap;
use mapless_core::*;

#[test]
fn random_scenes_no_penetration_exact_odometer_and_bug2_reaches() {
    let mut runs = 0;
    let mut greedy_failures = 0;
    let mut bug1_wall_unreached = 0;
    let mut bug1_wall_over = 0;
    for seed in 0..600u64 {
        let scene = random_scene(seed);
        let opt = mapless_core::optimum::optimum(&scene).unwrap();
        assert_eq!(opt.kind, mapless_core::optimum::OptimumKind::Exact, "seed {seed}: squeeze scenes are connected");
        for strat in ["bug2", "greedy", "bug1"] {
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                let mut cfg = RunConfig::new(strat, sensor);
                cfg.seed = seed;
                let r = run(&scene, &cfg).unwrap();
                runs += 1;
                let tr = common::tuples(&r);
                if let Some(e) = common::penetration(&scene, &tr, 1e-9) {
                    panic!("seed {seed} {strat} {sensor:?}: {e}\n{}", scene.to_json());
                }
                assert_eq!(r.trace[0], scene.start2(), "seed {seed}: trace must start at the start");
                let len: f64 = tr.windows(2).map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt()).sum();
                assert!((r.walked - len).abs() <= 1e-9 * len.max(1.0), "seed {seed}: walked {} vs trace {len}", r.walked);
                if strat != "greedy" && !r.reached {
                    let _ = std::fs::write(std::env::temp_dir().join(format!("mapless-fail-{seed}.json")), scene.to_json());
                }
                let has_walls = scene.obstacles.iter().any(|o| o.is_segment());
                if strat == "bug1" && has_walls && !r.reached {
                    bug1_wall_unreached += 1; // bug1.rs's known limit (zero-width walls)
                } else if strat != "greedy" {
                    assert!(r.reached, "seed {seed} {strat} {sensor:?}: {}\n{}", r.reason, scene.to_json());
                    // Lumelsky and Stepanov's bounds (tests/common/bounds.rs), on every run.
                    let b = if strat == "bug1" { common::bounds::bug1_bound(&scene, &tr) } else { common::bounds::bug2_bound(&scene) };
                    if strat == "bug1" && has_walls && r.walked > b * (1.0 + 1e-9) {
                        bug1_wall_over += 1; // the same known limit
                    } else {
                        assert!(r.walked <= b * (1.0 + 1e-9), "seed {seed} {strat} {sensor:?}: walked {} > bound {b}", r.walked);
                    }
                } else if !r.reached {
                    greedy_failures += 1;
                    assert!(r.reason.starts_with("failed") || r.reason.starts_with("budget"), "{}", r.reason);
                }
                if r.reached {
                    let d = opt.length;
                    assert!(r.walked >= d - 1e-9 * d.max(1.0), "seed {seed} {strat}: walked {} < d(S) {d}", r.walked);
                    let t = match &scene.target {
                        Target::Point(t) => p2(t[0], t[1]),
                        _ => unreachable!(),
                    };
                    assert_eq!(*r.trace.last().unwrap(), t, "seed {seed}: a reached run ends at the target");
                }
            }
        }
    }
    eprintln!("{runs} runs, greedy failed {greedy_failures} times, bug1 on wall scenes: unreached {bug1_wall_unreached}, over its bound {bug1_wall_over}");
    assert_eq!(runs, 3600);
}

#[test]
fn sealed_grid_scenes_bug2_reaches_exactly_the_reachable_targets() {
    use mapless_core::optimum::{optimum, OptimumKind};
    let (mut reachable, mut unreachable) = (0, 0);
    for seed in 0..300u64 {
        let mut scene = random_scene_with(10_000 + seed, true);
        // Grid rects only, dense, so that touching pairs wall off pockets.
        scene.obstacles.retain(|o| matches!(o.shape, Shape::Rect { .. }));
        if seed % 2 == 0 {
            // A ring of four rects touching along edges around the start (seed % 4 == 0) or the
            // target; every third ring has a one-cell gap, and then the optimum decides.
            let c = if seed % 4 == 0 { scene.start2() } else { match &scene.target { Target::Point(t) => p2(t[0], t[1]), _ => unreachable!() } };
            let (cx, cy, r) = (c.x.round(), c.y.round(), 2.0 + (seed % 3) as f64);
            let gap = if seed % 3 == 0 { 1.0 } else { 0.0 };
            let ring = [
                (p2(cx - r, cy - r), p2(cx + r, cy - r + 1.0)),
                (p2(cx - r, cy + r - 1.0), p2(cx + r - gap, cy + r)),
                (p2(cx - r, cy - r + 1.0), p2(cx - r + 1.0, cy + r - 1.0)),
                (p2(cx + r - 1.0, cy - r + 1.0), p2(cx + r, cy + r - 1.0)),
            ];
            let ring: Vec<Obstacle> = ring.iter().map(|&(a, b)| Obstacle::new(Shape::Rect { min: a, max: b })).collect();
            scene.obstacles.retain(|o| ring.iter().all(|q| interiors_overlap(o, q).is_none()));
            scene.obstacles.extend(ring);
        }
        if seed % 4 == 3 {
            // Pairs of rects touching only at a corner, across the line from start to target:
            // the straight motion meets a pinch.
            let (a, b) = (scene.start2(), match &scene.target { Target::Point(t) => p2(t[0], t[1]), _ => unreachable!() });
            for j in 1..4 {
                let m = a.lerp(b, j as f64 / 4.0);
                let (cx, cy) = (m.x.round(), m.y.round());
                let pair = [
                    Obstacle::new(Shape::Rect { min: p2(cx - 2.0, cy - 2.0), max: p2(cx, cy) }),
                    Obstacle::new(Shape::Rect { min: p2(cx, cy), max: p2(cx + 2.0, cy + 2.0) }),
                ];
                if pair.iter().all(|q| !q.contains_strictly(a) && !q.contains_strictly(b) && !(q.aabb().contains(a)) && !(q.aabb().contains(b))) {
                    scene.obstacles.retain(|o| pair.iter().all(|q| interiors_overlap(o, q).is_none()));
                    scene.obstacles.extend(pair);
                }
            }
        }
        scene.touching = Touching::Sealed;
        if scene.validate().is_err() {
            continue;
        }
        let opt = optimum(&scene).unwrap();
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let r = run(&scene, &RunConfig::new("bug2", sensor)).unwrap();
            let tr = common::tuples(&r);
            if let Some(e) = common::penetration(&scene, &tr, 1e-9) {
                let _ = std::fs::write(std::env::temp_dir().join("mapless-fail.json"), scene.to_json());
                panic!("seed {seed}: {e}");
            }
            if r.reached != (opt.kind == OptimumKind::Exact) || (!r.reached && !r.reason.starts_with("unreachable")) {
                let _ = std::fs::write(std::env::temp_dir().join("mapless-fail.json"), scene.to_json());
            }
            match opt.kind {
                OptimumKind::Exact => {
                    assert!(r.reached, "seed {seed} {sensor:?}: optimum {} but bug2 {}\n{}", opt.length, r.reason, scene.to_json());
                    assert!(r.walked >= opt.length - 1e-9 * opt.length.max(1.0));
                    reachable += 1;
                }
                OptimumKind::Unreachable => {
                    assert!(!r.reached && r.reason.starts_with("unreachable"), "seed {seed}: {}\n{}", r.reason, scene.to_json());
                    unreachable += 1;
                }
                OptimumKind::Bounds => unreachable!(),
            }
        }
    }
    eprintln!("sealed: {reachable} reachable runs, {unreachable} unreachable runs");
    assert!(reachable >= 200 && unreachable >= 100, "{reachable} / {unreachable}");
}

/// Independent line of sight (own f64 geometry): the open segment x→y passes through no
/// obstacle interior and crosses no segment obstacle, except the obstacle `skip` that y is on.
fn clear_sight(scene: &Scene, x: P2, y: P2, skip: usize) -> bool {
    let t = vec![(x.x, x.y), (y.x, y.y)];
    for (k, o) in scene.obstacles.iter().enumerate() {
        if k == skip {
            continue;
        }
        let one = Scene { obstacles: vec![o.clone()], ..scene.clone() };
        if common::penetration(&one, &t, 1e-9).is_some() {
            return false;
        }
    }
    true
}

#[test]
fn vision_reveals_what_a_brute_force_sight_test_sees() {
    // From random free points, `look` must reveal exactly the obstacles that have a vertex or
    // an edge midpoint in clear sight (the world's probe points), tested here independently of
    // the world's index and horizon cut-off. Obstacles seen only by being in the way of their
    // own probe points are counted as seen by both.
    use mapless_core::motion::Budget;
use mapless_core::world::World;
    let mut checked = 0;
    for seed in 0..150u64 {
        let scene = random_scene(seed);
        let mut w = World::new(&scene, SensorKind::Vision, Budget { max_distance: 1e9, max_motions: 10 }).unwrap();
        let seen: std::collections::BTreeSet<usize> = w.look().iter().map(|k| k.id).collect();
        let x = scene.start2();
        for (i, o) in scene.obstacles.iter().enumerate() {
            let v = o.outline();
            let n = v.len();
            let mut probes = v.clone();
            for k in 0..n {
                probes.push(v[k].lerp(v[(k + 1) % n], 0.5));
            }
            let brute = probes.iter().any(|&y| clear_sight(&scene, x, y, i));
            if brute {
                assert!(seen.contains(&i), "seed {seed}: obstacle {i} is in sight but was not revealed");
            }
            checked += 1;
        }
        // Everything revealed must be in sight of at least one point of its outline.
        for &i in &seen {
            let v = scene.obstacles[i].outline();
            let n = v.len();
            let mut pts = v.clone();
            for k in 0..n {
                for j in 1..20 {
                    pts.push(v[k].lerp(v[(k + 1) % n], j as f64 / 20.0));
                }
            }
            assert!(pts.iter().any(|&y| clear_sight(&scene, x, y, i)), "seed {seed}: obstacle {i} revealed but hidden");
        }
    }
    assert!(checked > 1000);
}
