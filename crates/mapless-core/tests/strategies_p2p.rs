//! Evidence for `point-to-point` (§4, Theorem 4.1; tactile §5): on ≥ 200 seeded scenes per
//! family and sensor (t in every direction from s), it reaches t, never penetrates an
//! obstacle, and each phase stays within the bound the proof gives it.
mod common;
use common::bounds::*;
use mapless_core::strategies::room_find::Version;
use mapless_core::*;
use serde_json::{json, Map, Value};

const SEEDS: u64 = 200;

fn evidence(family: &str, params: Map<String, Value>, version: Version) {
    let mut worst = 0.0f64;
    for seed in 0..SEEDS {
        let n = 16.0 + (seed % 6) as f64 * 8.0;
        let scene = gen::generate(family, n, seed, &params).unwrap();
        let d = mapless_core::optimum::optimum(&scene).unwrap().length;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("p2p {family} {version:?} n={n} seed={seed} {sensor:?}");
            let (reached, reason, walked, trace, st) = run_p2p(&scene, sensor, version);
            assert!(reached, "{name}: {reason}");
            if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                panic!("{name}: {p}");
            }
            check_theorem_4_1(&name, scene.n(), d, walked, &st, sensor == SensorKind::Tactile);
            worst = worst.max(walked / d / scene.n().sqrt());
        }
    }
    eprintln!("p2p {family} {version:?}: {} runs; worst R/(d·√n) = {worst:.3}", 2 * SEEDS);
}

fn point(extra: &[(&str, Value)]) -> Map<String, Value> {
    let mut m = Map::new();
    for (k, v) in extra {
        m.insert(k.to_string(), v.clone());
    }
    m
}

#[test]
fn p2p_rects_any_direction() {
    evidence("rects-point", Map::new(), Version::Recursive);
    evidence("rects-point", Map::new(), Version::NonRecursive);
}

#[test]
fn p2p_bricks() {
    evidence("bricks", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_staircase() {
    evidence("staircase", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_lopsided() {
    evidence("lopsided", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_long_thin() {
    evidence("long-thin", point(&[("target", json!("point"))]), Version::Recursive);
}
