//! Evidence for `point-to-point` (§4, Theorem 4.1; tactile §5): on ≥ 200 seeded scenes per
//! family and sensor (t in every direction from s), it reaches t, never penetrates an
//! obstacle, and each phase stays within the bound the proof gives it.
mod common;
use mapless_core::robot::Robot;
use mapless_core::strategies::point_to_point::{navigate_stats, P2pStats};
use mapless_core::strategies::room_find::Version;
use mapless_core::motion::Budget;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::{json, Map, Value};

const SEEDS: u64 = 200;

fn run_p2p(scene: &Scene, sensor: SensorKind, v: Version) -> (bool, String, f64, Vec<(f64, f64)>, P2pStats) {
    let n = scene.n();
    let mut w = World::new(scene, sensor, Budget { max_distance: 1e4 + 1e3 * n.powf(1.5), max_motions: 5_000_000 }).unwrap();
    let (out, st) = {
        let mut r = Robot::new(&mut w);
        navigate_stats(&mut r, v)
    };
    (w.reached(), out.reason(), w.walked(), w.trace().iter().map(|p| (p.x, p.y)).collect(), st)
}

/// Theorem 4.1's accounting, phase by phase:
/// 1. the greedy ⟨+x,+y⟩ path to s' is monotone: ≤ |Δx| + |Δy| ≤ √2·n;
/// 2. the sweep from s' to t's line: Theorem 2.1 with its own n' (distance from s' to the line):
///    vision ≤ (5 + 4/√n')·W_f√n'; tactile ≤ n' + 2n'τ_f + 4W_f(√n'+3) + contacts·(9τ_f + 2);
/// 3. the greedy ⟨−y,−x⟩ path back: ≤ (y0 − n) + (n − x0) ≤ W_f/2 + n';
/// 4. the room of Theorem 3.2 on the rectangle N × n'' it leaves (N ≥ n''):
///    ≤ c·N·2^√(3 log n'') with c = 16(2 + √2) (tactile: 13c, §5's constant factor);
/// and d(S) ≥ max(n, c₂·W_f − |s s'|) with Theorem 2.2's c₂ for the sweep.
fn check(name: &str, n: f64, d: f64, walked: f64, st: &P2pStats, tactile: bool) {
    let eps = 1e-6 * walked.max(1.0);
    assert!(st.greedy1 <= 2f64.sqrt() * n + eps, "{name}: greedy to s' walked {} > √2·n", st.greedy1);
    let total = st.greedy1 + st.sweep + st.greedy2 + st.room;
    assert!((total - walked).abs() <= 1e-6 * walked.max(1.0), "{name}: phases {total} ≠ walked {walked}");
    assert!(d >= n * (1.0 - 1e-9), "{name}: d(S) = {d} < n");
    let ss = &st.sweep_stats;
    if ss.n == 0.0 {
        return; // reached t on the way to s'
    }
    let (wf, tf, n1) = (ss.w_final, ss.tau_final, ss.n);
    let sq = n1.sqrt();
    let sweep_b = if tactile {
        n1 + 2.0 * n1 * tf + 4.0 * wf * (sq + 3.0) + ss.contacts as f64 * (9.0 * tf + 2.0)
    } else {
        (5.0 + 4.0 / sq) * wf * sq
    };
    assert!(st.sweep <= sweep_b + eps, "{name}: sweep walked {} > {sweep_b}", st.sweep);
    assert!(st.greedy2 <= wf / 2.0 + n1 + eps, "{name}: greedy back walked {} > W_f/2 + n'", st.greedy2);
    let (a, b) = st.room_size;
    let (big, small) = (a.max(b), a.min(b).max(2.0));
    let c = 16.0 * (2.0 + 2f64.sqrt()) * if tactile { 13.0 } else { 1.0 };
    let room_b = c * big.max(1.0) * 2f64.powf((3.0 * small.log2()).sqrt());
    assert!(st.room <= room_b + eps, "{name}: room walked {} > {room_b}", st.room);
    let c2 = match ss.last_doubling {
        "initial" => 1.0,
        "rule2" => 0.25,
        _ => 0.25 - 0.5 / sq,
    };
    let lower = c2 * wf - st.greedy1;
    assert!(d >= lower * (1.0 - 1e-9), "{name}: d(S) = {d} < c₂·W_f − |ss'| = {lower}");
}

fn evidence(family: &str, params: Map<String, Value>, version: Version) {
    let mut worst = 0.0f64;
    for seed in 0..SEEDS {
        let n = 16.0 + (seed % 6) as f64 * 8.0;
        let scene = gen::generate(family, n, seed, &params).unwrap();
        let d = mapless_core::optimum::optimum(&scene).unwrap().length;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("p2p {family} {version:?} n={n} seed={seed} {sensor:?}");
            let (reached, reason, walked, trace, st) = run_p2p(&scene, sensor, version);
            assert!(reached, "{name}: {reason}");
            if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                panic!("{name}: {p}");
            }
            check(&name, scene.n(), d, walked, &st, sensor == SensorKind::Tactile);
            worst = worst.max(walked / d / scene.n().sqrt());
        }
    }
    eprintln!("p2p {family} {version:?}: {} runs; worst R/(d·√n) = {worst:.3}", 2 * SEEDS);
}

fn point(extra: &[(&str, Value)]) -> Map<String, Value> {
    let mut m = Map::new();
    for (k, v) in extra {
        m.insert(k.to_string(), v.clone());
    }
    m
}

#[test]
fn p2p_rects_any_direction() {
    evidence("rects-point", Map::new(), Version::Recursive);
    evidence("rects-point", Map::new(), Version::NonRecursive);
}

#[test]
fn p2p_bricks() {
    evidence("bricks", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_staircase() {
    evidence("staircase", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_lopsided() {
    evidence("lopsided", point(&[("target", json!("point"))]), Version::Recursive);
}

#[test]
fn p2p_long_thin() {
    evidence("long-thin", point(&[("target", json!("point"))]), Version::Recursive);
}
