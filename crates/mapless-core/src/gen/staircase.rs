//! The scene family `staircase` (what it is for: its `summary` in [`info`]).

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
    params.push(ParamSpec::float("step", 0.0, Some(0.0), None, "how much further south each step reaches (0: √n)"));
    FamilyInfo { name: "staircase", summary: "thin walls each reaching a step further south than the last: Rule 3's worst case", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let sq = n.sqrt();
    let (target, free) = wall_or_point(p, n);
    let step = {
        let v = p.f64("step");
        if v > 0.0 { v } else { sq.max(1.0) }
    };
    let mut pl = Placer::for_n(n, free);
    let mut x = 1.0;
    let mut i = 0.0;
    let top = uniform(rng, 2.0, 2.0 + step);
    while x + 1.0 <= n - 0.5 && !pl.exceeded() {
        let south = -(i + 1.0) * step - uniform(rng, 0.0, step / 2.0);
        let b = rect(x, south, x + 1.0, top + i * 0.5);
        pl.try_push(b, 0.25);
        x += 2.0 + rng.gen_range(0.0..1.0);
        i += 1.0;
    }
    build(name, p2(0.0, 0.0), target, None, &pl)
}
