//! Benchmark of the exact optimum on seeded random rectangles at 25% coverage
//! (`mapless_core::gen::random_rects`). A plain main (harness = false) that prints a
//! Markdown table:
//!
//!     cargo bench -p mapless-core --bench optimum            # N = 100, 400, 1000, 10^4, 10^5
//!     cargo bench -p mapless-core --bench optimum -- 1000    # chosen N only
//!
//! Times are wall-clock for `optimum(&scene)` alone (scene generation excluded), the
//! median over seeds 0..k (k = 5 up to N = 1000, 3 for 10^4, 1 for 10^5).

use mapless_core::gen::random_rects;
use mapless_core::optimum::{optimum, OptimumKind};
use std::time::Instant;

fn main() {
    let mut ns: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    if ns.is_empty() {
        ns = vec![100, 400, 1000, 10_000, 100_000];
    }
    println!("| N | seeds | median s | max s | d(S) seed 0 | path vertices seed 0 |");
    println!("|---:|---:|---:|---:|---:|---:|");
    for n in ns {
        let seeds: u64 = if n <= 1000 { 5 } else if n <= 10_000 { 3 } else { 1 };
        let mut times = vec![];
        let mut first = None;
        for seed in 0..seeds {
            let scene = random_rects(n, 0.25, seed);
            let t = Instant::now();
            let o = optimum(&scene).expect("optimum");
            times.push(t.elapsed().as_secs_f64());
            assert_eq!(o.kind, OptimumKind::Exact);
            if first.is_none() {
                first = Some((o.length, o.path.len()));
            }
        }
        times.sort_by(|a, b| a.total_cmp(b));
        let (len, nv) = first.unwrap();
        println!("| {n} | {seeds} | {:.4} | {:.4} | {len:.6} | {nv} |", times[times.len() / 2], times[times.len() - 1]);
    }
}
