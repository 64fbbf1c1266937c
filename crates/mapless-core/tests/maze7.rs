//! §9, Theorem 9.1: the `maze7` family (Figure 7's maze and its generalisation) and the
//! `adversary:maze7` lower bound. The long runs (more passages, rao-map, the growth plot) are in
//! bench/experiments/maze7.py.
mod common;
use mapless_core::gen::maze7::Maze7;
use mapless_core::gen::vertex_count;
use mapless_core::optimum::{optimum, OptimumKind};
use mapless_core::*;
use serde_json::{json, Map, Value};

fn params(v: Value) -> Map<String, Value> {
    v.as_object().unwrap().clone()
}

/// The passage whose sealing Γ is flat (open), one entry per flat Γ_1 … Γ_k.
fn open_passages(s: &Scene, k: usize) -> Vec<usize> {
    (0..k)
        .filter(|&i| {
            let v = s.obstacles[i + 1].outline();
            v[4].y == v[5].y // top-right vertex level with the top-left: not raised
        })
        .collect()
}

/// Whether passage i alone connects to t: start in its horizontal run, the run below it cut
/// off by a bar across the rising run (touching both walls, sealed); the exact optimum says
/// whether t is reachable.
fn passage_connects(s: &Scene, m: &Maze7, i: usize) -> bool {
    let mut v = s.clone();
    let x = 3.0 * (i + 1) as f64;
    let y = m.y(i + 1);
    v.start = vec![x + 0.5, y + 1.5];
    let mid = (4.0 + y) / 2.0;
    v.obstacles.push(Obstacle::new(Shape::Rect { min: p2(x - 2.0, mid), max: p2(x, mid + 1.0) }));
    v.validate().unwrap();
    let o = optimum(&v).unwrap();
    o.kind != OptimumKind::Unreachable
}

#[test]
fn maze7_has_6k_plus_10_vertices_and_exactly_one_open_passage() {
    let mut seen_open = std::collections::BTreeSet::new();
    for k in 1..=7usize {
        let m = Maze7::new(k, 20);
        for seed in 0..4u64 {
            let s = gen::generate("maze7", 40.0, seed, &params(json!({"passages": k}))).unwrap();
            s.validate().unwrap();
            assert_eq!(vertex_count(&s), 6 * k + 10, "k={k}");
            assert_eq!((vertex_count(&s) - 10) / 6, k);
            let open = open_passages(&s, k);
            assert_eq!(open.len(), 1, "k={k} seed={seed}: open {open:?}");
            if k == 7 {
                seen_open.insert(open[0]);
            }
            let connects: Vec<usize> = (0..k).filter(|&i| passage_connects(&s, &m, i)).collect();
            assert_eq!(connects, open, "k={k} seed={seed}: the passages that reach t");
            let o = optimum(&s).unwrap();
            assert_eq!(o.kind, OptimumKind::Exact, "k={k} seed={seed}");
        }
    }
    // The open passage is drawn from the seed (not always the same one).
    for seed in 4..40u64 {
        let s = gen::generate("maze7", 40.0, seed, &params(json!({"passages": 7}))).unwrap();
        seen_open.insert(open_passages(&s, 7)[0]);
    }
    assert!(seen_open.len() >= 5, "open passages drawn over 40 seeds: {seen_open:?}");
    // `open` picks it; a passage that does not exist is a config error naming the family.
    let s = gen::generate("maze7", 40.0, 0, &params(json!({"passages": 5, "open": 3}))).unwrap();
    assert_eq!(open_passages(&s, 5), vec![3]);
    let e = gen::generate("maze7", 40.0, 0, &params(json!({"passages": 5, "open": 5}))).unwrap_err();
    assert!(e.to_string().contains("maze7") && e.to_string().contains("open"), "{e}");
}

/// The polyline's corners: the trace without repeated points and points on a straight run.
fn bends(t: &[P2]) -> Vec<P2> {
    let mut out: Vec<P2> = vec![];
    for &p in t {
        if out.last() == Some(&p) {
            continue;
        }
        if out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            let straight = (b.x - a.x) * (p.y - b.y) - (b.y - a.y) * (p.x - b.x) == 0.0 && (b.x - a.x) * (p.x - b.x) + (b.y - a.y) * (p.y - b.y) > 0.0;
            if straight {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}

/// One run against adversary:maze7 with k passages: (reached, reason, walked, d, |V|, ratio).
fn adversary_run(strategy: &str, sensor: SensorKind, k: usize) -> (bool, String, f64, f64, usize) {
    let cfg = RunConfig::new(strategy, sensor);
    let r = adversary::run("maze7", 10.0 * k as f64, &params(json!({"passages": k})), &cfg).unwrap();
    let fs = r.final_scene.clone().unwrap();
    let name = format!("{strategy} {sensor:?} k={k}");
    if let Some(p) = common::penetration(&fs, &common::tuples(&r), 1e-9) {
        panic!("{name}: trace not clean under the validator: {p}");
    }
    let v = vertex_count(&fs);
    assert_eq!(v, 6 * k + 10, "{name}");
    if !r.reached {
        return (false, r.reason.clone(), r.walked, f64::NAN, v);
    }
    // The committed scene is plain maze7: exactly one passage open, the family's scene with it.
    let open = open_passages(&fs, k);
    assert_eq!(open.len(), 1, "{name}: open {open:?}");
    let plain = gen::generate("maze7", 10.0 * k as f64, 0, &params(json!({"passages": k, "open": open[0]}))).unwrap();
    assert_eq!(fs.obstacles, plain.obstacles, "{name}: the final scene is not plain maze7");
    let o = optimum(&fs).unwrap();
    assert_eq!(o.kind, OptimumKind::Exact, "{name}");
    // Replayed on the committed scene, the strategy walks the same path: the world's wedges
    // and the raised Γs are the same free space.
    let replay = run(&fs, &cfg).unwrap();
    // (The adversary's run may have one more trace point where a follow piece along Γ_{i+1}'s
    // raised edge met the wedge's corner: the same polyline, split.)
    assert!(replay.reached && bends(&replay.trace) == bends(&r.trace), "{name}: the replay on the committed scene differs");
    assert_eq!(replay.walked, r.walked, "{name}");
    (true, r.reason.clone(), r.walked, o.length, v)
}

/// Theorem 9.1 for deterministic strategies: against adversary:maze7 each pays at least
/// (|V| − 10)/6 · d(S) (here k = 2 … 8; larger k in bench/experiments/maze7.py). Bug2 reaches
/// under both sensors; greedy (no guarantee on non-convex scenes) must stop within its budget
/// with a reason, and when it reaches it pays the bound too.
#[test]
fn theorem_9_1_every_deterministic_strategy_pays_the_bound() {
    for k in [2usize, 3, 4, 6, 8] {
        for (strategy, sensor, must_reach) in [
            ("bug2", SensorKind::Tactile, true),
            ("bug2", SensorKind::Vision, true),
            ("greedy", SensorKind::Vision, false),
            ("greedy", SensorKind::Tactile, false),
        ] {
            let (reached, reason, walked, d, v) = adversary_run(strategy, sensor, k);
            let name = format!("{strategy} {sensor:?} k={k}");
            assert!(!reason.is_empty(), "{name}: no reason");
            if must_reach {
                assert!(reached, "{name}: {reason}");
            }
            if reached {
                let bound = (v as f64 - 10.0) / 6.0;
                eprintln!("{name}: ratio {:.3} ≥ (|V| − 10)/6 = {bound}", walked / d);
                assert!(walked >= bound * d, "{name}: walked {walked} < {bound} · d = {}", bound * d);
            }
        }
    }
}

/// Theorem 9.1 for rao-map (Rao et al.'s map builder, deterministic): against adversary:maze7 it
/// reaches with a clean trace (checked in `adversary_run`, with the replay on the committed scene)
/// and pays at least (|V| − 10)/6 · d(S). Larger k in bench/experiments/sec9_maze.py.
#[test]
fn theorem_9_1_rao_map_pays_the_bound_against_the_adversary() {
    for k in [2usize, 3, 4, 6] {
        let (reached, reason, walked, d, v) = adversary_run("rao-map", SensorKind::Vision, k);
        let name = format!("rao-map k={k}");
        assert!(reached, "{name}: {reason}");
        let bound = (v as f64 - 10.0) / 6.0;
        eprintln!("{name}: ratio {:.3} ≥ (|V| − 10)/6 = {bound}", walked / d);
        assert!(walked >= bound * d, "{name}: walked {walked} < {bound} · d = {}", bound * d);
    }
}

/// Theorem 9.1 in expectation for the randomized cone-walk (Theorem 9.3's walk): on maze7 with the
/// open passage drawn from the family's seed, over 50 seeds (scene seed and walk seed both vary),
/// every run reaches within the default budget with a clean trace, and the mean ratio is at least
/// (|V| − 10)/6. k = 2 and 4 here; larger k in bench/experiments/sec9_maze.py.
#[test]
fn theorem_9_1_cone_walk_pays_the_bound_in_expectation_on_maze7() {
    for k in [2usize, 4] {
        let mut ratios = vec![];
        let mut opens = std::collections::BTreeSet::new();
        for seed in 0..50u64 {
            let s = gen::generate("maze7", 10.0 * k as f64, seed, &params(json!({"passages": k}))).unwrap();
            let v = vertex_count(&s);
            assert_eq!(v, 6 * k + 10);
            opens.insert(open_passages(&s, k)[0]);
            let o = optimum(&s).unwrap();
            assert_eq!(o.kind, OptimumKind::Exact, "k={k} seed={seed}");
            let mut cfg = RunConfig::new("cone-walk", SensorKind::Vision);
            cfg.seed = 7919 + seed;
            let r = run(&s, &cfg).unwrap();
            let name = format!("cone-walk k={k} seed={seed}");
            assert!(r.reached, "{name}: {}", r.reason);
            if let Some(p) = common::penetration(&s, &common::tuples(&r), 1e-9) {
                panic!("{name}: trace not clean under the validator: {p}");
            }
            assert!(r.walked >= o.length * (1.0 - 1e-12), "{name}: walked {} < d {}", r.walked, o.length);
            ratios.push(r.walked / o.length);
        }
        assert_eq!(opens.len(), k, "k={k}: the open passage is not drawn over all passages: {opens:?}");
        let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
        let bound = (k * 6) as f64 / 6.0;
        eprintln!("cone-walk k={k}: mean ratio {mean:.3} over 50 seeds ≥ (|V| − 10)/6 = {bound}");
        assert!(mean >= bound, "cone-walk k={k}: mean ratio {mean} < {bound}");
    }
}

/// The adversary decides from where the robot goes, not where it is sent: a straight motion sent
/// from s into passage 0's top stops at the first bar, so no passage is decided; walking up passage 0 to its top decides passage 0 (sealed: not the last).
#[test]
fn adversary_decides_only_passages_the_robot_reaches() {
    let k = 5;
    let m = Maze7::new(k, 20);
    let mut ses = adversary::session("maze7", 10.0 * k as f64, &Map::new(), SensorKind::Vision, 0, None).unwrap();
    // Sent to passage 0's horizontal run: the line crosses passage 0's decision boxes, but the
    // robot stops against Γ_3's bar low in passage 3's rising run.
    let y1 = m.y(1);
    let stop = ses.robot().move_to(p2(2.0, y1 + 1.0));
    assert!(ses.robot().position().y < 30.0, "{stop:?} at {:?}", ses.robot().position());
    assert_eq!(open_passages(&ses.final_scene(), k).len(), k, "a motion blocked low down decided a passage");
    let mut ses = adversary::session("maze7", 10.0 * k as f64, &Map::new(), SensorKind::Vision, 0, None).unwrap();
    // Passage 0's rising run is x ∈ [1, 3]; its decision boxes start 2 below Γ_1's arm top.
    for q in [p2(2.0, 3.0), p2(2.0, y1 - 2.5)] {
        ses.robot().move_to(q);
    }
    assert_eq!(open_passages(&ses.final_scene(), k).len(), k, "decided below the decision boxes");
    ses.robot().move_to(p2(2.0, y1 - 1.0));
    assert_eq!(open_passages(&ses.final_scene(), k), vec![1, 2, 3, 4], "passage 0 should be sealed on entry");
}
