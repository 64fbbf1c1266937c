//! §9 on the one kernel: non-convex polygons move, touch and are seen like convex ones, and the
//! twelve-cone vertex percept (`Robot::cones`, `world/cones.rs`), each degenerate case named.
mod common;
use mapless_core::geom::{cone12, p2, P2};
use mapless_core::motion::{Budget, Side, Stop, Until};
use mapless_core::world::World;
use mapless_core::*;

fn scene_t(obstacles: &str, start: [f64; 2], target: [f64; 2], touching: &str) -> Scene {
    let j = format!(
        r#"{{"format":"mapless/scene@1","dim":2,"start":[{},{}],"target":{{"kind":"point","at":[{},{}]}},
            "obstacles":[{}],"touching":"{}"}}"#,
        start[0], start[1], target[0], target[1], obstacles, touching
    );
    Scene::from_json(&j).unwrap_or_else(|e| panic!("{e}\n{j}"))
}
fn scene(obstacles: &str, start: [f64; 2], target: [f64; 2]) -> Scene {
    scene_t(obstacles, start, target, "squeeze")
}
fn world(s: &Scene, sensor: SensorKind) -> World {
    World::new(s, sensor, Budget { max_distance: 1e9, max_motions: 10_000 }).unwrap()
}
fn clean(s: &Scene, w: &World) {
    let t: Vec<(f64, f64)> = w.trace().iter().map(|p| (p.x, p.y)).collect();
    if let Some(e) = common::penetration(s, &t, 1e-9) {
        panic!("penetration: {e}\ntrace {:?}", w.trace());
    }
}
/// The cone view from the world's robot position (through the strategy's door).
fn cones(w: &mut World) -> sensor::ConeView {
    robot::Robot::new(w).cones()
}

/// A U opening west: pocket [4,7]×[-2,2] inside [4,8]×[-3,3]; reflex vertices (7,2), (7,-2).
const U: &str = r#"{"kind":"polygon","vertices":[[4,-3],[8,-3],[8,3],[4,3],[4,2],[7,2],[7,-2],[4,-2]]}"#;

// ---- the cones, exactly ----

#[test]
fn cone_of_each_axis_direction_is_the_cone_it_opens() {
    let o = p2(0.0, 0.0);
    assert_eq!(cone12(o, p2(1.0, 0.0)), Some(0));
    assert_eq!(cone12(o, p2(0.0, 1.0)), Some(3));
    assert_eq!(cone12(o, p2(-1.0, 0.0)), Some(6));
    assert_eq!(cone12(o, p2(0.0, -1.0)), Some(9));
    assert_eq!(cone12(o, o), None);
    // One direction well inside each of the twelve cones.
    for i in 0..12 {
        let a = std::f64::consts::PI / 6.0 * (i as f64 + 0.5);
        assert_eq!(cone12(o, p2(a.cos(), a.sin())), Some(i), "cone {i}");
    }
}

/// Pell solutions: u² − 3w² = 1 lies just below 30°, u² − 3w² = −2 just above, at every scale
/// (up to u ≈ 3.6·10^6, where u² − 3w² is 10^-13 of u²: the exact path decides), offset far
/// from the origin on a dyadic grid, in all four quadrants; the answer is checked in i128.
#[test]
fn cone_boundary_at_30_and_60_degrees_is_exact_on_pell_lattice_points() {
    let mut pell = vec![];
    let (mut u, mut w) = (2i128, 1i128); // u² − 3w² = 1
    let (mut a, mut b) = (1i128, 1i128); // a² − 3b² = −2
    for _ in 0..12 {
        pell.push((u, w));
        pell.push((a, b));
        (u, w) = (2 * u + 3 * w, u + 2 * w);
        (a, b) = (2 * a + 3 * b, a + 2 * b);
    }
    let mut checked = 0;
    for &(u, w) in &pell {
        for (ox, oy) in [(0.0, 0.0), (1e8 + 0.25, -3e7 + 0.75), (-12345.5, 678.125)] {
            let x = p2(ox, oy);
            for quad in 0..4 {
                // The direction (u, w) near 30°, and (w, u) near 60°, rotated by quad·90°.
                for (du, dw) in [(u, w), (w, u)] {
                    let (dx, dy) = match quad {
                        0 => (du, dw),
                        1 => (-dw, du),
                        2 => (-du, -dw),
                        _ => (dw, -du),
                    };
                    let v = p2(ox + dx as f64, oy + dy as f64);
                    assert_eq!((v.x - ox, v.y - oy), (dx as f64, dy as f64), "not exact");
                    let sub = if du * du > 3 * dw * dw {
                        0
                    } else if dw * dw < 3 * du * du {
                        1
                    } else {
                        2
                    };
                    assert_eq!(cone12(x, v), Some(3 * quad + sub), "({du},{dw}) quad {quad} at {x:?}");
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 24 * 3 * 4 * 2);
}

#[test]
fn exact_nearest_breaks_a_one_ulp_distance_tie() {
    use std::cmp::Ordering;
    let x = p2(1e8 + 0.5, 0.25);
    // |a−x|² = 3² + 4² = 25 and |b−x|² = 5² = 25: a tie; c is nearer by a hair.
    let a = p2(x.x + 3.0, x.y + 4.0);
    let b = p2(x.x + 5.0, x.y);
    assert_eq!(geom::cmp_dist(x, a, b), Ordering::Equal);
    let c = p2(x.x + 5.0 - 2f64.powi(-25), x.y);
    assert_eq!(geom::cmp_dist(x, c, b), Ordering::Less);
    assert_eq!(geom::cmp_dist(x, a, c), Ordering::Greater);
}

// ---- the percept ----

#[test]
fn cones_give_the_nearest_visible_vertex_of_each_cone() {
    // A unit square [2,3]×[-0.5,0.5] east of the robot, and a far square in the same cones.
    let s = scene(
        r#"{"kind":"rect","min":[2,-0.5],"max":[3,0.5]},{"kind":"rect","min":[20,-0.5],"max":[21,0.5]}"#,
        [0.0, 0.0],
        [30.0, 0.0],
    );
    let mut w = world(&s, SensorKind::Vision);
    let v = cones(&mut w);
    assert!(!v.target_visible);
    // (2,0.5) at 14°: cone 0; (2,-0.5): cone 11. (3,±0.5) are hidden: the segment
    // (0,0)→(3,0.5) crosses x = 2 at y = 1/3, inside the square; the far square likewise.
    assert_eq!(v.cones[0], Some(p2(2.0, 0.5)));
    assert_eq!(v.cones[11], Some(p2(2.0, -0.5)));
    assert_eq!(v.seen().len(), 2, "{:?}", v.cones);
}

#[test]
fn vertex_behind_the_robots_own_polygon_is_not_visible() {
    // The robot stands at the U's corner (4,-3); (8,3) lies across the U's interior.
    let s = scene(U, [4.0, -3.0], [20.0, 0.0]);
    let mut w = world(&s, SensorKind::Vision);
    assert!(!w.visible(p2(4.0, -3.0), p2(8.0, 3.0)), "diagonal through the interior");
    // Along its own edges: visible (the open segment runs on the boundary, not the interior).
    assert!(w.visible(p2(4.0, -3.0), p2(8.0, -3.0)));
    assert!(w.visible(p2(4.0, -3.0), p2(4.0, -2.0)));
    let v = cones(&mut w);
    let seen: Vec<P2> = v.cones.iter().flatten().copied().collect();
    assert!(seen.contains(&p2(8.0, -3.0)) && seen.contains(&p2(4.0, -2.0)), "{seen:?}");
    assert!(!seen.contains(&p2(8.0, 3.0)));
}

#[test]
fn reflex_vertices_are_seen_from_inside_the_pocket() {
    let s = scene(U, [5.0, 0.0], [20.0, 0.0]);
    let mut w = world(&s, SensorKind::Vision);
    let v = cones(&mut w);
    let seen: Vec<P2> = v.cones.iter().flatten().copied().collect();
    assert!(seen.contains(&p2(7.0, 2.0)) && seen.contains(&p2(7.0, -2.0)), "{seen:?}");
    // The outer corners are hidden behind the pocket's walls.
    for c in [p2(8.0, 3.0), p2(8.0, -3.0)] {
        assert!(!seen.contains(&c));
    }
    assert!(!v.target_visible);
}

#[test]
fn collinear_vertices_on_one_ray_the_nearer_is_chosen_and_both_are_visible() {
    // Two squares whose corners (2,0) and (5,0) lie on the robot's +x ray: the ray grazes the
    // first square's corner and runs on to the second's; both are visible (grazing a corner
    // enters no interior), cone 0 takes the nearer.
    let s = scene(
        r#"{"kind":"rect","min":[2,-1],"max":[3,0]},{"kind":"rect","min":[5,0],"max":[6,1]}"#,
        [0.0, 0.0],
        [30.0, 5.0],
    );
    let mut w = world(&s, SensorKind::Vision);
    assert!(w.visible(p2(0.0, 0.0), p2(5.0, 0.0)), "the ray grazes (2,0) and runs along y = 0");
    assert_eq!(cones(&mut w).cones[0], Some(p2(2.0, 0.0)));
}

#[test]
fn motion_along_an_edge_sees_the_far_vertex_of_a_collinear_chain() {
    // A polygon with a straight vertex (3,0) on its bottom edge: from (0,0) the robot looks
    // along the edge's line; (3,0) is nearer than (6,0) in cone 0.
    let p = r#"{"kind":"polygon","vertices":[[1,0],[3,0],[6,0],[6,2],[1,2]]}"#;
    let s = scene(p, [0.0, 0.0], [10.0, -3.0]);
    let mut w = world(&s, SensorKind::Vision);
    assert!(w.visible(p2(0.0, 0.0), p2(6.0, 0.0)));
    assert!(w.visible(p2(1.0, 0.0), p2(6.0, 0.0)), "from a vertex along its own collinear edges");
    assert_eq!(cones(&mut w).cones[0], Some(p2(1.0, 0.0)));
    // The motion along the collinear edges: no contact, ends at (6,0) exactly.
    assert_eq!(w.move_to(p2(6.0, 0.0)), Stop::Arrived);
    assert_eq!(w.contacts(), 0);
    clean(&s, &w);
}

#[test]
fn touching_polygons_seam_is_seen_through_under_squeeze_and_blocked_under_sealed() {
    // Two triangles touching at (0,0); the robot at (-1,-1) looks through the pinch at (1,1).
    let two = r#"{"kind":"polygon","vertices":[[0,0],[-2,2],[-3,0]]},{"kind":"polygon","vertices":[[0,0],[3,0],[2,-2]]},{"kind":"rect","min":[1,1],"max":[2,2]}"#;
    let sq = scene_t(two, [-1.0, -1.0], [5.0, 5.0], "squeeze");
    let mut w = world(&sq, SensorKind::Vision);
    assert!(w.visible(p2(-1.0, -1.0), p2(1.0, 1.0)), "squeeze: the pinch hides nothing");
    let se = scene_t(two, [-1.0, -1.0], [5.0, 5.0], "sealed");
    let mut w = world(&se, SensorKind::Vision);
    assert!(!w.visible(p2(-1.0, -1.0), p2(1.0, 1.0)), "sealed: no straight motion through the pinch");
    assert!(!cones(&mut w).cones.iter().flatten().any(|&v| v == p2(1.0, 1.0)));
    // The touching point itself is one vertex, visible from both sides.
    assert!(w.visible(p2(-1.0, -1.0), p2(0.0, 0.0)));
}

#[test]
fn target_visibility_and_tactile_sees_nothing() {
    let s = scene(U, [0.0, 0.0], [2.0, 0.0]);
    let mut w = world(&s, SensorKind::Vision);
    assert!(cones(&mut w).target_visible);
    let mut w = world(&s, SensorKind::Tactile);
    let v = cones(&mut w);
    assert!(!v.target_visible && v.seen().is_empty(), "tactile robots see no vertices");
    assert!(robot::Robot::new(&mut w).visible_vertices().vertices.is_empty());
}

#[test]
fn visible_vertices_are_exactly_the_cones_candidates() {
    // The cone view is the nearest of the visible vertices in each cone, on random scenes.
    for seed in 0..60u64 {
        let s = common::scenes::random_scene(seed);
        let mut w = world(&s, SensorKind::Vision);
        let x = w.position();
        let all = robot::Robot::new(&mut w).visible_vertices();
        let v = cones(&mut w);
        for i in 0..12 {
            let nearest = all.vertices.iter().filter(|&&u| cone12(x, u) == Some(i)).min_by(|a, b| {
                geom::cmp_dist(x, **a, **b).then(a.x.partial_cmp(&b.x).unwrap()).then(a.y.partial_cmp(&b.y).unwrap())
            });
            assert_eq!(v.cones[i], nearest.copied(), "seed {seed} cone {i}");
        }
        // Every visible vertex: a straight motion there arrives with no contact.
        for &u in all.vertices.iter().take(5) {
            let mut w2 = world(&s, SensorKind::Tactile);
            assert_eq!(w2.move_to(u), Stop::Arrived, "seed {seed} to {u:?}");
            clean(&s, &w2);
        }
    }
}

// ---- non-convex polygons move, touch and follow like convex ones ----

#[test]
fn nonconvex_reflex_vertex_on_the_line_of_motion_is_entered_there() {
    // From inside the pocket heading north-east through the reflex vertex (7,2): past it the
    // motion is inside the U's wall. Contact exactly at the vertex.
    let s = scene(U, [5.0, 0.0], [20.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(9.0, 4.0)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(7.0, 2.0)),
        other => panic!("{other:?}"),
    }
    clean(&s, &w);
}

#[test]
fn nonconvex_motion_ending_at_a_reflex_vertex_arrives() {
    let s = scene(U, [5.0, 0.0], [20.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(7.0, 2.0)), Stop::Arrived);
    assert_eq!(w.contacts(), 0);
    assert!(w.in_contact());
    // And leaves along the pocket's top edge, towards (4,2), with no contact.
    assert_eq!(w.move_to(p2(4.0, 2.0)), Stop::Arrived);
    assert_eq!(w.contacts(), 0);
    clean(&s, &w);
}

#[test]
fn nonconvex_collinear_edges_motion_along_them_is_free() {
    // An L with an extra straight vertex (2,0) on its bottom edge and another on its inner edge.
    let l = r#"{"kind":"polygon","vertices":[[0,0],[2,0],[4,0],[4,1],[2,1],[1,1],[1,4],[0,4]]}"#;
    let s = scene(l, [-2.0, 0.0], [10.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(10.0, 0.0)), Stop::Target);
    assert_eq!(w.contacts(), 0);
    // Along the inner edge y = 1 from (4,1) through (2,1) to the reflex corner (1,1).
    let s = scene(l, [5.0, 1.0], [10.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(1.0, 1.0)), Stop::Arrived);
    assert_eq!(w.contacts(), 0);
    // Continuing west past the reflex corner enters the L's upright: a contact at (1,1).
    match w.move_to(p2(-3.0, 1.0)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(1.0, 1.0)),
        other => panic!("{other:?}"),
    }
    clean(&s, &w);
}

#[test]
fn nonconvex_touching_polygons_pinch_squeeze_and_sealed() {
    // A square touching the U's outer corner (8,3): going straight through the touching
    // point, the robot squeezes through under squeeze and is blocked under sealed.
    let sq = r#"{"kind":"rect","min":[8,3],"max":[9,4]}"#;
    let obs = format!("{U},{sq}");
    let s = scene_t(&obs, [10.0, 2.0], [6.0, 5.0], "squeeze");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(6.0, 4.0)), Stop::Arrived, "squeeze through (8,3)");
    clean(&s, &w);
    let s = scene_t(&obs, [10.0, 2.0], [6.0, 5.0], "sealed");
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(6.0, 4.0)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(8.0, 3.0)),
        other => panic!("sealed: {other:?}"),
    }
}

#[test]
fn nonconvex_follow_goes_round_the_pocket_and_back() {
    // Following the U from inside its pocket, left side: the robot traces the pocket, leaves
    // it, goes round the outside and returns to where it started (a full loop).
    let s = scene(U, [7.0, 0.0], [20.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile);
    assert!(w.in_contact());
    let stop = w.follow(Side::Left, &[Until::FullLoop]);
    assert!(matches!(stop, Stop::Met(_, Until::FullLoop)), "{stop:?}");
    assert_eq!(w.position(), p2(7.0, 0.0));
    // The perimeter: 4 + 6 + 4 + 1 (outside) + 3 + 4 + 3 (pocket) + 1.
    assert!((w.walked() - 26.0).abs() < 1e-9, "walked {}", w.walked());
    clean(&s, &w);
}

/// The percept's candidates come from the vision look (the solids visible from the point); the
/// reference tries every vertex. Both give the same twelve cones from every vertex, s and t, on
/// the property scenes (rects, convex and L/U polygons, segments, bounds, touching, both
/// touching modes) and on random-polygons.
#[test]
fn cone_candidates_from_the_look_equal_the_all_vertex_reference() {
    let mut points = 0;
    for seed in 0..80u64 {
        let mut scenes = vec![common::scenes::random_scene(seed)];
        scenes.push(gen::generate("random-polygons", 12.0, seed, &serde_json::Map::new()).unwrap());
        let (lat, _) = common::lattice::point_scene(seed);
        scenes.push(lat);
        for mut s in scenes {
            if seed % 2 == 1 {
                s.touching = Touching::Sealed;
            }
            let mut w = world(&s, SensorKind::Tactile);
            let mut xs = w.vertices();
            let t = match &s.target {
                Target::Point(t) => p2(t[0], t[1]),
                _ => unreachable!(),
            };
            let extra = [s.start2(), t];
            xs.extend(extra);
            for x in xs {
                let a = w.cone_neighbours(x, &extra);
                let b = w.cone_neighbours_reference(x, &extra);
                assert_eq!(a, b, "{} from {x:?}", s.name);
                points += 1;
            }
        }
    }
    assert!(points > 5000, "{points}");
}
