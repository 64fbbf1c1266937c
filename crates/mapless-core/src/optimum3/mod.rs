//! d(S) in three dimensions: a certified bracket lower ≤ d(S) ≤ upper (§7 of the paper runs
//! in 3-D; exact Euclidean shortest paths among polyhedra are NP-hard, Canny and Reif 1987, so
//! 3-D runs carry `optimum_kind: "bounds"`), exact where the scene allows.
//!
//! Obstacles are axis-parallel boxes (open interiors forbidden, closed boxes may touch); the
//! free space is the bounds minus the open boxes. A path may touch boxes and run along their
//! faces and edges (squeeze); in sealed scenes the upper path also keeps off every point where
//! two obstacles, or an obstacle and the bounds' walls, touch (stricter than the sealed rule,
//! so its paths are valid under it; the lower bound is that of the squeeze relaxation, which is
//! a lower bound under sealed too).
//!
//! # Exact cases
//! - The target is visible: the segment s–t (or the perpendicular from s to the target plane)
//!   is a valid leg, by the exact test of [`exact::segment_meets`]: d(S) = |st| (the distance to
//!   the plane).
//! - The scene reduces to 2-D: every obstacle spans the bounds' whole extent along one axis k
//!   and the target plane (if any) is parallel to that axis. The free space is then a product
//!   F₂ × [lo_k, hi_k], whose shortest paths are the 2-D ones with the k-coordinate moving
//!   linearly with the arc length: d(S) = √(d₂² + Δ_k²) (Δ_k = 0 for a plane). d₂ is the 2-D
//!   exact optimum of the cross-section (`crate::optimum`); any 3-D path projects to a 2-D path
//!   of length L₂ ≥ d₂ and has length ≥ √(L₂² + Δ_k²).
//!
//! # The upper bound
//! The length of a real path: a polyline from s to the target whose every leg passes
//! [`Problem::leg_ok`] (in the bounds, through no box's interior, the exact predicates of
//! `exact.rs`), checked again leg by leg on the final path. It is found by A* over Steiner points
//! on the boxes' edges (the corners and points along the 12 edges of every box), first lazily
//! among the `knn` nearest boxes of each node (it scales to 10⁵ boxes), then over every Steiner
//! point of the region that can hold a shorter path, and shortened locally: a bend is dropped
//! when its shortcut is a valid leg, and each bend slides along its edge to the point that
//! minimises its two legs (golden section; a leg is convex in the position on a line), the
//! legs tested exactly before the move is accepted.
//!
//! # The lower bound, and why it is sound
//! Let P* be a shortest path, s = b₀, b₁, …, b_k, b_{k+1} = w on the target. (1) Every interior
//! bend b_i lies on an edge of a box: a bend at a point with a neighbourhood free of obstacles,
//! or where the obstacles near it form one half-space (the relative interior of a face, or of
//! two boxes' coplanar faces), or inside the zero-width contact of two boxes' faces, can be
//! shortcut locally, so it is not a bend of a shortest path (the bounds are convex and only
//! ever lie outside; at a point of a bounds' face the free space is locally a half-space). (2)
//! For a plane target, either the last leg b_k–w is perpendicular to the plane, or w lies on
//! the intersection of the plane with the boundary of a box or of the bounds: otherwise the
//! approach side of w holds a free half-ball B, and moving w by ε in the plane towards the foot
//! of b_k, with the last leg bent at a point m of it inside B, shortens the path by a second
//! order amount (|m w'| < |m w| for the best ε), a contradiction.
//!
//! Every edge (and every segment where the plane meets a box's face or the bounds) is cut into
//! pieces ("cells"); cell c has a midpoint m_c and a radius r_c ≥ |x − m_c| for all x in it. The
//! start and a target point are cells of radius 0; a cell is a goal cell if it is the target
//! point or lies in the target plane. With the potential h (|x t|, or the distance to the
//! plane; 1-Lipschitz), write each leg's length as |b_i b_{i+1}| = h(b_i) − h(b_{i+1}) +
//! δ_i with δ_i = |b_i b_{i+1}| + h(b_{i+1}) − h(b_i) ≥ 0, so that
//! length(P*) = h(s) + Σ δ_i. If b_i ∈ c and b_{i+1} ∈ c′, then, each of |·|, h being
//! 1-Lipschitz, δ_i ≥ |m_c m_c′| + h(m_c′) − h(m_c) − 2r_c − 2r_c′, and δ_i ≥ 0: the cost of the
//! relaxation's arc c → c′ is the larger of the two. The arc exists when the segment m_c–m_c′
//! meets no box shrunk by max(r_c, r_c′): the segment b_i b_{i+1} meets no open box, and the
//! segment between the midpoints is, point by point ((1−λ)m_c + λm_c′ against (1−λ)b_i +
//! λb_{i+1}), within max(r_c, r_c′) of it, and a point within r of a point outside an open box
//! is outside the box shrunk by r (`Box3::shrunk`, its faces rounded inwards). The last leg
//! costs δ_k ≥ 0 into the goal: from a goal cell, or (plane) from a cell whose perpendicular,
//! shortened by r_c, clears the boxes shrunk by r_c (the perpendicular last leg moved by
//! m_c − b_k covers it). So P*'s cells form a path of the relaxation whose cost is at most
//! Σ δ_i, and the relaxation's shortest path cost C satisfies h(s) + C ≤ d(S). The bounds are
//! ignored (fewer constraints only lower C), except that their cross-section with the plane is
//! a goal segment, as (2) requires.
//!
//! The relaxation is searched by Dijkstra on these costs (all ≥ 0) from the start; an arc whose
//! partial cost exceeds U − h(s) is never needed (P*'s partial costs are at most d − h(s) ≤
//! U − h(s)), nor a cell outside the region |s m_c| + h(m_c) − 2r_c ≤ U (every point of P*
//! has |s x| + h(x) ≤ d(S)). A search stopped by its budget still gives a bound: the smallest
//! key on the open list (Dijkstra's invariant: P*'s first unsettled cell is there with a key at
//! most its cost). The cells on the relaxation's path are then cut finer and both searches run
//! again, until the relative gap (U − L)/U is at most `target_gap` or the rounds run out. The
//! float sums of a few thousand terms round by far less than the allowance `1e-12·U` taken
//! off the final lower bound. Target planes with a normal that is not an axis direction get
//! the lower bound h(s) only (the cross-sections (2) needs would not be exact).
//!
//! Prisms (general cylinders along x) are not handled yet: `Unsupported`.

mod exact;
mod problem;
mod search;
mod prism;
mod shorten;

pub use exact::{segment_meets, Box3, P3};
pub use prism::Prism3;

use crate::error::{Error, Result};
use crate::optimum::OptimumKind;
use crate::scene::{Obstacle, Scene, Shape, Target};
use exact::{dist, polyline_length, BoxSet};
use prism::PrismSet;
use problem::{Goal3, Problem};
use search::{Cell, UNode};
use serde_json::{json, Map, Value};

/// The bracket and its certificate path.
#[derive(Clone, Debug, PartialEq)]
pub struct Optimum3 {
    pub kind: OptimumKind,
    /// The upper bound (the path's length); NaN if unreachable.
    pub length: f64,
    pub lower: f64,
    pub upper: f64,
    /// The path certifying the upper bound, from the start to a point of the target.
    pub path: Vec<P3>,
    pub stats: Stats3,
}

/// What the bracket cost: rounds of refinement, cells of the last lower search, expansions.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Stats3 {
    pub rounds: usize,
    pub cells: usize,
    pub lower_expanded: usize,
    /// How the result was decided: "visible", "2-D", "bracket", "unreachable".
    pub method: &'static str,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Options3 {
    /// Stop refining when (upper − lower)/upper is at most this.
    pub target_gap: f64,
    /// Refinement rounds at most.
    pub max_rounds: usize,
    /// Expansions of each lower search at most (its bound is valid when stopped).
    pub max_lower_expanded: usize,
    /// Expansions of each upper search at most.
    pub max_upper_expanded: usize,
    /// Boxes read from each node in the first (lazy) upper search.
    pub knn: usize,
    /// Pieces each edge is cut into at first.
    pub cells_per_edge: usize,
    /// Pieces each edge is cut into at first, at most.
    pub max_cells_per_edge: usize,
    /// Pieces a cell on the relaxation's path is cut into at each round.
    pub split: usize,
    /// No refinement beyond this many cells.
    pub max_cells: usize,
}

impl Default for Options3 {
    fn default() -> Self {
        Options3 {
            target_gap: 0.005,
            max_rounds: 24,
            max_lower_expanded: 60_000,
            max_upper_expanded: 60_000,
            knn: 16,
            cells_per_edge: 2,
            max_cells_per_edge: 32,
            split: 4,
            max_cells: 60_000,
        }
    }
}

use crate::optimum::num;

impl Optimum3 {
    /// `{"optimum", "optimum_kind", "optimum_lower", "optimum_upper", "optimum_gap", "path"}`
    /// (the 2-D optimum's keys, the path with three coordinates, and the relative gap).
    pub fn to_value(&self) -> Value {
        let mut m = Map::new();
        m.insert("optimum".into(), num(self.length));
        m.insert("optimum_kind".into(), json!(self.kind.as_str()));
        m.insert("optimum_lower".into(), num(self.lower));
        m.insert("optimum_upper".into(), num(self.upper));
        m.insert("optimum_gap".into(), num(self.gap()));
        m.insert("path".into(), Value::Array(self.path.iter().map(|p| json!([p[0], p[1], p[2]])).collect()));
        m.insert(
            "optimum_stats".into(),
            json!({"rounds": self.stats.rounds, "cells": self.stats.cells, "lower_expanded": self.stats.lower_expanded,
                   "method": self.stats.method}),
        );
        Value::Object(m)
    }

    /// (upper − lower)/upper; 0 when exact, NaN when unreachable or no upper path.
    pub fn gap(&self) -> f64 {
        if self.upper > 0.0 && self.upper.is_finite() {
            (self.upper - self.lower) / self.upper
        } else if self.upper == 0.0 {
            0.0
        } else {
            f64::NAN
        }
    }
}

/// d(S) of a 3-D scene with the default options.
pub fn optimum3(scene: &Scene) -> Result<Optimum3> {
    optimum3_with(scene, &Options3::default())
}

/// The boxes and the prisms of the scene (a 2-D shape is refused).
fn solids_of(obstacles: &[Obstacle]) -> Result<(Vec<Box3>, Vec<Prism3>)> {
    let (mut boxes, mut prisms) = (vec![], vec![]);
    for (i, o) in obstacles.iter().enumerate() {
        match &o.shape {
            Shape::Box { min, max } => boxes.push(Box3::new(*min, *max)),
            Shape::Prism { x, section, .. } => prisms.push(Prism3::new(x[0], x[1], section.iter().map(|v| [v.x, v.y]).collect())),
            _ => {
                return Err(Error::Unsupported(format!(
                    "obstacles[{i}]: the 3-D optimum handles box and prism obstacles, not {}",
                    o.kind()
                )))
            }
        }
    }
    Ok((boxes, prisms))
}

fn arr3(v: &[f64]) -> P3 {
    [v[0], v[1], v[2]]
}

fn problem_of(scene: &Scene, boxes: Vec<Box3>, prisms: Vec<Prism3>) -> Problem {
    let bounds = scene.bounds.as_ref().map(|(a, b)| Box3::new(arr3(a), arr3(b)));
    let goal = match &scene.target {
        Target::Point(t) => Goal3::Point(arr3(t)),
        Target::Wall { point, normal } => {
            let n = arr3(normal);
            let nz: Vec<usize> = (0..3).filter(|&k| n[k] != 0.0).collect();
            let axis = if nz.len() == 1 { Some(nz[0]) } else { None };
            Goal3::Plane { p: arr3(point), n, norm: dist(&n, &[0.0; 3]), axis }
        }
    };
    let mut lower = boxes.clone();
    let contacts = if scene.touching == crate::scene::Touching::Sealed {
        let set = BoxSet::new(boxes.clone());
        let pairs = set.contacts();
        let mut c: Vec<Box3> = pairs.iter().map(|(b, _)| *b).collect();
        for (ct, (i, j)) in pairs.iter().map(|(b, ij)| (b, *ij)) {
            let flat: Vec<usize> = (0..3).filter(|&k| ct.lo[k] == ct.hi[k]).collect();
            if flat.len() == 1 {
                let k = flat[0];
                let (a, b) = (&boxes[i], &boxes[j]);
                let (mut lo, mut hi) = (ct.lo, ct.hi);
                lo[k] = a.lo[k].min(b.lo[k]);
                hi[k] = a.hi[k].max(b.hi[k]);
                lower.push(Box3::new(lo, hi));
            }
        }
        if let Some(b) = &bounds {
            for x in &boxes {
                for k in 0..3 {
                    for (face, on) in [(b.lo[k], x.lo[k] == b.lo[k]), (b.hi[k], x.hi[k] == b.hi[k])] {
                        if on {
                            let (mut lo, mut hi) = (x.lo, x.hi);
                            lo[k] = face;
                            hi[k] = face;
                            c.push(Box3::new(lo, hi));
                        }
                    }
                }
            }
        }
        Some(BoxSet::new(c))
    } else {
        None
    };
    Problem {
        boxes: BoxSet::new(boxes),
        lower_boxes: BoxSet::new(lower),
        contacts,
        prisms: PrismSet::new(prisms),
        bounds,
        start: arr3(&scene.start),
        goal,
    }
}

fn exact(len: f64, path: Vec<P3>, method: &'static str) -> Optimum3 {
    Optimum3 { kind: OptimumKind::Exact, length: len, lower: len, upper: len, path, stats: Stats3 { method, ..Default::default() } }
}

pub fn optimum3_with(scene: &Scene, opts: &Options3) -> Result<Optimum3> {
    if scene.dim != 3 {
        return Err(Error::Unsupported("optimum3 is for 3-D scenes".into()));
    }
    let (boxes, prisms) = solids_of(&scene.obstacles)?;
    if !prisms.is_empty() && scene.touching == crate::scene::Touching::Sealed {
        return Err(Error::Unsupported(
            "the 3-D optimum handles prisms in squeeze scenes only (touching: sealed with prisms is not implemented)".into(),
        ));
    }
    let prob = problem_of(scene, boxes, prisms);
    let s = prob.start;
    if let Some((end, _)) = prob.goal_leg(&s) {
        let path = if end == s { vec![s] } else { vec![s, end] };
        return Ok(exact(polyline_length(&path).max(0.0), path, "visible"));
    }
    if let Some(o) = reduce_to_2d(scene, &prob)? {
        return Ok(o);
    }
    Ok(bracket(&prob, opts))
}

/// The scene as a 2-D one when every box spans the bounds along an axis k (and a target plane
/// is parallel to it): the exact 2-D optimum of the cross-section, lifted.
fn reduce_to_2d(scene: &Scene, prob: &Problem) -> Result<Option<Optimum3>> {
    let b = match &prob.bounds {
        Some(b) => *b,
        None => return Ok(None),
    };
    for k in 0..3 {
        if !prob.boxes.boxes.iter().all(|x| x.lo[k] <= b.lo[k] && x.hi[k] >= b.hi[k]) {
            continue;
        }
        // prisms: only along x, spanning the bounds (their section is then the 2-D polygon)
        if !prob.prisms.prisms.iter().all(|x| k == 0 && x.x0 <= b.lo[0] && x.x1 >= b.hi[0]) {
            continue;
        }
        if let Goal3::Plane { n, .. } = &prob.goal {
            if n[k] != 0.0 {
                continue;
            }
        }
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let pick = |p: &[f64]| vec![p[i], p[j]];
        let target = match &scene.target {
            Target::Point(t) => Target::Point(pick(t)),
            Target::Wall { point, normal } => Target::Wall { point: pick(point), normal: pick(normal) },
        };
        let mut obstacles: Vec<Obstacle> = prob
            .boxes
            .boxes
            .iter()
            .map(|x| Obstacle::new(Shape::Rect { min: crate::geom::p2(x.lo[i], x.lo[j]), max: crate::geom::p2(x.hi[i], x.hi[j]) }))
            .collect();
        // (k = 0: i, j = y, z, the section's own coordinates, counter-clockwise)
        obstacles.extend(prob.prisms.prisms.iter().map(|x| {
            Obstacle::new(Shape::Polygon { vertices: x.sec.iter().map(|v| crate::geom::p2(v[0], v[1])).collect(), reversed: false })
        }));
        let s2 = Scene {
            name: scene.name.clone(),
            dim: 2,
            start: pick(&scene.start),
            target,
            bounds: Some((vec![b.lo[i], b.lo[j]], vec![b.hi[i], b.hi[j]])),
            obstacles,
            touching: scene.touching,
            extra: Map::new(),
        };
        let o2 = crate::optimum::optimum(&s2)?;
        let dk = match &prob.goal {
            Goal3::Point(t) => t[k] - prob.start[k],
            Goal3::Plane { .. } => 0.0,
        };
        let lift = |x: f64| (x * x + dk * dk).sqrt();
        if o2.kind == OptimumKind::Unreachable {
            return Ok(Some(unreachable("2-D")));
        }
        // the path: the 2-D path with coordinate k moving linearly with the arc length
        let total = crate::geom::polyline_length(&o2.path);
        let mut acc = 0.0;
        let mut path = vec![];
        for (w, q) in o2.path.iter().enumerate() {
            if w > 0 {
                acc += q.dist(o2.path[w - 1]);
            }
            let mut p = [0.0; 3];
            p[i] = q.x;
            p[j] = q.y;
            p[k] = if total > 0.0 { prob.start[k] + dk * (acc / total) } else { prob.start[k] };
            path.push(p);
        }
        if let (Goal3::Point(t), Some(last)) = (&prob.goal, path.last_mut()) {
            *last = *t;
        }
        let mut o = Optimum3 {
            kind: o2.kind,
            length: lift(o2.length),
            lower: lift(o2.lower),
            upper: lift(o2.upper),
            path,
            stats: Stats3 { method: "2-D", ..Default::default() },
        };
        if o.kind == OptimumKind::Exact {
            o.lower = o.length;
            o.upper = o.length;
        }
        return Ok(Some(o));
    }
    Ok(None)
}

fn unreachable(method: &'static str) -> Optimum3 {
    Optimum3 {
        kind: OptimumKind::Unreachable,
        length: f64::NAN,
        lower: f64::NAN,
        upper: f64::NAN,
        path: vec![],
        stats: Stats3 { method, ..Default::default() },
    }
}

/// Every leg valid, the start first and the end on the target: the upper path's certificate.
fn verified(prob: &Problem, pts: &[P3]) -> bool {
    if pts.is_empty() || pts[0] != prob.start {
        return false;
    }
    let end = pts[pts.len() - 1];
    let on = match &prob.goal {
        Goal3::Plane { axis: None, .. } => prob.h(&end) <= 1e-12 * dist(&end, &prob.start).max(1.0),
        _ => prob.on_goal(&end),
    };
    on && pts.windows(2).all(|w| prob.leg_ok(&w[0], &w[1]))
}

/// The cells of the boxes' edges (and of the target plane's cross-sections), the start first,
/// a target point second.
///
/// Only the obstacles that can hold a point of the region |s x| + h(x) ≤ `upper` (module doc: no
/// other cell is ever needed) are cut: a box is skipped when its distance from s plus the least h
/// over it exceeds the upper bound (both bounds from below, so only useless boxes are skipped).
fn initial_cells(prob: &Problem, opts: &Options3, upper: f64) -> Vec<Cell> {
    let useful = |b: &Box3| useful(prob, b, upper);
    // pieces no longer than half the thinnest box (so a box shrunk by a piece's radius keeps
    // half its thickness), at least `cells_per_edge` and at most `max_cells_per_edge` per edge
    let thin = prob.boxes.boxes.iter().map(|b| (0..3).map(|k| b.hi[k] - b.lo[k]).fold(f64::INFINITY, f64::min)).fold(f64::INFINITY, f64::min);
    let thin = prob.prisms.prisms.iter().map(|p| p.x1 - p.x0).fold(thin, f64::min);
    let pieces = |a: &P3, b: &P3| -> usize {
        let len = dist(a, b);
        let n = if thin.is_finite() && thin > 0.0 { (len / (thin * 0.5)).ceil() as usize } else { 1 };
        n.clamp(opts.cells_per_edge, opts.max_cells_per_edge.max(opts.cells_per_edge))
    };
    let mut cells = vec![Cell::point(prob.start, false)];
    if let Goal3::Point(t) = &prob.goal {
        cells.push(Cell::point(*t, true));
    }
    for b in prob.boxes.boxes.iter().filter(|b| useful(b)) {
        for e in b.edges() {
            let goal = prob.on_goal(&e.0) && prob.on_goal(&e.1);
            Cell::split_segment(e.0, e.1, pieces(&e.0, &e.1), goal, e, &mut cells);
        }
    }
    for pr in prob.prisms.prisms.iter().filter(|p| useful(&p.aabb)) {
        for e in pr.edges() {
            let goal = prob.on_goal(&e.0) && prob.on_goal(&e.1);
            Cell::split_segment(e.0, e.1, pieces(&e.0, &e.1), goal, e, &mut cells);
        }
    }
    // a plane x = c through a prism: its section at c (exact points) is a goal outline
    if let Goal3::Plane { p, axis: Some(0), .. } = &prob.goal {
        let c = p[0];
        for pr in prob.prisms.prisms.iter().filter(|pr| pr.x0 < c && c < pr.x1 && useful(&pr.aabb)) {
            let k = pr.sec.len();
            for i in 0..k {
                let (u, v) = (pr.sec[i], pr.sec[(i + 1) % k]);
                let (a, b) = ([c, u[0], u[1]], [c, v[0], v[1]]);
                Cell::split_segment(a, b, pieces(&a, &b), true, (a, b), &mut cells);
            }
        }
    }
    if let Goal3::Plane { p, axis: Some(a), .. } = &prob.goal {
        let c = p[*a];
        let mut rects: Vec<Box3> = prob.boxes.boxes.iter().filter(|b| b.lo[*a] < c && c < b.hi[*a] && useful(b)).copied().collect();
        if let Some(b) = &prob.bounds {
            if b.lo[*a] < c && c < b.hi[*a] {
                rects.push(*b);
            }
        }
        for b in rects {
            let (mut lo, mut hi) = (b.lo, b.hi);
            lo[*a] = c;
            hi[*a] = c;
            let flat = Box3::new(lo, hi);
            for e in flat.edges() {
                if e.0 != e.1 && e.0[*a] == c && e.1[*a] == c {
                    Cell::split_segment(e.0, e.1, pieces(&e.0, &e.1), true, e, &mut cells);
                }
            }
        }
    }
    cells
}

/// Can the box hold a point x with |s x| + h(x) ≤ upper? (Both terms bounded from below.)
fn useful(prob: &Problem, b: &Box3, upper: f64) -> bool {
        if !upper.is_finite() {
            return true;
        }
        let ds = (0..3).map(|k| (b.lo[k] - prob.start[k]).max(prob.start[k] - b.hi[k]).max(0.0).powi(2)).sum::<f64>().sqrt();
        let hmin = match &prob.goal {
            Goal3::Point(t) => (0..3).map(|k| (b.lo[k] - t[k]).max(t[k] - b.hi[k]).max(0.0).powi(2)).sum::<f64>().sqrt(),
            Goal3::Plane { p, axis: Some(a), .. } => (b.lo[*a] - p[*a]).max(p[*a] - b.hi[*a]).max(0.0),
            Goal3::Plane { .. } => 0.0,
        };
        (ds + hmin) * (1.0 - 1e-9) <= upper
    }

fn in_region(prob: &Problem, c: &Cell, u: f64) -> bool {
    !u.is_finite() || dist(&prob.start, &c.mid) + prob.h(&c.mid) - 2.0 * c.r <= u * (1.0 + 1e-12)
}

fn unodes(prob: &Problem, cells: &[Cell], upper: f64) -> Vec<UNode> {
    let mut out = vec![UNode { p: prob.start, edges: vec![], on_goal: false }];
    for b in prob.boxes.boxes.iter().filter(|b| useful(prob, b, upper)) {
        for c in b.corners() {
            let edges = b.edges().iter().filter(|e| e.0 == c || e.1 == c).copied().collect();
            out.push(UNode { p: c, edges, on_goal: prob.on_goal(&c) });
        }
    }
    for pr in prob.prisms.prisms.iter().filter(|p| useful(prob, &p.aabb, upper)) {
        let edges = pr.edges();
        for c in pr.corners() {
            let at: Vec<(P3, P3)> = edges.iter().filter(|e| e.0 == c || e.1 == c).copied().collect();
            out.push(UNode { p: c, edges: at, on_goal: prob.on_goal(&c) });
        }
    }
    for c in cells.iter().skip(1) {
        if c.r > 0.0 {
            out.push(UNode { p: c.mid, edges: vec![c.edge], on_goal: c.goal });
        }
    }
    out
}

fn debug() -> bool {
    std::env::var_os("MAPLESS_OPTIMUM3_DEBUG").is_some()
}

fn bracket(prob: &Problem, opts: &Options3) -> Optimum3 {
    let hs = prob.h(&prob.start);
    let mut best: Option<Vec<P3>> = None;
    let mut upper = f64::INFINITY;
    let take = |p: &mut search::UPath, best: &mut Option<Vec<P3>>, upper: &mut f64| {
        shorten::shorten(prob, p, 200);
        if verified(prob, &p.pts) {
            let len = polyline_length(&p.pts);
            if len < *upper {
                *upper = len;
                *best = Some(p.pts.clone());
            }
        }
    };
    if let Some(mut p) = search::upper_knn(prob, opts.knn, opts.max_upper_expanded) {
        take(&mut p, &mut best, &mut upper);
    }
    if debug() {
        let t = match &prob.goal { Goal3::Point(t) => *t, _ => prob.start };
        eprintln!("optimum3: {} boxes, {} lower boxes, s-t blocked in the relaxation: {}", prob.boxes.boxes.len(), prob.lower_boxes.boxes.len(), prob.lower_boxes.blocked_tapered(&prob.start, &t, 0.0, 0.0));
    }
    // (a plane y = c or z = c through a prism cuts its lateral faces at points that are not
    // floats: the cross-sections (2) needs are not built, the lower bound is h(s) there)
    let axis_ok = match &prob.goal {
        Goal3::Plane { axis: None, .. } => false,
        Goal3::Plane { p, axis: Some(a), .. } if *a > 0 => {
            !prob.prisms.prisms.iter().any(|pr| pr.aabb.lo[*a] < p[*a] && p[*a] < pr.aabb.hi[*a])
        }
        _ => true,
    };
    let mut lower = hs;
    let mut stats = Stats3 { method: "bracket", ..Default::default() };
    if axis_ok {
        let mut cells: Vec<Cell> = initial_cells(prob, opts, upper);
        for round in 0..opts.max_rounds {
            stats.rounds = round + 1;
            let keep = |c: &Cell| in_region(prob, c, upper);
            let first = cells.len();
            let mut region: Vec<Cell> = Vec::with_capacity(first);
            region.push(cells[0].clone());
            region.extend(cells.iter().skip(1).filter(|c| keep(c)).cloned());
            cells = region;
            stats.cells = cells.len();
            let budget = if upper.is_finite() { upper - hs } else { f64::INFINITY };
            let lr = search::lower_search(prob, &cells, budget, opts.max_lower_expanded);
            stats.lower_expanded = lr.expanded;
            if debug() {
                eprintln!(
                    "optimum3 round {round}: cells {} expanded {} bound {} (lower {}) upper {upper}",
                    cells.len(),
                    lr.expanded,
                    lr.bound,
                    hs + lr.bound
                );
            }
            if lr.bound.is_infinite() && lr.path.is_none() && lr.expanded < opts.max_lower_expanded {
                if !upper.is_finite() {
                    // the relaxation over every cell has no path: neither has the scene
                    return Optimum3 { stats: Stats3 { method: "unreachable", ..stats }, ..unreachable("unreachable") };
                }
                // every path the relaxation could hold costs more than U − h(s): L = U
                lower = upper;
                break;
            }
            lower = lower.max(hs + lr.bound);
            if upper.is_finite() && (upper - lower) <= opts.target_gap * upper {
                break;
            }
            let path = match &lr.path {
                Some(p) => p.clone(),
                None => break,
            };
            if cells.len() >= opts.max_cells || round + 1 == opts.max_rounds {
                break;
            }
            // cut the relaxation path's cells finer
            // the path's cells, and every settled cell (one a path of cost at most the bound may
            // use) at least half as coarse as the path's coarsest
            let r_path = path.iter().fold(0.0f64, |m, &i| m.max(cells[i].r));
            let mut on: std::collections::HashSet<usize> = path.iter().copied().filter(|&i| cells[i].r > 0.0).collect();
            on.extend(lr.settled.iter().copied().filter(|&i| cells[i].r > 0.0 && cells[i].r >= 0.5 * r_path));
            let mut next = Vec::with_capacity(cells.len() + on.len() * opts.split);
            for (i, c) in cells.iter().enumerate() {
                if on.contains(&i) {
                    next.extend(c.halves(opts.split));
                } else {
                    next.push(c.clone());
                }
            }
            cells = next;
            // and search the upper path again among the finer points
            let nodes = unodes(prob, &cells, upper);
            let nodes: Vec<UNode> = nodes
                .into_iter()
                .enumerate()
                .filter(|(i, u)| *i == 0 || !upper.is_finite() || dist(&prob.start, &u.p) + prob.h(&u.p) <= upper)
                .map(|(_, u)| u)
                .collect();
            if let Some(mut p) = search::upper_search(prob, &nodes, upper, opts.max_upper_expanded) {
                take(&mut p, &mut best, &mut upper);
            }
        }
    }
    let upper_path = best.unwrap_or_default();
    // the rounding allowance of the float sums (module doc)
    let allowance = 1e-12 * if upper.is_finite() { upper } else { lower };
    let lower = (lower - allowance).max(hs.min(lower)).min(upper);
    Optimum3 { kind: OptimumKind::Bounds, length: upper, lower, upper, path: upper_path, stats }
}

/// d(S) as the run files write it, for a scene of either dimension: the 2-D optimum's value,
/// or the 3-D bracket's.
pub fn optimum_value(scene: &Scene) -> Result<Value> {
    if scene.dim == 3 {
        Ok(optimum3(scene)?.to_value())
    } else {
        Ok(crate::optimum::optimum(scene)?.to_value())
    }
}
