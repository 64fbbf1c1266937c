mod common;
use mapless_core::*;
use serde_json::Map;

fn check(strategy: &str, params: &[(&str, &str)], family: &str, n: f64, seeds: std::ops::Range<u64>, fam_params: &Map<String, serde_json::Value>) {
    let mut fails = 0;
    for seed in seeds.clone() {
        let s = gen::generate(family, n, seed, fam_params).unwrap();
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let mut cfg = RunConfig::new(strategy, sensor);
            for (k, v) in params {
                cfg.params.insert(k.to_string(), serde_json::json!(v));
            }
            let r = run(&s, &cfg).unwrap();
            let pen = common::penetration(&s, &common::tuples(&r), 1e-9);
            if !r.reached || pen.is_some() {
                fails += 1;
                if fails < 6 {
                    eprintln!("{strategy} {family} n={n} seed={seed} {sensor:?}: reached={} reason={} pen={:?} walked={}", r.reached, r.reason, pen, r.walked);
                }
            }
        }
    }
    assert_eq!(fails, 0, "{strategy} on {family}: {fails} failures");
}

#[test]
fn smoke_wall_sweep() {
    for fam in ["rects-wall", "bricks", "staircase", "lopsided", "long-thin"] {
        check("wall-sweep", &[], fam, 50.0, 0..30, &Map::new());
    }
}

#[test]
fn smoke_room() {
    for v in ["recursive", "nonrecursive"] {
        check("room-find", &[("version", v)], "rects-room", 40.0, 0..30, &Map::new());
    }
}

#[test]
fn smoke_p2p() {
    check("point-to-point", &[], "rects-point", 40.0, 0..30, &Map::new());
}
