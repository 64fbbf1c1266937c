//! Write the seeded random-rectangle benchmark scenes as scene files.
//!
//!     cargo run --release -p mapless-core --example dump_scenes -- OUTDIR N [N ...]
//!
//! Writes OUTDIR/rects-N-s{seed}.json for seeds 0..3 (coverage 25%).

use mapless_core::gen::random_rects;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = std::path::PathBuf::from(&args[0]);
    std::fs::create_dir_all(&dir).unwrap();
    let seeds: u64 = std::env::var("SEEDS").ok().and_then(|s| s.parse().ok()).unwrap_or(3);
    for a in &args[1..] {
        let n: usize = a.parse().expect("N");
        for seed in 0..seeds {
            let s = random_rects(n, 0.25, seed);
            let p = dir.join(format!("rects-{n}-s{seed}.json"));
            std::fs::write(&p, s.to_json()).unwrap();
            println!("{}", p.display());
        }
    }
}
