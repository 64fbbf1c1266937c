//! Occluder pieces for vision ([`crate::world::World::look`]): which directions seen from the
//! robot are certainly blocked before a given distance.
//!
//! A convex obstacle (or a segment) with x strictly outside it hides, beyond radius R, the
//! open angular interval of directions towards the part of its *facing chain* (the edges x is
//! strictly outside of) that lies within R: every ray strictly inside that interval crosses
//! the chain within R and so enters the obstacle (or crosses the segment) there. Pieces are
//! made for R = 2·dmin, 8·dmin, 32·dmin, … (dmin: the distance from x to the chain) and for
//! the whole chain (R = its farthest vertex), lazily, one radius at a time, like the optimum
//! module's radius pieces (`optimum/search.rs`). The distance along the facing chain is
//! unimodal (no chain vertex is a local maximum: both its edges face x), so the part within
//! R is one contiguous sub-chain.
//!
//! The hidden set is a union of open intervals (a seam where two obstacles touch is never
//! covered), each shrunk by a margin; a piece is used only for points farther than its radius
//! by a relative slack. Pruning is conservative: it may fail to hide, never hide a probe
//! point that `World::sees` would find in line of sight.
use crate::geom::{orient, P2};
use crate::world::{Solid, SolidKind};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

/// Angular margin (radians) at an exact vertex end.
const MARGIN: f64 = 1e-9;
/// Angular margin at a computed end (a circle–edge intersection).
const MARGIN_SUB: f64 = 1e-8;
/// A piece of radius R is used only for points farther than R·(1 + DIST_SLACK).
const DIST_SLACK: f64 = 1e-7;
/// Longest facing chain (edges) that gets radius pieces (longer: only the whole piece).
const CHAIN_MAX: usize = 64;
const WHOLE: u8 = u8::MAX;

#[derive(Clone, Copy, PartialEq)]
struct Pending {
    /// The piece's radius: every ray inside it is blocked within this distance.
    r: f64,
    /// Occluder slot (its chain in `Occlusion::chains`).
    slot: u32,
    level: u8,
    /// The farthest chain vertex.
    far: f64,
}
impl Eq for Pending {}
impl PartialOrd for Pending {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Pending {
    fn cmp(&self, o: &Self) -> Ordering {
        o.r.total_cmp(&self.r).then(o.slot.cmp(&self.slot)).then(o.level.cmp(&self.level))
    }
}

/// Hidden directions seen from x, built up as a nearest-first scan passes occluders.
pub(crate) struct Occlusion {
    x: P2,
    /// Disjoint open intervals (radians), sorted; an interval may reach past [-pi, pi].
    hid: Vec<(f64, f64)>,
    pending: BinaryHeap<Pending>,
    /// Facing chains, counter-clockwise extreme first (clockwise order seen from x).
    pts: Vec<P2>,
    slots: Vec<(u32, u32)>,
}

impl Occlusion {
    pub(crate) fn new(x: P2) -> Occlusion {
        Occlusion { x, hid: vec![], pending: BinaryHeap::new(), pts: vec![], slots: vec![] }
    }

    /// Add convex solid `s` (a convex polygon or a segment) as an occluder.
    pub(crate) fn add(&mut self, s: &Solid) {
        let x = self.x;
        let start = self.pts.len();
        if !facing_chain(x, s, &mut self.pts) {
            self.pts.truncate(start);
            return;
        }
        let ch = &self.pts[start..];
        let m = ch.len();
        // The interval must turn counter-clockwise from the cw end to the ccw end.
        if orient(x, ch[m - 1], ch[0]) != Ordering::Greater {
            self.pts.truncate(start);
            return;
        }
        // (Rounding here is far below the slack.)
        let far = ch.iter().map(|p| p.dist_2(x)).fold(0.0, f64::max).sqrt();
        let mut dmin2 = f64::INFINITY;
        for k in 0..m - 1 {
            dmin2 = dmin2.min(seg_d2(ch[k], ch[k + 1], x));
        }
        let scale = x.x.abs().max(x.y.abs()).max(ch[0].x.abs()).max(ch[0].y.abs()).max(1.0);
        let slot = self.slots.len() as u32;
        self.slots.push((start as u32, m as u32));
        self.pending.push(Pending { r: far, slot, level: WHOLE, far });
        // Computed points on the chain are off by a few ulps of the coordinates: keep R well
        // above that so that their directions are good to far better than the margin.
        let r = (2.0 * dmin2.sqrt()).max(1e-5 * scale);
        if m - 1 <= CHAIN_MAX && r < 0.5 * far {
            self.pending.push(Pending { r, slot, level: 0, far });
        }
    }

    /// Make every piece whose radius (with the slack) is below `d` part of the hidden set.
    pub(crate) fn advance(&mut self, d: f64) {
        while let Some(&pp) = self.pending.peek() {
            if !(pp.r * (1.0 + DIST_SLACK) < d) {
                break;
            }
            self.pending.pop();
            self.activate(pp);
        }
    }

    fn activate(&mut self, pp: Pending) {
        let x = self.x;
        let (start, m) = self.slots[pp.slot as usize];
        let (start, m) = (start as usize, m as usize);
        if pp.level == WHOLE {
            let (hp, lp) = (self.pts[start], self.pts[start + m - 1]);
            self.hide_between(lp, MARGIN, hp, MARGIN);
            return;
        }
        // First and last chain points within radius r: the ccw and cw ends.
        let r2 = pp.r * pp.r;
        let ends = crate::geom::chain_within(x, &self.pts[start..start + m], r2);
        if let Some(((hp, hx), (lp, lx))) = ends {
            // Computed ends lie on the circle up to rounding, far below the slack.
            let m_of = |exact: bool| if exact { MARGIN } else { MARGIN_SUB };
            self.hide_between(lp, m_of(lx), hp, m_of(hx));
        }
        let r = pp.r * 4.0;
        if r < 0.5 * pp.far && pp.level < WHOLE - 1 {
            self.pending.push(Pending { r, level: pp.level + 1, ..pp });
        }
    }

    /// Hide the open interval of directions from x→lp counter-clockwise to x→hp, shrunk by the
    /// margins.
    fn hide_between(&mut self, lp: P2, ml: f64, hp: P2, mh: f64) {
        let x = self.x;
        let lo = (lp.y - x.y).atan2(lp.x - x.x);
        let mut hi = (hp.y - x.y).atan2(hp.x - x.x);
        if hi < lo {
            hi += 2.0 * PI;
        }
        if hi - lo >= PI {
            return; // cannot happen for x strictly outside a convex chain; be safe
        }
        let (lo, hi) = (lo + ml, hi - mh);
        if !(hi > lo) {
            return;
        }
        if hi > PI {
            self.insert(lo, PI + 1.0);
            self.insert(-PI - 1.0, hi - 2.0 * PI);
        } else {
            self.insert(lo, hi);
        }
    }

    /// Union with the open interval (lo, hi).
    fn insert(&mut self, lo: f64, hi: f64) {
        if !(hi > lo) {
            return;
        }
        let iv = &mut self.hid;
        // Intervals meeting (lo, hi) in an open set: t.1 > lo and t.0 < hi.
        let i = iv.partition_point(|t| t.1 <= lo);
        let j = iv.partition_point(|t| t.0 < hi);
        if i >= j {
            iv.insert(i, (lo, hi));
            return;
        }
        let nlo = lo.min(iv[i].0);
        let nhi = hi.max(iv[j - 1].1);
        iv.splice(i..j, std::iter::once((nlo, nhi)));
    }

    /// Is the direction x→y strictly inside a hidden interval?
    fn hides_dir(&self, y: P2) -> bool {
        let a = (y.y - self.x.y).atan2(y.x - self.x.x);
        let k = self.hid.partition_point(|t| t.0 < a);
        k > 0 && self.hid[k - 1].1 > a
    }

    /// Is the closed interval [lo, hi] of directions (lo in [-pi, pi], hi - lo < 2 pi) inside
    /// one hidden interval?
    fn covers(&self, lo: f64, hi: f64) -> bool {
        if hi > PI {
            return self.covers(lo, PI) && self.covers(-PI, hi - 2.0 * PI);
        }
        let k = self.hid.partition_point(|t| t.0 < lo);
        k > 0 && self.hid[k - 1].1 > hi
    }

    /// May every solid inside the box [bmin, bmax] (all its points at distance at least the
    /// `d` last passed to [`Occlusion::advance`]) be skipped: is every direction from x towards
    /// the closed box, widened by the margin, hidden? False when x is in the closed box.
    pub(crate) fn hides_box(&self, bmin: P2, bmax: P2) -> bool {
        if self.hid.is_empty() {
            return false;
        }
        let x = self.x;
        let Some((cw, ccw)) = crate::bvh::box_silhouette(x, bmin, bmax) else { return false };
        let t1 = (cw.y - x.y).atan2(cw.x - x.x);
        let t2 = (ccw.y - x.y).atan2(ccw.x - x.x);
        let mut len = t2 - t1;
        if len < 0.0 {
            len += 2.0 * PI;
        }
        if len > 1.5 * PI {
            len = 0.0; // a rounding-negative extent (the span is below pi)
        }
        let mut lo = t1 - MARGIN;
        if lo < -PI {
            lo += 2.0 * PI;
        }
        self.covers(lo, lo + len + 2.0 * MARGIN)
    }

    /// May candidate `s` (all its points at distance at least the `d` last passed to
    /// [`Occlusion::advance`]) be skipped: is every probe point of it within range `r` (its
    /// vertices and edge midpoints, as in `World::sees`) in a hidden direction?
    pub(crate) fn hides(&self, s: &Solid, r: f64) -> bool {
        if self.hid.is_empty() {
            return false;
        }
        let x = self.x;
        let n = s.verts.len();
        for k in 0..n {
            let a = s.verts[k];
            let b = s.verts[(k + 1) % n];
            for y in [a, a.lerp(b, 0.5)] {
                if r.is_finite() && y.dist(x) > r {
                    continue;
                }
                if y == x || !self.hides_dir(y) {
                    return false;
                }
            }
        }
        true
    }
}

/// Push the facing chain of convex solid `s` seen from x onto `out` (counter-clockwise extreme
/// first). False when there is none (x on or inside the solid, or on a segment's line) or the
/// solid is not a usable kind.
fn facing_chain(x: P2, s: &Solid, out: &mut Vec<P2>) -> bool {
    match s.kind {
        SolidKind::Segment => {
            let (a, b) = (s.verts[0], s.verts[1]);
            match orient(x, a, b) {
                Ordering::Less => out.extend([a, b]),
                Ordering::Greater => out.extend([b, a]),
                Ordering::Equal => return false,
            }
            true
        }
        SolidKind::Polygon => {
            let v = &s.verts;
            let n = v.len();
            if n < 3 {
                return false;
            }
            let facing = |k: usize| orient(v[k % n], v[(k + 1) % n], x) == Ordering::Less;
            let Some(k0) = (0..n).find(|&k| facing(k) && !facing(k + n - 1)) else { return false };
            out.push(v[k0]);
            let mut m = 0;
            while facing(k0 + m) {
                if m == n {
                    return false;
                }
                m += 1;
                out.push(v[(k0 + m) % n]);
            }
            true
        }
        SolidKind::Outside => false,
    }
}

#[inline]
fn seg_d2(a: P2, b: P2, x: P2) -> f64 {
    let d = b.sub(a);
    let l = d.dot(d);
    let t = if l > 0.0 { (x.sub(a).dot(d) / l).clamp(0.0, 1.0) } else { 0.0 };
    a.add(d.scale(t)).dist_2(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::p2;

    #[test]
    fn insert_merges_open_intervals_and_keeps_seams() {
        let mut o = Occlusion::new(p2(0.0, 0.0));
        o.insert(0.0, 1.0);
        o.insert(1.0, 2.0);
        assert_eq!(o.hid.len(), 2, "touching open intervals leave the seam uncovered");
        o.insert(0.5, 1.5);
        assert_eq!(o.hid, vec![(0.0, 2.0)]);
        o.insert(-3.0, -2.0);
        o.insert(2.5, 3.0);
        assert_eq!(o.hid, vec![(-3.0, -2.0), (0.0, 2.0), (2.5, 3.0)]);
        o.insert(-2.5, 2.7);
        assert_eq!(o.hid, vec![(-3.0, 3.0)]);
    }
}
