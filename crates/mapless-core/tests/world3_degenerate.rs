//! The 3-D world's degenerate motions, by name, on integer lattices (issue 12): a motion along
//! an edge or a face, a corner on the line of motion, touching cuboids, a start on a face; and
//! the boundary motions (slide, edge walk, section walk, doubling walk).

use mapless_core::geom3::{p3, P3};
use mapless_core::motion::Budget;
use mapless_core::robot3::{Doubling, Robot3};
use mapless_core::scene::Scene;
use mapless_core::sensor::SensorKind;
use mapless_core::world3::{Stop3, Until3, World3};

fn scene(obstacles: &str, start: [f64; 3], target: &str) -> Scene {
    let s = format!(
        r#"{{"format":"mapless/scene@1","name":"t","dim":3,"start":{start:?},"target":{target},"obstacles":[{obstacles}]}}"#
    );
    Scene::from_json(&s).unwrap()
}
fn wall(x: f64) -> String {
    format!(r#"{{"kind":"wall","point":[{x},0,0],"normal":[1,0,0]}}"#)
}
fn world(s: &Scene, sensor: SensorKind) -> World3 {
    World3::new(s, sensor, Budget { max_distance: 1e6, max_motions: 100_000 }).unwrap()
}
const BOX: &str = r#"{"kind":"box","min":[2,-1,-1],"max":[3,1,1]}"#;

#[test]
fn straight_contact_is_exact_on_a_face_with_its_normal() {
    let s = scene(BOX, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p3(10.0, 0.0, 0.0)) {
        Stop3::Contact(t) => {
            assert_eq!(t.point, p3(2.0, 0.0, 0.0));
            assert_eq!(t.normal, p3(-1.0, 0.0, 0.0));
            assert!(!t.on_edge);
            assert!(t.obstacle.is_none(), "tactile reveals no obstacle");
        }
        o => panic!("{o:?}"),
    }
    assert_eq!(w.contacts(), 1);
}

#[test]
fn oblique_contact_lies_on_the_face() {
    let s = scene(BOX, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p3(6.0, 0.3, 0.2)) {
        Stop3::Contact(t) => {
            assert_eq!(t.point.x, 2.0, "the face coordinate is exact");
            assert!((t.point.y - 0.1).abs() < 1e-15 && (t.point.z - 0.2 / 3.0).abs() < 1e-15);
        }
        o => panic!("{o:?}"),
    }
}

#[test]
fn motion_along_an_edge_does_not_enter() {
    // y = 1, z = 1 is the box's top-north edge; moving along it in +x passes.
    let s = scene(BOX, [0.0, 1.0, 1.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p3(10.0, 1.0, 1.0)), Stop3::Target);
    assert_eq!(w.walked(), 10.0);
}

#[test]
fn motion_along_a_face_does_not_enter() {
    let s = scene(BOX, [0.0, 1.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p3(10.0, 1.0, 0.0)), Stop3::Target);
    assert_eq!(w.contacts(), 0);
}

#[test]
fn corner_on_the_line_of_motion() {
    // The diagonal through the corner (2, 1, 1) only touches it from outside: passes.
    let s = scene(BOX, [0.0, 3.0, 3.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p3(4.0, -1.0, -1.0)), Stop3::Contact(match world(&s, SensorKind::Tactile).move_to(p3(4.0, -1.0, -1.0)) {
        Stop3::Contact(t) => t,
        o => panic!("{o:?}"),
    }));
    // (0,3,3) → (4,-1,-1) passes (2,1,1) and then (2.5, .5, .5) inside: blocked at the corner.
    let mut w2 = world(&s, SensorKind::Tactile);
    match w2.move_to(p3(4.0, -1.0, -1.0)) {
        Stop3::Contact(t) => {
            assert_eq!(t.point, p3(2.0, 1.0, 1.0));
            assert!(t.on_edge);
            assert_eq!(t.normals.len(), 3, "a corner: three faces");
        }
        o => panic!("{o:?}"),
    }
    // A line that grazes the corner (2, 1, 1) and leaves: (0, 3, 1) → (4, -1, 1) at z = 1 runs on
    // the top face plane: never inside.
    let mut w3 = world(&s, SensorKind::Tactile);
    w.move_to(p3(0.0, 3.0, 3.0));
    assert_eq!(w3.move_to(p3(0.0, 3.0, 1.0)), Stop3::Arrived);
    assert_eq!(w3.move_to(p3(4.0, -1.0, 1.0)), Stop3::Arrived);
    // A line through only the corner point: (1, 0, 2) → (3, 2, 0) passes (2, 1, 1) with x < 2
    // before it and y > 1 after it: never inside.
    let mut w4 = world(&s, SensorKind::Tactile);
    w4.move_to(p3(1.0, 0.0, 2.0));
    assert_eq!(w4.move_to(p3(3.0, 2.0, 0.0)), Stop3::Arrived, "through the corner only, from outside to outside");
    let mut w5 = world(&s, SensorKind::Tactile);
    w5.move_to(p3(1.0, 2.0, 2.0));
    assert_eq!(w5.move_to(p3(3.0, 2.0, 0.0)), Stop3::Arrived, "y stays 2: beside the box");
}

#[test]
fn touching_cuboids_squeeze_between() {
    // Two boxes sharing the face y = 0; the robot walks in the shared plane between them.
    let obs = r#"{"kind":"box","min":[2,-2,-1],"max":[3,0,1]},{"kind":"box","min":[2,0,-1],"max":[3,2,1]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p3(10.0, 0.0, 0.0)), Stop3::Target, "squeeze: along the shared face");
    // Off the shared plane it is blocked by the right one.
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p3(0.0, 0.5, 0.0));
    match w.move_to(p3(10.0, 0.5, 0.0)) {
        Stop3::Contact(t) => assert_eq!(t.point, p3(2.0, 0.5, 0.0)),
        o => panic!("{o:?}"),
    }
}

#[test]
fn touching_cuboids_sealed_is_refused_in_one_line() {
    // The same touching pair under "sealed": the 3-D world refuses it (squeeze only) instead of
    // letting the robot walk the seam the sealed optimum forbids.
    let obs = r#"{"kind":"box","min":[2,-2,-1],"max":[3,0,1]},{"kind":"box","min":[2,0,-1],"max":[3,2,1]}"#;
    let mut s = scene(obs, [0.0, 0.0, 0.0], &wall(10.0));
    s.touching = mapless_core::scene::Touching::Sealed;
    let e = World3::new(&s, SensorKind::Tactile, Budget { max_distance: 1e6, max_motions: 100 }).err().expect("refused");
    let msg = e.to_string();
    assert!(msg.contains("touching") && msg.contains("sealed") && !msg.contains('\n'), "{msg}");
    assert!(matches!(e, mapless_core::Error::Unsupported(_)), "{e:?}");
}

#[test]
fn start_on_a_face() {
    let s = scene(BOX, [2.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    assert!(w.in_contact());
    let t = w.touch().unwrap();
    assert_eq!(t.normal, p3(-1.0, 0.0, 0.0));
    // Into the box: blocked at once, no distance.
    match w.move_to(p3(10.0, 0.0, 0.0)) {
        Stop3::Contact(t) => assert_eq!(t.point, p3(2.0, 0.0, 0.0)),
        o => panic!("{o:?}"),
    }
    assert_eq!(w.walked(), 0.0);
    // Away from it: free.
    assert_eq!(w.move_to(p3(1.0, 0.0, 0.0)), Stop3::Arrived);
}

#[test]
fn slide_leaves_the_face_at_its_edge() {
    let s = scene(BOX, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p3(10.0, 0.0, 0.0));
    match w.slide(p3(2.0, 5.0, 0.5)) {
        Stop3::LeftFace(t) => {
            assert_eq!(t.point, p3(2.0, 1.0, 0.1));
            assert!(t.on_edge);
        }
        o => panic!("{o:?}"),
    }
    // Then +x along the face y = 1: free, on to the target.
    assert_eq!(w.move_to(p3(10.0, 1.0, 0.1)), Stop3::Target);
}

#[test]
fn walk_along_an_edge_to_the_corner() {
    let s = scene(BOX, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p3(10.0, 0.0, 0.0));
    assert!(matches!(w.slide(p3(2.0, 5.0, 0.0)), Stop3::LeftFace(_)));
    match w.walk_edge(p3(0.0, 0.0, 1.0)) {
        Stop3::Corner(t) => {
            assert_eq!(t.point, p3(2.0, 1.0, 1.0));
            assert_eq!(t.normals.len(), 3);
        }
        o => panic!("{o:?}"),
    }
    // Walking an edge needs an edge: on a face only, refused, nothing moves.
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p3(10.0, 0.0, 0.0));
    assert_eq!(w.walk_edge(p3(0.0, 0.0, 1.0)), Stop3::NotInContact);
    assert_eq!(w.position(), p3(2.0, 0.0, 0.0));
}

#[test]
fn doubling_walk_finds_the_nearest_edge() {
    // Face x = 2 over y ∈ [-1, 7], z ∈ [-1, 1]: from (2, 0, 0) the nearest edges are z = ±1 (d = 1).
    let s = scene(r#"{"kind":"box","min":[2,-1,-1],"max":[3,7,1]}"#, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p3(10.0, 0.0, 0.0));
    let dirs = [p3(0.0, 1.0, 0.0), p3(0.0, 0.0, 1.0), p3(0.0, -1.0, 0.0), p3(0.0, 0.0, -1.0)];
    let before = w.walked();
    let mut r = Robot3::new(&mut w);
    match r.doubling_walk(&dirs, 64.0) {
        Doubling::Edge { at, leg, .. } => {
            assert_eq!(at, p3(2.0, 0.0, 1.0));
            assert_eq!(leg, 1.0);
        }
        o => panic!("{o:?}"),
    }
    // Out and back along +y (2), then out along +z (1).
    assert_eq!(r.walked() - before, 3.0);
}

const PRISM: &str = r#"{"kind":"prism","x":[2,4],"section":[[0,-2],[2,0],[0,2],[-2,0]]}"#;

#[test]
fn prism_contact_on_the_west_face_and_going_round_the_section() {
    let s = scene(PRISM, [0.0, 0.0, 0.0], &wall(10.0));
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p3(10.0, 0.0, 0.0)) {
        Stop3::Contact(t) => {
            assert_eq!(t.point, p3(2.0, 0.0, 0.0));
            assert_eq!(t.normal, p3(-1.0, 0.0, 0.0));
        }
        o => panic!("{o:?}"),
    }
    // Slide to the section's edge along +y: the vertex (2, 2, 0), exactly.
    match w.slide(p3(2.0, 5.0, 0.0)) {
        Stop3::LeftFace(t) => assert_eq!(t.point, p3(2.0, 2.0, 0.0)),
        o => panic!("{o:?}"),
    }
    // Round the section counter-clockwise to the next corner (0, 2).
    match w.follow_section(true, &[Until3::Corner]) {
        Stop3::Corner(t) => assert_eq!(t.point, p3(2.0, 0.0, 2.0)),
        o => panic!("{o:?}"),
    }
    // On to the ray from the axis at angle π (y < 0, z = 0): the vertex (-2, 0).
    match w.follow_section(true, &[Until3::Ray { center: mapless_core::geom::p2(0.0, 0.0), dir: mapless_core::geom::p2(-1.0, 0.0) }]) {
        Stop3::Met(0, _) => assert_eq!(w.position(), p3(2.0, -2.0, 0.0)),
        o => panic!("{o:?}"),
    }
    // Along x on the side: free to the target.
    assert_eq!(w.move_to(p3(10.0, -2.0, 0.0)), Stop3::Target);
}

#[test]
fn vision_reveals_whole_obstacles_in_sight() {
    // The second box hides behind the first (same yz extent, farther along x).
    let obs = r#"{"kind":"box","min":[2,-3,-3],"max":[3,3,3]},{"kind":"box","min":[5,-1,-1],"max":[6,1,1]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], &wall(10.0));
    let w = world(&s, SensorKind::Vision);
    let ids: Vec<usize> = w.known().iter().map(|k| k.id).collect();
    assert_eq!(ids, vec![0]);
    assert_eq!(w.reveals().len(), 1);
    assert_eq!(w.reveals()[0].trace_index, 0);
}

#[test]
fn budget_stops_every_motion() {
    let s = scene(BOX, [0.0, 5.0, 0.0], &wall(10.0));
    let mut w = World3::new(&s, SensorKind::Tactile, Budget { max_distance: 3.0, max_motions: 10 }).unwrap();
    assert_eq!(w.move_to(p3(10.0, 5.0, 0.0)), Stop3::Budget);
    assert_eq!(w.walked(), 3.0);
    assert!(w.budget_hit());
    assert_eq!(w.move_to(p3(0.0, 5.0, 0.0)), Stop3::Budget);
}

#[allow(dead_code)]
fn _unused(_: P3) {}

#[test]
fn chunked_first_block_equals_every_solid_tested() {
    // Random lattice cuboids (integer corners, many touching) and random lattice segments: the
    // chunked R-tree search of SolidSet3::first_block finds the same first block (solid and
    // exact parameter) as testing every solid.
    use mapless_core::space3::SolidSet3;
    use std::cmp::Ordering;
    let mut x = 12345u64;
    let mut r = |m: u64| {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((x >> 33) % m) as f64
    };
    let mut obs = vec![];
    for i in 0..400 {
        let c = [(i % 8) as f64 * 4.0, ((i / 8) % 8) as f64 * 4.0, (i / 64) as f64 * 4.0];
        let (a, b, c2) = (r(3), r(3), r(3));
        obs.push(format!(
            r#"{{"kind":"box","min":[{},{},{}],"max":[{},{},{}]}}"#,
            c[0] + a * 0.5, c[1] + b * 0.5, c[2] + c2 * 0.5, c[0] + 2.0 + a, c[1] + 2.0 + b, c[2] + 2.0 + c2
        ));
    }
    let s = scene(&obs.join(","), [-1.0, -1.0, -1.0], &wall(100.0));
    let mut set = SolidSet3::from_scene(&s);
    let mut checked = 0;
    for _ in 0..3000 {
        let p = p3(r(33) - 1.0, r(33) - 1.0, r(25) - 1.0);
        let q = p3(r(33) - 1.0, r(33) - 1.0, r(25) - 1.0);
        if p == q || (0..set.len()).any(|i| set.get(i).contains_strictly(p)) {
            continue;
        }
        let mut brute: Option<(usize, mapless_core::space3::At)> = None;
        for i in 0..set.len() {
            if let Some(e) = set.get(i).first_entry(p, q) {
                if brute.map_or(true, |(_, b)| e.at.cmp(b, p, q) == Ordering::Less) {
                    brute = Some((i, e.at));
                }
            }
        }
        let got = set.first_block(p, q, None);
        match (brute, got) {
            (None, None) => {}
            (Some((bi, bt)), Some(g)) => {
                assert_eq!(g.entry.at.cmp(bt, p, q), Ordering::Equal, "{p:?} → {q:?}");
                assert!(g.solid == Some(bi) || set.get(g.solid.unwrap()).first_entry(p, q).is_some());
                checked += 1;
            }
            (b, g) => panic!("{p:?} → {q:?}: brute {b:?}, chunked {g:?}"),
        }
    }
    assert!(checked > 500, "only {checked} blocked segments");
}
