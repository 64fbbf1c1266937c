//! The scene family `rings6`: the rings of Theorem 6.1 (§6.1), the room scene with rotated
//! rectangles whose shortest path is at least πn^{3/2}/81.
//!
//! The construction, as the proof of Theorem 6.1 states it: ⌊n/27⌋ + 1 circles centred at t
//! with radii ⌊n/3⌋ + 1 + 9i, i = 0, …, ⌊n/27⌋; a regular ⌊√n⌋-gon inscribed in each, all
//! aligned (a vertex at angle 0), then every polygon with i even rotated by π/√n; each edge of
//! each polygon replaced by a rectangle of unit width in the radial direction. The room is the
//! one of `rects-room`: [0, 2n]², s = (0, 0), t = (n, n) (the outermost ring reaches
//! 2n/3 + 2 < n from t, so every ring is inside the room and away from its walls).
//!
//! **Choices the paper leaves open.**
//! - *Which side of the edge.* The rectangle lies on the outer side of its edge: its inner long
//!   side is the polygon's edge itself. Two consecutive rectangles then share exactly one point,
//!   the polygon's vertex, and their outer corners diverge by the exterior angle 2π/⌊√n⌋, so their
//!   interiors never overlap ("length very nearly the length of that edge": with `gap` = 0 the
//!   length is the edge's, and the gap between them is the touching point). Under the paper's
//!   model (`touching: squeeze`, §1.1) the robot squeezes through that point, so every ring is
//!   closed except at its ⌊√n⌋ vertices. `gap` > 0 shortens each rectangle by gap/2 at both ends
//!   instead (an opening of width about `gap` at each vertex).
//! - *Rounding.* Every coordinate is rounded to the 2^-20 grid (exact binary, and independent of
//!   the last bit of the platform's sin/cos), after which a vertex shared by two rectangles is the
//!   same point in both; the width is 1 up to that rounding.
//! - *The seed* is unused: the construction is deterministic.
//!
//! Why d(S) ≥ πn^{3/2}/81 (the proof, and the test `rings6_theorem_6_1` checks it on the exact
//! optimum): every path from s to t passes through a vertex of every ring, outer to inner, and
//! consecutive rings' vertices are π/√n apart in angle (⌊√n⌋ ≤ √n, so no vertex of one ring is
//! nearer in angle to one of the next), which costs about R·π/√n ≥ π√n/3 per ring crossed.

use super::FamilyInfo;
use crate::error::{Error, Result};
use crate::geom::{p2, P2};
use crate::limits::MAX_GENERATED_OBSTACLES;
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use rand_chacha::ChaCha8Rng;
use serde_json::Map;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "rings6",
        summary: "Theorem 6.1's rings (§6.1): ⌊n/27⌋+1 regular ⌊√n⌋-gons around t = (n, n), every second one rotated \
                  by π/√n, each edge a unit-width rotated rectangle; room [0,2n]², s = (0, 0); d(S) ≥ πn^{3/2}/81 \
                  (deterministic)",
        params: vec![ParamSpec::float(
            "gap",
            0.0,
            Some(0.0),
            Some(1.0),
            "opening at each polygon vertex (0: consecutive rectangles touch at the vertex, the robot squeezes through)",
        )],
        generate,
    }
}

/// One ring of the construction: its rectangles (rectangle j on edge j of the polygon, from
/// vertex j to vertex j + 1, counter-clockwise around t).
#[derive(Clone, Debug)]
pub(crate) struct Ring {
    pub(crate) rects: Vec<Obstacle>,
}

/// The whole construction at n: the room's corner s, the centre t, the rings from the inside out.
#[derive(Clone, Debug)]
pub(crate) struct Rings {
    pub(crate) s: P2,
    pub(crate) t: P2,
    pub(crate) room: f64,
    pub(crate) rings: Vec<Ring>,
}

fn snap(v: f64) -> f64 {
    const G: f64 = 1048576.0; // 2^20
    (v * G).round() / G
}

fn snap2(x: f64, y: f64) -> P2 {
    p2(snap(x), snap(y))
}

/// The number of rings and the number of sides at n (`Err` when n is too small for a polygon
/// or the scene too large).
pub(crate) fn shape_counts(n: f64) -> Result<(usize, usize)> {
    let sides = n.sqrt().floor();
    if sides < 3.0 {
        return Err(Error::Config(format!(
            "rings6 needs n ≥ 9 (a ⌊√n⌋-gon needs at least 3 sides), got n = {}",
            crate::limits::show(n)
        )));
    }
    let rings = (n / 27.0).floor() + 1.0;
    if rings * sides > MAX_GENERATED_OBSTACLES as f64 {
        return Err(Error::Config(format!(
            "rings6 at n = {} has {} obstacles, more than {MAX_GENERATED_OBSTACLES} (the limit)",
            crate::limits::show(n),
            rings * sides
        )));
    }
    Ok((rings as usize, sides as usize))
}

/// The construction of Theorem 6.1 at n (see the module doc).
pub(crate) fn rings(n: f64, gap: f64) -> Result<Rings> {
    let (count, k) = shape_counts(n)?;
    let t = p2(snap(n), snap(n));
    let rot = std::f64::consts::PI / n.sqrt();
    let step = 2.0 * std::f64::consts::PI / k as f64;
    let mut out = Vec::with_capacity(count);
    for i in 0..count {
        let radius = (n / 3.0).floor() + 1.0 + 9.0 * i as f64;
        let rotated = i % 2 == 0;
        let phase = if rotated { rot } else { 0.0 };
        let vertices: Vec<P2> = (0..k)
            .map(|j| {
                let a = phase + step * j as f64;
                snap2(t.x + radius * a.cos(), t.y + radius * a.sin())
            })
            .collect();
        let mut rects = Vec::with_capacity(k);
        for j in 0..k {
            let (a, b) = (vertices[j], vertices[(j + 1) % k]);
            let d = b.sub(a);
            let len = d.norm();
            let u = d.scale(1.0 / len);
            // Outward normal: to the right of a→b (the polygon is counter-clockwise around t).
            let nrm = p2(u.y, -u.x);
            let (a, b) = if gap > 0.0 {
                let h = 0.5 * gap;
                (snap2(a.x + h * u.x, a.y + h * u.y), snap2(b.x - h * u.x, b.y - h * u.y))
            } else {
                (a, b)
            };
            let (ao, bo) = (snap2(a.x + nrm.x, a.y + nrm.y), snap2(b.x + nrm.x, b.y + nrm.y));
            // Counter-clockwise: the rectangle is on the left of b→a.
            rects.push(Obstacle::new(Shape::Polygon { vertices: vec![b, a, ao, bo], reversed: false }));
        }
        out.push(Ring { rects });
    }
    Ok(Rings { s: p2(0.0, 0.0), t, room: 2.0 * snap(n), rings: out })
}

impl Rings {
    /// The scene with every rectangle of every ring (inner ring first, each ring's edges in order).
    pub(crate) fn scene(&self, name: String) -> Result<Scene> {
        let obstacles = self.rings.iter().flat_map(|r| r.rects.iter().cloned()).collect();
        let scene = Scene {
            name,
            dim: 2,
            start: vec![self.s.x, self.s.y],
            target: Target::Point(vec![self.t.x, self.t.y]),
            bounds: Some((vec![0.0, 0.0], vec![self.room, self.room])),
            obstacles,
            touching: Touching::Squeeze,
            extra: Map::new(),
        };
        scene.validate()?;
        Ok(scene)
    }
}

fn generate(n: f64, p: &Params, _rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    rings(n, p.f64("gap"))?.scene(name)
}
