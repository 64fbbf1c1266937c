//! The larger lattice fuzzer (issue 9): `bench/fuzz/run.sh COUNT SEED` (this example). Lattice
//! and half-lattice scenes (the lattice scenes of tests/common/lattice.rs, and the same scaled
//! by 1.5: coordinates on the half-lattice, obstacles still ≥ 1 wide), each in both touching
//! modes and both sensors, with the checks of tests/lattice.rs on the paper's strategy for the
//! scene's kind (wall-sweep, room-find alternating versions, point-to-point): reaches iff the
//! optimum does (in the model), clean trace, the proof's bound. Prints the count, the failures
//! and the worst walked/bound per strategy and sensor.
#[path = "../tests/common/mod.rs"]
mod common;
use common::bounds::*;
use common::lattice::{point_scene, room_scene, scaled, wall_scene};
use mapless_core::optimum::{optimum, OptimumKind};
use mapless_core::strategies::room_find::Version;
use mapless_core::*;
use std::collections::BTreeMap;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let count: u64 = a.get(1).map_or(10_000, |s| s.parse().expect("COUNT"));
    let seed: u64 = a.get(2).map_or(0, |s| s.parse().expect("SEED"));
    std::panic::set_hook(Box::new(|_| {}));
    let t0 = std::time::Instant::now();
    let mut worst: BTreeMap<String, (f64, String)> = BTreeMap::new();
    let (mut runs, mut failures, mut out_of_model) = (0u64, 0u64, 0u64);
    for i in seed..seed + count {
        let kind = i % 3;
        let j = i / 3;
        let (base, _) = match kind {
            0 => wall_scene(j),
            1 => room_scene(j),
            _ => point_scene(j),
        };
        let half = (j / 7) % 2 == 1;
        let mut scene = if half { scaled(&base, 1.5) } else { base };
        for mode in [Touching::Squeeze, Touching::Sealed] {
            scene.touching = mode;
            let pre = mapless_core::precondition::Precondition::SqueezeOrApart.check(&scene);
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                runs += 1;
                let tactile = sensor == SensorKind::Tactile;
                let name = format!("{} half={half} {mode:?} {sensor:?}", scene.name);
                let res = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| -> (String, f64) {
                    let o = optimum(&scene).unwrap();
                    let reachable = o.kind != OptimumKind::Unreachable;
                    let d = if o.kind == OptimumKind::Exact { o.length } else { o.lower };
                    match kind {
                        0 => {
                            let r = run_sweep(&scene, sensor);
                            if pre.is_some() {
                                assert!(common::penetration(&scene, &r.trace, 1e-9).is_none(), "trace");
                                return (String::new(), 0.0);
                            }
                            assert!(r.reached == reachable, "reachable {reachable}: {}", r.reason);
                            assert!(common::penetration(&scene, &r.trace, 1e-9).is_none(), "trace");
                            if !r.reached {
                                return (String::new(), 0.0);
                            }
                            check_theorem_2_1(&name, scene.n(), &r, sensor);
                            check_theorem_2_2(&name, scene.n(), d, &r.st);
                            (format!("wall-sweep {}", sensor.name()), r.walked / sweep_bound(scene.n(), &r, sensor))
                        }
                        1 => {
                            let v = if j % 2 == 0 { Version::Recursive } else { Version::NonRecursive };
                            let (reached, reason, walked, trace, st) = run_room(&scene, sensor, v);
                            assert!(common::penetration(&scene, &trace, 1e-9).is_none(), "trace");
                            if pre.is_some() {
                                return (String::new(), 0.0);
                            }
                            assert!(reached == reachable, "reachable {reachable}: {reason}");
                            if !reached {
                                return (String::new(), 0.0);
                            }
                            check_iterations(&name, &st, v, tactile);
                            let b = room_bound(v, st.n_long, st.n_short, tactile);
                            assert!(walked <= b, "walked {walked} > {b}");
                            (format!("room-find {v:?} {}", sensor.name()), walked / b)
                        }
                        _ => {
                            let (reached, reason, walked, trace, st) = run_p2p(&scene, sensor, Version::Recursive);
                            assert!(common::penetration(&scene, &trace, 1e-9).is_none(), "trace");
                            if pre.is_some() {
                                return (String::new(), 0.0);
                            }
                            assert!(reached == reachable, "reachable {reachable}: {reason}");
                            if reached {
                                check_theorem_4_1(&name, scene.n(), d, walked, &st, tactile);
                            }
                            (format!("point-to-point {}", sensor.name()), if reached { walked / d / scene.n().sqrt() } else { 0.0 })
                        }
                    }
                }));
                match res {
                    Ok((k, f)) if !k.is_empty() => {
                        let w = worst.entry(k).or_insert((0.0, String::new()));
                        if f > w.0 {
                            *w = (f, name.clone());
                        }
                    }
                    Ok(_) => out_of_model += pre.is_some() as u64,
                    Err(e) => {
                        failures += 1;
                        let m = e.downcast_ref::<String>().cloned().or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default();
                        if failures <= 20 {
                            println!("FAIL {name}: {m}");
                        }
                    }
                }
            }
        }
    }
    println!("scenes {count} (seed {seed}), runs {runs}, failures {failures}, out-of-model runs (sealed, touching) {out_of_model}, {:.0}s", t0.elapsed().as_secs_f64());
    for (k, (w, at)) in &worst {
        let what = if k.starts_with("point-to-point") { "walked/(d·√n)" } else { "walked/bound" };
        println!("  worst {what} {k}: {w:.4} ({at})");
    }
}
