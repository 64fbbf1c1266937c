//! What the families share: placing non-overlapping rectangles on the 1/64 grid, scattering
//! random ones over an area, the rectangle families' parameters, and building the validated
//! scene.

use crate::error::{Error, Result};
use crate::limits::{MAX_GENERATED_OBSTACLES, MAX_PLACEMENT_ATTEMPTS};
use crate::geom::{p2, Aabb, IndexedBox, P2};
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

/// Rectangles placed so far, with an overlap test through an R-tree of their boxes (the exact
/// interior test on the candidates it returns): O(log N) per placement, whatever the shapes
/// (a bucket grid of n/8 cells made staircase and room-comb quadratic: > 60 s at n = 10^5).
pub(super) struct Placer {
    pub(super) rects: Vec<Aabb>,
    keep_free: Vec<P2>,
    tree: rstar::RTree<IndexedBox>,
    attempts: usize,
    /// Set when a limit was reached: [`build`] then returns this error instead of a scene.
    exceeded: Option<String>,
}

impl Placer {
    /// The placer every family uses (`n` is kept for the families' call sites).
    pub(super) fn for_n(_n: f64, keep_free: Vec<P2>) -> Placer {
        Placer { rects: vec![], keep_free, tree: rstar::RTree::new(), attempts: 0, exceeded: None }
    }
    /// Interiors disjoint from every placed rectangle (touching allowed) and no kept-free point
    /// within `margin` of the rectangle.
    fn fits(&self, b: &Aabb, margin: f64) -> bool {
        for q in &self.keep_free {
            if q.x >= b.min.x - margin && q.x <= b.max.x + margin && q.y >= b.min.y - margin && q.y <= b.max.y + margin {
                return false;
            }
        }
        !self.tree.locate_in_envelope_intersecting(&b.to_rstar()).any(|e| overlap(&self.rects[e.idx], b))
    }
    fn push(&mut self, b: Aabb) {
        self.tree.insert(IndexedBox::new(self.rects.len(), &b));
        self.rects.push(b);
    }
    /// True once a limit was reached: the family's loops stop, [`build`] reports it.
    pub(super) fn exceeded(&self) -> bool {
        self.exceeded.is_some()
    }
    pub(super) fn try_push(&mut self, b: Aabb, margin: f64) -> bool {
        if self.exceeded.is_some() {
            return false;
        }
        self.attempts += 1;
        if self.attempts > MAX_PLACEMENT_ATTEMPTS {
            self.exceeded = Some(format!("gave up after {MAX_PLACEMENT_ATTEMPTS} placement attempts (the limit)"));
            return false;
        }
        if !(b.min.x.is_finite() && b.min.y.is_finite() && b.max.x.is_finite() && b.max.y.is_finite()) {
            self.exceeded = Some(format!(
                "a rectangle's coordinates overflow ({}, {})–({}, {}); the parameters are too large",
                b.min.x, b.min.y, b.max.x, b.max.y
            ));
            return false;
        }
        if self.rects.len() >= MAX_GENERATED_OBSTACLES {
            self.exceeded = Some(format!("more than {MAX_GENERATED_OBSTACLES} obstacles (the limit); use a smaller n or sparser parameters"));
            return false;
        }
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
    if !target_area.is_finite() {
        pl.exceeded = Some(format!(
            "the area to fill ({}, {})–({}, {}) overflows; the parameters are too large",
            area.min.x, area.min.y, area.max.x, area.max.y
        ));
        return;
    }
    let mut covered = 0.0;
    let mut tries = 0;
    // Attempts: 20,000, or 8 per rectangle placed once that is more (a fixed 20,000 capped a scene
    // at 20,000 rectangles whatever its size; scenes of up to 2,500 rectangles are as before).
    // MAX_PLACEMENT_ATTEMPTS in the placer bounds the whole.
    let start = pl.rects.len();
    while covered < target_area && tries < 20_000usize.max(8 * (pl.rects.len() - start)) && !pl.exceeded() {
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

/// The validated scene of the placed rectangles, or the error of a limit the placer reached.
pub(super) fn build(name: String, start: P2, target: Target, bounds: Option<Aabb>, pl: &Placer) -> Result<Scene> {
    if let Some(why) = &pl.exceeded {
        return Err(Error::Config(why.clone()));
    }
    let rects = &pl.rects;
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

/// Uniform in [lo, hi), or `lo` when that range is empty in floating point (hi ≤ lo, e.g.
/// `2 + 1e-300`) or too wide to sample: a parameter at an extreme never panics the sampler.
pub(super) fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    if hi > lo && (hi - lo).is_finite() {
        rng.gen_range(lo..hi)
    } else {
        lo
    }
}
