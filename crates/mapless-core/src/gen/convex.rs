//! What the §6 families share: rotated rectangles and convex polygons placed without overlap in
//! a room, each containing a disc of unit diameter (§6: "a unit circle can be inscribed in
//! each obstacle"; the project's unit disc is of unit diameter, `Obstacle::holds_unit_disc`).
//!
//! Exactness: a rotated rectangle is `c + α·u + β·v` with u = (p, q), v = (−q, p) for small
//! integers p, q (|p|, |q| ≤ 16) and α, β, c on the 1/64 grid, so every vertex is an exact
//! binary number and the edges are exactly perpendicular: a strategy can recognise a rectangle
//! by exact dot products, and its angle is atan2(q, p). Polygon vertices are on the 1/64 grid;
//! convexity is checked exactly (`geom::orient`) after snapping.
//!
//! Placement: candidates from an R-tree of bounding boxes, then a separating-axis test with a
//! gap of 1/64 (so touching never happens and rounding in the test cannot matter); the scene's
//! own validation checks the interiors exactly afterwards.

use super::place::q;
use crate::error::{Error, Result};
use crate::geom::{orient, p2, Aabb, IndexedBox, Orientation, P2};
use crate::limits::{MAX_GENERATED_OBSTACLES, MAX_PLACEMENT_ATTEMPTS};
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;
use std::f64::consts::PI;

/// Which angles a family's obstacles take (the angle of a rectangle is that of its longest
/// edge, §6.1; of a convex polygon, that of a longest diagonal, §6.2), in [0, π).
#[derive(Clone, Copy, Debug)]
pub(super) enum Angles {
    /// [0, π/2] (§6.1's room algorithm).
    Quarter,
    /// [0, π) without the open range (d1, d2) (Theorem 6.3).
    Excluding(f64, f64),
    /// [0, π) (Theorem 6.4).
    Any,
}

impl Angles {
    fn allows(self, a: f64) -> bool {
        match self {
            Angles::Quarter => (0.0..=PI / 2.0).contains(&a),
            Angles::Excluding(d1, d2) => !(a > d1 && a < d2),
            Angles::Any => true,
        }
    }
    fn draw(self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Angles::Quarter => rng.gen_range(0.0..=PI / 2.0),
            Angles::Excluding(d1, d2) => {
                let keep = PI - (d2 - d1);
                let u = rng.gen_range(0.0..keep);
                if u <= d1 {
                    u
                } else {
                    u + (d2 - d1)
                }
            }
            Angles::Any => rng.gen_range(0.0..PI),
        }
    }
}

/// The parameters of the §6 families: density and sizes as for the rectangle families.
pub(super) fn params() -> Vec<ParamSpec> {
    vec![
        ParamSpec::float("density", 0.3, Some(0.0), Some(0.8), "fraction of the room the obstacles try to cover"),
        ParamSpec::float("size_max", 0.0, Some(0.0), None, "largest long side (0: max(4, n/4))"),
        ParamSpec::float("aspect_max", 8.0, Some(1.0), None, "largest aspect ratio (log-uniform in [1, aspect_max])"),
    ]
}

/// The angle in [0, π) of the direction d (a line's angle: d and −d give the same).
pub fn line_angle(d: P2) -> f64 {
    let mut a = d.y.atan2(d.x);
    if a < 0.0 {
        a += PI;
    }
    if a >= PI {
        a -= PI;
    }
    a
}

struct Placer {
    polys: Vec<Vec<P2>>,
    tree: rstar::RTree<IndexedBox>,
    keep_free: Vec<P2>,
    attempts: usize,
}

impl Placer {
    fn try_push(&mut self, v: Vec<P2>) -> Result<bool> {
        self.attempts += 1;
        if self.attempts > MAX_PLACEMENT_ATTEMPTS {
            return Err(Error::Config(format!("gave up after {MAX_PLACEMENT_ATTEMPTS} placement attempts (the limit)")));
        }
        if self.polys.len() >= MAX_GENERATED_OBSTACLES {
            return Err(Error::Config(format!("more than {MAX_GENERATED_OBSTACLES} obstacles (the limit)")));
        }
        if !v.iter().all(|p| p.is_finite()) {
            return Err(Error::Config("an obstacle's coordinates overflow; the parameters are too large".into()));
        }
        let b = Aabb::of_points(&v);
        let gap = 1.0 / 64.0;
        for &k in &self.keep_free {
            if k.x >= b.min.x - 0.25 && k.x <= b.max.x + 0.25 && k.y >= b.min.y - 0.25 && k.y <= b.max.y + 0.25 {
                return Ok(false);
            }
        }
        let grown = Aabb::new(p2(b.min.x - gap, b.min.y - gap), p2(b.max.x + gap, b.max.y + gap));
        if self.tree.locate_in_envelope_intersecting(&grown.to_rstar()).any(|e| !separated(&self.polys[e.idx], &v, gap)) {
            return Ok(false);
        }
        self.tree.insert(IndexedBox::new(self.polys.len(), &b));
        self.polys.push(v);
        Ok(true)
    }
}

/// Separating-axis test for two convex polygons: some edge normal separates them by more than
/// `gap` (a conservative test: false means "maybe overlapping").
fn separated(a: &[P2], b: &[P2], gap: f64) -> bool {
    for (poly, other) in [(a, b), (b, a)] {
        for k in 0..poly.len() {
            let e = poly[(k + 1) % poly.len()].sub(poly[k]);
            let nrm = p2(e.y, -e.x).unit(); // outward for a counter-clockwise polygon
            let ref_ = nrm.dot(poly[k]);
            let max_self = poly.iter().map(|p| nrm.dot(*p)).fold(f64::MIN, f64::max);
            let min_other = other.iter().map(|p| nrm.dot(*p)).fold(f64::MAX, f64::min);
            if min_other - max_self.max(ref_) > gap {
                return true;
            }
        }
    }
    false
}

/// A rotated rectangle of long side ≈ `long`, short side ≈ `short` (≥ 1), centred near c,
/// angled near `angle` (its long edge), exact (see the module doc). None if the snapped
/// rectangle's angle left the allowed set or a side fell below 1.
fn rotated_rect(c: P2, long: f64, short: f64, angle: f64, angles: Angles) -> Option<Vec<P2>> {
    let (pp, qq) = ((16.0 * angle.cos()).round(), (16.0 * angle.sin()).round());
    if pp == 0.0 && qq == 0.0 {
        return None;
    }
    let h = (pp * pp + qq * qq).sqrt();
    let u = p2(pp, qq);
    let v = p2(-qq, pp);
    let a = q(long / (2.0 * h)).max(1.0 / 64.0);
    let b = q(short / (2.0 * h)).max(1.0 / 64.0);
    // Sides 2a·h and 2b·h: the long one is along u, both at least 1.
    if 2.0 * b * h < 1.0 || b > a {
        return None;
    }
    if !angles.allows(line_angle(u)) {
        return None;
    }
    let c = p2(q(c.x), q(c.y));
    let corner = |s: f64, t: f64| c.add(u.scale(s * a)).add(v.scale(t * b));
    // Counter-clockwise: u then v is a positive turn.
    Some(vec![corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)])
}

/// A convex polygon with 3–8 vertices on an ellipse of semi-axes (r·aspect, r) turned by a
/// random angle, snapped to the 1/64 grid, with a disc of diameter 1 at its centre (every edge
/// line at least 0.55 from it) and a longest diagonal in the allowed set (mirrored about the
/// vertical through c when it is not: the mirror maps the angle a to π − a). None if it fails.
fn convex_polygon(rng: &mut ChaCha8Rng, c: P2, r: f64, aspect: f64, angles: Angles) -> Option<Vec<P2>> {
    let k = rng.gen_range(3..=8usize);
    let turn = rng.gen_range(0.0..PI);
    // Angles with gaps at most 2π/3 (so the centre is well inside).
    let mut ts: Vec<f64> = (0..k).map(|i| (i as f64 + rng.gen_range(0.2..0.8)) * 2.0 * PI / k as f64).collect();
    ts.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let c = p2(q(c.x), q(c.y));
    let mut v: Vec<P2> = ts
        .iter()
        .map(|&t| {
            let (x, y) = (r * aspect * t.cos(), r * t.sin());
            p2(q(c.x + x * turn.cos() - y * turn.sin()), q(c.y + x * turn.sin() + y * turn.cos()))
        })
        .collect();
    v.dedup();
    if v.len() < 3 || v.first() == v.last() {
        return None;
    }
    let n = v.len();
    for i in 0..n {
        if orient(v[i], v[(i + 1) % n], v[(i + 2) % n]) != Orientation::Ccw {
            return None;
        }
        let e = v[(i + 1) % n].sub(v[i]);
        if e.cross(c.sub(v[i])) / e.norm() < 0.55 {
            return None;
        }
    }
    let a = longest_diagonal_angle(&v);
    let ok = |v: &[P2], a: f64| match angles {
        Angles::Quarter => crate::sensor::outline_axis(v).in_quarter(),
        _ => angles.allows(a),
    };
    if !ok(&v, a) {
        let m: Vec<P2> = v.iter().rev().map(|p| p2(2.0 * c.x - p.x, p.y)).collect();
        if ok(&m, longest_diagonal_angle(&m)) {
            return Some(m);
        }
        return None;
    }
    Some(v)
}

/// The angle of the polygon's axis (a longest diagonal, §6.2), by the one definition the
/// strategies and the preconditions read ([`crate::sensor::outline_axis`]).
fn longest_diagonal_angle(v: &[P2]) -> f64 {
    crate::sensor::outline_axis(v).angle()
}

/// What a §6 family fills its room with.
#[derive(Clone, Copy, Debug)]
pub(super) enum Kind {
    Rects,
    Polygons,
}

/// The room [0, 2n]², s = (0, 0), t = (n, n) (§3), filled with obstacles of `kind` angled in
/// `angles`, none touching the walls or each other, none within 1/4 of s or t.
pub(super) fn room(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String, kind: Kind, angles: Angles) -> Result<Scene> {
    let n = q(n);
    let side = 2.0 * n;
    let s = p2(0.0, 0.0);
    let t = p2(n, n);
    let mut pl = Placer { polys: vec![], tree: rstar::RTree::new(), keep_free: vec![s, t], attempts: 0 };
    let smax = {
        let v = p.f64("size_max");
        if v > 0.0 { v } else { (n / 4.0).max(4.0) }
    };
    let amax = p.f64("aspect_max").max(1.0);
    let target_area = p.f64("density") * side * side;
    let (lo, hi) = (0.5, side - 0.5);
    let mut covered = 0.0;
    let mut tries = 0;
    while covered < target_area && tries < 20_000 {
        tries += 1;
        let long = rng.gen_range(1.0..=smax.max(1.0));
        let aspect = rng.gen_range(0.0..=amax.ln()).exp();
        let short = (long / aspect).max(1.0).min(long);
        let c = p2(rng.gen_range(lo..hi), rng.gen_range(lo..hi));
        let angle = angles.draw(rng);
        let v = match kind {
            Kind::Rects => rotated_rect(c, long, short, angle, angles),
            Kind::Polygons => convex_polygon(rng, c, (short / 2.0).max(1.5), (long / short).max(1.0), angles),
        };
        let v = match v {
            Some(v) => v,
            None => continue,
        };
        let b = Aabb::of_points(&v);
        if b.min.x < lo || b.min.y < lo || b.max.x > hi || b.max.y > hi {
            continue;
        }
        if pl.try_push(v.clone())? {
            covered += crate::geom::signed_area_2(&v).abs() / 2.0;
        }
    }
    let scene = Scene {
        name,
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: Some((vec![0.0, 0.0], vec![side, side])),
        obstacles: pl.polys.into_iter().map(|v| Obstacle::new(Shape::Polygon { vertices: v, reversed: false })).collect(),
        touching: Touching::Squeeze,
        extra: Map::new(),
    };
    scene.validate()?;
    Ok(scene)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn rotated_rects_are_exact_rectangles_in_range() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut made = 0;
        for _ in 0..2000 {
            let a = Angles::Quarter.draw(&mut rng);
            if let Some(v) = rotated_rect(p2(10.3, 7.1), rng.gen_range(1.0..20.0), 1.0 + rng.gen_range(0.0..3.0), a, Angles::Quarter) {
                made += 1;
                for k in 0..4 {
                    let e0 = v[(k + 1) % 4].sub(v[k]);
                    let e1 = v[(k + 2) % 4].sub(v[(k + 1) % 4]);
                    assert_eq!(e0.dot(e1), 0.0, "not exactly perpendicular: {v:?}");
                    assert!(e0.norm() >= 1.0);
                }
                let long = if v[1].dist(v[0]) >= v[2].dist(v[1]) { v[1].sub(v[0]) } else { v[2].sub(v[1]) };
                assert!((0.0..=PI / 2.0).contains(&line_angle(long)), "{v:?}");
                assert!(crate::geom::signed_area_2(&v) > 0.0);
            }
        }
        assert!(made > 1000);
    }

    #[test]
    fn excluded_range_is_kept_empty() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let ang = Angles::Excluding(PI / 5.0, PI / 4.0);
        for _ in 0..5000 {
            let a = ang.draw(&mut rng);
            assert!(!(a > PI / 5.0 && a < PI / 4.0));
        }
    }
}
