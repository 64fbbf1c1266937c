//! The scene family `column-walls`: random column scenes for §8 (Theorem 8.1's scenes in the
//! paper's "obstacles 1–2 wide with their left walls at even x" form): a wall at x = n and, at
//! each even x = 2, 4, … short of it, with probability `density`, a column of up to
//! `per_column` rectangles [x, x + 1] × [y, y + h], y and h integers, y uniform in
//! [−span·n/2, span·n/2), h uniform in 1..=max(1, round(height·√n)); rectangles of one column
//! never overlap (touching allowed). Every gap (2c + 1, 2c + 2) is free, so a robot there sees
//! the whole next column.

use super::place::{build, Placer};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "column-walls",
        summary: "random column scenes for §8: unit-wide rectangles with integral corners, left walls at even x, a wall at x = n",
        params: vec![
            ParamSpec::float("density", 0.8, Some(0.0), Some(1.0), "probability that an even x holds a column"),
            ParamSpec::int("per_column", 3, Some(1.0), Some(1000.0), "at most this many rectangles per column"),
            ParamSpec::float("height", 2.0, Some(0.0), Some(1e6), "rectangle heights up to round(height·√n)"),
            ParamSpec::float("span", 1.0, Some(0.0), Some(1e6), "rectangles start in y ∈ [−span·n/2, span·n/2)"),
        ],
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let hmax = ((p.f64("height") * n.sqrt()).round() as i64).max(1);
    let half = ((p.f64("span") * n / 2.0).round() as i64).max(1);
    let per = p.i64("per_column");
    let mut pl = Placer::for_n(n, vec![p2(0.0, 0.0)]);
    let mut x = 2.0;
    while x + 1.0 < n && !pl.exceeded() {
        if rng.gen_bool(p.f64("density")) {
            for _ in 0..rng.gen_range(1..=per) {
                let y = rng.gen_range(-half..half) as f64;
                let h = rng.gen_range(1..=hmax) as f64;
                pl.try_push(Aabb::new(p2(x, y), p2(x + 1.0, y + h)), 0.0);
            }
        }
        x += 2.0;
    }
    build(name, p2(0.0, 0.0), Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] }, None, &pl)
}
