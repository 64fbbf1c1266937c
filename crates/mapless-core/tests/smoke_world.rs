mod common;
use mapless_core::*;

fn scene(json: &str) -> Scene {
    Scene::from_json(json).unwrap()
}

#[test]
fn smoke_bug2_and_greedy_round_one_rect() {
    let s = scene(r#"{"format":"mapless/scene@1","name":"one","dim":2,"start":[0,0],
        "target":{"kind":"point","at":[10,0]},
        "obstacles":[{"kind":"rect","min":[4,-2],"max":[6,3]}]}"#);
    for strat in ["bug2", "greedy"] {
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let r = run(&s, &RunConfig::new(strat, sensor)).unwrap();
            eprintln!("{strat} {:?} reached={} walked={} reason={} trace={:?}", sensor, r.reached, r.walked, r.reason, r.trace);
            assert!(r.reached, "{strat} {sensor:?}: {}", r.reason);
            assert!(common::penetration(&s, &common::tuples(&r), 1e-9).is_none());
        }
    }
}
