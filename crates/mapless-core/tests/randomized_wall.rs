//! Evidence for `randomized-wall` (§8, Theorem 8.1): the world's vision shows a robot in a gap
//! the whole next column; the strategy reaches the wall with a clean trace on every column
//! family (random, built-to-be-hard, and the scenes the PY adversary committed against the
//! deterministic sweep), both server algorithms, fixed seeds; its walking obeys the mapping's
//! accounting (vertical ≤ online server cost + W/n per column); a run is reproducible from its
//! seed; non-column scenes are refused.
mod common;
use common::{penetration, tuples};
use mapless_core::kserver::requests::columns_of_scene;
use mapless_core::kserver::Algorithm;
use mapless_core::run::{RunConfig, Session};
use mapless_core::strategies::randomized_wall::{navigate, WallStats};
use mapless_core::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Map};

fn py_wall_scene(n: f64) -> Scene {
    let r = adversary::run("py-wall", n, &Map::new(), &RunConfig::new("wall-sweep", SensorKind::Tactile)).unwrap();
    assert!(r.reached);
    r.final_scene.unwrap()
}

fn scenes() -> Vec<(String, Scene)> {
    let mut out = vec![];
    for n in [16.0, 64.0, 200.0] {
        for seed in 0..3 {
            for fam in ["column-walls", "column-sweep"] {
                out.push((format!("{fam} n={n} seed={seed}"), gen::generate(fam, n, seed, &Map::new()).unwrap()));
            }
        }
        out.push((format!("py-wall n={n}"), py_wall_scene(n)));
    }
    // dense columns, and vertical segments at integral x (the paper's first form)
    let dense: Map<_, _> = json!({"density": 1.0, "per_column": 8, "height": 4.0}).as_object().unwrap().clone();
    out.push(("column-walls dense n=64".into(), gen::generate("column-walls", 64.0, 5, &dense).unwrap()));
    let mut seg = gen::generate("column-walls", 40.0, 1, &Map::new()).unwrap();
    seg.obstacles = seg
        .obstacles
        .iter()
        .map(|o| {
            let b = o.aabb();
            Obstacle::new(Shape::Segment { from: p2(b.min.x, b.min.y), to: p2(b.min.x, b.max.y) })
        })
        .collect();
    seg.validate().unwrap();
    out.push(("segments n=40".into(), seg));
    out
}

fn run_stats(scene: &Scene, kind: Algorithm, seed: u64) -> (RunResult, WallStats) {
    let mut s = Session::new(scene, SensorKind::Vision, seed, None, None).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut st = WallStats::default();
    let out = navigate(&mut s.robot(), &mut rng, 0.0, kind, &mut st);
    (s.finish("randomized-wall", json!({}), &out), st)
}

#[test]
fn a_robot_in_a_gap_has_seen_the_whole_next_column() {
    // At every stop of the robot between two columns, every obstacle of the next column has
    // been revealed (reveals are recorded at the trace index of the stop that saw them).
    let mut checked = 0;
    for (name, scene) in scenes() {
        let cols = columns_of_scene(&scene);
        let (r, _) = run_stats(&scene, Algorithm::Randomized, 1);
        assert!(r.reached, "{name}: {}", r.reason);
        let mut revealed_at = vec![usize::MAX; scene.obstacles.len()];
        for v in &r.reveals {
            revealed_at[v.obstacle] = revealed_at[v.obstacle].min(v.trace_index);
        }
        for (k, p) in r.trace.iter().enumerate() {
            let Some(c) = cols.iter().position(|c| c.x > p.x) else { continue };
            if c > 0 && cols[c - 1].right >= p.x {
                continue; // inside a column, not in a gap
            }
            for (i, o) in scene.obstacles.iter().enumerate() {
                if o.aabb().min.x == cols[c].x {
                    assert!(revealed_at[i] <= k, "{name}: at trace[{k}] = {p:?}, obstacles[{i}] of the column x = {} unseen", cols[c].x);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "{checked}");
}

#[test]
fn the_pruned_look_agrees_with_the_reference_look_on_column_scenes() {
    for (name, scene) in scenes().into_iter().step_by(3) {
        let check = std::sync::Arc::new(world::LookCheck::default());
        let mut cfg = RunConfig::new("randomized-wall", SensorKind::Vision);
        cfg.seed = 3;
        let r = run::run_look_checked(&scene, &cfg, None, check.clone()).unwrap();
        assert!(r.reached, "{name}");
        let (c, m) = (check.checks.load(std::sync::atomic::Ordering::Relaxed), check.mismatches.load(std::sync::atomic::Ordering::Relaxed));
        assert!(c > 0);
        assert_eq!(m, 0, "{name}: {m} of {c} looks differ");
    }
}

#[test]
fn reaches_with_a_clean_trace_on_every_column_family() {
    for (name, scene) in scenes() {
        let n = match &scene.target { Target::Wall { point, .. } => point[0] - scene.start2().x, _ => unreachable!() };
        let pts = (n.round() as usize).max(2) as f64;
        for kind in [Algorithm::Randomized, Algorithm::Deterministic] {
            for seed in 0..3 {
                let (r, st) = run_stats(&scene, kind, seed);
                let what = format!("{name} {kind:?} seed {seed}");
                assert!(r.reached, "{what}: {}", r.reason);
                assert!(penetration(&scene, &tuples(&r), 1e-9).is_none(), "{what}: {:?}", penetration(&scene, &tuples(&r), 1e-9));
                // walked = n east + the vertical walking, exactly the strategy's account
                assert!((r.walked - (n + st.vertical)).abs() <= 1e-9 * r.walked, "{what}: {} vs {} + {}", r.walked, n, st.vertical);
                // §8: vertical ≤ online server cost + W/n per column (W: the window at the time ≤ W_f)
                assert!(st.vertical <= st.online + st.columns as f64 * st.w_final / pts + 1e-9, "{what}: {st:?}");
                assert_eq!(st.columns as usize, columns_of_scene(&scene).len(), "{what}");
                assert!(st.w_final >= n && (st.w_final / n).log2().fract() == 0.0, "{what}: W_f {}", st.w_final);
            }
        }
    }
}

#[test]
fn a_run_is_reproducible_from_its_seed_and_the_coins_matter() {
    let scene = gen::generate("column-sweep", 200.0, 0, &Map::new()).unwrap();
    let mut cfg = RunConfig::new("randomized-wall", SensorKind::Vision);
    cfg.seed = 4;
    let a = run(&scene, &cfg).unwrap();
    let b = run(&scene, &cfg).unwrap();
    assert_eq!(a.trace, b.trace);
    cfg.seed = 5;
    let c = run(&scene, &cfg).unwrap();
    assert_ne!(a.trace, c.trace, "seeds 4 and 5 walk the same path");
    // the deterministic server ignores the coins
    cfg.params.insert("server".into(), json!("deterministic"));
    let d = run(&scene, &cfg).unwrap();
    cfg.seed = 4;
    assert_eq!(d.trace, run(&scene, &cfg).unwrap().trace);
}

#[test]
fn non_column_scenes_are_refused_by_name() {
    let cfg = RunConfig::new("randomized-wall", SensorKind::Vision);
    let rw = gen::generate("rects-wall", 30.0, 0, &Map::new()).unwrap();
    let e = run(&rw, &cfg).unwrap_err().to_string();
    assert!(e.contains("column-scene") || e.contains("integer") || e.contains("gap"), "{e}");
    let tilted = gen::generate("rects-wall", 30.0, 0, &json!({"angle": 30.0}).as_object().unwrap().clone()).unwrap();
    assert!(run(&tilted, &cfg).is_err());
    let point = gen::generate("rects-point", 30.0, 0, &Map::new()).unwrap();
    assert!(run(&point, &cfg).is_err());
    let tactile = RunConfig::new("randomized-wall", SensorKind::Tactile);
    assert!(run(&gen::generate("column-walls", 30.0, 0, &Map::new()).unwrap(), &tactile).is_err());
}

#[test]
fn the_column_fast_path_walks_the_worlds_path_bit_for_bit() {
    use mapless_core::strategies::randomized_wall::fast_run;
    let mut runs = 0;
    for (name, scene) in scenes() {
        for kind in [Algorithm::Randomized, Algorithm::Deterministic] {
            for seed in [0u64, 7] {
                let (r, st) = run_stats(&scene, kind, seed);
                let f = fast_run(&scene, kind, seed, None).unwrap();
                assert_eq!(f.trace, r.trace, "{name} {kind:?} seed {seed}: the fast path walked elsewhere");
                assert_eq!(f.walked, r.walked, "{name}");
                assert!(f.outcome.reached());
                assert_eq!(f.stats, st, "{name}");
                runs += 1;
            }
        }
    }
    assert_eq!(runs, scenes().len() * 4);
    // Not a column scene: refused by name.
    let rw = gen::generate("rects-wall", 30.0, 0, &Map::new()).unwrap();
    assert!(fast_run(&rw, Algorithm::Randomized, 0, None).unwrap_err().to_string().contains("column fast path"));
}

#[test]
fn the_window_doubles_when_a_column_blocks_it_or_the_offline_cost_reaches_w() {
    // A column at x = 2 that blocks the whole first window (y in [-40, 40] ⊃ [-16, 16]) and
    // beyond: W doubles without requests until a range is free (W = 32 → 64 → 128).
    let mut s = gen::generate("column-walls", 32.0, 0, &json!({"density": 0.0}).as_object().unwrap().clone()).unwrap();
    s.obstacles = vec![Obstacle::new(Shape::Rect { min: p2(2.0, -40.0), max: p2(3.0, 40.0) })];
    s.validate().unwrap();
    for kind in [Algorithm::Randomized, Algorithm::Deterministic] {
        let (r, st) = run_stats(&s, kind, 0);
        assert!(r.reached && penetration(&s, &tuples(&r), 1e-9).is_none());
        assert_eq!(st.w_final, 128.0, "{kind:?} {st:?}");
        assert_eq!(st.doublings, 2);
        // in the 128-wide window (ranges of 4) the rect blocks the 18 ranges strictly inside
        // (−40, 40); the hole starts inside, so at least one request is made
        let w = mapless_core::kserver::requests::Window::centred(0.0, 128.0, 32);
        assert_eq!(w.blocked(&[(-40.0, 40.0)]).len(), 18);
        assert!(st.requests >= 1, "{st:?}"); // Randomized-Line may leave at its first Step 3
        // it passes at y = ±40 (the rect's edge) at the earliest: 32 east + at least 40 up or down
        assert!(r.walked >= 72.0 && st.vertical >= 40.0, "{}", r.walked);
    }
    // A zigzag: free only above y = 12, then only below y = −12, …: an offline server that
    // sees every blocked point pays 12 + 23 + … ranges. The requests stop once the online hole
    // is free, so the offline cost (of the requests made) rises more slowly, but past W = 32
    // within 14 columns: the window doubles from the offline cost (not from a blocked window).
    let mut z = s.clone();
    z.obstacles = (0..14)
        .map(|k| {
            let x = 2.0 + 2.0 * k as f64;
            let (lo, hi) = if k % 2 == 0 { (-100.0, 12.0) } else { (-12.0, 100.0) };
            Obstacle::new(Shape::Rect { min: p2(x, lo), max: p2(x + 1.0, hi) })
        })
        .collect();
    z.validate().unwrap();
    for kind in [Algorithm::Randomized, Algorithm::Deterministic] {
        for seed in 0..3 {
            let (r, st) = run_stats(&z, kind, seed);
            assert!(r.reached && penetration(&z, &tuples(&r), 1e-9).is_none());
            assert!(st.doublings >= 1 && st.w_final >= 64.0, "{kind:?} seed {seed}: {st:?}");
            assert!(st.offline >= 32.0, "{st:?}");
        }
    }
}

#[test]
fn the_strategy_requests_what_the_mapping_generator_produces() {
    use mapless_core::kserver::requests::navigation;
    for seed in 0..4 {
        let scene = gen::generate("column-walls", 100.0, seed, &Map::new()).unwrap();
        let (w, seq) = navigation(&scene, 1);
        assert_eq!((w.lo, w.width, w.points), (-50.0, 100.0, 100));
        let mut s = Session::new(&scene, SensorKind::Vision, seed, None, None).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut st = WallStats { log: Some(vec![]), ..Default::default() };
        assert!(navigate(&mut s.robot(), &mut rng, 0.0, Algorithm::Deterministic, &mut st).reached());
        let log = st.log.unwrap();
        assert_eq!(log.len() as u64, st.requests);
        // In the first window every request is a completely blocked point of some column, read
        // in the same order as the generator's sequence (each column's rounds repeat a prefix).
        let first: Vec<usize> = log.iter().filter(|(k, _)| *k == 0).map(|&(_, p)| p as usize).collect();
        let allowed: std::collections::BTreeSet<usize> = seq.iter().copied().collect();
        assert!(!first.is_empty() && first.iter().all(|p| allowed.contains(p)), "seed {seed}");
    }
}
