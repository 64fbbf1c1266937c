//! The scene family `rects-room` (what it is for: its `summary` in [`info`]).

use super::place::{build, Placer, q, rect, rect_params, scatter};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let mut params = rect_params(0.3);
    params.push(ParamSpec::choice("start", &["corner", "boundary", "inside"], "corner", "where s is"));
    params.push(ParamSpec::float("ratio", 1.0, Some(1.0), None, "rectangular room: [0, 2·ratio·n] × [0, 2n], t = (ratio·n, n) (§3, r = N/n)"));
    FamilyInfo { name: "rects-room", summary: "random oriented rectangles in the room [0,2n]², s at a corner, t = (n, n) (§3)", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let rr = p.f64("ratio").max(1.0);
    let big = q(rr * n);
    let b = Aabb::new(p2(0.0, 0.0), p2(2.0 * big, 2.0 * n));
    let t = p2(big, n);
    let s = match p.str("start") {
        "boundary" => {
            let (w, h) = (2.0 * big, 2.0 * n);
            let u = rng.gen_range(0.0..2.0 * (w + h));
            if u < w {
                p2(u, 0.0)
            } else if u < w + h {
                p2(w, u - w)
            } else if u < 2.0 * w + h {
                p2(2.0 * w + h - u, h)
            } else {
                p2(0.0, 2.0 * (w + h) - u)
            }
        }
        "inside" => p2(rng.gen_range(0.0..2.0 * big), rng.gen_range(0.0..2.0 * n)),
        _ => p2(0.0, 0.0),
    };
    let mut pl = Placer::for_n(n, vec![s, t]);
    // Obstacles do not touch the walls (§3).
    scatter(rng, &mut pl, rect(0.5, 0.5, 2.0 * big - 0.5, 2.0 * n - 0.5), p, n, 0.25);
    build(name, s, Target::Point(vec![t.x, t.y]), Some(b), &pl)
}
