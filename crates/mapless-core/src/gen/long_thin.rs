//! The scene family `long-thin` (what it is for: its `summary` in [`info`]).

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
    params.push(ParamSpec::float("count", 0.0, Some(0.0), None, "number of walls (0: n/4)"));
    FamilyInfo { name: "long-thin", summary: "long walls 1 wide (length n/4..n), random positions, mostly vertical", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let (target, free) = wall_or_point(p, n);
    let count = {
        let v = p.f64("count");
        let c = if v > 0.0 { v.ceil() } else { (n / 4.0).ceil() };
        if c > crate::limits::MAX_GENERATED_OBSTACLES as f64 {
            return Err(crate::error::Error::Config(format!(
                "parameter count: {} walls is more than {} (MAX_GENERATED_OBSTACLES)",
                crate::limits::show(v),
                crate::limits::MAX_GENERATED_OBSTACLES
            )));
        }
        c as usize
    };
    let mut pl = Placer::for_n(n, free);
    let mut placed = 0;
    let mut tries = 0;
    while placed < count && tries < 50 * count + 100 && !pl.exceeded() {
        tries += 1;
        let len = rng.gen_range(n / 4.0..=n).max(1.0);
        let vertical = rng.gen_bool(0.8);
        let (w, h) = if vertical { (1.0, len) } else { (len, 1.0) };
        let x = rng.gen_range(0.5..(n - 0.5 - w).max(0.6));
        let y = uniform(rng, -n, n) - h / 2.0;
        if pl.try_push(rect(x, y, x + w, y + h), 0.25) {
            placed += 1;
        }
    }
    build(name, p2(0.0, 0.0), target, None, &pl)
}
