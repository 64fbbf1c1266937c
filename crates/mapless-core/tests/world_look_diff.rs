//! Differential test of vision: at every look (the automatic one after each motion and the
//! explicit ones), the occluder-pruned `look` must reveal exactly the obstacles the former
//! implementation (horizon only, ray casts for every candidate) reveals. The world compares the
//! two itself when `world::LOOK_CHECK` is set; this test drives vision robots over many
//! seeded scenes (the generator families, comb scenes at several n, random polygons, segments
//! and touching rects, bounded and sealed) and asserts that no look differed.
mod common;
use mapless_core::world::{LOOK_CHECK, LOOK_CHECKS, LOOK_MISMATCHES};
use mapless_core::*;
use serde_json::Map;
use std::sync::atomic::Ordering;

fn run_all(scene: &Scene, strategies: &[(&str, Option<&str>)], seed: u64) -> usize {
    let mut ran = 0;
    for &(strat, version) in strategies {
        let mut cfg = RunConfig::new(strat, SensorKind::Vision);
        cfg.seed = seed;
        if let Some(v) = version {
            cfg.params.insert("version".into(), serde_json::Value::String(v.into()));
        }
        if run(scene, &cfg).is_ok() {
            ran += 1;
        }
    }
    ran
}

/// Random obstacles in [-20, 20]²: rects (on the integer grid when `grid`, so that many
/// touch), convex polygons, L/U shapes (non-convex), segments.
/// The property tests' random scenes (common/scenes.rs), every fifth one sealed.
fn random_scene(seed: u64) -> Scene {
    let mut scene = common::scenes::random_scene(seed);
    scene.name = format!("look-{seed}");
    if seed % 5 == 2 {
        scene.touching = Touching::Sealed;
    }
    scene.validate().unwrap();
    scene
}

#[test]
fn pruned_look_reveals_exactly_what_the_reference_look_reveals() {
    LOOK_CHECK.store(true, Ordering::SeqCst);
    let mut runs = 0;
    let all = [("bug2", None), ("greedy", None), ("point-to-point", None), ("wall-sweep", None), ("room-find", Some("recursive")), ("room-find", Some("nonrecursive"))];
    let fams: [(&str, &[f64]); 8] = [
        ("rects-wall", &[8.0, 24.0]),
        ("rects-room", &[8.0, 24.0]),
        ("rects-point", &[8.0, 24.0]),
        ("bricks", &[8.0, 24.0]),
        ("staircase", &[8.0, 24.0]),
        ("lopsided", &[8.0, 24.0]),
        ("long-thin", &[16.0, 48.0]),
        ("room-comb", &[8.0, 16.0, 32.0, 64.0, 128.0]),
    ];
    for (fam, ns) in fams {
        for &n in ns {
            for seed in 0..8u64 {
                let scene = gen::generate(fam, n, seed, &Map::new()).unwrap();
                runs += run_all(&scene, &all, seed);
            }
        }
    }
    for seed in 0..500u64 {
        let scene = random_scene(seed);
        runs += run_all(&scene, &all[..4], seed);
    }
    let checks = LOOK_CHECKS.load(Ordering::SeqCst);
    let bad = LOOK_MISMATCHES.load(Ordering::SeqCst);
    eprintln!("{runs} runs, {checks} looks compared, {bad} differed");
    assert!(runs > 300, "too few runs: {runs}");
    assert!(checks > 10_000, "too few looks compared: {checks}");
    assert_eq!(bad, 0, "{bad} of {checks} looks differed from the reference");
}
