//! Differential test of vision: at every look (the automatic one after each motion and the
//! explicit ones), the occluder-pruned `look` must reveal exactly the obstacles the former
//! implementation (horizon only, ray casts for every candidate) reveals. The world compares the
//! two itself when built with a `world::LookCheck` (`run::run_look_checked`); this test drives vision robots over many
//! seeded scenes (the generator families, comb scenes at several n up to 512, random polygons, segments
//! and touching rects, bounded and sealed) and asserts that no look differed.
mod common;
use mapless_core::world::LookCheck;
use mapless_core::*;
use serde_json::Map;
use std::sync::atomic::Ordering;
use std::sync::Arc;

fn run_all(check: &Arc<LookCheck>, scene: &Scene, strategies: &[(&str, Option<&str>)], seed: u64) -> usize {
    let mut ran = 0;
    for &(strat, version) in strategies {
        let mut cfg = RunConfig::new(strat, SensorKind::Vision);
        cfg.seed = seed;
        if let Some(v) = version {
            cfg.params.insert("version".into(), serde_json::Value::String(v.into()));
        }
        if run::run_look_checked(scene, &cfg, None, check.clone()).is_ok() {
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
    let check = Arc::new(LookCheck::default());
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
                runs += run_all(&check, &scene, &all, seed);
            }
        }
    }
    // A larger comb scene, where the pruned look skips whole subtrees of the solids' tree (the
    // reference look is quadratic there: n = 512 would add over a minute, bug2 alone ~20 s).
    let comb = [("room-find", Some("recursive")), ("room-find", Some("nonrecursive")), ("bug2", None)];
    let scene = gen::generate("room-comb", 256.0, 1, &Map::new()).unwrap();
    runs += run_all(&check, &scene, &comb, 1);
    for seed in 0..500u64 {
        let scene = random_scene(seed);
        runs += run_all(&check, &scene, &all[..4], seed);
    }
    let checks = check.checks.load(Ordering::SeqCst);
    let bad = check.mismatches.load(Ordering::SeqCst);
    eprintln!("{runs} runs, {checks} looks compared, {bad} differed");
    assert!(runs > 300, "too few runs: {runs}");
    assert!(checks > 10_000, "too few looks compared: {checks}");
    assert_eq!(bad, 0, "{bad} of {checks} looks differed from the reference");
}

/// Commits unit squares on a grid east of the scene, 8 per motion (away from the robot), so
/// that the look's tree gets solids pushed after it was built (visited one by one, then the
/// tree rebuilt). Not a sound adversary: it only exercises the look.
struct Sprinkle {
    x0: f64,
    y0: f64,
    k: usize,
}

impl mapless_core::world::Adversary for Sprinkle {
    fn before_motion(&mut self, from: P2, _to: P2, set: &mut mapless_core::space::SolidSet, committed: &mut Vec<Obstacle>) {
        for _ in 0..8 {
            if self.k >= 400 {
                return;
            }
            let (i, j) = (self.k % 20, self.k / 20);
            let min = p2(self.x0 + 3.0 * i as f64, self.y0 + 3.0 * j as f64);
            let max = p2(min.x + 1.0, min.y + 1.0);
            if from.x > min.x - 2.0 && from.x < max.x + 2.0 && from.y > min.y - 2.0 && from.y < max.y + 2.0 {
                return;
            }
            self.k += 1;
            let ob = Obstacle::new(Shape::Rect { min, max });
            let idx = committed.len();
            committed.push(ob.clone());
            set.push(&ob, idx);
        }
    }
}

#[test]
fn pruned_look_with_solids_committed_during_the_run() {
    let check = Arc::new(LookCheck::default());
    let (mut runs, mut motions) = (0, 0);
    for seed in 0..6u64 {
        let scene = gen::random_rects(200, 0.25, seed);
        let xmax = scene.obstacles.iter().flat_map(|o| o.outline()).map(|v| v.x).fold(0.0, f64::max);
        let ymin = scene.obstacles.iter().flat_map(|o| o.outline()).map(|v| v.y).fold(0.0, f64::min);
        for strat in ["bug2", "greedy"] {
            let mut cfg = RunConfig::new(strat, SensorKind::Vision);
            cfg.seed = seed;
            let adv = Box::new(Sprinkle { x0: xmax + 5.0, y0: ymin, k: 0 });
            if let Ok(r) = run::run_look_checked(&scene, &cfg, Some(adv), check.clone()) {
                runs += 1;
                motions += r.motions;
            }
        }
    }
    let bad = check.mismatches.load(Ordering::SeqCst);
    assert!(check.checks.load(Ordering::SeqCst) > 300, "too few looks compared");
    eprintln!("{runs} adversarial runs, {motions} motions (a look after each), {bad} looks differed");
    assert!(runs >= 8, "too few runs: {runs}");
    assert!(motions > 300, "too few motions: {motions}");
    assert_eq!(bad, 0, "{bad} looks differed from the reference");
}
