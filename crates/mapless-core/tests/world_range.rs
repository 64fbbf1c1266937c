//! Range-limited vision (`vision:range=R`, issue 17): the look reveals an obstacle only when a
//! point of its boundary within R is in the line of sight; R = ∞ is §1.1's vision.
use mapless_core::motion::Budget;
use mapless_core::world::World;
use mapless_core::*;

fn scene(obstacles: &str) -> Scene {
    Scene::from_json(&format!(
        r#"{{"format": "mapless/scene@1", "name": "range", "dim": 2, "start": [0, 0],
            "target": {{"kind": "point", "at": [100, 0]}}, "obstacles": [{obstacles}]}}"#
    ))
    .unwrap()
}

fn seen(s: &Scene, r: f64) -> Vec<usize> {
    let mut w = World::new(s, SensorKind::Vision, Budget { max_distance: 1e6, max_motions: 1000 }).unwrap();
    w.set_vision_range(r);
    let mut ids: Vec<usize> = w.look().iter().map(|o| o.id).collect();
    ids.sort();
    ids
}

#[test]
fn range_reveals_only_within_r() {
    // A box 5 away (its nearest corner at (5, 1), distance √26 ≈ 5.10) and one 20 away.
    let s = scene(r#"{"kind": "rect", "min": [5, 1], "max": [6, 2]}, {"kind": "rect", "min": [20, -1], "max": [21, 1]}"#);
    assert_eq!(seen(&s, f64::INFINITY), vec![0, 1]);
    assert_eq!(seen(&s, 5.0), Vec::<usize>::new());
    assert_eq!(seen(&s, 5.2), vec![0]);
    assert_eq!(seen(&s, 20.0), vec![0, 1]); // (20, 0): the near edge's point nearest the robot
}

#[test]
fn range_sees_an_edge_passing_within_r_with_no_vertex_or_midpoint_within_r() {
    // A long wall y = 3 from x = -50 to 150 (midpoint (50, 3)): nearest point (0, 3).
    let s = scene(r#"{"kind": "rect", "min": [-50, 3], "max": [150, 4]}"#);
    assert_eq!(seen(&s, 2.9), Vec::<usize>::new());
    assert_eq!(seen(&s, 3.0), vec![0]);
}

#[test]
fn range_zero_reveals_only_what_is_touched() {
    let s = scene(r#"{"kind": "rect", "min": [5, -1], "max": [6, 1]}"#);
    let mut w = World::new(&s, SensorKind::Vision, Budget { max_distance: 1e6, max_motions: 1000 }).unwrap();
    w.set_vision_range(0.0);
    assert!(w.look().is_empty());
    let stop = w.move_to(p2(100.0, 0.0));
    assert!(matches!(stop, motion::Stop::Contact(_)), "{stop:?}");
    assert_eq!(w.look().iter().map(|o| o.id).collect::<Vec<_>>(), vec![0]);
}

#[test]
fn range_behind_an_occluder_stays_hidden() {
    // The near box hides the far one; a range that covers both reveals only the near one.
    let s = scene(r#"{"kind": "rect", "min": [2, -5], "max": [3, 5]}, {"kind": "rect", "min": [6, -1], "max": [7, 1]}"#);
    assert_eq!(seen(&s, 10.0), vec![0]);
}

#[test]
fn sensor_specs_parse_and_run_records_the_range() {
    assert_eq!(SensorKind::parse_spec("vision").unwrap(), (SensorKind::Vision, None));
    assert_eq!(SensorKind::parse_spec("tactile").unwrap(), (SensorKind::Tactile, None));
    assert_eq!(SensorKind::parse_spec("vision:range=2.5").unwrap(), (SensorKind::Vision, Some(2.5)));
    assert_eq!(SensorKind::parse_spec("vision:range=inf").unwrap(), (SensorKind::Vision, Some(f64::INFINITY)));
    for bad in ["vision:range=-1", "vision:range=x", "vision:r=2", "sonar"] {
        assert!(matches!(SensorKind::parse_spec(bad), Err(Error::Config(_))), "{bad}");
    }
    let s = scene(r#"{"kind": "rect", "min": [5, -1], "max": [6, 1]}"#);
    let mut cfg = RunConfig::new("bug2", SensorKind::Vision);
    cfg.range = Some(3.0);
    let r = run(&s, &cfg).unwrap();
    assert!(r.reached);
    assert_eq!(r.to_value()["sensor"], "vision:range=3");
    // The obstacle became known only once within 3 of the robot.
    let first = r.reveals[0].trace_index;
    let at = r.trace[first];
    assert!(at.x >= 2.0 - 1e-9, "revealed at {at:?}");
}
