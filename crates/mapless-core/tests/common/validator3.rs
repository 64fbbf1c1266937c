//! An independent 3-D trace validator (issue 12): it shares no code with the 3-D world
//! (`world3`, `space3`, `geom3`). Its only geometric primitive is Shewchuk's exact `orient2d`
//! (the `robust` crate, called directly), everything else is its own.
//!
//! Given a 3-D scene (or a hand-built list of [`Solid`]s) and a trace, [`validate`] checks
//! - the trace starts exactly at s and ends at the target (a point, or a plane `wall`);
//! - every point is finite and inside the bounds, when there are bounds;
//! - no segment meets the *interior* of any obstacle (touching, sliding on a face, running along
//!   an edge, grazing a corner, passing between two touching cuboids through their shared face
//!   are all clean: obstacles are closed sets the robot may touch);
//!
//! and returns the trace's length.
//!
//! **Boxes**, exactly for every f64 input (eps = 0): a closed segment `ab` meets the open box iff
//! the origin is interior to the Minkowski difference box − ab, a zonotope with generators
//! e_x, e_y, e_z, d = b − a, whose facet normals are e_k and d × e_k. So: on each axis k, the
//! segment's k-range must overlap (min_k, max_k) strictly (comparisons of input coordinates), and
//! for each k with a non-degenerate projection of ab onto the plane ⟂ e_k, the projected open
//! rectangle must have corners strictly on both sides of the projected line (signs of
//! `orient2d`, exact).
//!
//! **Prisms** (§7.1 general cylinders along x: (x0, x1) × int(section)): the segment is clipped to
//! the open slab x0 < x < x1 (exact when d_x = 0 or when the segment is parallel to x — the motions
//! the 3-D strategies make: along x, and in a plane x = const; in f64 otherwise), then its yz
//! projection is tested against the open simple polygon with an exact characterisation: it meets
//! the interior iff an endpoint is strictly inside, or it crosses an edge properly, or an endpoint
//! lies in an open edge and the other points inwards, or it passes through a vertex with one of
//! its directions strictly inside the interior angle there. All four are `orient2d` signs.
//!
//! A tolerance `eps_rel` (relative to the coordinates' magnitude, for rounded contact points of
//! oblique slides) accepts penetrations shallower than eps: a box is shrunk by eps on every side
//! before the exact test; a prism's hit must have a witness point at depth > eps. `eps_rel = 0`
//! is the exact check.
#![allow(dead_code)]

use mapless_core::{Scene, Shape, Target};
use robust::{orient2d, Coord};

pub type V3 = [f64; 3];
type V2 = (f64, f64);

/// An obstacle as the validator sees it (its own representation, built from the scene).
#[derive(Clone, Debug)]
pub enum Solid {
    Box { min: V3, max: V3 },
    /// (x0, x1) × section, the section a simple polygon in (y, z), either orientation.
    Prism { x: [f64; 2], section: Vec<V2> },
}

/// The target as the validator sees it.
#[derive(Clone, Debug)]
pub enum Goal {
    Point(V3),
    Plane { point: V3, normal: V3 },
}

/// The scene's obstacles as [`Solid`]s.
pub fn solids(scene: &Scene) -> Vec<Solid> {
    scene
        .obstacles
        .iter()
        .map(|o| match &o.shape {
            Shape::Box { min, max } => Solid::Box { min: *min, max: *max },
            other => prism_of(other).unwrap_or_else(|| panic!("validator3: not a 3-D obstacle: {other:?}")),
        })
        .collect()
}

/// A prism from the scene's shape (the section's points are (y, z) in `.x`, `.y`).
fn prism_of(s: &Shape) -> Option<Solid> {
    match s {
        Shape::Prism { x, section, .. } => Some(Solid::Prism { x: *x, section: section.iter().map(|p| (p.x, p.y)).collect() }),
        _ => None,
    }
}

pub fn goal(scene: &Scene) -> Goal {
    let v = |x: &Vec<f64>| [x[0], x[1], x[2]];
    match &scene.target {
        Target::Point(t) => Goal::Point(v(t)),
        Target::Wall { point, normal } => Goal::Plane { point: v(point), normal: v(normal) },
    }
}

/// Check a run's trace against its scene; the trace's length, or what is wrong.
pub fn validate(scene: &Scene, trace: &[V3], eps_rel: f64) -> Result<f64, String> {
    let s = [scene.start[0], scene.start[1], scene.start[2]];
    let bounds = scene.bounds.as_ref().map(|(a, b)| ([a[0], a[1], a[2]], [b[0], b[1], b[2]]));
    validate_solids(&solids(scene), s, &goal(scene), bounds, trace, eps_rel)
}

/// The trace of a run that did not reach: start, bounds and segments checked, not the end.
pub fn validate_partial(scene: &Scene, trace: &[V3], eps_rel: f64) -> Result<f64, String> {
    let s = [scene.start[0], scene.start[1], scene.start[2]];
    let bounds = scene.bounds.as_ref().map(|(a, b)| ([a[0], a[1], a[2]], [b[0], b[1], b[2]]));
    validate_solids_inner(&solids(scene), s, None, bounds, trace, eps_rel)
}

/// [`validate`] on hand-built inputs.
pub fn validate_solids(
    obstacles: &[Solid],
    s: V3,
    goal: &Goal,
    bounds: Option<(V3, V3)>,
    trace: &[V3],
    eps_rel: f64,
) -> Result<f64, String> {
    validate_solids_inner(obstacles, s, Some(goal), bounds, trace, eps_rel)
}

fn validate_solids_inner(
    obstacles: &[Solid],
    s: V3,
    goal: Option<&Goal>,
    bounds: Option<(V3, V3)>,
    trace: &[V3],
    eps_rel: f64,
) -> Result<f64, String> {
    if trace.is_empty() {
        return Err("empty trace".into());
    }
    if trace[0] != s {
        return Err(format!("trace starts at {:?}, not at s = {:?}", trace[0], s));
    }
    for (i, p) in trace.iter().enumerate() {
        if !p.iter().all(|c| c.is_finite()) {
            return Err(format!("trace point {i} {p:?} is not finite"));
        }
        if let Some((lo, hi)) = bounds {
            if (0..3).any(|k| p[k] < lo[k] || p[k] > hi[k]) {
                return Err(format!("trace point {i} {p:?} is outside the bounds"));
            }
        }
    }
    let last = *trace.last().unwrap();
    let scale = |a: &V3, b: &V3| a.iter().chain(b.iter()).fold(1f64, |m, c| m.max(c.abs()));
    match goal {
        None => {}
        Some(Goal::Point(t)) => {
            let d = dist(&last, t);
            if d > eps_rel * scale(&last, t) {
                return Err(format!("trace ends at {last:?}, {d} from the target {t:?}"));
            }
        }
        Some(Goal::Plane { point, normal }) => {
            let off = plane_offset(&last, point, normal);
            let nn = normal.iter().map(|c| c * c).sum::<f64>().sqrt();
            if off.abs() > eps_rel * scale(&last, point) * nn {
                return Err(format!("trace ends at {last:?}, off the target plane by {}", off / nn));
            }
        }
    }
    let mut length = 0.0;
    for (si, w) in trace.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        length += dist(&a, &b);
        let eps = eps_rel * scale(&a, &b);
        for (oi, o) in obstacles.iter().enumerate() {
            if hits(o, &a, &b, eps) {
                return Err(format!("trace segment {si} ({a:?} -> {b:?}) enters the interior of obstacle {oi} ({o:?})"));
            }
        }
    }
    Ok(length)
}

fn dist(a: &V3, b: &V3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// (p − q)·n; exact when n has one non-zero component (the axis planes every family uses).
fn plane_offset(p: &V3, q: &V3, n: &V3) -> f64 {
    let nz: Vec<usize> = (0..3).filter(|&k| n[k] != 0.0).collect();
    if nz.len() == 1 {
        let k = nz[0];
        return if p[k] == q[k] { 0.0 } else { (p[k] - q[k]) * n[k] };
    }
    (0..3).map(|k| (p[k] - q[k]) * n[k]).sum()
}

/// Does the closed segment ab meet the interior of `o` deeper than eps?
pub fn hits(o: &Solid, a: &V3, b: &V3, eps: f64) -> bool {
    match o {
        Solid::Box { min, max } => {
            let mut lo = *min;
            let mut hi = *max;
            for k in 0..3 {
                lo[k] += eps;
                hi[k] -= eps;
                if !(lo[k] < hi[k]) {
                    return false;
                }
            }
            segment_meets_open_box(a, b, &lo, &hi)
        }
        Solid::Prism { x, section } => segment_meets_open_prism(a, b, x, section, eps),
    }
}

fn c(p: V2) -> Coord<f64> {
    Coord { x: p.0, y: p.1 }
}

/// The sign of orient2d(p, q, r): +1 counter-clockwise, −1 clockwise, 0 collinear. Exact.
fn orient(p: V2, q: V2, r: V2) -> i32 {
    let v = orient2d(c(p), c(q), c(r));
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// The exact zonotope test (module doc).
pub fn segment_meets_open_box(a: &V3, b: &V3, lo: &V3, hi: &V3) -> bool {
    for k in 0..3 {
        if a[k].max(b[k]) <= lo[k] || a[k].min(b[k]) >= hi[k] {
            return false;
        }
    }
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (pa, pb) = ((a[i], a[j]), (b[i], b[j]));
        if pa == pb {
            continue; // ab is parallel to e_k: d × e_k = 0, no facet.
        }
        let corners = [(lo[i], lo[j]), (hi[i], lo[j]), (hi[i], hi[j]), (lo[i], hi[j])];
        let signs: Vec<i32> = corners.iter().map(|&q| orient(pa, pb, q)).collect();
        if !(signs.contains(&1) && signs.contains(&-1)) {
            return false;
        }
    }
    true
}

/// A simple polygon made counter-clockwise (the sign of its area in f64; a simple polygon's area
/// is far from 0 in every scene that holds a unit cube).
fn ccw(section: &[V2]) -> Vec<V2> {
    let n = section.len();
    let area2: f64 = (0..n).map(|i| {
        let (p, q) = (section[i], section[(i + 1) % n]);
        p.0 * q.1 - q.0 * p.1
    }).sum();
    let mut v = section.to_vec();
    if area2 < 0.0 {
        v.reverse();
    }
    v
}

fn on_closed_segment(p: V2, a: V2, b: V2) -> bool {
    orient(a, b, p) == 0 && p.0 >= a.0.min(b.0) && p.0 <= a.0.max(b.0) && p.1 >= a.1.min(b.1) && p.1 <= a.1.max(b.1)
}

/// Strictly inside a counter-clockwise simple polygon (exact: on the boundary is not inside).
pub fn strictly_inside(poly: &[V2], p: V2) -> bool {
    let n = poly.len();
    let mut winding = 0i32;
    for i in 0..n {
        let (u, v) = (poly[i], poly[(i + 1) % n]);
        if on_closed_segment(p, u, v) {
            return false;
        }
        if u.1 <= p.1 {
            if v.1 > p.1 && orient(u, v, p) > 0 {
                winding += 1;
            }
        } else if v.1 <= p.1 && orient(u, v, p) < 0 {
            winding -= 1;
        }
    }
    winding != 0
}

/// Does the direction from vertex w towards o point strictly into the interior angle at w
/// (prev p, next q, polygon counter-clockwise)?
fn into_interior(p: V2, w: V2, q: V2, o: V2) -> bool {
    let l1 = orient(p, w, o) > 0;
    let l2 = orient(w, q, o) > 0;
    match orient(p, w, q) {
        1 => l1 && l2,
        -1 => l1 || l2,
        _ => l1,
    }
}

/// Does the closed 2-D segment ab meet the interior of the counter-clockwise simple polygon?
/// Exact (module doc's four cases).
pub fn segment_meets_open_polygon(poly: &[V2], a: V2, b: V2) -> bool {
    if strictly_inside(poly, a) || strictly_inside(poly, b) {
        return true;
    }
    if a == b {
        return false;
    }
    let n = poly.len();
    for i in 0..n {
        let (u, v) = (poly[i], poly[(i + 1) % n]);
        // Proper crossing.
        let (o1, o2) = (orient(a, b, u), orient(a, b, v));
        let (o3, o4) = (orient(u, v, a), orient(u, v, b));
        if o1 * o2 < 0 && o3 * o4 < 0 {
            return true;
        }
        // An endpoint in the open edge uv, the other endpoint strictly inwards.
        for (e, other) in [(a, b), (b, a)] {
            if e != u && e != v && on_closed_segment(e, u, v) && orient(u, v, other) > 0 {
                return true;
            }
        }
        // Through the vertex u (prev poly[i-1], next v).
        if on_closed_segment(u, a, b) {
            let p = poly[(i + n - 1) % n];
            if (u != b && into_interior(p, u, v, b)) || (u != a && into_interior(p, u, v, a)) {
                return true;
            }
        }
    }
    false
}

/// Depth of a point strictly inside the polygon: its distance to the boundary (f64).
fn depth_2d(poly: &[V2], p: V2) -> f64 {
    let n = poly.len();
    let mut best = f64::INFINITY;
    for i in 0..n {
        let (u, v) = (poly[i], poly[(i + 1) % n]);
        let (dx, dy) = (v.0 - u.0, v.1 - u.1);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 { (((p.0 - u.0) * dx + (p.1 - u.1) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
        let (qx, qy) = (u.0 + t * dx, u.1 + t * dy);
        best = best.min(((p.0 - qx).powi(2) + (p.1 - qy).powi(2)).sqrt());
    }
    best
}

fn segment_meets_open_prism(a: &V3, b: &V3, x: &[f64; 2], section: &[V2], eps: f64) -> bool {
    let poly = ccw(section);
    let (x0, x1) = (x[0] + eps, x[1] - eps);
    if !(x0 < x1) || a[0].max(b[0]) <= x0 || a[0].min(b[0]) >= x1 {
        return false;
    }
    // The part of ab in the open slab x0 < x < x1, as yz endpoints.
    let (pa, pb) = if a[0] == b[0] || (a[1] == b[1] && a[2] == b[2]) {
        // In a plane x = const (checked strictly inside the slab above), or parallel to x: exact.
        ((a[1], a[2]), (b[1], b[2]))
    } else {
        // Oblique: clip in f64.
        let dx = b[0] - a[0];
        let (mut t0, mut t1) = ((x0 - a[0]) / dx, (x1 - a[0]) / dx);
        if t0 > t1 {
            std::mem::swap(&mut t0, &mut t1);
        }
        let (t0, t1) = (t0.max(0.0), t1.min(1.0));
        if !(t0 < t1) {
            return false;
        }
        let at = |t: f64| (a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]));
        (at(t0), at(t1))
    };
    if !segment_meets_open_polygon(&poly, pa, pb) {
        return false;
    }
    if eps <= 0.0 {
        return true;
    }
    // Tolerance: some witness deeper than eps (the midpoints of the pieces between the
    // segment's crossings of the section's edge lines, and its endpoints).
    let mut ts = vec![0.0, 1.0];
    let r = (pb.0 - pa.0, pb.1 - pa.1);
    let n = poly.len();
    for i in 0..n {
        let (u, v) = (poly[i], poly[(i + 1) % n]);
        let s = (v.0 - u.0, v.1 - u.1);
        let den = r.0 * s.1 - r.1 * s.0;
        if den != 0.0 {
            let t = ((u.0 - pa.0) * s.1 - (u.1 - pa.1) * s.0) / den;
            if t > 0.0 && t < 1.0 {
                ts.push(t);
            }
        }
    }
    ts.sort_by(|p, q| p.partial_cmp(q).unwrap());
    let mut cands: Vec<f64> = ts.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    cands.extend([0.0, 1.0]);
    cands.iter().any(|&t| {
        let p = (pa.0 + t * r.0, pa.1 + t * r.1);
        strictly_inside(&poly, p) && depth_2d(&poly, p) > eps
    })
}

/// The eps a 3-D run's trace is validated with when it went through the plane slice
/// (`world3/slice.rs`): 1e-9 (relative) when the plane was oblique — the slice maps 2-D points
/// back rounded — and 0 (exact) otherwise. Read from the run's `strategy_record` (point-to-point's
/// `p2p3.plane_exact`, bug2's `plane.exact`).
pub fn slice_eps(record: &serde_json::Map<String, serde_json::Value>) -> f64 {
    let oblique = record.get("p2p3").and_then(|v| v.get("plane_exact")).and_then(|v| v.as_bool()) == Some(false)
        || record.get("plane").and_then(|v| v.get("exact")).and_then(|v| v.as_bool()) == Some(false);
    if oblique {
        1e-9
    } else {
        0.0
    }
}
