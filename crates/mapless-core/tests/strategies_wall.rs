//! Evidence for `wall-sweep` (§2, Theorems 2.1, 2.2, 2.4; tactile §5): on ≥ 200 seeded scenes
//! per family and sensor it reaches the wall, never penetrates an obstacle (the independent
//! validator), and walks within the proofs' bounds, with the constants written out.
mod common;
use mapless_core::geom::p2;
use mapless_core::robot::Robot;
use mapless_core::strategies::wall_sweep::{navigate_stats, SweepStats};
use mapless_core::motion::Budget;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::{json, Map, Value};

const SEEDS: u64 = 200;

fn budget(n: f64) -> Budget {
    Budget { max_distance: 1e3 + 200.0 * n.powf(1.5) + 100.0 * n, max_motions: 2_000_000 }
}

struct Run {
    reached: bool,
    reason: String,
    walked: f64,
    trace: Vec<(f64, f64)>,
    st: SweepStats,
}

fn run_sweep(scene: &Scene, sensor: SensorKind) -> Run {
    let mut w = World::new(scene, sensor, budget(scene.n())).unwrap();
    let (out, st) = {
        let mut r = Robot::new(&mut w);
        navigate_stats(&mut r, 0.0)
    };
    Run {
        reached: w.reached(),
        reason: out.reason(),
        walked: w.walked(),
        trace: w.trace().iter().map(|p| (p.x, p.y)).collect(),
        st,
    }
}

/// Theorem 2.1's three components, each against its bound from the proof:
/// (1) horizontal = n ≤ W_f√n (the robot never walks west, W_f ≥ n);
/// (2) Rule 1 vertical ≤ 2nτ_f (at most n obstacles, each ≥ 1 wide, each passed within 2τ);
/// (3) Rule 3 vertical ≤ Σ_W (⌊√n⌋ + 2)·W ≤ 2W_f(√n + 2) (at most √n + 1 complete sweeps and a
///     partial one per window, each ≤ W; windows double). Tactile: each sweep may also walk back
///     across the window to test Rule 2: ≤ 4W_f(√n + 3).
/// Tactile search (§5): ≤ 9τ_f + 2 per contact (the doubling walk, capped at τ).
fn check_theorem_2_1(name: &str, n: f64, r: &Run, sensor: SensorKind) {
    let st = &r.st;
    let (wf, tf, sq) = (st.w_final, st.tau_final, n.sqrt());
    let eps = 1e-6 * (1.0 + r.walked);
    assert!(st.horizontal <= n + eps, "{name}: horizontal {} > n = {n}", st.horizontal);
    assert!(st.rule1 <= 2.0 * n * tf + eps, "{name}: Rule 1 vertical {} > 2nτ_f = {}", st.rule1, 2.0 * n * tf);
    let r3 = if sensor == SensorKind::Vision { 2.0 * wf * (sq + 2.0) } else { 4.0 * wf * (sq + 3.0) };
    assert!(st.rule3 <= r3 + eps, "{name}: Rule 3 vertical {} > {r3}", st.rule3);
    let search = st.contacts as f64 * (9.0 * tf + 2.0);
    assert!(st.search <= search + eps, "{name}: search {} > {search}", st.search);
    let sum = st.horizontal + st.rule1 + st.rule3 + st.search;
    assert!((sum - r.walked).abs() <= 1e-6 * r.walked.max(1.0), "{name}: components {sum} ≠ walked {}", r.walked);
    if sensor == SensorKind::Vision {
        // The whole: n + 2W_f√n + 2W_f(√n+2) ≤ (5 + 4/√n)·W_f√n.
        assert!(r.walked <= (5.0 + 4.0 / sq) * wf * sq + eps, "{name}: walked {} > (5+4/√n)W_f√n", r.walked);
    }
}

/// Theorem 2.2: d(S) ≥ n, and d(S) ≥ c·W_f: W_f = n gives c = 1; a Rule-2 doubling (an obstacle
/// past both sides of the window W_f/2 around the start's line) gives d ≥ W_f/4; √n + 1 sweeps
/// of the window W = W_f/2 give d ≥ min(W/2 − τ, τ√n) = W_f(1/4 − 1/(2√n)).
fn check_theorem_2_2(name: &str, n: f64, d: f64, st: &SweepStats) -> f64 {
    let wf = st.w_final;
    let c = match st.last_doubling {
        "initial" => 1.0,
        "rule2" => 0.25,
        _ => 0.25 - 0.5 / n.sqrt(),
    };
    assert!(d >= n * (1.0 - 1e-9), "{name}: d(S) = {d} < n = {n}");
    assert!(d >= c * wf * (1.0 - 1e-9), "{name}: d(S) = {d} < {c}·W_f = {} ({})", c * wf, st.last_doubling);
    d / wf
}

fn family_evidence(family: &str, params: Map<String, Value>) {
    let t0 = std::time::Instant::now();
    let mut t_opt = 0.0;
    let mut t_pen = 0.0;
    let mut worst_ratio: f64 = 0.0;
    let mut min_c = f64::INFINITY;
    let mut total = 0;
    for seed in 0..SEEDS {
        let n = 16.0 + (seed % 7) as f64 * 9.0; // 16, 25, 34, ... (square and non-square n)
        let scene = gen::generate(family, n, seed, &params).unwrap();
        // d(S) from the exact optimum when Theorem 2.2 has something to check (W_f > n); when
        // W_f = n the check is d(S) ≥ n, true of every path to a wall at distance n, and the
        // ratio below uses d(S) ≥ n (so it over-states the ratio).
        let mut d: Option<f64> = None;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("{family} n={n} seed={seed} {sensor:?}");
            let r = run_sweep(&scene, sensor);
            let d = if r.st.w_final > n {
                *d.get_or_insert_with(|| {
                    let t1 = std::time::Instant::now();
                    let v = mapless_core::optimum::optimum(&scene).unwrap().length;
                    t_opt += t1.elapsed().as_secs_f64();
                    v
                })
            } else {
                n
            };
            assert!(r.reached, "{name}: {}", r.reason);
            let t1 = std::time::Instant::now();
            if let Some(p) = common::penetration(&scene, &r.trace, 1e-9) {
                panic!("{name}: {p}");
            }
            t_pen += t1.elapsed().as_secs_f64();
            check_theorem_2_1(&name, n, &r, sensor);
            min_c = min_c.min(check_theorem_2_2(&name, n, d, &r.st));
            worst_ratio = worst_ratio.max(r.walked / d / n.sqrt());
            total += 1;
        }
    }
    eprintln!(
        "{family}: {total} runs; worst R/(d·√n) = {worst_ratio:.3}; min d/W_f = {min_c:.3} ({:.1}s, optimum {t_opt:.1}s, validator {t_pen:.1}s)",
        t0.elapsed().as_secs_f64()
    );
}

#[test]
fn wall_sweep_rects_wall() {
    family_evidence("rects-wall", Map::new());
}

#[test]
fn wall_sweep_bricks() {
    family_evidence("bricks", Map::new());
}

#[test]
fn wall_sweep_staircase() {
    family_evidence("staircase", Map::new());
}

#[test]
fn wall_sweep_lopsided() {
    family_evidence("lopsided", Map::new());
}

#[test]
fn wall_sweep_long_thin() {
    family_evidence("long-thin", Map::new());
}

/// Theorem 2.4: tilted walls in all orientations. Case 1 (sin θ ≥ 1/√n): the greedy east-south
/// path walks the L1 distance to where it meets the wall, ≤ n/cos θ + n/sin θ. Case 2: the sweep
/// (Theorem 2.1's bound) and then a greedy path of at most W_f·(1 + tan θ).
#[test]
fn wall_sweep_tilted_walls_theorem_2_4() {
    let mut cases = [0u32; 3];
    let mut rng = common::Rng(11);
    for seed in 0..SEEDS {
        let n = 16.0 + (seed % 7) as f64 * 9.0;
        // Quadrant, then the tilt from the nearest axis: small tilts exercise case 2.
        let base = 90.0 * (seed % 4) as f64;
        let small = (1.0 / n.sqrt()).asin().to_degrees();
        let tilt = if seed % 3 == 0 { rng.range(0.05, 0.9) * small } else { rng.range(small * 1.1, 44.0) };
        let sign = if seed % 2 == 0 { 1.0 } else { -1.0 };
        let angle = base + sign * tilt;
        let mut params = Map::new();
        params.insert("angle".into(), json!(angle));
        let scene = gen::generate("rects-wall", n, seed, &params).unwrap();
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("tilted n={n} angle={angle:.2} seed={seed} {sensor:?}");
            let r = run_sweep(&scene, sensor);
            assert!(r.reached, "{name}: {}", r.reason);
            if let Some(p) = common::penetration(&scene, &r.trace, 1e-9) {
                panic!("{name}: {p}");
            }
            let th = tilt.to_radians();
            cases[r.st.tilt_case as usize] += 1;
            let eps = 1e-6 * r.walked;
            if r.st.tilt_case == 1 {
                assert!(th.sin() >= 1.0 / n.sqrt() - 1e-12, "{name}: case 1 with a small tilt");
                let b = n / th.cos() + n / th.sin();
                assert!(r.walked <= b + eps, "{name}: greedy walked {} > n/cosθ + n/sinθ = {b}", r.walked);
            } else {
                assert_eq!(r.st.tilt_case, 2, "{name}");
                let (wf, sq) = (r.st.w_final, n.sqrt());
                let sweep_b = if sensor == SensorKind::Vision {
                    (5.0 + 4.0 / sq) * wf * sq
                } else {
                    n + 2.0 * n * r.st.tau_final + 4.0 * wf * (sq + 3.0) + r.st.contacts as f64 * (9.0 * r.st.tau_final + 2.0)
                };
                let b = sweep_b + wf * (1.0 + th.tan());
                assert!(r.walked <= b + eps, "{name}: walked {} > {b}", r.walked);
            }
        }
    }
    eprintln!("tilted walls: case 1 {} runs, case 2 {} runs", cases[1], cases[2]);
    assert!(cases[1] > 50 && cases[2] > 50);
}

/// The PY adversary (tactile only): 200 values of n; reached, no penetration in the final
/// scene, Theorem 2.1/2.2 against d(S) of the committed scene; vision is refused.
#[test]
fn wall_sweep_against_py_adversary() {
    let cfg = RunConfig::new("wall-sweep", SensorKind::Vision);
    let e = mapless_core::adversary::run("py-wall", 64.0, &Map::new(), &cfg).unwrap_err();
    assert!(e.to_string().contains("tactile"), "{e}");
    let mut ratios = vec![];
    for k in 0..SEEDS {
        let n = 16.0 + k as f64 / 2.0; // 200 values of n in [16, 115.5]
        let cfg = RunConfig::new("wall-sweep", SensorKind::Tactile);
        let r = mapless_core::adversary::run("adversary:py-wall", n, &Map::new(), &cfg).unwrap();
        let fs = r.final_scene.clone().expect("final scene");
        fs.validate().unwrap();
        let name = format!("py n={n}");
        assert!(r.reached, "{name}: {}", r.reason);
        assert!(common::penetration(&fs, &common::tuples(&r), 1e-9).is_none(), "{name}: penetration");
        let d = mapless_core::optimum::optimum(&fs).unwrap().length;
        // Replaying the run on the committed scene as a static scene walks the same path (and
        // gives the sweep's statistics).
        let rr = run_sweep(&fs, SensorKind::Tactile);
        assert!((rr.walked - r.walked).abs() <= 1e-9 * r.walked, "{name}: replay differs");
        check_theorem_2_1(&name, n, &rr, SensorKind::Tactile);
        check_theorem_2_2(&name, n, d, &rr.st);
        ratios.push((n, r.walked / d));
    }
    let (n0, r0) = ratios[0];
    let (n1, r1) = *ratios.last().unwrap();
    eprintln!("py adversary: ratio {r0:.2} at n={n0}, {r1:.2} at n={n1}; local exponent {:.3}", (r1 / r0).ln() / (n1 / n0).ln());
    let _ = p2(0.0, 0.0);
}
