//! The 3-D greedy baseline ⟨+x, +y, +z⟩ (strategies3/greedy.rs) on hand-built scenes.
mod common;
use common::validator3::validate;
use mapless_core::run::RunConfig;
use mapless_core::run3::run3;
use mapless_core::scene::Scene;
use mapless_core::sensor::SensorKind;

fn scene(obstacles: &str, target: &str) -> Scene {
    Scene::from_json(&format!(
        r#"{{"format":"mapless/scene@1","name":"g","dim":3,"start":[0,0,0],"target":{target},"obstacles":[{obstacles}]}}"#
    ))
    .unwrap()
}
const WALL6: &str = r#"{"kind":"wall","point":[6,0,0],"normal":[1,0,0]}"#;

fn walk(s: &Scene) -> Vec<f64> {
    [SensorKind::Tactile, SensorKind::Vision]
        .into_iter()
        .map(|k| {
            let r = run3(s, &RunConfig::new("greedy", k)).unwrap();
            assert!(r.reached, "{k:?}: {}", r.reason);
            let t: Vec<[f64; 3]> = r.trace.iter().map(|p| [p.x, p.y, p.z]).collect();
            let len = validate(s, &t, 0.0).unwrap();
            assert_eq!(len, r.walked);
            r.walked
        })
        .collect()
}

#[test]
fn a_cuboid_in_front_is_passed_in_plus_y_exactly() {
    // +x to (2,0,0), +y on the face to its edge (2,1,0), +x to the wall: 2 + 1 + 4.
    let s = scene(r#"{"kind":"box","min":[2,-1,-1],"max":[4,1,1]}"#, WALL6);
    assert_eq!(walk(&s), vec![7.0, 7.0]);
}

#[test]
fn at_the_face_edge_another_cuboid_blocks_plus_y() {
    // A blocks +x; at A's edge y = 1 the cuboid B (touching A along y = 1) stands in +y. Either the
    // robot squeezes on in +x between A and B (touching: allowed), 2 + 1 + 4, or it climbs B's
    // face in +z to z = 2 first, 2 + 1 + 2 + 4: both are the greedy's rule; the world says which.
    let s = scene(
        r#"{"kind":"box","min":[2,-1,-1],"max":[4,1,1]},{"kind":"box","min":[1,1,-1],"max":[3,3,2]}"#,
        WALL6,
    );
    for w in walk(&s) {
        assert!(w == 7.0 || w == 9.0, "{w}");
    }
}

#[test]
fn a_target_that_is_not_a_wall_in_x_is_refused() {
    // A plane y = 3 is refused; a point target is the greedy to a point (session 6).
    let s = scene("", r#"{"kind":"wall","point":[0,3,0],"normal":[0,1,0]}"#);
    let r = run3(&s, &RunConfig::new("greedy", SensorKind::Tactile)).unwrap();
    assert!(!r.reached && r.reason.contains("wall x = c"), "{}", r.reason);
    let s = scene("", r#"{"kind":"point","at":[3,3,3]}"#);
    let r = run3(&s, &RunConfig::new("greedy", SensorKind::Tactile)).unwrap();
    assert!(r.reached && r.walked == 9.0, "{} {}", r.reason, r.walked);
}
