//! The scene family `bricks` (what it is for: its `summary` in [`info`]).

use super::place::{build, common_params, Placer, rect, wall_or_point};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::p2;
use crate::params::{ParamSpec, Params};
use crate::scene::Scene;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let mut params = common_params("wall");
    params.extend([
        ParamSpec::float("brick_w", 1.0, Some(1.0), None, "brick width (x)"),
        ParamSpec::float("brick_h", 0.0, Some(0.0), None, "brick height (0: √n)"),
        ParamSpec::float("period", 3.0, Some(1.0), None, "distance between columns"),
    ]);
    FamilyInfo { name: "bricks", summary: "columns of touching bricks (the robot squeezes through the joints), staggered", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let sq = n.sqrt();
    let (target, free) = wall_or_point(p, n);
    let bw = p.f64("brick_w").max(1.0);
    let bh = {
        let v = p.f64("brick_h");
        if v > 0.0 { v } else { sq.max(1.0) }
    };
    let period = p.f64("period").max(bw);
    let height = 2.0 * n;
    let mut pl = Placer::for_n(n, free);
    let mut x = 1.0 + rng.gen_range(0.0..period.min(2.0));
    let mut col = 0;
    while x + bw <= n - 0.5 {
        let off = if col % 2 == 0 { 0.0 } else { bh / 2.0 } + rng.gen_range(0.0..bh / 4.0);
        let mut y = -height - off;
        while y < height {
            let b = rect(x, y, x + bw, y + bh);
            pl.try_push(b, 0.0);
            y += bh;
        }
        x += period;
        col += 1;
    }
    build(name, p2(0.0, 0.0), target, None, &pl.rects)
}
