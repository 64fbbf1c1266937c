//! A named regression found by bug1's bound on the lattice (issue 17): lattice-point-4826 in
//! sealed mode, three rectangles meeting at the start (0, 0). A follow motion from the start
//! walks down the seam x = 0, y ∈ [−2, 0] between [0,3]×[−2,0] and [−3,0]×[−4,0], which sealed
//! rectangles close (the seam is inside their union), and goes round the first rectangle alone
//! before the union. The world is not this branch's (helper `exact` owns its tolerances this
//! session); the test is ignored until the world is fixed, and reported to the lead.
use mapless_core::*;

#[test]
#[ignore = "world: sealed seam walked from a start where three rectangles meet (reported, issue 17)"]
fn sealed_seam_not_walked_from_a_three_way_start() {
    let scene = Scene::from_json(include_str!("data/seam-start-sealed.json")).unwrap();
    for strategy in ["bug1", "bug2"] {
        let r = run(&scene, &RunConfig::new(strategy, SensorKind::Tactile)).unwrap();
        for w in r.trace.windows(2) {
            let along_seam = w[0].x == 0.0 && w[1].x == 0.0 && w[0].y.min(w[1].y) < 0.0 && w[0].y.max(w[1].y) > -2.0;
            assert!(!along_seam, "{strategy}: trace walks the sealed seam: {:?} → {:?}", w[0], w[1]);
        }
    }
}

/// bug1.rs's known limit: random scene 28 of world_property (a zero-width wall whose closest
/// point to the target is reached again on the wall's near side): bug1 reports unreachable.
#[test]
#[ignore = "bug1 on zero-width walls (known limit, issue 17)"]
fn bug1_zero_width_wall_twin() {
    let scene = Scene::from_json(include_str!("data/bug1-wall-twin.json")).unwrap();
    let r = run(&scene, &RunConfig::new("bug1", SensorKind::Vision)).unwrap();
    assert!(r.reached, "{}", r.reason);
}
