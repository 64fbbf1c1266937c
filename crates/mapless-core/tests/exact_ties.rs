//! Issue 9's mechanisms, one regression test per case, on the scenes that showed them.
mod common;
use common::bounds::*;
use mapless_core::optimum::optimum;
use mapless_core::strategies::room_find::Version;
use mapless_core::*;

fn scene(json: &str) -> Scene {
    Scene::from_json(json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

fn wall(start: [f64; 2], x: f64, rects: &[[f64; 4]]) -> Scene {
    let obs: Vec<String> =
        rects.iter().map(|r| format!(r#"{{"kind":"rect","min":[{},{}],"max":[{},{}]}}"#, r[0], r[1], r[2], r[3])).collect();
    scene(&format!(
        r#"{{"format":"mapless/scene@1","dim":2,"start":[{},{}],"target":{{"kind":"wall","point":[{x},0],"normal":[1,0]}},"obstacles":[{}]}}"#,
        start[0],
        start[1],
        obs.join(",")
    ))
}

/// Theorem 2.1 and 2.2 on one wall scene, both sensors: reached, clean, the components within
/// their bounds, d(S) ≥ c·W_f; returns walked/d(S) per sensor.
fn sweep_evidence(name: &str, s: &Scene) -> Vec<f64> {
    let d = optimum(s).unwrap().length;
    let n = s.n();
    [SensorKind::Vision, SensorKind::Tactile]
        .into_iter()
        .map(|sensor| {
            let r = run_sweep(s, sensor);
            let name = format!("{name} {sensor:?}");
            assert!(r.reached, "{name}: {}", r.reason);
            assert!(common::penetration(s, &r.trace, 1e-9).is_none(), "{name}: penetration");
            check_theorem_2_1(&name, n, &r, sensor);
            check_theorem_2_2(&name, n, d, &r.st);
            r.walked / d
        })
        .collect()
}

/// The issue's scene: a corner exactly on the window's edge y = −W/2 = −8 (Rule 3's corner
/// case). It walked the whole perimeter (ratio ≈ 8,700 at n = 16); the ratio is now within
/// Theorem 2.1's bound.
#[test]
fn rule3_corner_on_the_window_edge() {
    let s = wall([0.0, 0.0], 16.0, &[[1.0, -8.0, 2.0, 100000.0]]);
    let ratios = sweep_evidence("corner on window edge", &s);
    eprintln!("walked/d(S) vision {:.3}, tactile {:.3}", ratios[0], ratios[1]);
    for r in ratios {
        assert!(r < 2.0, "ratio {r}");
    }
}

/// point-to-point on the same rectangle with the point target (16, 0): it walked the perimeter
/// too (ratio ≈ 7,900); now Theorem 4.1's phases hold.
#[test]
fn point_to_point_corner_on_the_window_edge() {
    let s = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[16,0]},
            "obstacles":[{"kind":"rect","min":[1,-8],"max":[2,100000]}]}"#,
    );
    let d = optimum(&s).unwrap().length;
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let (reached, reason, walked, trace, st) = run_p2p(&s, sensor, Version::Recursive);
        assert!(reached, "{sensor:?}: {reason}");
        assert!(common::penetration(&s, &trace, 1e-9).is_none());
        check_theorem_4_1(&format!("{sensor:?}"), s.n(), d, walked, &st, sensor == SensorKind::Tactile);
        eprintln!("p2p {sensor:?}: walked/d(S) = {:.3}", walked / d);
        assert!(walked / d < 3.0, "{sensor:?}: ratio {}", walked / d);
    }
}

/// A corner at distance exactly τ = W/√n = 2 from the robot's line (n = 4): not Rule 1 ("less
/// than τ"); the tactile robot walked the obstacle's perimeter before (lattice-wall-27).
#[test]
fn corner_at_distance_exactly_tau() {
    let s = wall([0.0, 0.0], 4.0, &[[0.0, -4.0, 3.0, 11.0], [3.0, -2.0, 4.0, 0.0]]);
    sweep_evidence("corner at τ", &s);
    let s = wall([0.0, 0.0], 4.0, &[[0.0, -2.0, 3.0, 2.0], [3.0, -2.0, 5.0, 1.0]]);
    sweep_evidence("corners at τ both ways, start on the edge", &s);
}

/// An edge on the robot's own y (the robot meets the obstacle at a corner of its neighbour):
/// Rule 1 goes round in two legs, so no `Until::Y` runs along an edge lying on that y.
#[test]
fn edge_on_the_robots_y() {
    let s = wall([0.0, 0.0], 9.0, &[[2.0, 0.0, 4.0, 5.0], [2.0, -7.0, 3.0, 0.0]]);
    sweep_evidence("edge on y = 0", &s);
}

/// The tactile Rule 2 test: "reaches the other edge" at a corner exactly there is not
/// "extends past it" (an obstacle from −W/2 to +W/2 exactly is swept, not doubled on).
#[test]
fn tactile_rule2_reaching_the_edge_is_not_extending_past() {
    let s = wall([0.0, 0.0], 16.0, &[[1.0, -8.0, 2.0, 8.0]]);
    let r = run_sweep(&s, SensorKind::Tactile);
    assert!(r.reached, "{}", r.reason);
    assert_eq!(r.st.rule2_count, 0, "{:?}", r.st);
    sweep_evidence("obstacle spanning the window exactly", &s);
}

/// Targets on an obstacle's boundary (room-find): an edge, a corner, on a path line; both
/// versions, both sensors, both touching modes where the rectangles are apart.
#[test]
fn room_target_on_an_obstacle_boundary() {
    for (name, obs) in [
        ("target on the west edge", r#"{"kind":"rect","min":[7,1],"max":[8,6]},{"kind":"rect","min":[1,7],"max":[8,9]}"#),
        ("target on the south edge", r#"{"kind":"rect","min":[6,5],"max":[8,8]}"#),
        ("target at a corner", r#"{"kind":"rect","min":[7,5],"max":[9,7]}"#),
    ] {
        for start in [[0.0, 0.0], [14.0, 0.0], [14.0, 10.0], [0.0, 10.0]] {
            let s = scene(&format!(
                r#"{{"format":"mapless/scene@1","dim":2,"start":[{},{}],"target":{{"kind":"point","at":[7,5]}},
                    "bounds":{{"min":[0,0],"max":[14,10]}},"obstacles":[{obs}]}}"#,
                start[0], start[1]
            ));
            for version in [Version::Recursive, Version::NonRecursive] {
                for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                    let (reached, reason, _, trace, _) = run_room(&s, sensor, version);
                    assert!(reached, "{name} from {start:?} {version:?} {sensor:?}: {reason}");
                    assert!(common::penetration(&s, &trace, 1e-9).is_none());
                }
            }
        }
    }
}

struct Run {
    walked: f64,
    st: mapless_core::strategies::wall_sweep::SweepStats,
}

/// §5: the tactile robot pays at most 9× the vision robot's distance plus a constant. The
/// issue's tall rectangle (start (0, 0), wall x = 1, rect [0, −1000]–[1, 2000]) cost 19×.
#[test]
fn tactile_overhead_on_a_tall_rectangle() {
    let s = wall([0.0, 0.0], 1.0, &[[0.0, -1000.0, 1.0, 2000.0]]);
    let go = |sensor| {
        let mut w = mapless_core::world::World::new(&s, sensor, mapless_core::motion::Budget { max_distance: 1e6, max_motions: 100_000 }).unwrap();
        let (out, st) = mapless_core::strategies::wall_sweep::navigate_stats(&mut mapless_core::robot::Robot::new(&mut w), 0.0);
        assert!(w.reached(), "{sensor:?}: {}", out.reason());
        (w.walked(), st)
    };
    let (v, t) = (go(SensorKind::Vision), go(SensorKind::Tactile));
    let (v, t) = (Run { walked: v.0, st: v.1 }, Run { walked: t.0, st: t.1 });
    eprintln!("tall rectangle: vision {}, tactile {}, ratio {:.3}", v.walked, t.walked, t.walked / v.walked);
    // The constant: the doubling walk's +2 per search, and one unit of the first leg.
    assert!(t.walked <= 9.0 * v.walked + 2.0 * t.st.searches as f64 + 1.0, "tactile {} > 9 × {} + c", t.walked, v.walked);
}

/// One room run checked as the lattice test checks it: reached (the optimum reaches: squeeze lets
/// the robot through the seam), clean trace, the iteration counts and the proof's bound.
fn room_run_in_model(name: &str, s: &Scene, version: Version, sensor: SensorKind) {
    let reachable = optimum(s).unwrap().kind != mapless_core::optimum::OptimumKind::Unreachable;
    let tactile = sensor == SensorKind::Tactile;
    let (reached, reason, walked, trace, st) = run_room(s, sensor, version);
    let name = format!("{name} {version:?} {sensor:?}");
    assert_eq!(reached, reachable, "{name}: reachable {reachable}, run: {reason}");
    assert!(common::penetration(s, &trace, 1e-9).is_none(), "{name}: penetration");
    if reached {
        check_iterations(&name, &st, version, tactile);
        let b = room_bound(version, st.n_long, st.n_short, tactile);
        assert!(walked <= b, "{name}: walked {walked} > {b}");
    }
}

/// Tactile Step 3's "followed the border of a single obstacle" criterion under squeeze, with the
/// target on an obstacle's edge that a touching neighbour meets (the fuzzer's one failure class,
/// 9 of 10^6 scenes, e.g. `lattice-room-72521`): the greedy path ran down the neighbour's edge,
/// round its corner, and met the target's rectangle by a zero-length blocked move at the corner
/// where the two touch; that second contact was not counted, so the walk along the target
/// rectangle's far edge "ran along one obstacle" and the run ended OnObstacle beside a t it could
/// reach through the seam. Now any contact after the first motion is another obstacle. The
/// issue's scene in its four mirror images (the start at each corner), then the neighbour moved
/// along the shared edge x = 6 (every lattice span crossing the target's row), with and without
/// the third rectangle that makes the seam at x = 7.
#[test]
fn room_target_on_an_edge_a_touching_neighbour_meets() {
    let (w, h) = (10i64, 12i64);
    let mirror = |k: u64, x: i64, y: i64| (if k & 1 != 0 { w - x } else { x }, if k & 2 != 0 { h - y } else { y });
    let mut scenes = 0;
    for lo in 0..6i64 {
        for hi in 7..12i64 {
            for third in [false, true] {
                let mut rects = vec![[1, 2, 6, 6], [6, lo, 7, hi], [9, 7, 10, 8]];
                if third {
                    rects.push([7, 5, 8, 10]);
                }
                for k in 0..4u64 {
                    let obs: Vec<String> = rects
                        .iter()
                        .map(|r| {
                            let (a, b) = (mirror(k, r[0], r[1]), mirror(k, r[2], r[3]));
                            format!(r#"{{"kind":"rect","min":[{},{}],"max":[{},{}]}}"#, a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1))
                        })
                        .collect();
                    let st = mirror(k, 10, 0);
                    let s = scene(&format!(
                        r#"{{"format":"mapless/scene@1","dim":2,"start":[{},{}],"target":{{"kind":"point","at":[5,6]}},
                            "bounds":{{"min":[0,0],"max":[{w},{h}]}},"touching":"squeeze","obstacles":[{}]}}"#,
                        st.0,
                        st.1,
                        obs.join(",")
                    ));
                    let name = format!("neighbour [6,{lo}]-[7,{hi}] third {third} mirror {k}");
                    for version in [Version::Recursive, Version::NonRecursive] {
                        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                            room_run_in_model(&name, &s, version, sensor);
                        }
                    }
                    scenes += 1;
                }
            }
        }
    }
    assert_eq!(scenes, 240);
}

/// The fuzzer's nine failures of that class, as it ran them (squeeze, the `half` ones scaled by
/// 1.5; `bench/fuzz/run.sh`): lattice-room-51047, 72521, 142880, 172721, 210567, 232703, 261503,
/// 283267, 314665.
#[test]
fn room_fuzz_failures_touching_neighbour_at_the_target_edge() {
    for j in [51047u64, 72521, 142880, 172721, 210567, 232703, 261503, 283267, 314665] {
        let (mut s, _) = common::lattice::room_scene(j);
        if (j / 7) % 2 == 1 {
            s = common::lattice::scaled(&s, 1.5);
        }
        s.touching = Touching::Squeeze;
        let version = if j % 2 == 0 { Version::Recursive } else { Version::NonRecursive };
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            room_run_in_model(&s.name.clone(), &s, version, sensor);
        }
    }
}
