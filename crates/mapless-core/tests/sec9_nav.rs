//! §9: the cone graph G(S) against the exact optimum (Lemma 9.2), and the two §9 strategies
//! (`cone-walk`, Theorem 9.3; `rao-map`, Rao et al.): every run reaches, or the optimum says
//! the target is unreachable and the strategy stops within its budget saying so; every trace
//! clean under the independent validator. The long runs (≥ 1000 scenes, ≥ 50 seeds per scene)
//! are in bench/sec9/.
mod common;
use mapless_core::cone_graph::ConeGraph;
use mapless_core::gen::generate;
use mapless_core::motion::Budget;
use mapless_core::optimum::{optimum, OptimumKind};
use mapless_core::*;
use serde_json::{json, Map};

fn random_polygons(n: f64, seed: u64) -> Scene {
    generate("random-polygons", n, seed, &Map::new()).unwrap()
}

/// Lemma 9.2 on one scene: ℓ_st ≤ 2.1·d_st(S) when t is reachable, and under squeeze ℓ_st ≥ d_st
/// (a path of G(S) is a free path); no path in G(S) when the optimum says unreachable. Returns ℓ/d.
fn lemma(s: &Scene) -> Option<f64> {
    let g = ConeGraph::build(s).unwrap();
    assert!(g.edges.len() <= 12 * g.nodes.len(), "{}: more than 12 edges per node", s.name);
    let o = optimum(s).unwrap();
    match (o.kind, g.l_st()) {
        (OptimumKind::Unreachable, None) => None,
        (OptimumKind::Unreachable, Some(l)) => panic!("{}: unreachable but ℓ_st = {l}", s.name),
        (OptimumKind::Exact, None) => panic!("{}: d = {} but no path in G(S)", s.name, o.length),
        (OptimumKind::Exact, Some(l)) => {
            let d = o.length;
            if d == 0.0 {
                return None;
            }
            assert!(l <= 2.1 * d, "{}: Lemma 9.2 broken: ℓ = {l}, d = {d}, ℓ/d = {}", s.name, l / d);
            // Under squeeze a path of G(S) is a free path. Under sealed the offline graph has no
            // history, so a path may pass through a pinch from one edge to the next (cone_graph.rs).
            if s.touching == Touching::Squeeze {
                assert!(l >= d * (1.0 - 1e-12), "{}: ℓ = {l} shorter than d = {d}", s.name);
            }
            Some(l / d)
        }
        (k, _) => panic!("{}: optimum kind {k:?}", s.name),
    }
}

#[test]
fn lemma_9_2_on_random_polygons_and_property_scenes() {
    let mut worst = (1.0f64, String::new());
    let mut count = 0;
    for seed in 0..60u64 {
        let n = [10.0, 20.0, 30.0][seed as usize % 3];
        for s in [random_polygons(n, seed), common::scenes::random_scene(seed)] {
            if let Some(r) = lemma(&s) {
                count += 1;
                if r > worst.0 {
                    worst = (r, s.name.clone());
                }
            }
        }
    }
    println!("Lemma 9.2: {count} reachable scenes, worst ℓ/d = {:.4} on {}", worst.0, worst.1);
    assert!(count >= 100, "only {count} reachable scenes");
}

#[test]
fn cone_graph_of_a_known_scene() {
    // One square: 4 vertices + s + t; every node sees what it should.
    let s = Scene::from_json(
        r#"{"format":"mapless/scene@1","start":[0,0],"target":{"kind":"point","at":[4,0]},
            "obstacles":[{"kind":"rect","min":[1,-1],"max":[3,1]}]}"#,
    )
    .unwrap();
    let g = ConeGraph::build(&s).unwrap();
    assert_eq!((g.vertices, g.nodes.len()), (4, 6));
    // d = 2·√2 + 2 (over the top or the bottom); ℓ: s → (1,1) → (3,1) → t, the same path.
    let d = 2.0 * 2f64.sqrt() + 2.0;
    assert!((g.l_st().unwrap() - d).abs() < 1e-12, "{:?}", g.l_st());
    // s's out-edges: (1,1) in cone 1 (45°), (1,-1) in cone 10 (315°); nothing else visible.
    let mut out: Vec<(usize, usize)> = g.edges.iter().filter(|e| e.0 == g.s).map(|e| (e.2, e.1)).collect();
    out.sort();
    let at = |i: usize| g.nodes[i];
    assert_eq!(out.iter().map(|&(c, j)| (c, at(j))).collect::<Vec<_>>(), vec![(1, p2(1.0, 1.0)), (10, p2(1.0, -1.0))]);
    let v = g.to_value();
    assert_eq!(v["format"], "mapless/cone-graph@1");
    assert_eq!(v["vertices"], 4);
}

fn check_run(s: &Scene, r: &RunResult, reachable: bool) {
    let t = common::tuples(r);
    if let Some(e) = common::penetration(s, &t, 1e-9) {
        panic!("{} {} seed {}: penetration {e}", s.name, r.strategy, r.seed);
    }
    if reachable {
        assert!(r.reached, "{} {} seed {}: {}", s.name, r.strategy, r.seed, r.reason);
    } else {
        assert!(!r.reached);
    }
}

#[test]
fn cone_walk_and_rao_map_reach_on_random_polygons_with_clean_traces() {
    for seed in 0..12u64 {
        let s = random_polygons([10.0, 20.0][seed as usize % 2], seed);
        let o = optimum(&s).unwrap();
        let reachable = o.kind == OptimumKind::Exact;
        let mut cfg = RunConfig::new("rao-map", SensorKind::Vision);
        cfg.seed = seed;
        let r = run(&s, &cfg).unwrap();
        check_run(&s, &r, reachable);
        if reachable {
            assert!(r.walked >= o.length * (1.0 - 1e-12));
        } else {
            assert!(r.reason.starts_with("unreachable"), "{}", r.reason);
        }
        let map = &r.to_value()["strategy_record"]["map"];
        assert!(map["nodes"].as_array().unwrap().len() >= 2 && map["visited"].as_array().is_some());
        for k in 0..5u64 {
            let mut cfg = RunConfig::new("cone-walk", SensorKind::Vision);
            cfg.seed = 1000 * seed + k;
            let r = run(&s, &cfg).unwrap();
            check_run(&s, &r, reachable);
        }
    }
}

#[test]
fn cone_walk_is_reproducible_from_its_seed_and_varies_with_it() {
    let s = random_polygons(20.0, 3);
    let go = |seed: u64| {
        let mut cfg = RunConfig::new("cone-walk", SensorKind::Vision);
        cfg.seed = seed;
        run(&s, &cfg).unwrap()
    };
    assert_eq!(go(5).trace, go(5).trace);
    let distinct: std::collections::BTreeSet<u64> = (0..8).map(|k| go(k).walked.to_bits()).collect();
    assert!(distinct.len() > 1, "the walk ignores its seed");
}

/// t inside a closed ring of four rectangles sharing edge pieces, under `sealed` (under
/// `squeeze`, the paper's model, the robot squeezes along every seam: no scene of simple
/// polygons encloses t), and an L-shaped polygon outside.
fn enclosed() -> Scene {
    Scene::from_json(
        r#"{"format":"mapless/scene@1","start":[0,0],"target":{"kind":"point","at":[10,0]},
            "obstacles":[
              {"kind":"rect","min":[6,-4],"max":[14,-3]},{"kind":"rect","min":[6,3],"max":[14,4]},
              {"kind":"rect","min":[6,-3],"max":[7,3]},{"kind":"rect","min":[13,-3],"max":[14,3]},
              {"kind":"polygon","vertices":[[-5,5],[-4,5],[-4,6],[-6,6],[-6,4],[-5,4]]}],
            "touching":"sealed"}"#,
    )
    .unwrap()
}

#[test]
fn unreachable_target_rao_map_says_so_and_cone_walk_stops_at_its_budget() {
    let s = enclosed();
    assert_eq!(optimum(&s).unwrap().kind, OptimumKind::Unreachable);
    let r = run(&s, &RunConfig::new("rao-map", SensorKind::Vision)).unwrap();
    check_run(&s, &r, false);
    assert!(r.reason.starts_with("unreachable: visited all"), "{}", r.reason);
    let mut cfg = RunConfig::new("cone-walk", SensorKind::Vision);
    cfg.budget = Some(Budget { max_distance: 2000.0, max_motions: 100_000 });
    let r = run(&s, &cfg).unwrap();
    check_run(&s, &r, false);
    assert!(r.reason.starts_with("budget"), "{}", r.reason);
    assert!(r.walked <= 2000.0 + 1e-9);
}

#[test]
fn section_9_strategies_refuse_a_wall_target_and_tactile() {
    let s = generate("rects-wall", 10.0, 0, &Map::new()).unwrap();
    for name in ["rao-map", "cone-walk"] {
        assert!(run(&s, &RunConfig::new(name, SensorKind::Vision)).is_err(), "{name}: wall target");
        let p = generate("rects-point", 10.0, 0, &Map::new()).unwrap();
        assert!(run(&p, &RunConfig::new(name, SensorKind::Tactile)).is_err(), "{name}: tactile");
    }
    let _ = json!(null);
}

/// The lattice point scenes of issue 9 (integer rectangles, ties forced: corners on the lines
/// of motion, touching columns, targets on edges), in both touching modes: the §9 strategies
/// reach iff the optimum does (rao-map says `unreachable` otherwise; cone-walk, memoryless,
/// stops at its budget), traces clean; Lemma 9.2 holds on each.
#[test]
fn section_9_on_the_lattice_point_scenes_both_touching_modes() {
    let (mut runs, mut unreachable) = (0, 0);
    for seed in 0..400u64 {
        let (base, tie) = common::lattice::point_scene(seed);
        for touching in [Touching::Squeeze, Touching::Sealed] {
            let mut s = base.clone();
            s.touching = touching;
            s.name = format!("{} {touching:?} [{tie}]", s.name);
            let o = optimum(&s).unwrap();
            let reachable = o.kind == OptimumKind::Exact;
            unreachable += !reachable as usize;
            lemma(&s);
            let r = run(&s, &RunConfig::new("rao-map", SensorKind::Vision)).unwrap();
            check_run(&s, &r, reachable);
            if !reachable {
                assert!(r.reason.starts_with("unreachable"), "{}: {}", s.name, r.reason);
            }
            for k in 0..3 {
                let mut cfg = RunConfig::new("cone-walk", SensorKind::Vision);
                cfg.seed = k;
                cfg.budget = Some(Budget { max_distance: 1e5, max_motions: 20_000 });
                let r = run(&s, &cfg).unwrap();
                check_run(&s, &r, reachable);
                if !reachable {
                    let sealed_in = r.reason.starts_with("unreachable: nothing visible") && r.trace.len() == 1;
                    assert!(r.reason.starts_with("budget") || sealed_in, "{}: {}", s.name, r.reason);
                }
                runs += 1;
            }
        }
    }
    println!("lattice: {runs} cone-walk runs, {unreachable} unreachable scenes");
    assert!(unreachable > 0, "no unreachable scene tested");
}
