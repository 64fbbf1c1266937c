//! The scene family `cup-comb` (§9, non-convex traps): a comb of U-shaped cups along the line
//! from s to t, each opening towards s so that the straight line enters it. Greedy (head for t,
//! slide along what blocks) walks into the first cup's bottom and cannot leave it; Bug2 enters
//! every cup on its m-line and follows each one's inside and outside before it leaves the
//! m-line past it.

use super::FamilyInfo;
use crate::error::Result;
use crate::geom::p2;
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;

pub fn info() -> FamilyInfo {
    let params = vec![
        ParamSpec::float("depth", 0.6, Some(0.1), Some(0.9), "each cup's depth as a share of its slot along s→t"),
        ParamSpec::float("height", 0.25, Some(0.05), Some(2.0), "a cup's mouth is up to height·n tall (at least 4)"),
    ];
    FamilyInfo {
        name: "cup-comb",
        summary: "a comb of U-shaped cups (8-vertex non-convex polygons) along s→t, each opening towards s and entered by \
                  the straight line: traps for greedy and Bug2 (§9)",
        params,
        generate,
    }
}

/// A cup ⊐ open to the west: back wall x ∈ [x1 − 1, x1], arms y ∈ [y0, y0 + 1] and
/// [y1 − 1, y1] from x0 to x1.
pub fn cup(x0: f64, x1: f64, y0: f64, y1: f64) -> Obstacle {
    Obstacle::new(Shape::Polygon {
        vertices: vec![p2(x0, y0), p2(x1, y0), p2(x1, y1), p2(x0, y1), p2(x0, y1 - 1.0), p2(x1 - 1.0, y1 - 1.0), p2(x1 - 1.0, y0 + 1.0), p2(x0, y0 + 1.0)],
        reversed: false,
    })
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let (s, t) = (p2(0.0, 0.0), p2(n, 0.0));
    // Slots of length 6 … 12 between x = 2 and x = n − 2, one cup in each.
    let mut cups = vec![];
    let mut x = 2.0;
    let hmax = (p.f64("height") * n).max(4.0);
    while x + 6.0 <= n - 2.0 {
        let slot = rng.gen_range(6.0..12.0f64).min(n - 2.0 - x).floor();
        let depth = (p.f64("depth") * slot).max(3.0).min(slot - 1.0).floor();
        let h = rng.gen_range(4.0..=hmax.max(4.0)).floor();
        // The mouth spans y = 0 strictly: the arms at least 1 away from the line.
        let below = rng.gen_range(1.0..=(h - 3.0).max(1.0)).floor();
        let (y0, y1) = (-below - 1.0, h - below - 1.0);
        cups.push(cup(x, x + depth, y0, y1.max(y0 + 4.0)));
        x += slot;
    }
    Ok(Scene {
        name,
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: None,
        obstacles: cups,
        touching: Touching::Squeeze,
        extra: Map::new(),
    })
}
