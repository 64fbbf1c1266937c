//! Preconditions checked by the runner before the first motion (issue 9): a scene outside a
//! strategy's model is refused with UnsupportedError naming the precondition, or (where the
//! paper's strategy still terminates) run with `assumptions_met: false` naming what it breaks.
use mapless_core::precondition::{check, Precondition};
use mapless_core::*;

fn scene(json: &str) -> Scene {
    Scene::from_json(json).unwrap_or_else(|e| panic!("{e}\n{json}"))
}

fn refused(s: &Scene, strategy: &str, pre: &str) {
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        match run(s, &RunConfig::new(strategy, sensor)) {
            Err(Error::Unsupported(m)) => assert!(m.contains(&format!("precondition {pre} ")), "{m}"),
            other => panic!("{strategy} {sensor:?}: expected UnsupportedError naming {pre}, got {other:?}"),
        }
    }
}

/// wall-sweep on a point target printed "failed … walked 0" and exited 0.
#[test]
fn wall_sweep_on_a_point_target_is_refused() {
    let s = scene(r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[5,0]},"obstacles":[]}"#);
    refused(&s, "wall-sweep", "wall-target");
}

/// point-to-point on an axis-parallel non-convex polygon failed mid-run ("doubling walk: the
/// first direction does not run along the touched edge"); room-find and point-to-point on a
/// tilted obstacle failed mid-run ("not axis-parallel").
#[test]
fn non_rectangles_are_refused_before_any_motion() {
    let ell = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[10,3]},
            "obstacles":[{"kind":"polygon","vertices":[[3,-2],[6,-2],[6,4],[5,4],[5,0],[3,0]]}]}"#,
    );
    refused(&ell, "point-to-point", "oriented-rectangles");
    let tilted = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[10,10]},"bounds":{"min":[0,0],"max":[20,20]},
            "obstacles":[{"kind":"polygon","vertices":[[4,3],[7,6],[6,7],[3,4]]}]}"#,
    );
    refused(&tilted, "room-find", "oriented-rectangles");
    refused(&tilted, "point-to-point", "oriented-rectangles");
    // A rectangle given as an axis-parallel 4-gon is an oriented rectangle.
    let quad = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[10,3]},
            "obstacles":[{"kind":"polygon","vertices":[[3,-2],[6,-2],[6,4],[3,4]]}]}"#,
    );
    assert!(run(&quad, &RunConfig::new("point-to-point", SensorKind::Tactile)).unwrap().reached);
}

/// room-find from a start that is not a corner (Theorem 3.1's remark: it walks to the nearest
/// corner first) still terminates: it runs, reaches t, and says which assumption it broke.
#[test]
fn room_find_off_its_assumptions_runs_and_says_so() {
    let s = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[3,0],"target":{"kind":"point","at":[7,5]},"bounds":{"min":[0,0],"max":[16,10]},
            "obstacles":[{"kind":"rect","min":[4,2],"max":[6,4]}]}"#,
    );
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let r = run(&s, &RunConfig::new("room-find", sensor)).unwrap();
        assert!(r.reached, "{}", r.reason);
        assert!(!r.assumptions_met);
        assert_eq!(r.assumptions_broken, vec!["start-at-corner".to_string(), "target-at-centre".to_string()]);
        assert_eq!(r.to_value()["assumptions_broken"][0], "start-at-corner");
    }
    // In the model: nothing broken.
    let s = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[8,5]},"bounds":{"min":[0,0],"max":[16,10]},
            "obstacles":[{"kind":"rect","min":[4,2],"max":[6,4]}]}"#,
    );
    let r = run(&s, &RunConfig::new("room-find", SensorKind::Tactile)).unwrap();
    assert!(r.reached && r.assumptions_met && r.assumptions_broken.is_empty(), "{:?}", r.assumptions_broken);
}

/// The check the CLI's `validate --strategy` and `mapless.check` print: every declared
/// precondition with whether it holds.
#[test]
fn check_lists_each_declared_precondition() {
    let s = scene(
        r#"{"format":"mapless/scene@1","dim":2,"start":[0,0],"target":{"kind":"point","at":[5,0]},"touching":"sealed",
            "obstacles":[{"kind":"rect","min":[1,-1],"max":[2,1]},{"kind":"rect","min":[2,-1],"max":[2.5,0.5]}]}"#,
    );
    let info = strategies::find("wall-sweep").unwrap();
    let c = check(&s, info.preconditions);
    assert_eq!(c.len(), info.preconditions.len());
    let broken: Vec<_> = c.iter().filter(|c| c.broken.is_some()).map(|c| c.precondition).collect();
    assert_eq!(broken, vec![Precondition::WallTarget, Precondition::UnitDisc, Precondition::SqueezeOrApart]);
}
