//! The scene family `lopsided` (what it is for: its `summary` in [`info`]).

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
    params.push(ParamSpec::float("ratio", 10.0, Some(1.0), None, "long side / short side of each wall"));
    FamilyInfo { name: "lopsided", summary: "walls far longer on one side of the robot's line than the other", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let sq = n.sqrt();
    let (target, free) = wall_or_point(p, n);
    let ratio = p.f64("ratio").max(1.0);
    let mut pl = Placer::for_n(n, free);
    let mut x = 1.0 + rng.gen_range(0.0..2.0);
    while x + 1.0 <= n - 0.5 && !pl.exceeded() {
        let short = rng.gen_range(1.0..(sq + 1.0));
        let long = short * ratio + rng.gen_range(0.0..n);
        let north_long = rng.gen_bool(0.5);
        let (lo, hi) = if north_long { (-short, long) } else { (-long, short) };
        let w = rng.gen_range(1.0..2.0);
        pl.try_push(rect(x, lo, x + w, hi), 0.25);
        x += w + rng.gen_range(1.0..(sq + 1.0));
    }
    build(name, p2(0.0, 0.0), target, None, &pl)
}
