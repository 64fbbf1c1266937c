//! World query benchmark: first-contact queries and boundary following, N = 10^2 … 10^6
//! random axis-parallel rectangles (jittered grid, about 25% coverage).
//!
//! `cargo bench -p mapless-core --bench world` prints a Markdown table:
//! N, build time, µs per first-contact query (random segments of length 10 cells), µs per
//! boundary-following step (squeeze and sealed), and the per-query growth relative to N = 100.
use mapless_core::motion::{Budget, Side, Stop, Until};
use mapless_core::world::World;
use mapless_core::*;
use std::time::Instant;

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// N rects in a jittered sqrt(N) x sqrt(N) grid of unit-ish cells: one rect per cell, inside it.
fn grid_scene(n: usize, seed: u64, sealed: bool) -> Scene {
    let k = (n as f64).sqrt().ceil() as usize;
    let mut rng = Rng(seed);
    let mut obs = Vec::with_capacity(n);
    for i in 0..n {
        let (cx, cy) = ((i % k) as f64 * 4.0, (i / k) as f64 * 4.0);
        let w = 1.0 + 2.0 * rng.f();
        let h = 1.0 + 2.0 * rng.f();
        let x = cx + rng.f() * (4.0 - w);
        let y = cy + rng.f() * (4.0 - h);
        obs.push(Obstacle::new(Shape::Rect { min: p2(x, y), max: p2(x + w, y + h) }));
    }
    let side = k as f64 * 4.0;
    let j = serde_json::json!({
        "format": "mapless/scene@1", "start": [-1.0, -1.0], "target": {"kind": "point", "at": [side + 1.0, side + 1.0]},
        "obstacles": [], "touching": if sealed {"sealed"} else {"squeeze"}
    });
    let mut s = Scene::from_value(&j).unwrap();
    s.obstacles = obs;
    s
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max_exp: u32 = args.iter().find_map(|a| a.strip_prefix("--max-exp=").and_then(|v| v.parse().ok())).unwrap_or(6);
    println!("| N | build (ms) | first contact (µs/query) | follow, squeeze (µs/step) | follow, sealed (µs/step) | query time / time at N=100 |");
    println!("|---:|---:|---:|---:|---:|---:|");
    let mut base = None;
    for e in 2..=max_exp {
        let n = 10usize.pow(e);
        let scene = grid_scene(n, 42, false);
        let k = (n as f64).sqrt().ceil() * 4.0;
        let t0 = Instant::now();
        let mut w = World::new(&scene, SensorKind::Tactile, Budget { max_distance: 1e18, max_motions: u64::MAX }).unwrap();
        let build = t0.elapsed().as_secs_f64() * 1e3;
        let mut rng = Rng(7);
        let queries = 20000;
        let mut pts = vec![];
        for _ in 0..queries {
            let p = p2(rng.f() * k, rng.f() * k);
            let a = rng.f() * std::f64::consts::TAU;
            pts.push((p, p2(p.x + 40.0 * a.cos(), p.y + 40.0 * a.sin())));
        }
        let t0 = Instant::now();
        let mut hits = 0;
        for &(p, q) in &pts {
            if w.first_contact(p, q).is_some() {
                hits += 1;
            }
        }
        let per_q = t0.elapsed().as_secs_f64() * 1e6 / queries as f64;
        // Boundary following: contact one obstacle, then corner-to-corner steps.
        let follow = |sealed: bool| -> f64 {
            let scene = if sealed { grid_scene(n, 42, true) } else { scene.clone() };
            let mut w = World::new(&scene, SensorKind::Tactile, Budget { max_distance: 1e18, max_motions: u64::MAX }).unwrap();
            let mut rng = Rng(9);
            let mut steps = 0u64;
            let t0 = Instant::now();
            for _ in 0..2000 {
                let p = p2(rng.f() * k, rng.f() * k);
                if scene.obstacles.iter().take(0).count() > 0 {
                    unreachable!()
                }
                w.bench_teleport(p);
                if !matches!(w.move_to(p2(p.x + 8.0, p.y + 0.1)), Stop::Contact(_)) {
                    continue;
                }
                for _ in 0..8 {
                    if let Stop::Met(..) = w.follow(Side::Left, &[Until::Corner]) {
                        steps += 1;
                    }
                }
            }
            t0.elapsed().as_secs_f64() * 1e6 / steps.max(1) as f64
        };
        let fs = follow(false);
        let fl = follow(true);
        let rel = match base {
            None => {
                base = Some(per_q);
                1.0
            }
            Some(b) => per_q / b,
        };
        let _ = hits;
        println!("| {n} | {build:.1} | {per_q:.2} | {fs:.2} | {fl:.2} | {rel:.2} |");
    }
}
