//! The optimum's view of the free space: the solids of [`crate::space`] as edges in an R-tree,
//! the sectors at a boundary point ([`Sector`], from the same per-edge rule as the world's
//! rays), exact leg (segment) validity, and the candidate bend vertices. Every combinatorial
//! decision is an [`orient`] sign or an exact coordinate comparison; floating point only
//! measures lengths.

use crate::geom::{on_segment, orient, orient_i, Orientation, P2};
use crate::scene::{Scene, Shape, Touching};
use crate::space::local::{arc_contains, fit_arc, sealed_passes, Sector};
use crate::space::{Solid, SolidKind};
use rstar::{RTree, RTreeObject, AABB};
use std::collections::HashMap;

#[derive(Clone, Copy, Debug)]
pub(crate) struct EdgeItem {
    pub ob: u32,
    pub k: u32,
    env: AABB<[f64; 2]>,
}

impl RTreeObject for EdgeItem {
    type Envelope = AABB<[f64; 2]>;
    fn envelope(&self) -> Self::Envelope {
        self.env
    }
}

/// A search vertex. For a bend vertex, `b1`/`b2` bound the blocked sector S (the closed
/// counter-clockwise arc from x→b1 to x→b2, less than 180°) that a taut path wraps.
#[derive(Clone, Debug)]
pub(crate) struct Node {
    pub p: P2,
    pub b1: P2,
    pub b2: P2,
    pub bend: bool,
    /// Squeeze scenes: segments whose relative interior holds `p` (a path may not turn
    /// through p from one side of such a segment to the other).
    pub cross: Vec<(P2, P2)>,
}


pub(crate) struct Domain {
    /// The obstacles as solids (and, in sealed scenes with bounds, the outside of the bounds
    /// last: there an edge on the bounds is "shared").
    pub obs: Vec<Solid>,
    pub edges: RTree<EdgeItem>,
    pub sealed: bool,
    pub bounds: Option<crate::geom::Aabb>,
    /// Bend vertices only (start and targets are added by the search).
    pub bends: Vec<Node>,
}

impl Domain {
    pub fn build(scene: &Scene) -> Domain {
        let sealed = scene.touching == Touching::Sealed;
        let bounds = scene.bounds2();
        let mut obs = Vec::with_capacity(scene.obstacles.len() + 1);
        for (i, ob) in scene.obstacles.iter().enumerate() {
            match &ob.shape {
                Shape::Rect { .. } | Shape::Polygon { .. } | Shape::Segment { .. } => obs.push(Solid::from_obstacle(ob, i)),
                Shape::Box { .. } | Shape::Prism { .. } => {}
            }
        }
        let n_real = obs.len();
        if sealed {
            if let Some(b) = bounds {
                obs.push(Solid::outside(b));
            }
        }
        let mut items = Vec::new();
        for (i, ob) in obs.iter().enumerate() {
            for k in 0..ob.n_edges() {
                let (a, b) = ob.edge(k);
                items.push(EdgeItem {
                    ob: i as u32,
                    k: k as u32,
                    env: AABB::from_corners([a.x.min(b.x), a.y.min(b.y)], [a.x.max(b.x), a.y.max(b.y)]),
                });
            }
        }
        let edges = RTree::bulk_load(items);
        let mut d = Domain { obs, edges, sealed, bounds, bends: vec![] };
        d.bends = d.make_bends(n_real);
        d
    }

    fn edges_at(&self, x: P2) -> impl Iterator<Item = &EdgeItem> {
        self.edges.locate_in_envelope_intersecting(&AABB::from_point([x.x, x.y]))
    }

    /// The sectors of all obstacles whose boundary holds x, from candidate edges.
    fn sectors_at<'a>(&self, x: P2, cand: impl Iterator<Item = &'a EdgeItem>, out: &mut Vec<Sector>) {
        out.clear();
        out.extend(cand.filter_map(|e| Sector::of_edge(&self.obs[e.ob as usize], e.k as usize, x)));
    }

    fn make_bends(&self, n_real: usize) -> Vec<Node> {
        let mut out = Vec::new();
        let mut sec = Vec::new();
        if !self.sealed {
            // `cross` lists segment obstacles only: without any, skip the per-vertex R-tree query.
            let any_seg = self.obs[..n_real].iter().any(|o| o.kind == SolidKind::Segment);
            let cross_at = |x: P2| if any_seg { self.cross_at(x) } else { vec![] };
            for ob in &self.obs[..n_real] {
                let n = ob.verts.len();
                match ob.kind {
                    SolidKind::Segment => {
                        for (p, q) in [(ob.verts[0], ob.verts[1]), (ob.verts[1], ob.verts[0])] {
                            out.push(Node { p, b1: q, b2: q, bend: true, cross: cross_at(p) });
                        }
                    }
                    _ => {
                        for k in 0..n {
                            let (prev, v, next) = (ob.verts[(k + n - 1) % n], ob.verts[k], ob.verts[(k + 1) % n]);
                            if orient(prev, v, next) == Orientation::Ccw {
                                out.push(Node { p: v, b1: next, b2: prev, bend: true, cross: cross_at(v) });
                            }
                        }
                    }
                }
            }
            return out;
        }
        // Sealed: one vertex per point, where the union of all sectors fits in an arc < 180°.
        let mut seen: HashMap<(u64, u64), ()> = HashMap::new();
        for ob in &self.obs[..n_real] {
            for &v in &ob.verts {
                if seen.insert((v.x.to_bits(), v.y.to_bits()), ()).is_some() {
                    continue;
                }
                self.sectors_at(v, self.edges_at(v), &mut sec);
                if let Some((b1, b2)) = fit_arc(v, &sec) {
                    out.push(Node { p: v, b1, b2, bend: true, cross: vec![] });
                }
            }
        }
        out
    }

    fn cross_at(&self, x: P2) -> Vec<(P2, P2)> {
        let mut v = vec![];
        for e in self.edges_at(x) {
            let ob = &self.obs[e.ob as usize];
            if let Some((c, d)) = ob.as_segment() {
                if c != x && d != x && on_segment(c, d, x) {
                    v.push((c, d));
                }
            }
        }
        v
    }

    /// Is the straight leg p→q a valid piece of path (exact)? See the module docs of
    /// `optimum` for the rules.
    pub fn leg_ok(&self, p: P2, q: P2, scratch: &mut LegScratch) -> bool {
        if p == q {
            return true;
        }
        scratch.cand.clear();
        scratch.touch.clear();
        for e in self.edges.locate_with_selection_function(SegSelect::new(p, q)) {
            let ob = &self.obs[e.ob as usize];
            let (c, d) = ob.edge(e.k as usize);
            let o1 = orient_i(p, q, c);
            let o2 = orient_i(p, q, d);
            if o1 * o2 < 0 {
                let o3 = orient_i(c, d, p);
                let o4 = orient_i(c, d, q);
                if o3 * o4 < 0 {
                    return false; // proper crossing of an edge or a segment
                }
            }
            scratch.cand.push(*e);
            if o1 == 0 && crate::geom::between(p, q, c) && c != p && c != q {
                scratch.touch.push(c);
            }
            if ob.kind == SolidKind::Segment && o2 == 0 && crate::geom::between(p, q, d) && d != p && d != q {
                scratch.touch.push(d);
            }
        }
        if scratch.cand.is_empty() {
            return true;
        }
        let mut sec = std::mem::take(&mut scratch.sec);
        let mut ok = self.point_ok(p, None, Some(q), &scratch.cand, &mut sec)
            && self.point_ok(q, Some(p), None, &scratch.cand, &mut sec);
        if ok {
            scratch.touch.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
            scratch.touch.dedup();
            for i in 0..scratch.touch.len() {
                let x = scratch.touch[i];
                if !self.point_ok(x, Some(p), Some(q), &scratch.cand, &mut sec) {
                    ok = false;
                    break;
                }
            }
        }
        scratch.sec = sec;
        ok
    }

    /// The local rule at a point x of a leg: `back` is a point in the direction the path
    /// comes from, `fwd` one in the direction it goes on (None at the leg's ends).
    fn point_ok(&self, x: P2, back: Option<P2>, fwd: Option<P2>, cand: &[EdgeItem], sec: &mut Vec<Sector>) -> bool {
        self.sectors_at(x, cand.iter(), sec);
        if sec.is_empty() {
            return true;
        }
        // No ray may point strictly into an obstacle.
        for r in [back, fwd].into_iter().flatten() {
            for s in sec.iter() {
                if let Sector::Arc(b1, b2) = *s {
                    if arc_contains(x, b1, b2, r, true) {
                        return false;
                    }
                }
            }
        }
        if !self.sealed {
            return true;
        }
        // The one sealed pinch rule (space::local).
        sealed_passes(x, back, fwd, sec)
    }

    /// Is x inside the closed bounds (when the scene has them)?
    pub fn in_bounds(&self, x: P2) -> bool {
        self.bounds.map_or(true, |b| b.contains(x))
    }
}

#[derive(Default)]
pub(crate) struct LegScratch {
    cand: Vec<EdgeItem>,
    touch: Vec<P2>,
    sec: Vec<Sector>,
}

/// R-tree selection of the boxes that a segment meets (a conservative slab test: boxes are
/// inflated by a relative 1e-9, so nothing the segment touches is missed; the exact tests
/// come after).
struct SegSelect {
    p: P2,
    d: P2,
    lo: [f64; 2],
    hi: [f64; 2],
    eps: f64,
}

impl SegSelect {
    fn new(p: P2, q: P2) -> SegSelect {
        let eps = 1e-9 * p.mag().max(q.mag());
        SegSelect { p, d: q.sub(p), lo: [p.x.min(q.x) - eps, p.y.min(q.y) - eps], hi: [p.x.max(q.x) + eps, p.y.max(q.y) + eps], eps }
    }
    #[inline]
    fn hits(&self, e: &AABB<[f64; 2]>) -> bool {
        let (mn, mx) = (e.lower(), e.upper());
        if mn[0] > self.hi[0] || mx[0] < self.lo[0] || mn[1] > self.hi[1] || mx[1] < self.lo[1] {
            return false;
        }
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (pp, dd, a, b) in [(self.p.x, self.d.x, mn[0], mx[0]), (self.p.y, self.d.y, mn[1], mx[1])] {
            let (a, b) = (a - self.eps, b + self.eps);
            if dd == 0.0 {
                if pp < a || pp > b {
                    return false;
                }
            } else {
                let (mut u, mut v) = ((a - pp) / dd, (b - pp) / dd);
                if u > v {
                    std::mem::swap(&mut u, &mut v);
                }
                t0 = t0.max(u - 1e-12);
                t1 = t1.min(v + 1e-12);
                if t0 > t1 {
                    return false;
                }
            }
        }
        true
    }
}

impl rstar::SelectionFunction<EdgeItem> for SegSelect {
    fn should_unpack_parent(&self, envelope: &AABB<[f64; 2]>) -> bool {
        self.hits(envelope)
    }
    fn should_unpack_leaf(&self, leaf: &EdgeItem) -> bool {
        self.hits(&leaf.env)
    }
}
