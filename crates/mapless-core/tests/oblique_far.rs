//! Issue 9: decisions about rounded points on oblique edges are made by feature (which solid
//! and edge the point was computed on) and exact predicates, not by a distance tolerance that
//! grows with |p|. Each test puts an oblique scene (integer vertices, oblique edges) at
//! offsets up to 2^52 along both axes, where a relative allowance of 1e-12·|p| is over a unit
//! wide at 2^40 and 4,500 units at 2^52, and checks that the run's decisions are those made at
//! the origin.
mod common;
use mapless_core::motion::Stop;
use mapless_core::optimum::optimum;
use mapless_core::run::Session;
use mapless_core::*;
use serde_json::json;

const OFFSETS: [f64; 6] = [0.0, 1048576.0, 1073741824.0, 1099511627776.0, 4503599627370496.0, -1099511627776.0];

fn scene(start: [f64; 2], target: [f64; 2], polys: &[Vec<[f64; 2]>], off: f64) -> Scene {
    let sh = |p: [f64; 2]| json!([p[0] + off, p[1] + off]);
    let obstacles: Vec<_> = polys
        .iter()
        .map(|vs| json!({"kind": "polygon", "vertices": vs.iter().map(|&p| sh(p)).collect::<Vec<_>>()}))
        .collect();
    let doc = json!({"format": "mapless/scene@1", "dim": 2, "start": sh(start),
        "target": {"kind": "point", "at": sh(target)}, "obstacles": obstacles});
    Scene::from_json(&doc.to_string()).unwrap()
}

fn check(name: &str, s: &Scene, strategy: &str, sensor: SensorKind, base: Option<&RunResult>) -> RunResult {
    let r = run(s, &RunConfig::new(strategy, sensor)).unwrap();
    let reachable = optimum(s).map(|o| o.length.is_finite()).unwrap_or(true);
    assert_eq!(r.reached, reachable, "{name} {strategy} {sensor:?}: {}", r.reason);
    if let Some(p) = common::penetration(s, &common::tuples(&r), 1e-9) {
        panic!("{name} {strategy} {sensor:?}: {p}");
    }
    if let Some(b) = base {
        assert_eq!(b.reason, r.reason, "{name} {strategy} {sensor:?}");
        assert_eq!(b.trace.len(), r.trace.len(), "{name} {strategy} {sensor:?}: {:?}", r.trace);
        assert_eq!(b.contacts, r.contacts, "{name} {strategy} {sensor:?}");
    }
    r
}

/// Bug2 hits an oblique edge half a unit before an acute corner (11.4°) and goes round it: the
/// next edge passes 0.1 from the hit point, which a tolerance of 1e-12·|p| (1.1 at 2^40) took
/// for a return to the hit point ("unreachable"). By feature the hit point lies on the first
/// edge only, so the robot meets the m-line on the second edge and goes on.
#[test]
fn bug2_hit_point_near_an_acute_corner_far_out() {
    let tri = vec![[0.0, 0.0], [10.0, -1.0], [10.0, 1.0]];
    for &off in &OFFSETS {
        for flip in [1.0, -1.0] {
            let f = |p: [f64; 2]| [flip * p[0], p[1]];
            let poly: Vec<[f64; 2]> = if flip > 0.0 { tri.clone() } else { tri.iter().rev().map(|&p| f(p)).collect() };
            let s = scene(f([0.5, 10.0]), f([0.5, -10.0]), &[poly], off);
            let name = format!("acute corner flip {flip} off {off}");
            for sensor in [SensorKind::Tactile, SensorKind::Vision] {
                let r = check(&name, &s, "bug2", sensor, None);
                assert!(r.reached, "{name}: {}", r.reason);
            }
        }
    }
}

/// `free_toward` from a rounded contact on an oblique edge decides by feature: blocked at once
/// iff the probe's end lies strictly on the interior side of the edge's line; along the edge
/// and away from it free, even when another obstacle blocks the probe 0.75 farther on. At
/// 2^40 the tolerance 1e-12·|p| (1.1 units) called every probe whose first block lay within
/// 1.1 of the start "blocked at the start".
#[test]
fn free_toward_from_a_rounded_contact_on_an_oblique_edge_far_out() {
    // A rotated square (edges of slope 3/4 and -4/3), approached from below.
    let sq = vec![[0.0, 0.0], [4.0, 3.0], [1.0, 7.0], [-3.0, 4.0]];
    // Not at 2^52: the blocking triangle's fractional vertices (spacing 1 there) collapse into one
    // point; every other offset keeps them distinct.
    for &off in OFFSETS.iter().filter(|&&o| o.abs() < 4503599627370496.0) {
        let tri = vec![[1.6, 0.3], [2.2, 0.3], [1.9, 0.7]];
        let s = scene([1.0, -5.0], [1.0, 20.0], &[sq.clone(), tri], off);
        let mut sess = Session::new(&s, SensorKind::Tactile, 0, None, None).unwrap();
        let mut robot = sess.robot();
        let hit = match robot.move_to(geom::p2(1.0 + off, 20.0 + off)) {
            Stop::Contact(c) => c.point,
            other => panic!("off {off}: {other:?}"),
        };
        // On edge (0,0)→(4,3) at x = 1 (y = 0.75, rounded far out).
        let name = format!("off {off}, contact {hit:?}");
        let p = |x: f64, y: f64| geom::p2(x + off, y + off);
        assert!(!robot.free_toward(p(1.0, 2.0)), "{name}: into the square");
        assert!(!robot.free_toward(p(0.0, 1.0)), "{name}: into the square, leaning back");
        assert!(robot.free_toward(p(4.0, 3.0)), "{name}: along the edge to its end");
        assert!(robot.free_toward(p(0.0, 0.0)), "{name}: along the edge to its start");
        assert!(robot.free_toward(p(1.0, -5.0)), "{name}: back the way it came");
        assert!(robot.free_toward(p(9.0, 0.0)), "{name}: away, nearly along the edge");
        assert!(robot.free_toward(p(3.0, 0.0)), "{name}: away, the triangle 0.75 farther on");
    }
}

/// bug1's leave point L, interpolated on an oblique edge of its lap half a unit from a right-angled
/// corner, is placed by the world on that edge (`Robot::place_on_walked_piece`). The return to L
/// comes round that corner: within 1e-12·|L| (1.1 units at 2^40) the corner itself passed for L,
/// and the robot left from the corner, one trace point short of the path walked at the origin.
#[test]
fn bug1_leave_point_half_a_unit_past_a_corner_far_out() {
    let sq = vec![[0.0, 0.0], [4.0, 3.0], [1.0, 7.0], [-3.0, 4.0]];
    let mut base: [Option<RunResult>; 2] = [None, None];
    for &off in OFFSETS.iter().filter(|&&o| o.abs() < 4503599627370496.0) {
        // L = (0.6, 6.7) on edge (1,7)→(-3,4); the target 10 units out along its normal.
        let s = scene([3.5, -5.0], [-5.4, 14.7], &[sq.clone()], off);
        for (i, sensor) in [SensorKind::Tactile, SensorKind::Vision].into_iter().enumerate() {
            let name = format!("bug1 off {off}");
            let r = check(&name, &s, "bug1", sensor, base[i].as_ref());
            assert!(r.reached, "{name}: {}", r.reason);
            if base[i].is_none() {
                base[i] = Some(r);
            }
        }
    }
}

/// bug2 meets an oblique zero-width wall, goes round its end and comes back along its far side
/// to the m-line: that crossing is the hit point's twin (the same wall line, the same m-line:
/// the same point by feature, `Robot::same_crossing`), a leave point although its rounded
/// coordinates differ from the hit point's. The m-line axis-parallel (`Until::X`) and oblique
/// (`Until::Line`); the run walks the same path at every offset.
#[test]
fn bug2_twin_hit_point_beyond_an_oblique_zero_width_wall_far_out() {
    for (start, target) in [([0.0, -10.0], [0.0, 10.0]), ([1.0, -10.0], [-2.0, 10.0])] {
        let mut base: [Option<RunResult>; 2] = [None, None];
        for &off in OFFSETS.iter().filter(|&&o| o.abs() < 4503599627370496.0) {
            let sh = |p: [f64; 2]| json!([p[0] + off, p[1] + off]);
            let doc = json!({"format": "mapless/scene@1", "dim": 2, "start": sh(start),
                "target": {"kind": "point", "at": sh(target)},
                "obstacles": [{"kind": "segment", "from": sh([-5.0, -1.0]), "to": sh([3.0, 2.0])}]});
            let s = Scene::from_json(&doc.to_string()).unwrap();
            for (i, sensor) in [SensorKind::Tactile, SensorKind::Vision].into_iter().enumerate() {
                let name = format!("bug2 wall {start:?} off {off}");
                let r = check(&name, &s, "bug2", sensor, base[i].as_ref());
                assert!(r.reached, "{name}: {}", r.reason);
                if base[i].is_none() {
                    base[i] = Some(r);
                }
            }
        }
    }
}
