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
