//! The shared building blocks on their own: the doubling walk's 9d + 2 (§5, Baeza-Yates et al.),
//! greedy paths' monotonicity, frames.
mod common;
use mapless_core::geom::p2;
use mapless_core::robot::Robot;
use mapless_core::strategies::kit::{doubling_corner, greedy, is_monotone_se, Compass, Frame, Limits, MoveEnd, FramedRobot};
use mapless_core::motion::Budget;
use mapless_core::world::World;
use mapless_core::*;

fn one_rect(lo: f64, hi: f64) -> Scene {
    let json = format!(
        r#"{{"format":"mapless/scene@1","name":"d","dim":2,"start":[-1,0],
        "target":{{"kind":"wall","point":[50,0],"normal":[1,0]}},
        "obstacles":[{{"kind":"rect","min":[0,{lo}],"max":[1,{hi}]}}]}}"#
    );
    Scene::from_json(&json).unwrap()
}

/// Walk from the contact point to a corner; returns (walked, nearest corner distance).
fn doubling_cost(lo: f64, hi: f64, first: Compass) -> (f64, f64) {
    let s = one_rect(lo, hi);
    let mut w = World::new(&s, SensorKind::Tactile, Budget { max_distance: 1e9, max_motions: 1_000_000 }).unwrap();
    let mut r = Robot::new(&mut w);
    let mut nav = FramedRobot::new(&mut r, Frame::IDENTITY);
    match nav.move_to(p2(10.0, 0.0)).unwrap() {
        MoveEnd::Contact(_) => {}
        other => panic!("expected a contact, got {other:?}"),
    }
    let w0 = nav.walked();
    let c = doubling_corner(&mut nav, first, [f64::INFINITY, f64::INFINITY]).unwrap().expect("a corner");
    let walked = nav.walked() - w0;
    let d = hi.min(-lo);
    assert!(c.dist <= 4.0 * d + 1.0, "found a corner at {} for nearest {d}", c.dist);
    (walked, d)
}

#[test]
fn doubling_walk_costs_at_most_9d_plus_2() {
    let mut rng = common::Rng(7);
    let mut worst: f64 = 0.0;
    let mut cases = 0;
    // Systematic: d from 1/64 to 1000 on a log grid, the far corner 1..100 times farther, both
    // ways round, both first directions.
    let mut d: f64 = 1.0 / 64.0;
    while d <= 1000.0 {
        for far_mul in [1.0, 1.5, 3.0, 100.0] {
            for near_north in [false, true] {
                for first in [Compass::N, Compass::S] {
                    let far = (d * far_mul).max(d);
                    let (lo, hi) = if near_north { (-far, d) } else { (-d, far) };
                    let (walked, dd) = doubling_cost(lo, hi, first);
                    assert!(walked <= 9.0 * dd + 2.0 + 1e-9, "d={dd} far={far} first={first:?}: walked {walked} > 9d+2");
                    worst = worst.max((walked - 2.0) / dd);
                    cases += 1;
                }
            }
        }
        d *= 1.37;
    }
    // Random.
    for _ in 0..500 {
        let d = (rng.range(-6.0, 7.0)).exp2();
        let far = d * rng.range(1.0, 50.0);
        let (lo, hi) = if rng.f() < 0.5 { (-far, d) } else { (-d, far) };
        let first = if rng.f() < 0.5 { Compass::N } else { Compass::S };
        let (walked, dd) = doubling_cost(lo, hi, first);
        assert!(walked <= 9.0 * dd + 2.0 + 1e-9, "random d={dd}: walked {walked} > 9d+2");
        cases += 1;
    }
    eprintln!("doubling walk: {cases} cases, worst (walked − 2)/d = {worst:.3} (bound 9)");
}

#[test]
fn doubling_walk_respects_caps() {
    let (lo, hi) = (-50.0, 60.0);
    let s = one_rect(lo, hi);
    let mut w = World::new(&s, SensorKind::Tactile, Budget { max_distance: 1e9, max_motions: 1_000_000 }).unwrap();
    let mut r = Robot::new(&mut w);
    let mut nav = FramedRobot::new(&mut r, Frame::IDENTITY);
    nav.move_to(p2(10.0, 0.0)).unwrap();
    let c = doubling_corner(&mut nav, Compass::S, [5.0, 7.0]).unwrap();
    assert!(c.is_none());
    let y = nav.pos().y;
    assert!((y + 5.0).abs() < 1e-9 || (y - 7.0).abs() < 1e-9, "stopped at y = {y}");
}

#[test]
fn greedy_paths_are_monotone_in_every_frame() {
    for seed in 0..40 {
        let s = gen::generate("rects-point", 30.0, seed, &serde_json::Map::new()).unwrap();
        for f in Frame::all() {
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                let mut w = World::new(&s, sensor, Budget { max_distance: 1e7, max_motions: 1_000_000 }).unwrap();
                let mut r = Robot::new(&mut w);
                let mut nav = FramedRobot::new(&mut r, f);
                let p = nav.pos();
                let g = greedy(&mut nav, Compass::E, Compass::S, Limits { a: Some(p.x + 25.0), b: Some(-p.y + 25.0), path: None, far: 0.0 });
                let g = match g {
                    Ok(g) => g,
                    Err(mapless_core::strategies::kit::Halt::Reached) => continue,
                    Err(e) => panic!("seed {seed} {f:?}: {e:?}"),
                };
                // East-south: x never decreases, y never increases.
                assert!(is_monotone_se(&g.points, 1e-9), "seed {seed}: not monotone {:?}", g.points);
                let tr: Vec<(f64, f64)> = w.trace().iter().map(|p| (p.x, p.y)).collect();
                assert!(common::penetration(&s, &tr, 1e-9).is_none());
            }
        }
    }
}

fn dir_of(v: mapless_core::P2) -> Compass {
    if v.x > 0.5 {
        Compass::E
    } else if v.x < -0.5 {
        Compass::W
    } else if v.y > 0.5 {
        Compass::N
    } else {
        Compass::S
    }
}

/// Regression: in a mirrored frame the local tangent at a corner is the *other* edge; a doubling
/// leg that ends exactly on a corner (d a power of two) must still turn back along the face, not
/// round the corner. Every frame, corners at distances that coincide with the legs' ends.
#[test]
fn doubling_walk_from_a_corner_in_every_frame() {
    for f in Frame::all() {
        for (lo, hi) in [(-1.0, 5.0), (-5.0, 1.0), (-2.0, 4.0), (-4.0, 2.0), (-1.5, 8.0), (-16.0, 3.0)] {
            for first_world in [p2(0.0, 1.0), p2(0.0, -1.0)] {
                let s = one_rect(lo, hi);
                let mut w = World::new(&s, SensorKind::Tactile, Budget { max_distance: 1e9, max_motions: 1_000_000 }).unwrap();
                let mut r = Robot::new(&mut w);
                let mut nav = FramedRobot::new(&mut r, f);
                let q = f.to_local(p2(10.0, 0.0));
                assert!(matches!(nav.move_to(q).unwrap(), MoveEnd::Contact(_)));
                let w0 = nav.walked();
                let first = dir_of(f.to_local(first_world));
                let c = doubling_corner(&mut nav, first, [f64::INFINITY, f64::INFINITY]).unwrap().unwrap();
                let d: f64 = hi.min(-lo);
                let walked = nav.walked() - w0;
                assert!(walked <= 9.0 * d + 2.0 + 1e-9, "{f:?} lo={lo} hi={hi}: walked {walked}");
                assert!((c.dist - d).abs() < 1e-9 || c.dist <= 4.0 * d + 1.0, "{f:?}: corner at {}", c.dist);
                // The robot is at a corner of the rectangle.
                let p = f.to_world(nav.pos());
                assert!((p.x == 0.0) && (p.y == lo || p.y == hi), "{f:?} lo={lo} hi={hi}: at {p:?}");
            }
        }
    }
}

/// A greedy path that meets the previous monotone path (room-find's Step 3) stops exactly on
/// it when the motion is axis-parallel: the meeting point takes the path's own coordinate, so
/// the walk along the path that follows does not start a rounding error off its line (next to
/// a bar whose bottom is on that line, that read as entering the bar).
#[test]
fn first_hit_of_an_axis_parallel_motion_is_exact() {
    use mapless_core::strategies::kit::first_hit;
    let mut checked = 0;
    for i in 0..400 {
        let yb = 0.5 + (i as f64) * 0.0123456789; // the path's horizontal line
        let xb = 3.0 + (i as f64) * 0.987654321; // its vertical piece
        let path = [p2(xb, 500.0), p2(xb, yb), p2(5000.0, yb)];
        let top = 183.95206088822366 + i as f64 * 1.7;
        // Down a vertical line onto the horizontal piece.
        let (p, q) = (p2(xb + 7.3, top), p2(xb + 7.3, yb - 3.1));
        let (_, k, h) = first_hit(p, q, &path, 1e-9).expect("meets the path");
        assert_eq!((k, h), (1, p2(xb + 7.3, yb)), "vertical motion {i}");
        // East along a horizontal line onto the vertical piece.
        let (p, q) = (p2(xb - 11.1, yb + 2.9), p2(xb + 50.0, yb + 2.9));
        let (_, k, h) = first_hit(p, q, &path, 1e-9).expect("meets the path");
        assert_eq!((k, h), (0, p2(xb, yb + 2.9)), "horizontal motion {i}");
        checked += 2;
    }
    assert_eq!(checked, 800);
}
