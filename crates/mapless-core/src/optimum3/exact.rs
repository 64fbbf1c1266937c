//! Exact segment–box predicates for the 3-D optimum, and the box tree that finds the boxes a
//! segment may meet.
//!
//! A segment p→q meets the box Π[lo_k, hi_k] at the parameters t ∈ [0, 1] that lie in every
//! axis' slab. On an axis where q_k ≠ p_k the slab is the t-interval between the entry time
//! t_e = (e − p_k)/(q_k − p_k) and the exit time t_x, with e, x the two faces; on an axis where
//! q_k = p_k it is everything or nothing (p_k inside the slab or not). So the segment meets the
//! box iff max(entry times) < min(exit times) (≤ for the closed box), max(entry) < 1 and
//! min(exit) > 0 (≤, ≥ for the closed box). Each comparison is decided exactly from the input
//! coordinates:
//! - t(i, m_i) against t(j, m_j) (two axes i ≠ j, face coordinates m_i, m_j): the sign of
//!   (m_i − p_i)(q_j − p_j) − (m_j − p_j)(q_i − p_i), divided by the signs of q_i − p_i and
//!   q_j − p_j. The numerator is minus the 2-D orientation of (p_i, p_j), (q_i, q_j),
//!   (m_i, m_j) in the (i, j) coordinate plane: `robust::orient2d`, exact (Shewchuk).
//! - t(k, m) against 0 or 1: a comparison of m with p_k or q_k, exact.
//!
//! The test uses the segment's end points and the box's coordinates as given; no tolerance.

use rstar::{RTree, RTreeObject, SelectionFunction, AABB};

pub type P3 = [f64; 3];

/// An axis-parallel box, closed: [lo, hi] in every coordinate (lo ≤ hi; equal for a
/// degenerate box, a face, an edge or a point, used for the sealed contact sets).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Box3 {
    pub lo: P3,
    pub hi: P3,
}

impl Box3 {
    pub fn new(lo: P3, hi: P3) -> Box3 {
        Box3 { lo, hi }
    }

    /// The box shrunk by at least `r` on every side (each new face rounded inwards), or None if
    /// nothing of its interior is left. Every point of the result's interior has the whole ball of
    /// radius r about it inside this box's interior.
    pub fn shrunk(&self, r: f64) -> Option<Box3> {
        if r <= 0.0 {
            return Some(*self);
        }
        let mut lo = [0.0; 3];
        let mut hi = [0.0; 3];
        for k in 0..3 {
            lo[k] = (self.lo[k] + r).next_up();
            hi[k] = (self.hi[k] - r).next_down();
            if lo[k] >= hi[k] {
                return None;
            }
        }
        Some(Box3 { lo, hi })
    }

    pub fn contains_strictly(&self, p: &P3) -> bool {
        (0..3).all(|k| p[k] > self.lo[k] && p[k] < self.hi[k])
    }

    pub fn contains_closed(&self, p: &P3) -> bool {
        (0..3).all(|k| p[k] >= self.lo[k] && p[k] <= self.hi[k])
    }

    /// The 12 edges, each as its two end points.
    pub fn edges(&self) -> [(P3, P3); 12] {
        let c = |i: usize| -> P3 {
            [
                if i & 1 == 0 { self.lo[0] } else { self.hi[0] },
                if i & 2 == 0 { self.lo[1] } else { self.hi[1] },
                if i & 4 == 0 { self.lo[2] } else { self.hi[2] },
            ]
        };
        let mut out = [([0.0; 3], [0.0; 3]); 12];
        let mut n = 0;
        for i in 0..8usize {
            for bit in [1usize, 2, 4] {
                if i & bit == 0 {
                    out[n] = (c(i), c(i | bit));
                    n += 1;
                }
            }
        }
        out
    }

    pub fn corners(&self) -> [P3; 8] {
        let mut out = [[0.0; 3]; 8];
        for (i, o) in out.iter_mut().enumerate() {
            *o = [
                if i & 1 == 0 { self.lo[0] } else { self.hi[0] },
                if i & 2 == 0 { self.lo[1] } else { self.hi[1] },
                if i & 4 == 0 { self.lo[2] } else { self.hi[2] },
            ];
        }
        out
    }

    fn envelope(&self) -> AABB<P3> {
        AABB::from_corners(self.lo, self.hi)
    }
}

/// Sign of t(i, m_i) − t(j, m_j) for the segment p→q, axes i ≠ j both moving (q ≠ p there).
fn cmp_times(p: &P3, q: &P3, i: usize, mi: f64, j: usize, mj: f64) -> std::cmp::Ordering {
    let o = robust::orient2d(
        robust::Coord { x: p[i], y: p[j] },
        robust::Coord { x: q[i], y: q[j] },
        robust::Coord { x: mi, y: mj },
    );
    // numerator N = −orient; sign(t_i − t_j) = sign(N)·sign(d_i)·sign(d_j)
    let mut s = if o > 0.0 { -1 } else if o < 0.0 { 1 } else { 0 };
    if q[i] < p[i] {
        s = -s;
    }
    if q[j] < p[j] {
        s = -s;
    }
    s.cmp(&0)
}

/// Does the closed segment p→q meet the box's interior (`open`) or the closed box? Exact.
pub fn segment_meets(p: &P3, q: &P3, b: &Box3, open: bool) -> bool {
    // (axis, entry face, exit face) for the moving axes
    let mut mv: [(usize, f64, f64); 3] = [(0, 0.0, 0.0); 3];
    let mut nm = 0;
    for k in 0..3 {
        if q[k] == p[k] {
            let inside = if open { p[k] > b.lo[k] && p[k] < b.hi[k] } else { p[k] >= b.lo[k] && p[k] <= b.hi[k] };
            if !inside {
                return false;
            }
        } else {
            let (e, x) = if q[k] > p[k] { (b.lo[k], b.hi[k]) } else { (b.hi[k], b.lo[k]) };
            mv[nm] = (k, e, x);
            nm += 1;
        }
    }
    let mv = &mv[..nm];
    for &(k, e, x) in mv {
        let up = q[k] > p[k];
        // entry time < 1 (≤ closed): e < q_k going up, e > q_k going down
        let e_before_1 = if up { if open { e < q[k] } else { e <= q[k] } } else if open { e > q[k] } else { e >= q[k] };
        // exit time > 0 (≥ closed): x > p_k going up, x < p_k going down
        let x_after_0 = if up { if open { x > p[k] } else { x >= p[k] } } else if open { x < p[k] } else { x <= p[k] };
        if !(e_before_1 && x_after_0) {
            return false;
        }
    }
    for &(i, e, _) in mv {
        for &(j, _, x) in mv {
            if i == j {
                continue;
            }
            let c = cmp_times(p, q, i, e, j, x);
            let ok = if open { c == std::cmp::Ordering::Less } else { c != std::cmp::Ordering::Greater };
            if !ok {
                return false;
            }
        }
    }
    // same axis: entry < exit since lo < hi (open); closed boxes may be flat: entry ≤ exit holds
    if open {
        for &(k, e, x) in mv {
            if e == x {
                return false;
            }
            let _ = k;
        }
    }
    true
}

/// Does the closed segment p→q meet the closed box? A float slab test widened so that it can
/// only say yes too often (a pruning rule for the tree walk, never a decision).
fn envelope_may_meet(p: &P3, q: &P3, env: &AABB<P3>) -> bool {
    let (lo, hi) = (env.lower(), env.upper());
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for k in 0..3 {
        let scale = p[k].abs().max(q[k].abs()).max(lo[k].abs()).max(hi[k].abs()).max(1.0);
        let pad = scale * 1e-9;
        let (l, h) = (lo[k] - pad, hi[k] + pad);
        let d = q[k] - p[k];
        if d == 0.0 {
            if p[k] < l || p[k] > h {
                return false;
            }
            continue;
        }
        let (mut a, mut b) = ((l - p[k]) / d, (h - p[k]) / d);
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        t0 = t0.max(a - 1e-9);
        t1 = t1.min(b + 1e-9);
        if t0 > t1 {
            return false;
        }
    }
    true
}

#[derive(Clone, Debug)]
pub struct Indexed {
    pub idx: usize,
    env: AABB<P3>,
}

impl Indexed {
    pub(crate) fn new(idx: usize, b: &Box3) -> Indexed {
        Indexed { idx, env: b.envelope() }
    }
}

/// The items of `tree` whose envelope the segment p→q may meet (a superset: float, widened).
pub(crate) fn along<'a>(tree: &'a RTree<Indexed>, p: &'a P3, q: &'a P3) -> impl Iterator<Item = &'a Indexed> + 'a {
    tree.locate_with_selection_function(AlongSegment { p, q })
}

impl RTreeObject for Indexed {
    type Envelope = AABB<P3>;
    fn envelope(&self) -> AABB<P3> {
        self.env
    }
}

struct AlongSegment<'a> {
    p: &'a P3,
    q: &'a P3,
}

impl SelectionFunction<Indexed> for AlongSegment<'_> {
    fn should_unpack_parent(&self, envelope: &AABB<P3>) -> bool {
        envelope_may_meet(self.p, self.q, envelope)
    }
    fn should_unpack_leaf(&self, leaf: &Indexed) -> bool {
        envelope_may_meet(self.p, self.q, &leaf.env)
    }
}

/// Boxes with an R-tree: "does a segment meet the interior of one of them (shrunk by r)?"
pub struct BoxSet {
    pub boxes: Vec<Box3>,
    tree: RTree<Indexed>,
}

impl BoxSet {
    pub fn new(boxes: Vec<Box3>) -> BoxSet {
        let tree = RTree::bulk_load(boxes.iter().enumerate().map(|(idx, b)| Indexed { idx, env: b.envelope() }).collect());
        BoxSet { boxes, tree }
    }

    /// Does p→q meet the interior of some box shrunk by `r` (r = 0: the boxes themselves)?
    /// `open` false: the closed boxes (r ignored).
    pub fn blocked(&self, p: &P3, q: &P3, r: f64, open: bool) -> bool {
        let sel = AlongSegment { p, q };
        for it in self.tree.locate_with_selection_function(sel) {
            let b = &self.boxes[it.idx];
            if open {
                if let Some(s) = b.shrunk(r) {
                    if segment_meets(p, q, &s, true) {
                        return true;
                    }
                }
            } else if segment_meets(p, q, b, false) {
                return true;
            }
        }
        false
    }

    /// Is some point (1−λ)p + λq strictly inside a box shrunk by (1−λ)·ra + λ·rb (λ ∈ [0, 1])?
    /// The lower bound's visibility rule (module doc of `optimum3`): a segment between points
    /// within ra of p and rb of q, at the same λ, is then inside the box. Each face is a linear
    /// condition in λ; float arithmetic on a box shrunk by a further margin far above the
    /// rounding, so that "blocked" is never said wrongly.
    pub fn blocked_tapered(&self, p: &P3, q: &P3, ra: f64, rb: f64) -> bool {
        let sel = AlongSegment { p, q };
        'boxes: for it in self.tree.locate_with_selection_function(sel) {
            let b = &self.boxes[it.idx];
            let (mut l0, mut l1) = (0.0f64, 1.0f64);
            for k in 0..3 {
                let scale = p[k].abs().max(q[k].abs()).max(b.lo[k].abs()).max(b.hi[k].abs()).max(ra).max(rb);
                let m = scale * 1e-9 + 1e-300;
                let d = q[k] - p[k];
                // x(λ) − ρ(λ) > lo + m  and  x(λ) + ρ(λ) < hi − m
                for (a0, a1) in [(p[k] - ra - b.lo[k] - m, d - (rb - ra)), (b.hi[k] - m - p[k] - ra, -d - (rb - ra))] {
                    // a0 + λ·a1 > 0
                    if a1 == 0.0 {
                        if a0 <= 0.0 {
                            continue 'boxes;
                        }
                    } else if a1 > 0.0 {
                        l0 = l0.max(-a0 / a1);
                    } else {
                        l1 = l1.min(-a0 / a1);
                    }
                }
                if l0 >= l1 {
                    continue 'boxes;
                }
            }
            if l0 < l1 {
                return true;
            }
        }
        false
    }

    /// Pairs of boxes whose closed boxes meet, with the closed box they share.
    pub fn contacts(&self) -> Vec<(Box3, (usize, usize))> {
        let mut out = vec![];
        for (i, b) in self.boxes.iter().enumerate() {
            for it in self.tree.locate_in_envelope_intersecting(&b.envelope()) {
                if it.idx <= i {
                    continue;
                }
                let c = &self.boxes[it.idx];
                let mut lo = [0.0; 3];
                let mut hi = [0.0; 3];
                let mut ok = true;
                for k in 0..3 {
                    lo[k] = b.lo[k].max(c.lo[k]);
                    hi[k] = b.hi[k].min(c.hi[k]);
                    ok &= lo[k] <= hi[k];
                }
                if ok {
                    out.push((Box3 { lo, hi }, (i, it.idx)));
                }
            }
        }
        out
    }
}

pub fn dist(a: &P3, b: &P3) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

pub fn polyline_length(p: &[P3]) -> f64 {
    p.windows(2).map(|w| dist(&w[0], &w[1])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Box3 {
        Box3::new([0.0; 3], [1.0; 3])
    }

    #[test]
    fn through_the_middle_meets() {
        assert!(segment_meets(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], &unit(), true));
    }

    #[test]
    fn along_a_face_touches_but_does_not_enter() {
        let (p, q) = ([-1.0, 0.0, 0.5], [2.0, 0.0, 0.5]);
        assert!(!segment_meets(&p, &q, &unit(), true));
        assert!(segment_meets(&p, &q, &unit(), false));
    }

    #[test]
    fn along_an_edge_and_through_a_corner() {
        assert!(!segment_meets(&[-1.0, 0.0, 0.0], &[2.0, 0.0, 0.0], &unit(), true));
        // diagonal through the corner (1,1,1) only
        assert!(!segment_meets(&[1.0, 1.0, 1.0], &[2.0, 2.0, 2.0], &unit(), true));
        assert!(segment_meets(&[1.0, 1.0, 1.0], &[2.0, 2.0, 2.0], &unit(), false));
        // diagonal through the box
        assert!(segment_meets(&[-1.0, -1.0, -1.0], &[2.0, 2.0, 2.0], &unit(), true));
        // skew line grazing the edge x = 1, y = 0: (2,-1,z)→(0,1,z) passes (1,0,z)
        assert!(!segment_meets(&[0.0, -1.0, 0.5], &[2.0, 1.0, 0.5], &unit(), true));
        assert!(segment_meets(&[0.0, -1.0, 0.5], &[2.0, 1.0, 0.5], &unit(), false));
        // the line x + y = 1 crosses the square's interior
        assert!(segment_meets(&[2.0, -1.0, 0.5], &[0.0, 1.0, 0.5], &unit(), true));
    }

    #[test]
    fn ends_on_the_boundary() {
        // ends on a face, from outside
        assert!(!segment_meets(&[-1.0, 0.5, 0.5], &[0.0, 0.5, 0.5], &unit(), true));
        // ends on the face, coming from inside direction: starts on the face and goes in
        assert!(segment_meets(&[0.0, 0.5, 0.5], &[0.1, 0.5, 0.5], &unit(), true));
        // a point segment on the face
        assert!(!segment_meets(&[0.0, 0.5, 0.5], &[0.0, 0.5, 0.5], &unit(), true));
    }

    #[test]
    fn agrees_with_dense_sampling_on_lattice_segments() {
        // Every segment between points of a small lattice around the unit box: the exact answer
        // against a dense rational sampling (the interior is open, so meeting it means some
        // sample strictly inside, when the sampling is fine enough for these lattice points).
        let b = Box3::new([0.0; 3], [2.0; 3]);
        let coords = [-1.0, 0.0, 1.0, 2.0, 3.0];
        let mut pts = vec![];
        for &x in &coords {
            for &y in &coords {
                for &z in &coords {
                    pts.push([x, y, z]);
                }
            }
        }
        let mut n = 0;
        for (a, p) in pts.iter().enumerate() {
            for q in pts.iter().skip(a + 1).step_by(3) {
                let mut sampled = false;
                for s in 1..720 {
                    let t = s as f64 / 720.0;
                    let x = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])];
                    if b.contains_strictly(&x) {
                        sampled = true;
                        break;
                    }
                }
                assert_eq!(segment_meets(p, q, &b, true), sampled, "{p:?} -> {q:?}");
                n += 1;
            }
        }
        assert!(n > 1000);
    }
}
