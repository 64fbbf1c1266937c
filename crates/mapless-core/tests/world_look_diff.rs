//! Differential test of vision: at every look (the automatic one after each motion and the
//! explicit ones), the occluder-pruned `look` must reveal exactly the obstacles the former
//! implementation (horizon only, ray casts for every candidate) reveals. The world compares the
//! two itself when `world::LOOK_CHECK` is set; this test drives vision robots over many
//! seeded scenes (the generator families, comb scenes at several n, random polygons, segments
//! and touching rects, bounded and sealed) and asserts that no look differed.
mod common;
use common::Rng;
use mapless_core::scene::interiors_overlap;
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
fn random_scene(seed: u64) -> Scene {
    let mut rng = Rng(seed.wrapping_mul(104729) + 5);
    let grid = seed % 3 == 0;
    let n = rng.int(3, 40);
    let mut obs: Vec<Obstacle> = vec![];
    let mut tries = 0;
    while (obs.len() as i64) < n && tries < 600 {
        tries += 1;
        let (cx, cy) = (rng.range(-20.0, 20.0), rng.range(-20.0, 20.0));
        let shape = match rng.int(0, 9) {
            0..=4 => {
                let (w, h) = (rng.range(0.5, 8.0), rng.range(0.3, 8.0));
                if grid {
                    let (x, y) = (cx.round(), cy.round());
                    Shape::Rect { min: p2(x, y), max: p2(x + w.round().max(1.0), y + h.round().max(1.0)) }
                } else {
                    Shape::Rect { min: p2(cx, cy), max: p2(cx + w, cy + h) }
                }
            }
            5 | 6 => {
                let k = rng.int(3, 8) as usize;
                let (rx, ry) = (rng.range(0.5, 5.0), rng.range(0.5, 5.0));
                let mut ang: Vec<f64> = (0..k).map(|_| rng.range(0.0, std::f64::consts::TAU)).collect();
                ang.sort_by(|a, b| a.partial_cmp(b).unwrap());
                ang.dedup_by(|a, b| (*a - *b).abs() < 0.2);
                if ang.len() < 3 {
                    ang = vec![0.0, 2.1, 4.2];
                }
                Shape::Polygon { vertices: ang.iter().map(|a| p2(cx + rx * a.cos(), cy + ry * a.sin())).collect(), reversed: false }
            }
            7 => {
                let s = rng.range(1.0, 3.0);
                let base: Vec<(f64, f64)> = if rng.int(0, 1) == 1 {
                    vec![(0., 0.), (3., 0.), (3., 3.), (0., 3.), (0., 2.), (2., 2.), (2., 1.), (0., 1.)]
                } else {
                    vec![(0., 0.), (3., 0.), (3., 1.), (1., 1.), (1., 3.), (0., 3.)]
                };
                Shape::Polygon { vertices: base.iter().map(|&(x, y)| p2(cx + s * x, cy + s * y)).collect(), reversed: false }
            }
            _ => {
                let a = rng.range(0.0, std::f64::consts::TAU);
                let l = rng.range(1.0, 12.0);
                let (cx, cy) = if grid { (cx.round(), cy.round()) } else { (cx, cy) };
                let a = if grid { (a / std::f64::consts::FRAC_PI_2).round() * std::f64::consts::FRAC_PI_2 } else { a };
                let to = p2(cx + l * a.cos(), cy + l * a.sin());
                let to = if grid { p2(to.x.round(), to.y.round()) } else { to };
                if to == p2(cx, cy) {
                    continue;
                }
                Shape::Segment { from: p2(cx, cy), to }
            }
        };
        let o = Obstacle::new(shape);
        if obs.iter().all(|p| interiors_overlap(p, &o).is_none()) {
            obs.push(o);
        }
    }
    let bounded = seed % 4 == 1;
    if bounded {
        obs.retain(|o| {
            let b = o.aabb();
            b.min.x >= -30.0 && b.min.y >= -30.0 && b.max.x <= 30.0 && b.max.y <= 30.0
        });
    }
    let free = |rng: &mut Rng, obs: &[Obstacle]| loop {
        let p = p2(rng.range(-28.0, 28.0), rng.range(-28.0, 28.0));
        if !obs.iter().any(|o| o.contains_strictly(p)) {
            return p;
        }
    };
    let s = free(&mut rng, &obs);
    let mut t = free(&mut rng, &obs);
    if t == s {
        t = p2(s.x + 1.0, s.y);
    }
    let scene = Scene {
        name: format!("look-{seed}"),
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: if bounded { Some((vec![-30.0, -30.0], vec![30.0, 30.0])) } else { None },
        obstacles: obs,
        touching: if seed % 5 == 2 { Touching::Sealed } else { Touching::Squeeze },
        extra: Map::new(),
    };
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
