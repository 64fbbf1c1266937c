//! The benchmark scene: `n` random axis-parallel rectangles in a square, start and target at
//! opposite corners. Not a family (its size is the obstacle count, not the paper's n); the
//! optimum's benchmarks, the look's differential test and the peer comparisons use it.

use crate::geom::p2;
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use serde_json::Map;

/// A seeded scene of `n` random axis-parallel rectangles covering about `coverage` of a
/// square: random sequential placement (uniform positions, sides uniform in [0.4, 1.6]·5,
/// a candidate overlapping an earlier rectangle's interior is redrawn), coordinates on a
/// 1/64 grid so that scenes survive a JSON round trip exactly. Start and target on the
/// diagonal near opposite corners (2% in), at free points; no bounds; touching squeeze. For benchmarks and peer
/// comparisons (`examples/dump_scenes.rs` writes them as scene files).
pub fn random_rects(n: usize, coverage: f64, seed: u64) -> Scene {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let s = 5.0f64;
    // E[w h] = s² for independent sides with mean s.
    let side = ((n as f64) * s * s / coverage.clamp(0.01, 0.5)).sqrt();
    let r = |v: f64| (v * 64.0).round() / 64.0;
    let cell = 1.6 * s;
    let gm = (side / cell).ceil() as usize + 1;
    let mut grid: Vec<Vec<u32>> = vec![vec![]; gm * gm];
    let mut rects: Vec<(f64, f64, f64, f64)> = Vec::with_capacity(n);
    let mut attempts = 0usize;
    while rects.len() < n && attempts < 200 * n.max(1) {
        attempts += 1;
        let w = r(s * rng.gen_range(0.4..1.6));
        let h = r(s * rng.gen_range(0.4..1.6));
        let x0 = r(rng.gen_range(0.0..(side - w)));
        let y0 = r(rng.gen_range(0.0..(side - h)));
        let (x1, y1) = (x0 + w, y0 + h);
        let (ci, cj) = ((x0 / cell) as usize, (y0 / cell) as usize);
        let mut ok = true;
        'chk: for gi in ci.saturating_sub(1)..=(ci + 1).min(gm - 1) {
            for gj in cj.saturating_sub(1)..=(cj + 1).min(gm - 1) {
                for &k in &grid[gi * gm + gj] {
                    let (a0, b0, a1, b1) = rects[k as usize];
                    if a0.max(x0) < a1.min(x1) && b0.max(y0) < b1.min(y1) {
                        ok = false;
                        break 'chk;
                    }
                }
            }
        }
        if ok {
            grid[ci * gm + cj].push(rects.len() as u32);
            rects.push((x0, y0, x1, y1));
        }
    }
    // Start and target: free lattice points near opposite corners, inside the field.
    let free = |x: f64, y: f64| !rects.iter().any(|&(a0, b0, a1, b1)| x > a0 && x < a1 && y > b0 && y < b1);
    let mut st = r(0.02 * side);
    while !free(st, st) {
        st += 0.25;
    }
    let mut tg = r(0.98 * side);
    while !free(tg, tg) {
        tg -= 0.25;
    }
    let obstacles = rects
        .into_iter()
        .map(|(x0, y0, x1, y1)| Obstacle::new(Shape::Rect { min: p2(x0, y0), max: p2(x1, y1) }))
        .collect();
    Scene {
        name: format!("random-rects-{n}-{coverage}-{seed}"),
        dim: 2,
        start: vec![st, st],
        target: Target::Point(vec![tg, tg]),
        bounds: None,
        obstacles,
        touching: Touching::Squeeze,
        extra: Map::new(),
    }
}
