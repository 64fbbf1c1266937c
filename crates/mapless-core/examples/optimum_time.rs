//! Time mapless's exact optimum on scene files, or on the seeded random-rectangle scenes.
//!
//!     cargo run --release -p mapless-core --example optimum_time -- SCENE.json [...]
//!     cargo run --release -p mapless-core --example optimum_time -- --random N [SEED]
//!     (--bounds first: force bounds mode, exact_limit = 0)
//!
//! Prints one JSON object per scene: name, obstacles, seconds, optimum, kind, path.

use mapless_core::gen::random_rects;
use mapless_core::optimum::{optimum_with, OptimumOptions};
use mapless_core::Scene;
use std::time::Instant;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut opts = OptimumOptions::default();
    if args.first().map(|s| s.as_str()) == Some("--bounds") {
        args.remove(0);
        opts.exact_limit = 0;
    }
    let mut scenes = vec![];
    if args.first().map(|s| s.as_str()) == Some("--random") {
        let n: usize = args[1].parse().expect("N");
        let seed: u64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0);
        scenes.push(random_rects(n, 0.25, seed));
    } else {
        for a in &args {
            let text = std::fs::read_to_string(a).unwrap_or_else(|e| panic!("{a}: {e}"));
            scenes.push(Scene::from_json(&text).unwrap_or_else(|e| panic!("{a}: {e}")));
        }
    }
    for s in scenes {
        let t = Instant::now();
        let o = optimum_with(&s, &opts).expect("optimum");
        let secs = t.elapsed().as_secs_f64();
        let mut v = o.to_value();
        v["name"] = serde_json::json!(s.name);
        v["obstacles"] = serde_json::json!(s.obstacles.len());
        v["seconds"] = serde_json::json!(secs);
        println!("{}", serde_json::to_string(&v).unwrap());
    }
}
