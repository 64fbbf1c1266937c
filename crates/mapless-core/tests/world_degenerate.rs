//! The world's motions in the degenerate cases, each test named for its case.
mod common;
use mapless_core::motion::{Budget, Heading, Side, Stop, Until};
use mapless_core::world::World;
use mapless_core::*;

fn scene(obstacles: &str, start: [f64; 2], target: [f64; 2], extra: &str) -> Scene {
    let j = format!(
        r#"{{"format":"mapless/scene@1","dim":2,"start":[{},{}],"target":{{"kind":"point","at":[{},{}]}},
            "obstacles":[{}]{}}}"#,
        start[0], start[1], target[0], target[1], obstacles, extra
    );
    Scene::from_json(&j).unwrap_or_else(|e| panic!("{e}\n{j}"))
}

fn world(s: &Scene, sensor: SensorKind) -> World {
    World::new(s, sensor, Budget { max_distance: 1e9, max_motions: 10_000 }).unwrap()
}

fn no_penetration(s: &Scene, w: &World) {
    let t: Vec<(f64, f64)> = w.trace().iter().map(|p| (p.x, p.y)).collect();
    if let Some(e) = common::penetration(s, &t, 1e-9) {
        panic!("penetration: {e}\ntrace {:?}", w.trace());
    }
}

const R: &str = r#"{"kind":"rect","min":[4,0],"max":[6,2]}"#;

#[test]
fn corner_on_line_of_motion_grazing_is_not_a_contact() {
    // Moving along y = 0 touches the rect's bottom-left corner and slides along its bottom edge.
    let s = scene(R, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(10., 0.)), Stop::Target);
    assert_eq!(w.walked(), 10.0);
    assert_eq!(w.contacts(), 0);
    no_penetration(&s, &w);
}

#[test]
fn corner_on_line_of_motion_entering_is_a_contact_at_the_corner() {
    // Diagonal motion through the corner (4,0) into the rect's interior stops exactly there.
    let s = scene(R, [2., -2.], [8., 4.], "");
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(8., 4.)) {
        Stop::Contact(t) => {
            assert_eq!(t.point, p2(4., 0.));
            assert!(t.at_corner);
        }
        other => panic!("{other:?}"),
    }
    no_penetration(&s, &w);
}

#[test]
fn corner_on_line_of_motion_passing_outside_the_wedge() {
    // Through the corner (6,2) going up-left: outside the rect's wedge, no contact.
    let s = scene(R, [8., 0.], [4., 4.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(4., 4.)), Stop::Target);
    assert_eq!(w.contacts(), 0);
    no_penetration(&s, &w);
}

#[test]
fn motion_along_an_edge_is_free() {
    let s = scene(R, [4., -3.], [4., 5.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(4., 5.)), Stop::Target);
    assert_eq!(w.contacts(), 0);
    no_penetration(&s, &w);
}

#[test]
fn head_on_contact_stops_exactly_on_an_axis_parallel_edge() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Vision);
    match w.move_to(p2(10., 1.)) {
        Stop::Contact(t) => {
            assert_eq!(t.point, p2(4., 1.));
            assert!(!t.at_corner);
            assert_eq!(t.tangent, p2(0., -1.)); // counter-clockwise along the left edge
            assert_eq!(t.obstacle.unwrap().id, 0);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(w.reveals()[0].obstacle, 0);
}

#[test]
fn tactile_touch_does_not_reveal_the_outline() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(10., 1.)) {
        Stop::Contact(t) => assert!(t.obstacle.is_none()),
        other => panic!("{other:?}"),
    }
}

#[test]
fn oblique_contact_is_pulled_back_outside() {
    let s = scene(r#"{"kind":"polygon","vertices":[[3,-1],[7,0.3],[5,4.1]]}"#, [0.1, 0.7], [10.3, 2.9], "");
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(10.3, 2.9)) {
        Stop::Contact(t) => assert!(!s.obstacles[0].contains_strictly(t.point)),
        other => panic!("{other:?}"),
    }
    no_penetration(&s, &w);
}

#[test]
fn touching_rects_squeeze_through_the_shared_corner() {
    // Two rects touching at (5,5); the diagonal through that point passes between them.
    let obs = r#"{"kind":"rect","min":[3,5],"max":[5,7]},{"kind":"rect","min":[5,3],"max":[7,5]}"#;
    let s = scene(obs, [3., 3.], [7., 7.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(7., 7.)), Stop::Target);
    no_penetration(&s, &w);
}

#[test]
fn touching_rects_sealed_block_at_the_shared_corner() {
    let obs = r#"{"kind":"rect","min":[3,5],"max":[5,7]},{"kind":"rect","min":[5,3],"max":[7,5]}"#;
    let s = scene(obs, [3., 3.], [7., 7.], r#","touching":"sealed""#);
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(7., 7.)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(5., 5.)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn touching_rects_squeeze_along_a_shared_edge() {
    let obs = r#"{"kind":"rect","min":[4,0],"max":[6,2]},{"kind":"rect","min":[4,2],"max":[6,4]}"#;
    let s = scene(obs, [0., 2.], [10., 2.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(10., 2.)), Stop::Target);
    no_penetration(&s, &w);
}

#[test]
fn touching_rects_sealed_shared_edge_blocks() {
    let obs = r#"{"kind":"rect","min":[4,0],"max":[6,2]},{"kind":"rect","min":[4,2],"max":[6,4]}"#;
    let s = scene(obs, [0., 2.], [10., 2.], r#","touching":"sealed""#);
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(10., 2.)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(4., 2.)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn sealed_follow_goes_round_the_union_not_between() {
    // Two rects sharing an edge; following under sealed goes round both as one solid.
    let obs = r#"{"kind":"rect","min":[4,0],"max":[6,2]},{"kind":"rect","min":[4,2],"max":[6,4]}"#;
    let s = scene(obs, [0., 1.], [10., 1.], r#","touching":"sealed""#);
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(p2(10., 1.)), Stop::Contact(_)));
    let st = w.follow(Side::Right, &[Until::FullLoop]);
    assert!(matches!(st, Stop::Met(_, Until::FullLoop)), "{st:?}");
    // Perimeter of the 2x4 union.
    assert!((w.walked() - 4.0 - 12.0).abs() < 1e-9, "walked {}", w.walked());
    no_penetration(&s, &w);
}

#[test]
fn start_on_a_boundary_can_leave_but_not_enter() {
    let s = scene(R, [4., 1.], [0., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert!(w.in_contact());
    // Into the rect: blocked at once.
    match w.move_to(p2(10., 1.)) {
        Stop::Contact(t) => assert_eq!(t.point, p2(4., 1.)),
        other => panic!("{other:?}"),
    }
    assert_eq!(w.walked(), 0.0);
    assert_eq!(w.move_to(p2(0., 1.)), Stop::Target);
}

#[test]
fn start_on_a_corner_follows_both_ways() {
    let s = scene(R, [4., 0.], [0., -5.], "");
    let mut w = world(&s, SensorKind::Tactile);
    let st = w.follow(Side::Left, &[Until::Corner]);
    assert!(matches!(st, Stop::Met(_, Until::Corner)), "{st:?}");
    assert_eq!(w.position(), p2(6., 0.));
    let st = w.follow(Side::Right, &[Until::Corner]);
    assert!(matches!(st, Stop::Met(_, Until::Corner)), "{st:?}");
    assert_eq!(w.position(), p2(4., 0.));
}

#[test]
fn follow_full_loop_walks_the_perimeter() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p2(10., 1.));
    let st = w.follow(Side::Left, &[Until::FullLoop]);
    assert!(matches!(st, Stop::Met(_, Until::FullLoop)), "{st:?}");
    assert!((w.walked() - 4.0 - 8.0).abs() < 1e-12);
    assert_eq!(w.position(), p2(4., 1.));
}

#[test]
fn follow_reversal_mid_edge_for_the_doubling_walk() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p2(10., 1.));
    let st = w.follow(Side::Left, &[Until::Distance(0.5)]);
    assert!(matches!(st, Stop::Met(_, Until::Distance(_))), "{st:?}");
    assert_eq!(w.position(), p2(4., 0.5));
    let st = w.follow(Side::Right, &[Until::Distance(1.0)]);
    assert!(matches!(st, Stop::Met(_, Until::Distance(_))), "{st:?}");
    assert_eq!(w.position(), p2(4., 1.5));
}

#[test]
fn follow_until_coordinate_and_line() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p2(10., 1.));
    let st = w.follow(Side::Left, &[Until::X(5.0)]);
    assert!(matches!(st, Stop::Met(_, Until::X(_))), "{st:?}");
    assert_eq!(w.position(), p2(5., 0.));
    let st = w.follow(Side::Left, &[Until::Line(p2(0., 1.), p2(10., 1.))]);
    assert!(matches!(st, Stop::Met(_, Until::Line(..))), "{st:?}");
    assert_eq!(w.position(), p2(6., 1.));
}

#[test]
fn follow_until_heading_opens_at_the_corner() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut w = world(&s, SensorKind::Tactile);
    w.move_to(p2(10., 1.));
    let st = w.follow(Side::Left, &[Until::Opens(Heading::Toward(p2(10., 1.)))]);
    assert!(matches!(st, Stop::Met(_, Until::Opens(_))), "{st:?}");
    assert_eq!(w.position(), p2(6., 0.));
}

#[test]
fn segment_obstacle_cannot_be_crossed() {
    let s = scene(r#"{"kind":"segment","from":[5,-2],"to":[5,2]}"#, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    match w.move_to(p2(10., 0.)) {
        Stop::Contact(t) => assert!(t.point.x < 5.0 && t.point.x > 5.0 - 1e-12),
        other => panic!("{other:?}"),
    }
    let st = w.follow(Side::Left, &[Until::Opens(Heading::Toward(p2(10., 0.)))]);
    assert!(matches!(st, Stop::Met(..)), "{st:?}");
    assert_eq!(w.move_to(p2(10., 0.)), Stop::Target);
    no_penetration(&s, &w);
}

#[test]
fn segment_obstacle_motion_ending_on_it_stops_short() {
    let s = scene(r#"{"kind":"segment","from":[5,-2],"to":[5,2]}"#, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(p2(5., 0.)), Stop::Contact(_)));
    assert!(w.position().x < 5.0);
    assert!(matches!(w.move_to(p2(10., 0.)), Stop::Contact(_)));
    no_penetration(&s, &w);
}

#[test]
fn segment_obstacle_tip_on_the_line_of_motion_is_passed() {
    let s = scene(r#"{"kind":"segment","from":[5,0],"to":[5,2]}"#, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(10., 0.)), Stop::Target);
}

#[test]
fn start_on_a_segment_obstacle_leaves_either_side() {
    let s = scene(r#"{"kind":"segment","from":[0,-2],"to":[0,2]}"#, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(-3., 0.)), Stop::Arrived);
    let s = scene(r#"{"kind":"segment","from":[0,-2],"to":[0,2]}"#, [0., 0.], [10., 0.], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(10., 0.)), Stop::Target);
}

#[test]
fn nonconvex_polygon_pocket_is_followed_out() {
    // A U opening to the west; the robot enters the pocket heading east and follows out.
    let u = r#"{"kind":"polygon","vertices":[[4,-3],[8,-3],[8,3],[4,3],[4,2],[7,2],[7,-2],[4,-2]]}"#;
    let s = scene(u, [0., 0.], [12., 0.], "");
    for strat in ["bug2"] {
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let r = run(&s, &RunConfig::new(strat, sensor)).unwrap();
            assert!(r.reached, "{strat}: {}", r.reason);
            let t: Vec<(f64, f64)> = r.trace.iter().map(|p| (p.x, p.y)).collect();
            assert!(common::penetration(&s, &t, 1e-9).is_none());
        }
    }
}

#[test]
fn greedy_is_trapped_by_a_nonconvex_pocket_and_says_so() {
    let u = r#"{"kind":"polygon","vertices":[[4,-3],[8,-3],[8,3],[4,3],[4,2],[7,2],[7,-2],[4,-2]]}"#;
    let s = scene(u, [0., 0.], [12., 0.], "");
    // Greedy heads for t, enters the pocket and comes back to the same hit point: one outcome.
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let r = run(&s, &RunConfig::new("greedy", sensor)).unwrap();
        assert!(!r.reached, "{sensor:?}");
        assert_eq!(r.reason, "failed: loop: hit the same point twice", "{sensor:?}");
    }
}

#[test]
fn bounds_are_walls_the_robot_follows() {
    let j = r#"{"format":"mapless/scene@1","start":[0,5],"target":{"kind":"point","at":[9,5]},
        "bounds":{"min":[0,0],"max":[10,10]},
        "obstacles":[{"kind":"rect","min":[3,0],"max":[5,8]}]}"#;
    let s = Scene::from_json(j).unwrap();
    let mut w = world(&s, SensorKind::Tactile);
    assert!(w.in_contact()); // start on the wall
    assert_eq!(w.move_to(p2(-5., 5.)), Stop::Contact(w.touch()));
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let r = run(&s, &RunConfig::new("bug2", sensor)).unwrap();
        assert!(r.reached, "{}", r.reason);
        assert!(r.trace.iter().all(|p| p.x >= 0.0 && p.x <= 10.0 && p.y >= 0.0 && p.y <= 10.0));
    }
}

#[test]
fn coordinates_near_1e6() {
    let off = 1e6 + 0.123456789;
    let j = format!(
        r#"{{"format":"mapless/scene@1","start":[{a},{b}],"target":{{"kind":"point","at":[{c},{d}]}},
        "obstacles":[{{"kind":"rect","min":[{e},{f}],"max":[{g},{h}]}},
                     {{"kind":"polygon","vertices":[[{i},{k}],[{l},{k}],[{l},{m}]]}}]}}"#,
        a = off, b = off, c = off + 20.0, d = off + 0.3, e = off + 4.0, f = off - 2.0, g = off + 6.0, h = off + 3.0,
        i = off + 10.0, k = off - 1.0, l = off + 14.0, m = off + 2.0
    );
    let s = Scene::from_json(&j).unwrap();
    for strat in ["bug2", "greedy"] {
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let r = run(&s, &RunConfig::new(strat, sensor)).unwrap();
            assert!(r.reached, "{strat} {sensor:?}: {}", r.reason);
            let t: Vec<(f64, f64)> = r.trace.iter().map(|p| (p.x, p.y)).collect();
            assert!(common::penetration(&s, &t, 1e-12).is_none(), "{:?}", common::penetration(&s, &t, 1e-12));
        }
    }
}

#[test]
fn budget_ends_the_run_with_a_reason() {
    let s = scene(R, [0., 1.], [10., 1.], "");
    let mut cfg = RunConfig::new("bug2", SensorKind::Tactile);
    cfg.budget = Some(Budget { max_distance: 5.0, max_motions: 100 });
    let r = run(&s, &cfg).unwrap();
    assert!(!r.reached);
    assert!(r.reason.starts_with("budget"), "{}", r.reason);
    assert!((r.walked - 5.0).abs() < 1e-9);
    cfg.budget = Some(Budget { max_distance: 1e9, max_motions: 1 });
    let r = run(&s, &cfg).unwrap();
    assert!(!r.reached);
    assert!(r.reason.starts_with("budget"), "{}", r.reason);
}

#[test]
fn bug2_reports_unreachable_inside_a_sealed_ring() {
    // A closed ring of touching rects around the start; sealed: no way out.
    let ring = r#"{"kind":"rect","min":[-3,-3],"max":[3,-2]},{"kind":"rect","min":[-3,2],"max":[3,3]},
                  {"kind":"rect","min":[-3,-2],"max":[-2,2]},{"kind":"rect","min":[2,-2],"max":[3,2]}"#;
    let s = scene(ring, [0., 0.], [10., 0.], r#","touching":"sealed""#);
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let r = run(&s, &RunConfig::new("bug2", sensor)).unwrap();
        assert!(!r.reached);
        assert!(r.reason.starts_with("unreachable"), "{}", r.reason);
    }
    // The same ring under squeeze: out through a seam.
    let s = scene(ring, [0., 0.], [10., 0.], "");
    let r = run(&s, &RunConfig::new("bug2", SensorKind::Tactile)).unwrap();
    assert!(r.reached, "{}", r.reason);
}

#[test]
fn bug2_reports_unreachable_target_inside_a_sealed_ring() {
    let ring = r#"{"kind":"rect","min":[7,-3],"max":[13,-2]},{"kind":"rect","min":[7,2],"max":[13,3]},
                  {"kind":"rect","min":[7,-2],"max":[8,2]},{"kind":"rect","min":[12,-2],"max":[13,2]}"#;
    let s = scene(ring, [0., 0.], [10., 0.], r#","touching":"sealed""#);
    let r = run(&s, &RunConfig::new("bug2", SensorKind::Tactile)).unwrap();
    assert!(!r.reached);
    assert!(r.reason.starts_with("unreachable"), "{}", r.reason);
}

#[test]
fn target_on_an_obstacle_boundary_is_reached() {
    let s = scene(R, [0., 1.], [4., 1.], "");
    let r = run(&s, &RunConfig::new("bug2", SensorKind::Tactile)).unwrap();
    assert!(r.reached, "{}", r.reason);
    assert_eq!(r.walked, 4.0);
}

#[test]
fn wall_target_is_reached_on_the_line() {
    let j = r#"{"format":"mapless/scene@1","start":[0,0.5],"target":{"kind":"wall","point":[10,0],"normal":[1,0]},
        "obstacles":[{"kind":"rect","min":[4,-2],"max":[6,3]}]}"#;
    let s = Scene::from_json(j).unwrap();
    for strat in ["bug2", "greedy"] {
        let r = run(&s, &RunConfig::new(strat, SensorKind::Tactile)).unwrap();
        assert!(r.reached, "{strat}: {}", r.reason);
        assert_eq!(r.trace.last().unwrap().x, 10.0);
    }
}


#[test]
fn sealed_pinch_on_the_line_of_motion_bug2_goes_round_the_union() {
    // Two pairs: one touching along an edge, one only at a corner (14,0) on the m-line. Under
    // sealed the corner is closed: bug2 stops at it, goes round, and still reaches the target
    // (returning to the pinch from the other side is not a loop).
    let obs = r#"{"kind":"rect","min":[4,-6],"max":[6,0]},{"kind":"rect","min":[4,0],"max":[6,6]},
                 {"kind":"rect","min":[12,-6],"max":[14,0]},{"kind":"rect","min":[14,0],"max":[16,6]}"#;
    let s = scene(obs, [0., 0.], [20., 0.], r#","touching":"sealed""#);
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let r = run(&s, &RunConfig::new("bug2", sensor)).unwrap();
        assert!(r.reached, "{}", r.reason);
        // Never straight through the pinch from the north-west sector to the south-east one.
        let through = r.trace.windows(3).any(|w| {
            w[1] == p2(14., 0.) && w[0].y == 0.0 && w[0].x < 14.0 && w[2].y == 0.0 && w[2].x > 14.0
        });
        assert!(!through, "{:?}", r.trace);
        no_penetration_run(&s, &r);
    }
}

#[test]
fn sealed_ring_closed_at_a_corner_keeps_greedy_out() {
    let ring = r#"{"kind":"rect","min":[8,-4],"max":[10,2]},{"kind":"rect","min":[10,2],"max":[16,4]},
                  {"kind":"rect","min":[14,-4],"max":[16,2]},{"kind":"rect","min":[8,-6],"max":[14,-4]}"#;
    let s = scene(ring, [0., 0.], [12., 0.], r#","touching":"sealed""#);
    for strat in ["greedy", "bug2"] {
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let r = run(&s, &RunConfig::new(strat, sensor)).unwrap();
            assert!(!r.reached, "{strat} {sensor:?} got into a sealed ring: {:?}", r.trace);
        }
    }
}

fn no_penetration_run(s: &Scene, r: &RunResult) {
    let t: Vec<(f64, f64)> = r.trace.iter().map(|p| (p.x, p.y)).collect();
    assert!(common::penetration(s, &t, 1e-9).is_none());
}

#[test]
fn follow_until_y_on_a_vertical_edge_stops_exactly_on_the_coordinate() {
    // Two bars sharing the bottom line y = 1.109375 (a room-comb floor). The robot hits the
    // first bar's west face at an arbitrary height, follows it down until y = 1.109375, and
    // then walks east along that line, under the first bar and past the second's corner. An
    // interpolated stop (1.1093750000000568) would start that walk a hair inside the bar.
    let b = 1.109375;
    let obs = format!(
        r#"{{"kind":"rect","min":[10,{b}],"max":[11,5000]}},{{"kind":"rect","min":[12,{b}],"max":[13,5000]}}"#
    );
    let s = scene(&obs, [0., 183.95206088822366], [20., b], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(p2(20., 183.95206088822366)), Stop::Contact(_)));
    for side in [Side::Left, Side::Right] {
        let st = w.follow(side, &[Until::Y(b)]);
        if w.position().y == b {
            assert!(matches!(st, Stop::Met(..)), "{st:?}");
            break;
        }
    }
    assert_eq!(w.position(), p2(10., b), "the stop is exact");
    assert_eq!(w.move_to(p2(20., b)), Stop::Target);
    no_penetration(&s, &w);
    // Strictly inside an edge, where interpolation rounds (1.849375 would come out as
    // 1.849375000000009): back up to the first bar's east face and stop at y = 1.849375 on it.
    let v = 1.849375;
    let s = scene(&obs, [11.5, 183.95206088822366], [20., b], "");
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(p2(10.5, 183.95206088822366)), Stop::Contact(_)));
    for side in [Side::Left, Side::Right] {
        let st = w.follow(side, &[Until::Y(v)]);
        if w.position().x == 11.0 {
            assert!(matches!(st, Stop::Met(..)), "{st:?}");
            break;
        }
    }
    assert_eq!(w.position(), p2(11., v), "the stop is exact");
    no_penetration(&s, &w);
}

/// A one-rectangle scene built in Rust (JSON text would round the coordinates once more).
fn rect_scene(min: P2, max: P2, start: P2) -> Scene {
    let mut s = scene(R, [0., 0.], [100., 100.], "");
    s.start = vec![start.x, start.y];
    s.obstacles[0].shape = Shape::Rect { min, max };
    s
}

/// Issue 9, "rounded contacts": an axis-parallel motion meeting an axis-parallel edge stops
/// exactly on the edge's coordinate and keeps its own (it stopped at x = 3.5999999999999996
/// before the edge x = 3.6, and in session 2 at y = 8.999999999999998 under y = 9).
#[test]
fn axis_parallel_motion_contact_on_an_axis_parallel_edge_is_exact() {
    let (p, q) = (p2(0.8237607454888738, -2.378640315929929), p2(18.66371923788196, -2.378640315929929));
    let s = rect_scene(p2(3.6, -10.0), p2(6.6, 10.0), p);
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(q), Stop::Contact(_)));
    assert_eq!(w.position(), p2(3.6, p.y));
    no_penetration(&s, &w);
    // The same, vertical, far from the origin.
    let (p, q) = (p2(1e8 + 0.5, 1e8 + 0.1), p2(1e8 + 0.5, 1e8 + 7.3));
    let s = rect_scene(p2(1e8, 1e8 + 3.3), p2(1e8 + 2.0, 1e8 + 5.0), p);
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(q), Stop::Contact(_)));
    assert_eq!(w.position(), p2(p.x, 1e8 + 3.3));
}

/// An oblique motion meeting an axis-parallel edge stops exactly on the edge's line (it stopped
/// at x = 3.0999999999999996 before the edge x = 3.1), the other coordinate the rounded
/// crossing within the edge's span.
#[test]
fn oblique_motion_contact_on_an_axis_parallel_edge_is_on_the_edge_line() {
    let (p, q) = (p2(-0.4630803916049866, -0.7008991759213381), p2(12.565529139655535, 0.6406247899317621));
    let s = rect_scene(p2(3.1, -10.0), p2(6.1, 10.0), p);
    let mut w = world(&s, SensorKind::Tactile);
    assert!(matches!(w.move_to(q), Stop::Contact(_)));
    let x = w.position();
    assert_eq!(x.x, 3.1);
    let y = p.y + (3.1 - p.x) * (q.y - p.y) / (q.x - p.x);
    assert!((x.y - y).abs() < 1e-12, "{x:?} vs {y}");
    no_penetration(&s, &w);
}

/// Issue 9 (found by the lattice test, room-find in a sealed room): walking back the way the
/// robot just came, along a rectangle's edge in sealed mode, is free (it was "blocked on a path
/// believed free": both arcs between the way back and the way in were the full turn).
#[test]
fn sealed_retracing_the_last_motion_along_an_edge_is_free() {
    let s = scene(r#"{"kind":"rect","min":[2,6],"max":[7,7]}"#, [2., 9.], [10., 0.], r#","touching":"sealed""#);
    let mut w = world(&s, SensorKind::Tactile);
    assert_eq!(w.move_to(p2(2., 6.)), Stop::Arrived);
    assert_eq!(w.move_to(p2(2., 9.)), Stop::Arrived);
    assert_eq!(w.position(), p2(2., 9.));
    no_penetration(&s, &w);
}

/// Sealed, a start on the seam of two touching rectangles (`lattice-point-38`): the start is
/// inside their union. The straight motions were already blocked there (the sealed rule), but
/// following slid along the seam, so bug2, greedy and point-to-point reached a target the optimum
/// calls unreachable. Now `follow` finds no free direction and stops (NotInContact): no strategy
/// moves, and world and optimum agree. Under squeeze the seam is passable and both say reachable.
#[test]
fn sealed_start_on_a_seam_is_enclosed() {
    let text = |touching: &str| {
        format!(
            r#"{{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{{"kind":"point","at":[1,-6]}},"touching":"{touching}",
            "obstacles":[{{"kind":"rect","min":[-1,0],"max":[3,4]}},{{"kind":"rect","min":[2,-6],"max":[6,-3]}},
                         {{"kind":"rect","min":[-1,-9],"max":[1,-6]}},{{"kind":"rect","min":[-2,-3],"max":[2,0]}}]}}"#
        )
    };
    for (touching, reachable) in [("sealed", false), ("squeeze", true)] {
        let s = Scene::from_json(&text(touching)).unwrap();
        let o = mapless_core::optimum::optimum(&s).unwrap();
        assert_eq!(o.kind != mapless_core::optimum::OptimumKind::Unreachable, reachable, "{touching}: optimum");
        for strategy in ["bug2", "greedy", "point-to-point"] {
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                let r = run(&s, &RunConfig::new(strategy, sensor)).unwrap();
                assert_eq!(r.reached, reachable, "{touching} {strategy} {sensor:?}: {}", r.reason);
                if !reachable {
                    assert_eq!(r.walked, 0.0, "{strategy} {sensor:?} moved from inside the sealed union");
                }
            }
        }
    }
}

#[test]
fn motion_along_an_oblique_edge_within_rounding_gives_a_finite_contact() {
    // Found by room-angled (angled-room n=40 seed=171, aspect_max 20, size_max 40): from a
    // rounded point on the upper-left edge of a rotated rectangle, a motion so nearly along
    // that edge that the floating-point intersection is 0/0, while the exact predicates say it
    // crosses into the interior. The contact was NaN (and every later motion with it); it is
    // now taken at the start of the motion, which is not inside.
    let poly = r#"{"kind":"polygon","vertices":[[4.53125,5.21875],[16.71875,10.90625],[15.84375,12.78125],[3.65625,7.09375]]}"#;
    let s = scene(poly, [0., 0.], [30., 30.], r#","bounds":{"min":[0,0],"max":[40,40]}"#);
    let mut w = world(&s, SensorKind::Vision);
    let from = p2(8.0, 9.120833333333334);
    w.bench_teleport(from);
    let st = w.move_to(p2(14.169642857142858, 12.0));
    assert!(w.position().is_finite(), "{st:?}");
    if let Stop::Contact(t) = &st {
        assert!(t.point.is_finite());
    }
    // The trace from the teleported point on (the jump itself is not a motion).
    let t: Vec<(f64, f64)> = w.trace()[1..].iter().map(|p| (p.x, p.y)).collect();
    assert!(common::penetration(&s, &t, 1e-9).is_none(), "{:?}", w.trace());
}

#[test]
fn a_follow_stopped_at_a_point_a_hair_inside_stops_on_the_boundary() {
    // Found by room-angled with an excluded range (angled-excluded n=16 seed=16): a follow
    // with `Until::Point(q)`, q a rounding inside an oblique edge (a point computed in another
    // frame), stopped at the raw interpolated point, which was strictly inside by exact
    // predicates; the next straight motion from there into the rectangle was not blocked
    // (`first_entry` sees no entry from inside) and walked through it. The stop point is now
    // nudged off the interior like every other follow stop.
    let poly = r#"{"kind":"polygon","vertices":[[31.21875,1.78125],[27.9375,3.09375],[27.5625,2.15625],[30.84375,0.84375]]}"#;
    let s = scene(poly, [29.0, 0.0], [32., 32.], r#","bounds":{"min":[0,0],"max":[40,40]}"#);
    let mut w = world(&s, SensorKind::Vision);
    let st = w.move_to(p2(29.9099937910273, 1.2172524835890797));
    assert!(matches!(st, Stop::Arrived | Stop::Contact(_)), "{st:?}");
    let st = w.move_to(p2(30.5, 3.0));
    assert!(matches!(st, Stop::Contact(_)), "{st:?}");
    let q = p2(28.8906818330196, 1.624977266792186);
    let st = w.follow(Side::Right, &[Until::Point(q), Until::Distance(20.0)]);
    assert!(matches!(st, Stop::Met(0, _)), "{st:?}");
    assert!(mapless_core::geom::point_in_polygon(&s.obstacles[0].outline(), w.position()) != Some(true), "{:?}", w.position());
    let st = w.move_to(p2(32.0, 32.0));
    assert!(matches!(st, Stop::Contact(_)), "{st:?} at {:?}", w.position());
    let t: Vec<(f64, f64)> = w.trace().iter().map(|p| (p.x, p.y)).collect();
    assert!(common::penetration(&s, &t, 1e-9).is_none(), "{:?}", w.trace());
}

#[test]
fn a_point_stop_a_hair_inside_keeps_the_line_the_follow_began_on() {
    // Found by room-angled (angled-room aspect_max 20, n=20, seed 8, tactile): the robot met a
    // steep oblique edge on y = 3 and followed it to `Point(q)`, q = the strategy's rounded
    // crossing of y = 3 with the far edge, a hair inside. Nudged off the interior in both
    // coordinates, the stop was (7.845833333333333, 3.0000000000000004): the next motion "along
    // y = 3" ran a hair above the line and met the next obstacle a rounding up its edge beside
    // the lowest vertex (10.875, 3), which the strategy's model passes exactly; the tactile
    // robot then learned a sliver vertex there and relearned the obstacle without end. The
    // rule (world/follow.rs `stop_point`): q's coordinate shared with the follow's start stays
    // exact; the other one moves off the interior.
    let a = r#"{"kind":"polygon","vertices":[[4.65625,1.78125],[7.9375,2.65625],[7.1875,5.46875],[3.90625,4.59375]]}"#;
    let b = r#"{"kind":"polygon","vertices":[[10.875,3.0],[13.875,5.75],[13.1875,6.5],[10.1875,3.75]]}"#;
    let s = scene(&format!("{a},{b}"), [3.0, 3.0], [30.0, 30.0], r#","bounds":{"min":[0,0],"max":[40,40]}"#);
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let mut w = world(&s, sensor);
        let st = w.move_to(p2(20.0, 3.0));
        assert!(matches!(st, Stop::Contact(_)), "{st:?}");
        assert_eq!(w.position(), p2(4.33125, 3.0));
        let q = p2(7.845833333333333, 3.0);
        // The test's premise: q is a rounding inside the first obstacle.
        assert_eq!(mapless_core::geom::point_in_polygon(&s.obstacles[0].outline(), q), Some(true));
        let st = w.follow(Side::Left, &[Until::Point(q), Until::Distance(100.0)]);
        assert!(matches!(st, Stop::Met(0, _)), "{st:?}");
        let y = w.position();
        assert_eq!(y.y, 3.0, "{y:?}");
        assert!(y.x > q.x && y.x - q.x < 1e-14, "{y:?}");
        assert!(mapless_core::geom::point_in_polygon(&s.obstacles[0].outline(), y) != Some(true), "{y:?}");
        // Along y = 3 exactly: the motion grazes the second obstacle's lowest vertex and goes on.
        let st = w.move_to(p2(20.0, 3.0));
        assert!(matches!(st, Stop::Arrived), "{st:?} at {:?}", w.position());
        no_penetration(&s, &w);
    }
}
