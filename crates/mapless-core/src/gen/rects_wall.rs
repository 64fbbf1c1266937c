//! The scene family `rects-wall` (what it is for: its `summary` in [`info`]).

use super::place::{build, Placer, rect, rect_params, scatter};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let mut params = rect_params(0.25);
    params.push(ParamSpec::float("span", 2.0, Some(0.1), None, "obstacles cover y in [−span·n, span·n]"));
    params.push(ParamSpec::float(
        "angle",
        0.0,
        Some(-360.0),
        Some(360.0),
        "direction of the wall's normal in degrees (0: the wall x = n; others tilt it, Theorem 2.4)",
    ));
    FamilyInfo { name: "rects-wall", summary: "random oriented rectangles between the start and a wall at x = n (§2)", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let span = p.f64("span") * n;
    let angle = p.f64("angle");
    let mut pl = Placer::for_n(n, vec![p2(0.0, 0.0)]);
    if angle == 0.0 {
        scatter(rng, &mut pl, rect(0.5, -span, n - 0.5, span), p, n, 0.25);
        let wall = Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] };
        return build(name, p2(0.0, 0.0), wall, None, &pl);
    }
    // A tilted wall through n·u, normal u: obstacles in a box around s and the foot,
    // kept on the start's side of the wall.
    let a = angle.to_radians();
    let u = p2(a.cos(), a.sin());
    let foot = u.scale(n);
    let lo = p2(foot.x.min(0.0) - span / 2.0, foot.y.min(0.0) - span / 2.0);
    let hi = p2(foot.x.max(0.0) + span / 2.0, foot.y.max(0.0) + span / 2.0);
    scatter(rng, &mut pl, Aabb::new(lo, hi), p, n, 0.25);
    pl.rects.retain(|r| r.corners().iter().all(|c| c.x * u.x + c.y * u.y < n - 0.5));
    let wall = Target::Wall { point: vec![foot.x, foot.y], normal: vec![u.x, u.y] };
    build(name, p2(0.0, 0.0), wall, None, &pl)
}
