//! 3-D world query benchmark (§7, issue 12): first-contact queries, N = 10^2 … 10^5 random
//! axis-parallel cuboids (one per cell of a jittered ∛N × ∛N × ∛N grid of cells 4 wide, sides
//! 1 to 3: about 12% of the volume).
//!
//! `cargo bench -p mapless-core --bench world3` prints a Markdown table: N, build time, µs per
//! first-contact query on random segments 10 cells long (oblique: the exact plane-order test on
//! every candidate), µs per +x query of the same length (the spiral's motions), and the growth
//! relative to N = 100. `--max-exp=K` stops at 10^K.
use mapless_core::geom3::{p3, P3};
use mapless_core::motion::Budget;
use mapless_core::world3::World3;
use mapless_core::*;
use std::time::Instant;

#[path = "common/grid3.rs"]
mod grid3;
use grid3::{grid_cuboids, Rng};

fn grid_scene(n: usize, seed: u64) -> (Scene, f64) {
    let (obs, side, _) = grid_cuboids(n, seed);
    let j = serde_json::json!({
        "format": "mapless/scene@1", "dim": 3, "start": [-1.0, -1.0, -1.0],
        "target": {"kind": "wall", "point": [side + 1.0, 0.0, 0.0], "normal": [1.0, 0.0, 0.0]}, "obstacles": []
    });
    let mut s = Scene::from_value(&j).unwrap();
    s.obstacles = obs;
    (s, side)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max_exp: u32 = args.iter().find_map(|a| a.strip_prefix("--max-exp=").and_then(|v| v.parse().ok())).unwrap_or(5);
    println!("| N | build (ms) | first contact, oblique (µs/query) | first contact, +x (µs/query) | oblique time / time at N=100 |");
    println!("|---:|---:|---:|---:|---:|");
    let mut base = None;
    for e in 2..=max_exp {
        let n = 10usize.pow(e);
        let (scene, side) = grid_scene(n, 42);
        let t0 = Instant::now();
        let mut w = World3::new(&scene, SensorKind::Tactile, Budget { max_distance: 1e18, max_motions: u64::MAX }).unwrap();
        let build = t0.elapsed().as_secs_f64() * 1e3;
        let mut rng = Rng(7);
        let queries = 20000;
        let pts: Vec<(P3, P3, P3)> = (0..queries)
            .map(|_| {
                let p = p3(rng.f() * side, rng.f() * side, rng.f() * side);
                let (a, b) = (rng.f() * std::f64::consts::TAU, (2.0 * rng.f() - 1.0).acos());
                let d = p3(b.sin() * a.cos(), b.sin() * a.sin(), b.cos()).scale(40.0);
                (p, p.add(d), p.add(p3(40.0, 0.0, 0.0)))
            })
            .collect();
        let mut hits = 0usize;
        let t1 = Instant::now();
        for &(p, q, _) in &pts {
            if w.first_contact(p, q).is_some() {
                hits += 1;
            }
        }
        let obl = t1.elapsed().as_secs_f64() * 1e6 / queries as f64;
        let t2 = Instant::now();
        for &(p, _, q) in &pts {
            if w.first_contact(p, q).is_some() {
                hits += 1;
            }
        }
        let px = t2.elapsed().as_secs_f64() * 1e6 / queries as f64;
        let b = *base.get_or_insert(obl);
        println!("| {n} | {build:.1} | {obl:.2} | {px:.2} | {:.2} |", obl / b);
        std::hint::black_box(hits);
    }
}
