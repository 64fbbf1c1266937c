//! hybrid-wall: greedy while walked ≤ c·n, then the sweep from where it stands (issue 17).
//! On family scenes under both sensors: it reaches; phase 1 never walks past c·n; when greedy
//! alone reaches within c·n the hybrid walks exactly greedy's path; and (vision) the whole walk
//! is within the doc comment's bound (c + K(1 + c)^{3/2}√n)·d(S), K = 48.
mod common;
use mapless_core::motion::Budget;
use mapless_core::optimum::optimum;
use mapless_core::robot::Robot;
use mapless_core::strategies::hybrid_wall::navigate_stats;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::Map;

#[test]
fn hybrid_wall_on_random_and_hard_families() {
    let c = 2.0;
    let (mut runs, mut handed) = (0, 0);
    for family in ["rects-wall", "staircase", "lopsided"] {
        for n in [16.0, 64.0, 256.0] {
            for seed in 0..3u64 {
                let s = gen::generate(family, n, seed, &Map::new()).unwrap();
                let d = optimum(&s).unwrap().length;
                for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                    let name = format!("{family} n={n} seed={seed} {sensor:?}");
                    let mut w = World::new(&s, sensor, common::bounds::budget(n)).unwrap();
                    let (out, st) = navigate_stats(&mut Robot::new(&mut w), c);
                    runs += 1;
                    assert!(w.reached(), "{name}: {}", out.reason());
                    let tr: Vec<(f64, f64)> = w.trace().iter().map(|p| (p.x, p.y)).collect();
                    assert!(common::penetration(&s, &tr, 1e-9).is_none(), "{name}");
                    assert!(st.greedy <= c * st.n * (1.0 + 1e-9), "{name}: phase 1 walked {} > c·n", st.greedy);
                    if st.handed_over {
                        handed += 1;
                    } else {
                        let g = run(&s, &RunConfig::new("greedy", sensor)).unwrap();
                        assert!(g.reached && (g.walked - w.walked()).abs() <= 1e-9 * g.walked, "{name}: not greedy's walk");
                    }
                    if sensor == SensorKind::Vision {
                        let b = (c + 48.0 * (1.0 + c).powf(1.5) * n.sqrt()) * d;
                        assert!(w.walked() <= b, "{name}: walked {} > bound {b}", w.walked());
                    }
                }
            }
        }
    }
    eprintln!("{runs} runs, {handed} handed over to the sweep");
    assert!(handed > 0 && handed < runs, "both branches exercised");
}

#[test]
fn hybrid_wall_hands_over_on_the_staircase() {
    // Greedy on the staircase walks far more than 2n: the hand-over must happen.
    let s = gen::generate("staircase", 256.0, 0, &Map::new()).unwrap();
    let mut w = World::new(&s, SensorKind::Tactile, Budget { max_distance: 1e9, max_motions: 5_000_000 }).unwrap();
    let (_, st) = navigate_stats(&mut Robot::new(&mut w), 2.0);
    assert!(w.reached() && st.handed_over, "{st:?}");
}
