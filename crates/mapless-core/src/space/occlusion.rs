//! Occlusion: which directions seen from a point x are certainly blocked before a given
//! distance. One set of rules for the vision look ([`Occlusion`], used by `world/look.rs`) and
//! the optimum's visibility scan (`optimum/search.rs`, which keeps its hidden set in the
//! coordinates of its taut cone).
//!
//! A convex solid (or a segment) with x strictly outside it hides, beyond radius R, the open
//! angular interval of directions towards the part of its *facing chain*
//! ([`crate::space::solid::OcclusionQuery::facing_chain`]: the edges x is strictly outside of)
//! that lies within R: every ray strictly inside that interval crosses the chain within R and
//! so enters the solid (or crosses the segment) there. *Radius pieces* are made for R = 2·dmin,
//! 8·dmin, 32·dmin, … (dmin: the distance from x to the chain, [`chain_radius`]) and for the
//! whole chain, lazily, one radius at a time ([`Piece`]). The distance along the facing chain
//! is unimodal (no chain vertex is a local maximum: both its edges face x), so the part within
//! R is one contiguous sub-chain ([`chain_within`]).
//!
//! The hidden set is a union of open intervals ([`AngleSet`], the one angle-set type; a seam
//! where two solids touch is never covered unless the caller's seal rule closes it), each
//! shrunk by a margin ([`MARGIN`], [`MARGIN_SUB`]). Pruning is conservative: it may fail to
//! hide, never hide a point that the exact test would find in line of sight.
//!
//! **Chain caps differ on purpose.** The look computes each occluder's facing chain once and
//! keeps it ([`LOOK_CHAIN_MAX`] = 64 edges get radius pieces); the optimum recomputes the
//! chain at every activation of a piece, for every expanded vertex, so it caps it lower
//! ([`OPTIMUM_CHAIN_MAX`] = 8: its obstacles are mostly rectangles and grid blocks, and a long
//! chain still hides through its whole piece). Unifying them would change which pieces exist
//! and so the work done (not the results; pruning never changes a result).
use super::solid::Solid;
use crate::geom::{orient, seg_d2, Orientation, P2};
use std::collections::BinaryHeap;
use std::f64::consts::PI;

/// Angular margin (radians) at an exact vertex end.
pub(crate) const MARGIN: f64 = 1e-9;
/// Angular margin at a computed end (a circle–edge intersection).
pub(crate) const MARGIN_SUB: f64 = 1e-8;
/// The look: a piece of radius R is used only for points farther than R·(1 + DIST_SLACK).
const DIST_SLACK: f64 = 1e-7;
/// The look: longest facing chain (edges) that gets radius pieces (longer: only the whole).
pub(crate) const LOOK_CHAIN_MAX: usize = 64;
/// The optimum: longest facing chain (edges) that gets radius pieces.
pub(crate) const OPTIMUM_CHAIN_MAX: usize = 8;
/// `Piece::level` of the whole-chain piece.
pub(crate) const WHOLE: u8 = u8::MAX;

/// Disjoint open intervals of directions (radians), sorted, each with a tag `E` at each end
/// (the optimum's seal rule reads them; the look's are `()`). The one angle-set type.
#[derive(Default, Debug)]
pub(crate) struct AngleSet<E> {
    pub(crate) iv: Vec<(f64, f64, E, E)>,
}

impl<E: Copy> AngleSet<E> {
    #[inline]
    pub(crate) fn clear(&mut self) {
        self.iv.clear();
    }
    #[inline]
    pub(crate) fn is_empty(&self) -> bool {
        self.iv.is_empty()
    }
    /// Is the closed interval [a, b] inside one interval?
    #[inline]
    pub(crate) fn covers(&self, a: f64, b: f64) -> bool {
        let k = self.iv.partition_point(|t| t.0 < a);
        k > 0 && self.iv[k - 1].1 > b
    }
    /// Union with the open interval (lo, hi). A gap of less than 3·MARGIN left between the new
    /// interval and a neighbour is closed when `seal(end of the lower, start of the upper)`.
    pub(crate) fn insert(&mut self, lo: f64, hi: f64, le: E, he: E, seal: impl Fn(E, E) -> bool) {
        if !(hi > lo) {
            return;
        }
        if self.covers(lo, hi) {
            return; // nothing new (and no end to bridge: both lie inside one interval)
        }
        let iv = &mut self.iv;
        // Intervals meeting (lo, hi) in an open set: t.1 > lo and t.0 < hi.
        let i = iv.partition_point(|t| t.1 <= lo);
        let j = iv.partition_point(|t| t.0 < hi);
        let (mut nlo, mut nle, mut nhi, mut nhe) = (lo, le, hi, he);
        if i < j {
            if iv[i].0 < nlo {
                nlo = iv[i].0;
                nle = iv[i].2;
            }
            if iv[j - 1].1 > nhi {
                nhi = iv[j - 1].1;
                nhe = iv[j - 1].3;
            }
        }
        if j == i + 1 {
            iv[i] = (nlo, nhi, nle, nhe);
        } else {
            iv.splice(i..j, std::iter::once((nlo, nhi, nle, nhe)));
        }
        let mut i = i;
        if i > 0 && nlo - iv[i - 1].1 < 3.0 * MARGIN && seal(iv[i - 1].3, nle) {
            iv[i - 1].1 = nhi;
            iv[i - 1].3 = nhe;
            iv.remove(i);
            i -= 1;
        }
        if i + 1 < iv.len() && iv[i + 1].0 - iv[i].1 < 3.0 * MARGIN && seal(iv[i].3, iv[i + 1].2) {
            iv[i].1 = iv[i + 1].1;
            iv[i].3 = iv[i + 1].3;
            iv.remove(i + 1);
        }
    }
}

/// An occluder piece waiting for the scan to pass `key` (its distance, in the caller's unit:
/// the look uses R, the optimum R²): the whole chain (`level` [`WHOLE`]) or its part within
/// radius `r` (same unit). Popped nearest first; ties by slot, then level.
#[derive(Clone, Copy, PartialEq, Debug)]
pub(crate) struct Piece {
    pub(crate) key: f64,
    /// The occluder (the look: its chain's slot; the optimum: the solid).
    pub(crate) slot: u32,
    pub(crate) level: u8,
    pub(crate) r: f64,
    /// The farthest chain vertex (same unit).
    pub(crate) far: f64,
}
heap_order!(Piece, |a, b| b.key.total_cmp(&a.key).then(b.slot.cmp(&a.slot)).then(b.level.cmp(&a.level)));

/// The first radius of a facing chain's pieces, squared and as its parts: (dmin², the
/// floor) with dmin the distance from x to the chain and the floor 1e-5 of the coordinates'
/// scale (computed points on the chain are off by a few ulps of the coordinates: R stays well
/// above that so that their directions are good to far better than the margin).
#[inline]
pub(crate) fn chain_radius(x: P2, chain: &[P2]) -> (f64, f64) {
    let mut dmin2 = f64::INFINITY;
    for k in 0..chain.len() - 1 {
        dmin2 = dmin2.min(seg_d2(chain[k], chain[k + 1], x));
    }
    let scale = x.x.abs().max(x.y.abs()).max(chain[0].x.abs()).max(chain[0].y.abs()).max(1.0);
    (dmin2, 1e-5 * scale)
}

/// The directions from x→lp counter-clockwise to x→hp as angles (lo in [-pi, pi], hi ≥ lo),
/// floating point.
#[inline]
pub(crate) fn dir_arc(x: P2, lp: P2, hp: P2) -> (f64, f64) {
    let lo = (lp.y - x.y).atan2(lp.x - x.x);
    let mut hi = (hp.y - x.y).atan2(hp.x - x.x);
    if hi < lo {
        hi += 2.0 * PI;
    }
    (lo, hi)
}

/// The part of the polyline `chain` within distance √r2 of x, as its first and last points:
/// `((first, exact), (last, exact))`, `exact` when the point is a vertex of the chain rather
/// than a computed crossing of the circle (floating point). None when no point of the chain is
/// within √r2. Used by the occlusion bookkeeping of the optimum and of vision (the distance
/// along a convex chain seen from outside is unimodal, so the part within √r2 is one piece).
pub(crate) fn chain_within(x: P2, chain: &[P2], r2: f64) -> Option<((P2, bool), (P2, bool))> {
    let mut ends: Option<((P2, bool), (P2, bool))> = None;
    for k in 0..chain.len().saturating_sub(1) {
        let (a, b) = (chain[k], chain[k + 1]);
        let d = b.sub(a);
        let f = a.sub(x);
        let aa = d.dot(d);
        let bb = f.dot(d);
        let disc = bb * bb - aa * (f.dot(f) - r2);
        if aa <= 0.0 || disc < 0.0 {
            continue;
        }
        let sq = disc.sqrt();
        let (t0, t1) = ((-bb - sq) / aa, (-bb + sq) / aa);
        if t1 < 0.0 || t0 > 1.0 {
            continue;
        }
        let e = if t1 >= 1.0 { (b, true) } else { (a.add(d.scale(t1)), false) };
        ends = Some(match ends {
            None => (if t0 <= 0.0 { (a, true) } else { (a.add(d.scale(t0)), false) }, e),
            Some((s, _)) => (s, e),
        });
    }
    ends
}

/// The vision look's hidden directions seen from x (absolute angles in [-pi, pi]), built up as
/// a nearest-first scan passes occluders.
pub(crate) struct Occlusion {
    x: P2,
    /// Intervals may reach past [-pi, pi].
    hid: AngleSet<()>,
    pending: BinaryHeap<Piece>,
    /// Facing chains, counter-clockwise extreme first (clockwise order seen from x).
    pts: Vec<P2>,
    slots: Vec<(u32, u32)>,
}

impl Occlusion {
    pub(crate) fn new(x: P2) -> Occlusion {
        Occlusion { x, hid: AngleSet::default(), pending: BinaryHeap::new(), pts: vec![], slots: vec![] }
    }

    /// Add convex solid `s` (a convex polygon or a segment) as an occluder.
    pub(crate) fn add(&mut self, s: &Solid) {
        let x = self.x;
        let start = self.pts.len();
        if !s.facing_chain(x, &mut self.pts, usize::MAX) {
            self.pts.truncate(start);
            return;
        }
        let ch = &self.pts[start..];
        let m = ch.len();
        // The interval must turn counter-clockwise from the cw end to the ccw end.
        if orient(x, ch[m - 1], ch[0]) != Orientation::Ccw {
            self.pts.truncate(start);
            return;
        }
        // (Rounding here is far below the slack.)
        let far = ch.iter().map(|p| p.dist_2(x)).fold(0.0, f64::max).sqrt();
        let (dmin2, floor) = chain_radius(x, ch);
        let slot = self.slots.len() as u32;
        self.slots.push((start as u32, m as u32));
        self.pending.push(Piece { key: far, slot, level: WHOLE, r: far, far });
        let r = (2.0 * dmin2.sqrt()).max(floor);
        if m - 1 <= LOOK_CHAIN_MAX && r < 0.5 * far {
            self.pending.push(Piece { key: r, slot, level: 0, r, far });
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

    fn activate(&mut self, pp: Piece) {
        let x = self.x;
        let (start, m) = self.slots[pp.slot as usize];
        let (start, m) = (start as usize, m as usize);
        if pp.level == WHOLE {
            let (hp, lp) = (self.pts[start], self.pts[start + m - 1]);
            self.hide_between(lp, MARGIN, hp, MARGIN);
            return;
        }
        // First and last chain points within radius r: the ccw and cw ends.
        let ends = chain_within(x, &self.pts[start..start + m], pp.r * pp.r);
        if let Some(((hp, hx), (lp, lx))) = ends {
            // Computed ends lie on the circle up to rounding, far below the slack.
            let m_of = |exact: bool| if exact { MARGIN } else { MARGIN_SUB };
            self.hide_between(lp, m_of(lx), hp, m_of(hx));
        }
        let r = pp.r * 4.0;
        if r < 0.5 * pp.far && pp.level < WHOLE - 1 {
            self.pending.push(Piece { key: r, r, level: pp.level + 1, ..pp });
        }
    }

    /// Hide the open interval of directions from x→lp counter-clockwise to x→hp, shrunk by the
    /// margins.
    fn hide_between(&mut self, lp: P2, ml: f64, hp: P2, mh: f64) {
        let (lo, hi) = dir_arc(self.x, lp, hp);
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

    /// Union with the open interval (lo, hi) (no seams are sealed).
    #[inline]
    fn insert(&mut self, lo: f64, hi: f64) {
        self.hid.insert(lo, hi, (), (), |_, _| false);
    }

    /// Is the direction x→y strictly inside a hidden interval?
    #[inline]
    fn hides_dir(&self, y: P2) -> bool {
        let a = (y.y - self.x.y).atan2(y.x - self.x.x);
        self.hid.covers(a, a)
    }

    /// Is the closed interval [lo, hi] of directions (lo in [-pi, pi], hi - lo < 2 pi) inside
    /// one hidden interval?
    fn covers(&self, lo: f64, hi: f64) -> bool {
        if hi > PI {
            return self.covers(lo, PI) && self.covers(-PI, hi - 2.0 * PI);
        }
        self.hid.covers(lo, hi)
    }

    /// May every solid inside the box [bmin, bmax] (all its points at distance at least the
    /// `d` last passed to [`Occlusion::advance`]) be skipped: is every direction from x towards
    /// the closed box, widened by the margin, hidden? False when x is in the closed box.
    pub(crate) fn hides_box(&self, bmin: P2, bmax: P2) -> bool {
        if self.hid.is_empty() {
            return false;
        }
        let Some((t1, len)) = super::bvh::box_arc(self.x, bmin, bmax) else { return false };
        let mut lo = t1 - MARGIN;
        if lo < -PI {
            lo += 2.0 * PI;
        }
        self.covers(lo, lo + len + 2.0 * MARGIN)
    }

    /// May candidate `s` (all its points at distance at least the `d` last passed to
    /// [`Occlusion::advance`]) be skipped: is every probe point of it within range `r` (its
    /// vertices and edge midpoints, as in the look's line-of-sight test) in a hidden direction?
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn insert_merges_open_intervals_and_keeps_seams() {
        let mut o = AngleSet::<()>::default();
        let ins = |o: &mut AngleSet<()>, lo, hi| o.insert(lo, hi, (), (), |_, _| false);
        let ivs = |o: &AngleSet<()>| o.iv.iter().map(|t| (t.0, t.1)).collect::<Vec<_>>();
        ins(&mut o, 0.0, 1.0);
        ins(&mut o, 1.0, 2.0);
        assert_eq!(o.iv.len(), 2, "touching open intervals leave the seam uncovered");
        ins(&mut o, 0.5, 1.5);
        assert_eq!(ivs(&o), vec![(0.0, 2.0)]);
        ins(&mut o, -3.0, -2.0);
        ins(&mut o, 2.5, 3.0);
        assert_eq!(ivs(&o), vec![(-3.0, -2.0), (0.0, 2.0), (2.5, 3.0)]);
        ins(&mut o, -2.5, 2.7);
        assert_eq!(ivs(&o), vec![(-3.0, 3.0)]);
    }
}
