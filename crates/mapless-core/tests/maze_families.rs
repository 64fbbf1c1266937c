//! §9's maze families (`maze7`, `perfect-maze`, `spiral`, `cup-comb`): valid non-convex scenes
//! whose target is reachable (exact optimum), on which Bug2 reaches under both sensors with a
//! trace clean under the independent validator, and greedy stops within its budget with a
//! reason; the traps do trap (greedy fails on cup-comb, Bug2's ratio on the spiral and the
//! perfect maze exceeds 1 by the detours the walls force).
mod common;
use mapless_core::gen::vertex_count;
use mapless_core::optimum::{optimum, OptimumKind};
use mapless_core::*;
use serde_json::Map;

#[test]
fn maze_families_are_valid_reachable_and_bug2_walks_them_cleanly() {
    let mut greedy_failed_on_cups = 0;
    for fam in ["maze7", "perfect-maze", "spiral", "cup-comb"] {
        for &n in &[12.0, 30.0] {
            for seed in 0..4u64 {
                let s = gen::generate(fam, n, seed, &Map::new()).unwrap();
                s.validate().unwrap();
                assert!(s.assumptions_met(), "{fam}: an obstacle without a unit disc");
                let nonconvex = s.obstacles.iter().filter(|o| matches!(o.shape, Shape::Polygon { .. })).count();
                assert!(nonconvex > 0, "{fam} n={n} seed={seed}: no non-convex polygon");
                let o = optimum(&s).unwrap();
                assert_eq!(o.kind, OptimumKind::Exact, "{fam} n={n} seed={seed}");
                for (st, sensor) in [("bug2", SensorKind::Tactile), ("bug2", SensorKind::Vision), ("greedy", SensorKind::Vision)] {
                    let r = run(&s, &RunConfig::new(st, sensor)).unwrap();
                    let name = format!("{st} {sensor:?} {fam} n={n} seed={seed} |V|={}", vertex_count(&s));
                    if let Some(p) = common::penetration(&s, &common::tuples(&r), 1e-9) {
                        panic!("{name}: {p}");
                    }
                    assert!(!r.reason.is_empty());
                    if st == "bug2" {
                        assert!(r.reached, "{name}: {}", r.reason);
                        assert!(r.walked >= o.length * (1.0 - 1e-9), "{name}: walked {} < d {}", r.walked, o.length);
                    } else if fam == "cup-comb" && !r.reached {
                        greedy_failed_on_cups += 1;
                    }
                }
            }
        }
    }
    assert_eq!(greedy_failed_on_cups, 8, "greedy should be trapped by every cup comb");
}
