//! The free space near a point x on the boundary of solids: the boundary *rays* from x (which
//! side of each is solid), the interior *wedges*, and the sectors the optimum reads. One
//! per-edge rule ([`edge_local`], [`wall_local`]) says what an edge contributes at x; the
//! world's rays and wedges ([`super::solid::LocalQuery::rays_at`]) and the optimum's sectors
//! ([`Sector::of_edge`]) are both read from it. Every decision is an exact [`orient`] sign or
//! an exact coordinate comparison.

use super::solid::{Solid, SolidKind};
use crate::geom::{on_segment, orient, orient_i, same_dir, same_way, Orientation, P2};
use std::cmp::Ordering;

/// What one edge of a closed boundary (interior on the left) contributes at x.
#[derive(Clone, Copy, Debug)]
pub enum EdgeLocal {
    /// x is the edge's start vertex: the boundary comes from `prev` and goes on to `next`.
    Vertex { next: P2, prev: P2 },
    /// x is inside the edge a→b.
    Interior { a: P2, b: P2 },
}

/// Edge a→b of a closed boundary (`prev` gives its start's predecessor) at x: x its start,
/// inside it, or neither (x its end is the next edge's start).
#[inline]
pub fn edge_local(a: P2, b: P2, prev: impl FnOnce() -> P2, x: P2) -> Option<EdgeLocal> {
    if a == x {
        Some(EdgeLocal::Vertex { next: b, prev: prev() })
    } else if b != x && on_segment(a, b, x) {
        Some(EdgeLocal::Interior { a, b })
    } else {
        None
    }
}

/// What a zero-width wall a–b contributes at x.
#[derive(Clone, Copy, Debug)]
pub enum WallLocal {
    /// x is an end; the wall runs towards `other`.
    End { other: P2 },
    /// x is inside the wall.
    Interior,
}

#[inline]
pub fn wall_local(a: P2, b: P2, x: P2) -> Option<WallLocal> {
    if x == a {
        Some(WallLocal::End { other: b })
    } else if x == b {
        Some(WallLocal::End { other: a })
    } else if on_segment(a, b, x) {
        Some(WallLocal::Interior)
    } else {
        None
    }
}

/// A boundary ray from a point x: towards `to`, with which sides are solid.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub to: P2,
    pub solid_left: bool,
    pub solid_right: bool,
    /// The solid whose boundary this ray runs along.
    pub solid: usize,
    /// The other end of the edge the ray runs along (the ray goes from x towards `to` on the
    /// line `from`→`to`; x may be a rounded point a hair off that line).
    pub from: P2,
}

/// The interior of a solid near x: the open angular range from ray `r1` counter-clockwise to
/// `r2` (a segment has none: its material near x is only its rays).
#[derive(Clone, Copy, Debug)]
pub struct Wedge {
    pub r1: P2,
    pub r2: P2,
}

impl Ray {
    /// At vertex a of a boundary prev→a→b (interior on the left): the two rays and the wedge.
    #[inline]
    pub fn vertex(si: usize, a: P2, b: P2, prev: P2, rays: &mut Vec<Ray>, wedges: &mut Vec<Wedge>) {
        rays.push(Ray { to: b, solid_left: true, solid_right: false, solid: si, from: a });
        rays.push(Ray { to: prev, solid_left: false, solid_right: true, solid: si, from: a });
        wedges.push(Wedge { r1: b, r2: prev });
    }
    /// Inside edge a→b (interior on the left): the two rays and the half-plane wedge.
    #[inline]
    pub fn edge(si: usize, a: P2, b: P2, rays: &mut Vec<Ray>, wedges: &mut Vec<Wedge>) {
        rays.push(Ray { to: b, solid_left: true, solid_right: false, solid: si, from: a });
        rays.push(Ray { to: a, solid_left: false, solid_right: true, solid: si, from: b });
        wedges.push(Wedge { r1: b, r2: a });
    }
    /// Along a zero-width wall from `from` towards `to`: solid on both sides.
    #[inline]
    pub fn wall(si: usize, from: P2, to: P2) -> Ray {
        Ray { to, solid_left: true, solid_right: true, solid: si, from }
    }
}

/// What one solid occupies around a point x of its boundary, as directions from x (the
/// optimum's view of [`EdgeLocal`] / [`WallLocal`]).
#[derive(Clone, Copy, Debug)]
pub enum Sector {
    /// The closed counter-clockwise arc of directions from x→b1 to x→b2 (may exceed 180°).
    Arc(P2, P2),
    /// Segment directions only (a zero-width wall): one ray (endpoint) or two (interior).
    Rays(P2, Option<P2>),
}

impl Sector {
    /// The sector that edge k of solid s contributes at x (each point of the boundary is
    /// covered by exactly one edge: the start vertex, or the inside).
    #[inline]
    pub fn of_edge(s: &Solid, k: usize, x: P2) -> Option<Sector> {
        let (c, d) = s.edge(k);
        if s.kind == SolidKind::Segment {
            return wall_local(c, d, x).map(|w| match w {
                WallLocal::End { other } => Sector::Rays(other, None),
                WallLocal::Interior => Sector::Rays(c, Some(d)),
            });
        }
        edge_local(c, d, || s.prev(k), x).map(|e| match e {
            EdgeLocal::Vertex { next, prev } => Sector::Arc(next, prev),
            EdgeLocal::Interior { a, b } => Sector::Arc(b, a),
        })
    }
}

/// Is direction v→d strictly inside the interior wedge at vertex v of a boundary u→v→w whose
/// interior is on the left? Exact.
pub fn wedge_contains(u: P2, v: P2, w: P2, d: P2) -> bool {
    let turn = orient(u, v, w);
    let lw = orient_i(v, w, d); // d left of v→w
    let lu = orient_i(v, u, d); // d left of v→u
    match turn {
        Orientation::Ccw => lw > 0 && lu < 0,
        Orientation::Cw => !(lu >= 0 && lw <= 0),
        Orientation::Collinear => lw > 0,
    }
}

/// Compare directions x→a and x→b by counter-clockwise angle measured from x→base, in (0, 2π]:
/// a direction equal to base counts as 2π (a full turn). Exact.
pub fn cmp_from(x: P2, base: P2, a: P2, b: P2) -> Ordering {
    // Half 0: (0, π); half 1: [π, 2π); half 2: base itself (a full turn).
    let half = |u: P2| -> (u8, bool) {
        match orient(x, base, u) {
            Orientation::Ccw => (0, false),
            Orientation::Cw => (1, false),
            Orientation::Collinear if same_way(x, base, u) => (2, false),
            Orientation::Collinear => (1, true), // opposite: angle π, first of half 1
        }
    };
    let (ha, a_opp) = half(a);
    let (hb, b_opp) = half(b);
    if ha != hb {
        return ha.cmp(&hb);
    }
    if ha == 2 {
        return Ordering::Equal;
    }
    if ha == 1 && (a_opp || b_opp) {
        return match (a_opp, b_opp) {
            (true, true) => Ordering::Equal,
            (true, false) => Ordering::Less,
            _ => Ordering::Greater,
        };
    }
    // Same half: a before b iff b is left of x→a.
    match orient(x, a, b) {
        Orientation::Ccw => Ordering::Less,
        Orientation::Cw => Ordering::Greater,
        Orientation::Collinear => Ordering::Equal,
    }
}

/// Is direction x→u strictly inside the open arc from x→a counter-clockwise to x→b? Exact.
pub fn in_open_arc(x: P2, a: P2, b: P2, u: P2) -> bool {
    // angle(u) from a in (0, 2π), strictly less than angle(b) from a.
    if same_dir(x, a, u) {
        return false;
    }
    cmp_from(x, a, u, b) == Ordering::Less
}

/// Is direction x→r in the counter-clockwise arc from x→b1 to x→b2 (closed, or open when
/// `strict`)? The arc is never of zero size here (b1, b2 not in the same direction).
pub fn arc_contains(x: P2, b1: P2, b2: P2, r: P2, strict: bool) -> bool {
    let o1 = orient_i(x, b1, r);
    let o2 = orient_i(x, b2, r);
    match orient(x, b1, b2) {
        Orientation::Ccw => {
            if strict {
                o1 > 0 && o2 < 0
            } else {
                o1 >= 0 && o2 <= 0
            }
        }
        Orientation::Cw => {
            if strict {
                o1 > 0 || o2 < 0
            } else {
                o1 >= 0 || o2 <= 0
            }
        }
        Orientation::Collinear => {
            // A half-plane: b2 opposite b1.
            if strict {
                o1 > 0
            } else {
                o1 >= 0
            }
        }
    }
}

/// Does the sector meet the open half-plane of directions strictly left of x→f?
pub fn sector_meets_left(x: P2, s: &Sector, f: P2) -> bool {
    match *s {
        Sector::Arc(b1, b2) => {
            orient(x, f, b1) == Orientation::Ccw || (arc_contains(x, b1, b2, f, false) && !same_dir(x, b2, f))
        }
        Sector::Rays(a, b) => orient(x, f, a) == Orientation::Ccw || b.map_or(false, |b| orient(x, f, b) == Orientation::Ccw),
    }
}

/// Does the sector meet the open arc of directions from x→a counter-clockwise to x→b (a and b
/// not the same direction)? Exact. A straight arc (b opposite a) is the open half-plane left of
/// x→a, [`sector_meets_left`].
pub fn sector_meets_open_arc(x: P2, s: &Sector, a: P2, b: P2) -> bool {
    if orient(x, a, b) == Orientation::Collinear && !same_way(x, a, b) {
        return sector_meets_left(x, s, a);
    }
    match *s {
        Sector::Arc(r1, r2) => {
            in_open_arc(x, a, b, r1)
                || in_open_arc(x, a, b, r2)
                || in_open_arc(x, r1, r2, a)
                || in_open_arc(x, r1, r2, b)
                || (same_dir(x, r1, a) && same_dir(x, r2, b))
        }
        Sector::Rays(u, v) => in_open_arc(x, a, b, u) || v.map_or(false, |v| in_open_arc(x, a, b, v)),
    }
}

/// The sealed pinch rule, stated once (`sealed`, §1.1 read strictly: obstacles that touch are
/// one solid), for the world's straight motions and the optimum's legs. `sec` is everything
/// solid at x (the outside of the bounds counting as a solid). A path through x, coming from
/// the direction x→`back` and going on towards x→`fwd`, passes when one of the two open sides
/// of it is free of every sector: the open arc from fwd counter-clockwise to back, or from back
/// to fwd (for a straight pass, the open half-planes left and right of it). So it never passes
/// through a point where two solids touch, nor runs along an edge two solids share. A path
/// that starts or ends at x (one direction `r` only) must border free directions on some side:
/// it is blocked only when r is the clockwise end of one interior arc and the counter-clockwise
/// end of another (running along a shared edge), or strictly inside an arc. Zero-width walls
/// block only through the first rule. Exact (orientation signs).
pub fn sealed_passes(x: P2, back: Option<P2>, fwd: Option<P2>, sec: &[Sector]) -> bool {
    match (back, fwd) {
        (Some(b), Some(f)) => {
            !sec.iter().any(|s| sector_meets_open_arc(x, s, f, b)) || !sec.iter().any(|s| sector_meets_open_arc(x, s, b, f))
        }
        (Some(r), None) | (None, Some(r)) => {
            let mut ccw_free = true;
            let mut cw_free = true;
            for s in sec {
                if let Sector::Arc(b1, b2) = *s {
                    if arc_contains(x, b1, b2, r, false) {
                        if !same_dir(x, b2, r) {
                            ccw_free = false;
                        }
                        if !same_dir(x, b1, r) {
                            cw_free = false;
                        }
                    }
                }
            }
            ccw_free || cw_free
        }
        (None, None) => true,
    }
}

/// Is there a free direction at x, an open range of directions outside every solid sector?
/// False when x is interior to the union of the solids touching it (a seam of two touching
/// rectangles under `sealed`). Exact: the range just counter-clockwise of some arc's end is free
/// when no arc holds that end strictly inside and none starts there.
pub fn free_direction_at(x: P2, sec: &[Sector]) -> bool {
    let arcs: Vec<(P2, P2)> = sec.iter().filter_map(|s| if let Sector::Arc(b1, b2) = *s { Some((b1, b2)) } else { None }).collect();
    arcs.is_empty()
        || arcs.iter().any(|&(_, e)| arcs.iter().all(|&(b1, b2)| !same_dir(x, b1, e) && !arc_contains(x, b1, b2, e, true)))
}

/// The world's local geometry at x ([`Ray`]s and [`Wedge`]s) as the optimum's [`Sector`]s: a
/// wedge is the arc r1→r2, a ray with solid on both sides a zero-width wall's direction.
pub fn sectors_of(rays: &[Ray], wedges: &[Wedge], out: &mut Vec<Sector>) {
    out.clear();
    out.extend(wedges.iter().map(|w| Sector::Arc(w.r1, w.r2)));
    out.extend(rays.iter().filter(|r| r.solid_left && r.solid_right).map(|r| Sector::Rays(r.to, None)));
}

/// Sealed scenes: the smallest arc [s, e] (< 180°) holding every sector at x, if any.
pub fn fit_arc(x: P2, sec: &[Sector]) -> Option<(P2, P2)> {
    if sec.is_empty() {
        return None;
    }
    let mut starts = vec![];
    let mut ends = vec![];
    for s in sec {
        match *s {
            Sector::Arc(b1, b2) => {
                if orient(x, b1, b2) != Orientation::Ccw {
                    return None; // a sector of 180° or more
                }
                starts.push(b1);
                ends.push(b2);
            }
            Sector::Rays(a, b) => {
                if b.is_some() {
                    return None; // inside a segment: 180°
                }
                starts.push(a);
                ends.push(a);
            }
        }
    }
    let inside = |s: P2, e: P2, r: P2| -> bool {
        if same_dir(x, s, e) {
            same_dir(x, s, r)
        } else {
            orient_i(x, s, r) >= 0 && orient_i(x, e, r) <= 0
        }
    };
    for &s in &starts {
        for &e in &ends {
            if !(same_dir(x, s, e) || orient(x, s, e) == Orientation::Ccw) {
                continue;
            }
            let all = sec.iter().all(|sc| match *sc {
                Sector::Arc(b1, b2) => inside(s, e, b1) && inside(s, e, b2),
                Sector::Rays(a, _) => inside(s, e, a),
            });
            if all {
                return Some((s, e));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::p2;

    #[test]
    fn cmp_from_orders_counter_clockwise_from_base() {
        let x = p2(0., 0.);
        let base = p2(-1., 0.); // west
        let s = p2(0., -1.);
        let e = p2(1., 0.);
        let n = p2(0., 1.);
        assert_eq!(cmp_from(x, base, s, e), Ordering::Less);
        assert_eq!(cmp_from(x, base, e, n), Ordering::Less);
        assert_eq!(cmp_from(x, base, n, base), Ordering::Less); // base itself is a full turn
        assert_eq!(cmp_from(x, base, e, p2(2., 0.)), Ordering::Equal);
        // From north: west is π/2, south (the opposite) π, east 3π/2.
        assert_eq!(cmp_from(x, p2(0., 1.), p2(0., -1.), p2(1., 0.)), Ordering::Less);
        assert_eq!(cmp_from(x, p2(0., 1.), p2(-1., 0.), p2(0., -1.)), Ordering::Less);
    }

    #[test]
    fn wedge_contains_convex_reflex_and_straight() {
        // Convex corner (0,0) of the unit square: interior towards +x+y.
        assert!(wedge_contains(p2(0., 1.), p2(0., 0.), p2(1., 0.), p2(1., 1.)));
        assert!(!wedge_contains(p2(0., 1.), p2(0., 0.), p2(1., 0.), p2(1., 0.)));
        // Reflex corner: interior is 270 degrees.
        assert!(wedge_contains(p2(1., 0.), p2(0., 0.), p2(0., 1.), p2(-1., -1.)));
        assert!(!wedge_contains(p2(1., 0.), p2(0., 0.), p2(0., 1.), p2(1., 1.)));
    }
}
