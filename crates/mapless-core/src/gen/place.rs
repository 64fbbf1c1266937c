//! What the families share: placing non-overlapping rectangles on the 1/64 grid, scattering
//! random ones over an area, the rectangle families' parameters, and building the validated
//! scene.

use crate::error::Result;
use crate::geom::{p2, Aabb, P2};
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;

const TARGETS: &[&str] = &["wall", "point"];

/// The `target` parameter of the static hard cases.
pub(super) fn common_params(default_target: &'static str) -> Vec<ParamSpec> {
    vec![ParamSpec::choice("target", TARGETS, default_target, "wall: x = n; point: (n, 0)")]
}

/// The parameters of [`scatter`] (the random-rectangle families), with their default density.
pub(super) fn rect_params(density: f64) -> Vec<ParamSpec> {
    vec![
        ParamSpec::float("density", density, Some(0.0), Some(0.9), "fraction of the area the rectangles try to cover"),
        ParamSpec::float("size_min", 1.0, Some(1.0), None, "smallest side"),
        ParamSpec::float("size_max", 0.0, Some(0.0), None, "largest long side (0: max(4, n/4))"),
        ParamSpec::float("aspect_max", 8.0, Some(1.0), None, "largest aspect ratio (log-uniform in [1, aspect_max])"),
        ParamSpec::float("tall", 0.5, Some(0.0), Some(1.0), "probability that a rectangle is taller than wide"),
    ]
}

/// Rectangles placed so far, with an overlap test.
pub(super) struct Placer {
    pub(super) rects: Vec<Aabb>,
    keep_free: Vec<P2>,
    /// Cell size of the bucket grid.
    cell: f64,
    grid: std::collections::HashMap<(i64, i64), Vec<usize>>,
}

impl Placer {
    fn new(cell: f64, keep_free: Vec<P2>) -> Placer {
        Placer { rects: vec![], keep_free, cell: cell.max(1.0), grid: Default::default() }
    }
    /// The placer every family uses: bucket cells of n/8 (at least 2).
    pub(super) fn for_n(n: f64, keep_free: Vec<P2>) -> Placer {
        Placer::new((n / 8.0).max(2.0), keep_free)
    }
    fn cells(&self, b: &Aabb) -> impl Iterator<Item = (i64, i64)> {
        let c = self.cell;
        let (x0, x1) = ((b.min.x / c).floor() as i64, (b.max.x / c).floor() as i64);
        let (y0, y1) = ((b.min.y / c).floor() as i64, (b.max.y / c).floor() as i64);
        (x0..=x1).flat_map(move |i| (y0..=y1).map(move |j| (i, j)))
    }
    /// Interiors disjoint from every placed rectangle (touching allowed) and no kept-free point
    /// within `margin` of the rectangle.
    fn fits(&self, b: &Aabb, margin: f64) -> bool {
        for q in &self.keep_free {
            if q.x >= b.min.x - margin && q.x <= b.max.x + margin && q.y >= b.min.y - margin && q.y <= b.max.y + margin {
                return false;
            }
        }
        let cells: Vec<(i64, i64)> = self.cells(b).collect();
        if cells.len() > 200_000 {
            return self.rects.iter().all(|r| !overlap(r, b));
        }
        for c in cells {
            if let Some(v) = self.grid.get(&c) {
                if v.iter().any(|&i| overlap(&self.rects[i], b)) {
                    return false;
                }
            }
        }
        true
    }
    fn push(&mut self, b: Aabb) {
        let i = self.rects.len();
        let cells: Vec<(i64, i64)> = self.cells(&b).collect();
        for c in cells {
            self.grid.entry(c).or_default().push(i);
        }
        self.rects.push(b);
    }
    pub(super) fn try_push(&mut self, b: Aabb, margin: f64) -> bool {
        if self.fits(&b, margin) {
            self.push(b);
            true
        } else {
            false
        }
    }
}

fn overlap(a: &Aabb, b: &Aabb) -> bool {
    a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y
}

/// Coordinates are multiples of 1/64 (exact in binary), so that sides of at least 1 stay at
/// least 1 after subtraction and alignments (shared lines, touching) actually occur.
pub(super) fn q(v: f64) -> f64 {
    (v * 64.0).round() / 64.0
}

/// A rectangle from two corners, snapped to the 1/64 grid, each side at least 1.
pub(super) fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Aabb {
    let (ax, bx) = (q(x0.min(x1)), q(x0.max(x1)));
    let (ay, by) = (q(y0.min(y1)), q(y0.max(y1)));
    Aabb::new(p2(ax, ay), p2(bx.max(ax + 1.0), by.max(ay + 1.0)))
}

/// A random side pair (w, h) from the size and aspect distributions.
fn random_size(rng: &mut ChaCha8Rng, smin: f64, smax: f64, amax: f64, tall: f64) -> (f64, f64) {
    let long = rng.gen_range(smin..=smax.max(smin));
    let aspect = (rng.gen_range(0.0..=amax.max(1.0).ln())).exp();
    let short = (long / aspect).max(smin).min(long);
    if rng.gen_bool(tall.clamp(0.0, 1.0)) {
        (short, long)
    } else {
        (long, short)
    }
}

pub(super) fn scatter(rng: &mut ChaCha8Rng, pl: &mut Placer, area: Aabb, p: &Params, n: f64, margin: f64) {
    let density = p.f64("density");
    let smin = p.f64("size_min").max(1.0);
    let smax = {
        let v = p.f64("size_max");
        if v > 0.0 { v } else { (n / 4.0).max(4.0) }
    }
    .max(smin);
    let amax = p.f64("aspect_max").max(1.0);
    let tall = p.f64("tall");
    let target_area = density * area.width() * area.height();
    let mut covered = 0.0;
    let mut tries = 0;
    while covered < target_area && tries < 20_000 {
        tries += 1;
        let (w, h) = random_size(rng, smin, smax, amax, tall);
        if w > area.width() || h > area.height() {
            continue;
        }
        let x = rng.gen_range(area.min.x..=area.max.x - w);
        let y = rng.gen_range(area.min.y..=area.max.y - h);
        let b = rect(x, y, x + w, y + h);
        if pl.try_push(b, margin) {
            covered += w * h;
        }
    }
}

pub(super) fn build(name: String, start: P2, target: Target, bounds: Option<Aabb>, rects: &[Aabb]) -> Result<Scene> {
    let scene = Scene {
        name,
        dim: 2,
        start: vec![start.x, start.y],
        target,
        bounds: bounds.map(|b| (vec![b.min.x, b.min.y], vec![b.max.x, b.max.y])),
        obstacles: rects.iter().map(|b| Obstacle::new(Shape::Rect { min: b.min, max: b.max })).collect(),
        touching: Touching::Squeeze,
        extra: Map::new(),
    };
    scene.validate()?;
    Ok(scene)
}

pub(super) fn wall_or_point(p: &Params, n: f64) -> (Target, Vec<P2>) {
    if p.str("target") == "point" {
        (Target::Point(vec![n, 0.0]), vec![p2(0.0, 0.0), p2(n, 0.0)])
    } else {
        (Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] }, vec![p2(0.0, 0.0)])
    }
}
