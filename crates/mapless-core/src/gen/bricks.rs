//! The scene family `bricks` (what it is for: its `summary` in [`info`]).

use super::place::{build, common_params, rect, uniform, wall_or_point, Placer};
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
    // Count the bricks before placing any: a tiny brick_h would otherwise loop for ever.
    let columns = ((n - 0.5 - 1.0) / period).ceil().max(1.0);
    let rows = ((2.0 * height + bh) / bh).ceil();
    if !(columns * rows <= crate::limits::MAX_GENERATED_OBSTACLES as f64) {
        return Err(crate::error::Error::Config(format!(
            "about {:.3e} bricks ({columns} columns of {}), more than {} (MAX_GENERATED_OBSTACLES); use a larger brick_h or period",
            columns * rows,
            crate::limits::show(rows),
            crate::limits::MAX_GENERATED_OBSTACLES
        )));
    }
    let mut pl = Placer::for_n(n, free);
    let mut x = 1.0 + rng.gen_range(0.0..period.min(2.0));
    let mut col = 0;
    while x + bw <= n - 0.5 && !pl.exceeded() {
        let off = if col % 2 == 0 { 0.0 } else { bh / 2.0 } + uniform(rng, 0.0, bh / 4.0);
        let mut y = -height - off;
        while y < height && !pl.exceeded() {
            let b = rect(x, y, x + bw, y + bh);
            pl.try_push(b, 0.0);
            y += bh;
        }
        x += period;
        col += 1;
    }
    build(name, p2(0.0, 0.0), target, None, &pl)
}
