//! 3-D optimum benchmark (§7, issue 12): the certified bracket `optimum3` on N = 10^2 … 10^5
//! random axis-parallel cuboids (the scenes of benches/world3.rs: one per cell of a jittered
//! ∛N × ∛N × ∛N grid of cells 4 wide, sides 1 to 3), s = (−1, y, z) in front of
//! the first cuboid of the grid's middle row, at its yz centre, target the plane x = side + 1 behind it (the wall problem) and, second, the
//! point (side + 1, side/2, side/2).
//!
//! `cargo bench -p mapless-core --bench optimum3` prints a Markdown table: N, target, lower,
//! upper, relative gap, refinement rounds, cells of the last lower search, seconds.
//! `--max-exp=K` stops at 10^K, `--min-exp=K` starts there.
use mapless_core::optimum3::optimum3;
use mapless_core::*;
use std::time::Instant;

#[path = "common/grid3.rs"]
mod grid3;
use grid3::grid_cuboids;

fn grid_scene(n: usize, seed: u64, point: bool) -> Scene {
    let (obs, side, k) = grid_cuboids(n, seed);
    let h = side / 2.0;
    // the start in front of the first cuboid of the middle row, at its yz centre (blocked)
    let mid = (k / 2) * k + (k / 2) * k * k;
    let (sy, sz) = match &obs[mid.min(n - 1)].shape {
        Shape::Box { min, max } => ((min[1] + max[1]) / 2.0, (min[2] + max[2]) / 2.0),
        _ => (h, h),
    };
    let target = if point {
        serde_json::json!({"kind": "point", "at": [side + 1.0, h, h]})
    } else {
        serde_json::json!({"kind": "wall", "point": [side + 1.0, 0.0, 0.0], "normal": [1.0, 0.0, 0.0]})
    };
    let j = serde_json::json!({
        "format": "mapless/scene@1", "dim": 3, "start": [-1.0, sy, sz], "target": target, "obstacles": []
    });
    let mut s = Scene::from_value(&j).unwrap();
    s.obstacles = obs;
    s
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max_exp: u32 = args.iter().find_map(|a| a.strip_prefix("--max-exp=").and_then(|v| v.parse().ok())).unwrap_or(5);
    let min_exp: u32 = args.iter().find_map(|a| a.strip_prefix("--min-exp=").and_then(|v| v.parse().ok())).unwrap_or(2);
    println!("| N | target | lower | upper | gap | rounds | cells | seconds |");
    println!("|---:|---|---:|---:|---:|---:|---:|---:|");
    for e in min_exp..=max_exp {
        let n = 10usize.pow(e);
        for point in [false, true] {
            let scene = grid_scene(n, 42, point);
            let t0 = Instant::now();
            let o = optimum3(&scene).unwrap();
            let dt = t0.elapsed().as_secs_f64();
            println!(
                "| {n} | {} | {:.4} | {:.4} | {:.3}% | {} | {} | {:.2} |",
                if point { "point" } else { "plane" },
                o.lower,
                o.upper,
                100.0 * o.gap(),
                o.stats.rounds,
                o.stats.cells,
                dt
            );
        }
    }
}
