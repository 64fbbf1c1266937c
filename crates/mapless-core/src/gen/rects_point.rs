//! The scene family `rects-point` (what it is for: its `summary` in [`info`]).

use super::place::{build, Placer, rect_params, scatter};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let mut params = rect_params(0.25);
    params.push(ParamSpec::choice("direction", &["random", "ne", "e"], "random", "where t lies from s (at distance n)"));
    FamilyInfo { name: "rects-point", summary: "random oriented rectangles around s and a point t at distance n (§4)", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let phi = match p.str("direction") {
        "ne" => std::f64::consts::FRAC_PI_4,
        "e" => 0.0,
        _ => rng.gen_range(0.0..std::f64::consts::TAU),
    };
    let t = p2(n * phi.cos(), n * phi.sin());
    let s = p2(0.0, 0.0);
    let lo = p2(s.x.min(t.x) - n / 2.0, s.y.min(t.y) - n / 2.0);
    let hi = p2(s.x.max(t.x) + n / 2.0, s.y.max(t.y) + n / 2.0);
    let mut pl = Placer::for_n(n, vec![s, t]);
    scatter(rng, &mut pl, Aabb::new(lo, hi), p, n, 0.25);
    build(name, s, Target::Point(vec![t.x, t.y]), None, &pl)
}
