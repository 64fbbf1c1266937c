//! Lazy A* over the tangent visibility graph (see the module docs of `optimum`).

use super::visibility::{Domain, LegScratch, Node};
use crate::geom::{orient, p2, P2};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug)]
pub(crate) enum Goal {
    Point(P2),
    /// Line through `p` with normal `n`.
    Wall { p: P2, n: P2 },
}

impl Goal {
    #[inline]
    pub fn h(&self, x: P2) -> f64 {
        match *self {
            Goal::Point(t) => x.dist(t),
            Goal::Wall { p, n } => (x.sub(p).dot(n)).abs() / n.norm(),
        }
    }
}

/// How neighbours are chosen: all tangent-visible ones (exact), or, for the upper bound of
/// bounds mode, the nearest visible one in each of `cones` equal angular cones.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Mode {
    Exact,
    Cones(usize),
}

pub(crate) struct SearchResult {
    /// None: the open list ran empty (no path), or the budget ran out (see `exhausted`).
    pub path: Option<Vec<P2>>,
    /// Smallest f on the open list when stopped by the budget (a lower bound on d(S)).
    pub min_open_f: f64,
    pub exhausted: bool,
    #[allow(dead_code)]
    pub expanded: usize,
}

#[derive(PartialEq)]
struct HeapItem {
    f: f64,
    g: f64,
    idx: u32,
}
impl Eq for HeapItem {}
impl PartialOrd for HeapItem {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for HeapItem {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on f, ties: larger g first.
        o.f.total_cmp(&self.f).then(self.g.total_cmp(&o.g))
    }
}

#[inline]
fn oi(a: P2, b: P2, c: P2) -> i32 {
    match orient(a, b, c) {
        Ordering::Greater => 1,
        Ordering::Less => -1,
        Ordering::Equal => 0,
    }
}

/// Tangency at a bend vertex w for an edge arriving from u: returns Some(true) for a
/// counter-clockwise wrap, Some(false) clockwise, None when no taut continuation exists.
#[inline]
pub(crate) fn wrap_side(w: &Node, u: P2) -> Option<bool> {
    let o1 = oi(w.p, u, w.b1);
    let o2 = oi(w.p, u, w.b2);
    if o1 >= 0 && o2 > 0 {
        Some(true)
    } else if o1 < 0 && o2 <= 0 {
        Some(false)
    } else {
        None
    }
}

/// Does the direction v→f leave the bend vertex v outside its blocked sector S (so that a
/// turn there stays in the free arc the path arrived in)? Always true for a non-bend vertex
/// and for a segment end (S has no interior).
#[inline]
fn leaves_free(vn: &Node, f: P2) -> bool {
    !vn.bend || vn.b1 == vn.b2 || !super::visibility::arc_contains(vn.p, vn.b1, vn.b2, f, true)
}

/// The directions allowed after bending at v (arrived from u): a closed cone.
#[derive(Clone, Copy)]
enum Cone {
    All,
    /// Counter-clockwise wrap: directions from v→b2 counter-clockwise to the continuation of u→v.
    Ccw { v: P2, u: P2, b: P2 },
    Cw { v: P2, u: P2, b: P2 },
}

impl Cone {
    #[inline]
    fn allows(&self, w: P2) -> bool {
        match *self {
            Cone::All => true,
            Cone::Ccw { v, u, b } => oi(v, b, w) >= 0 && oi(v, u, w) >= 0,
            Cone::Cw { v, u, b } => oi(v, b, w) <= 0 && oi(v, u, w) <= 0,
        }
    }
    /// (start angle, width) in radians, counter-clockwise, for the occlusion bookkeeping.
    fn angles(&self) -> (f64, f64) {
        let ang = |a: P2, b: P2| (b.y - a.y).atan2(b.x - a.x);
        match *self {
            Cone::All => (0.0, 2.0 * PI),
            Cone::Ccw { v, u, b } => {
                let s = ang(v, b);
                let e = ang(u, v);
                (s, wrap2pi(e - s))
            }
            Cone::Cw { v, u, b } => {
                let s = ang(u, v);
                let e = ang(v, b);
                (s, wrap2pi(e - s))
            }
        }
    }
}

#[inline]
fn wrap2pi(a: f64) -> f64 {
    let mut a = a % (2.0 * PI);
    if a < 0.0 {
        a += 2.0 * PI;
    }
    a
}

pub(crate) struct Search<'a> {
    pub dom: &'a Domain,
    pub nodes: Vec<Node>,
    /// 0 = start; then goal nodes (point target or wall crossings), then bends.
    pub n_goal_nodes: usize,
    pub goal: Goal,
    grid: CellGrid,
    bbox: crate::geom::Aabb,
    stats: (std::cell::Cell<usize>, std::cell::Cell<usize>),
}

const MARGIN: f64 = 1e-9;

impl<'a> Search<'a> {
    pub fn new(dom: &'a Domain, start: P2, goal: Goal) -> Search<'a> {
        let mut nodes = vec![Node { p: start, b1: start, b2: start, bend: false, cross: vec![] }];
        match goal {
            Goal::Point(t) => nodes.push(Node { p: t, b1: t, b2: t, bend: false, cross: vec![] }),
            Goal::Wall { p, n } => {
                // Ends of the wall's free intervals: where the wall line meets any edge.
                let mut pts = vec![];
                let side = |x: P2| x.sub(p).dot(n);
                // A crossing inside an edge is computed in floating point, so it may lie a hair
                // inside the obstacle; it is moved off the edge to its right (the outside of a
                // counter-clockwise polygon, the inside of the clockwise bounds frame), to both
                // sides for a segment, by the least step that the exact predicate confirms
                // (about 1e-13 relative: the end point may miss the wall by that much).
                let add_edge = |c: P2, d: P2, kind: Option<super::visibility::ObKind>, pts: &mut Vec<P2>| {
                    let (sc, sd) = (side(c), side(d));
                    if sc == 0.0 {
                        pts.push(c);
                    }
                    if sd == 0.0 {
                        pts.push(d);
                    }
                    if (sc < 0.0 && sd > 0.0) || (sc > 0.0 && sd < 0.0) {
                        let q = c.lerp(d, sc / (sc - sd));
                        let e = d.sub(c).unit();
                        let right = p2(e.y, -e.x);
                        let nudge = |dir: P2, want: Ordering| -> Option<P2> {
                            let mut eps = 1e-13 * q.mag();
                            for _ in 0..40 {
                                let q2 = q.add(dir.scale(eps));
                                if orient(c, d, q2) == want {
                                    return Some(q2);
                                }
                                eps *= 2.0;
                            }
                            None
                        };
                        match kind {
                            None => pts.push(q),
                            Some(super::visibility::ObKind::Seg) => {
                                pts.extend(nudge(right, Ordering::Less));
                                pts.extend(nudge(right.scale(-1.0), Ordering::Greater));
                            }
                            Some(_) => {
                                if orient(c, d, q) == Ordering::Less {
                                    pts.push(q);
                                } else {
                                    pts.extend(nudge(right, Ordering::Less));
                                }
                            }
                        }
                    }
                };
                for ob in &dom.obs {
                    let m = ob.pts.len();
                    let ne = if ob.kind == super::visibility::ObKind::Seg { 1 } else { m };
                    for k in 0..ne {
                        add_edge(ob.pts[k], ob.pts[(k + 1) % m], Some(ob.kind), &mut pts);
                    }
                }
                if let Some(b) = dom.bounds {
                    let c = b.corners();
                    for k in 0..4 {
                        add_edge(c[k], c[(k + 1) % 4], None, &mut pts);
                    }
                }
                pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
                pts.dedup();
                for q in pts {
                    if dom.in_bounds(q) {
                        nodes.push(Node { p: q, b1: q, b2: q, bend: false, cross: vec![] });
                    }
                }
            }
        }
        let n_goal_nodes = nodes.len() - 1;
        nodes.extend(dom.bends.iter().cloned());
        let pts: Vec<P2> = nodes.iter().map(|n| n.p).collect();
        let bbox = crate::geom::Aabb::of_points(&pts);
        let grid = CellGrid::new(dom, &pts, bbox);
        Search { dom, nodes, n_goal_nodes, goal, grid, bbox, stats: Default::default() }
    }

    #[inline]
    fn is_goal(&self, i: usize) -> bool {
        i >= 1 && i <= self.n_goal_nodes
    }

    pub fn run(&self, mode: Mode, budget: usize) -> SearchResult {
        self.run_w(mode, budget, 1.0)
    }

    /// `weight` > 1: weighted A* (f = g + weight·h), for the upper bound only.
    pub fn run_w(&self, mode: Mode, budget: usize, weight: f64) -> SearchResult {
        let n = self.nodes.len();
        let goal_idx = n; // virtual: a perpendicular foot on a wall
        let mut g = vec![f64::INFINITY; n + 1];
        let mut parent = vec![u32::MAX; n + 1];
        let mut closed = vec![false; n + 1];
        let mut foot = p2(f64::NAN, f64::NAN);
        let mut heap = BinaryHeap::new();
        let start = self.nodes[0].p;
        g[0] = 0.0;
        heap.push(HeapItem { f: weight * self.goal.h(start), g: 0.0, idx: 0 });
        let mut scratch = LegScratch::default();
        let mut occ: Vec<Occ> = Vec::new();
        let mut expanded = 0usize;
        let mut best_cone: Vec<(f64, u32)> = Vec::new();
        let mut ob_stamp = vec![0u32; self.dom.obs.len()];
        let mut stamp_id = 0u32;
        while let Some(HeapItem { f, idx, .. }) = heap.pop() {
            let v = idx as usize;
            if closed[v] {
                continue;
            }
            if expanded >= budget {
                return SearchResult { path: None, min_open_f: f, exhausted: true, expanded };
            }
            closed[v] = true;
            if v == goal_idx || self.is_goal(v) || (v == 0 && self.goal.h(start) == 0.0) {
                let mut path = vec![];
                if v == goal_idx {
                    path.push(foot);
                    let mut c = parent[v];
                    while c != u32::MAX {
                        path.push(self.nodes[c as usize].p);
                        c = parent[c as usize];
                    }
                } else {
                    let mut c = v as u32;
                    while c != u32::MAX {
                        path.push(self.nodes[c as usize].p);
                        c = parent[c as usize];
                    }
                }
                path.reverse();
                if std::env::var("MAPLESS_OPT_STATS").is_ok() {
                    eprintln!("expanded {expanded} scanned {} legs {} nodes {}", self.stats.0.get(), self.stats.1.get(), n);
                }
                return SearchResult { path: Some(path), min_open_f: f, exhausted: false, expanded };
            }
            expanded += 1;
            let vn = &self.nodes[v];
            let vp = vn.p;
            let gv = g[v];
            let cone = if vn.bend {
                let u = self.nodes[parent[v] as usize].p;
                match wrap_side(vn, u) {
                    Some(true) => Cone::Ccw { v: vp, u, b: vn.b2 },
                    Some(false) => Cone::Cw { v: vp, u, b: vn.b1 },
                    None => continue,
                }
            } else {
                Cone::All
            };
            let up = if vn.bend { Some(self.nodes[parent[v] as usize].p) } else { None };
            let turn_ok = |w: P2| -> bool {
                match up {
                    Some(u) => vn.cross.iter().all(|&(c, d)| oi(c, d, u) * oi(c, d, w) >= 0),
                    None => true,
                }
            };
            // A wall: the perpendicular foot.
            if let Goal::Wall { p, n: nn } = self.goal {
                let t = vp.sub(p).dot(nn) / nn.norm_2();
                let fpt = vp.sub(nn.scale(t));
                let gf = gv + vp.dist(fpt);
                if gf < g[goal_idx] && self.dom.in_bounds(fpt) && leaves_free(vn, fpt) && turn_ok(fpt) && self.dom.leg_ok(vp, fpt, &mut scratch) {
                    g[goal_idx] = gf;
                    parent[goal_idx] = v as u32;
                    foot = fpt;
                    heap.push(HeapItem { f: gf, g: gf, idx: goal_idx as u32 });
                }
            }

            let (a0, width) = cone.angles();
            occ.clear();
            stamp_id += 1;
            let (ci, cj) = self.grid.cell_of(vp);
            let ncones = match mode {
                Mode::Cones(k) => k.max(1),
                Mode::Exact => 0,
            };
            best_cone.clear();
            best_cone.resize(ncones, (f64::INFINITY, u32::MAX));
            // Cones outside the taut cone can never be filled: count them as done.
            for c in 0..ncones {
                let cs = c as f64 * 2.0 * PI / ncones as f64;
                let ce = cs + 2.0 * PI / ncones as f64;
                let rel = wrap2pi(cs - a0);
                let overlaps = rel <= width || rel + (ce - cs) >= 2.0 * PI;
                if !overlaps {
                    best_cone[c].0 = -1.0;
                }
            }
            let kmax = self.grid.max_ring(ci, cj);
            'rings: for k in 0..=kmax {
                // Ring k: cells at Chebyshev distance k from v's cell.
                let (i0, i1) = (ci as i64 - k as i64, ci as i64 + k as i64);
                let (j0, j1) = (cj as i64 - k as i64, cj as i64 + k as i64);
                for gj in j0.max(0)..=j1.min(self.grid.ny as i64 - 1) {
                    let edge_row = gj == j0 || gj == j1;
                    let hi = i1.min(self.grid.nx as i64 - 1);
                    let mut gi = i0.max(0);
                    if !edge_row && gi != i0 {
                        gi = i1; // interior rows: only the two ends belong to the ring
                    }
                    while gi <= hi {
                        let c = gj as usize * self.grid.nx + gi as usize;
                        for &o in self.grid.obs_in(c) {
                            if ob_stamp[o as usize] != stamp_id {
                                ob_stamp[o as usize] = stamp_id;
                                if let Some(iv) = self.occluder(vp, o as usize) {
                                    occ.push(iv);
                                }
                            }
                        }
                        for &w in self.grid.nodes_in(c) {
                            let w = w as usize;
                            self.stats.0.set(self.stats.0.get() + 1);
                            self.consider(v, w, vp, gv, &cone, up, &vn.cross, &mut best_cone, &closed, &mut g, &mut parent, &mut heap, &mut scratch, weight);
                        }
                        gi = if edge_row || gi == i1 { gi + 1 } else { i1 };
                    }
                }
                if k >= 1 {
                    let r = k as f64 * self.grid.cs;
                    if ncones > 0 && best_cone.iter().all(|b| b.0 < r) {
                        break 'rings;
                    }
                    if self.covered(vp, r, a0, width, &occ) {
                        break 'rings;
                    }
                }
            }
            if ncones > 0 {
                for &(dw, w) in best_cone.iter() {
                    if w == u32::MAX {
                        continue;
                    }
                    let w = w as usize;
                    let gw = gv + dw;
                    if gw < g[w] {
                        g[w] = gw;
                        parent[w] = v as u32;
                        heap.push(HeapItem { f: gw + weight * self.goal.h(self.nodes[w].p), g: gw, idx: w as u32 });
                    }
                }
            }
        }
        SearchResult { path: None, min_open_f: f64::INFINITY, exhausted: false, expanded }
    }

    /// Relax the edge v→w if it is taut at v, tangent at w, shorter, and valid.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn consider(
        &self,
        v: usize,
        w: usize,
        vp: P2,
        gv: f64,
        cone: &Cone,
        up: Option<P2>,
        cross: &[(P2, P2)],
        best_cone: &mut [(f64, u32)],
        closed: &[bool],
        g: &mut [f64],
        parent: &mut [u32],
        heap: &mut BinaryHeap<HeapItem>,
        scratch: &mut LegScratch,
        weight: f64,
    ) {
        if closed[w] || w == v {
            return;
        }
        let wn = &self.nodes[w];
        let wp = wn.p;
        if wp == vp {
            return;
        }
        // Computed end points (wall crossings) may sit a hair off the straight continuation:
        // for them only validity is required, not tautness (an extra valid edge cannot make
        // the result wrong, only the search larger).
        let computed = w >= 1 && w <= self.n_goal_nodes && matches!(self.goal, Goal::Wall { .. });
        if !(cone.allows(wp) || (computed && self.nodes[v].bend && leaves_free(&self.nodes[v], wp))) {
            return;
        }
        if wn.bend && wrap_side(wn, vp).is_none() {
            return;
        }
        let dw = vp.dist(wp);
        let gw = gv + dw;
        if gw >= g[w] {
            return;
        }
        let turn_ok = match up {
            Some(u) => cross.iter().all(|&(c, d)| oi(c, d, u) * oi(c, d, wp) >= 0),
            None => true,
        };
        if !turn_ok {
            return;
        }
        let ncones = best_cone.len();
        if ncones > 0 {
            let ang = wrap2pi((wp.y - vp.y).atan2(wp.x - vp.x));
            let c = ((ang / (2.0 * PI)) * ncones as f64) as usize % ncones;
            if best_cone[c].0 <= dw || !self.dom.leg_ok(vp, wp, scratch) {
                return;
            }
            best_cone[c] = (dw, w as u32);
            return;
        }
        self.stats.1.set(self.stats.1.get() + 1);
        if !self.dom.leg_ok(vp, wp, scratch) {
            return;
        }
        g[w] = gw;
        parent[w] = v as u32;
        heap.push(HeapItem { f: gw + weight * self.goal.h(wp), g: gw, idx: w as u32 });
    }

    /// The open angular interval that obstacle i hides from x beyond the farthest point of
    /// its facing edges.
    /// None when x is on or in its bounding box, or the interval is degenerate.
    fn occluder(&self, x: P2, i: usize) -> Option<Occ> {
        let ob = &self.dom.obs[i];
        let bb = crate::geom::Aabb::of_points(&ob.pts);
        if bb.contains(x) {
            return None;
        }
        // Extreme vertices by exact orientation (x is outside the convex obstacle, so its
        // vertices span less than 180° from x); among collinear ones, the nearest.
        let (mut lo_pt, mut hi_pt, mut far) = (ob.pts[0], ob.pts[0], 0.0f64);
        for &q in &ob.pts {
            match orient(x, lo_pt, q) {
                Ordering::Less => lo_pt = q,
                Ordering::Equal if q.dist_2(x) < lo_pt.dist_2(x) => lo_pt = q,
                _ => {}
            }
            match orient(x, hi_pt, q) {
                Ordering::Greater => hi_pt = q,
                Ordering::Equal if q.dist_2(x) < hi_pt.dist_2(x) => hi_pt = q,
                _ => {}
            }
        }
        // Every ray strictly inside the interval enters the interior through an edge that
        // faces x, so beyond the farthest end of a facing edge the ray is inside or past.
        let n = ob.pts.len();
        if ob.kind == super::visibility::ObKind::Seg {
            far = ob.pts[0].dist(x).max(ob.pts[1].dist(x));
        } else {
            for k in 0..n {
                let (a, b) = (ob.pts[k], ob.pts[(k + 1) % n]);
                if orient(a, b, x) == Ordering::Less {
                    far = far.max(a.dist(x)).max(b.dist(x));
                }
            }
        }
        if orient(x, lo_pt, hi_pt) != Ordering::Greater {
            return None;
        }
        let lo = (lo_pt.y - x.y).atan2(lo_pt.x - x.x);
        let mut hi = (hi_pt.y - x.y).atan2(hi_pt.x - x.x);
        if hi < lo {
            hi += 2.0 * PI;
        }
        if hi - lo <= 4.0 * MARGIN {
            return None;
        }
        Some(Occ { far, lo: lo + MARGIN, hi: hi - MARGIN, ob: i as u32, lo_pt, hi_pt })
    }

    /// Sealed scenes: do obstacles a and b touch at a point of the ray from x through pa and
    /// pb (their extreme vertices on a common ray)? Then the ray cannot pass between them.
    fn seals(&self, x: P2, a: u32, pa: P2, b: u32, pb: P2) -> bool {
        if !self.dom.sealed || orient(x, pa, pb) != Ordering::Equal {
            return false;
        }
        if pa == pb {
            return true;
        }
        let on = |ob: u32, q: P2| {
            let o = &self.dom.obs[ob as usize];
            let n = o.pts.len();
            (0..n).any(|k| crate::geom::on_segment(o.pts[k], o.pts[(k + 1) % n], q))
        };
        on(a, pb) || on(b, pa)
    }

    /// Are all directions of the cone [a0, a0+width] hidden beyond radius r (by occluders
    /// lying within r, or by the bounding box of all vertices)?
    fn covered(&self, x: P2, r: f64, a0: f64, width: f64, occ: &[Occ]) -> bool {
        // Pieces of open intervals in cone coordinates: (start, end, start closed, end
        // closed, obstacle and extreme vertex at the start, at the end). A piece cut at the
        // cone's start direction is closed there.
        type End = Option<(u32, P2)>;
        let mut iv: Vec<(f64, f64, bool, bool, End, End)> = Vec::with_capacity(occ.len() + 8);
        let push = |lo: f64, hi: f64, le: End, he: End, iv: &mut Vec<(f64, f64, bool, bool, End, End)>| {
            let len = hi - lo;
            if len <= 0.0 {
                return;
            }
            let s = wrap2pi(lo - a0);
            if s + len > 2.0 * PI {
                iv.push((s, 2.0 * PI, false, true, le, None));
                iv.push((0.0, s + len - 2.0 * PI, true, false, None, he));
            } else {
                iv.push((s, s + len, false, false, le, he));
            }
        };
        let rr = r * (1.0 - 1e-12);
        for o in occ {
            if o.far < rr {
                push(o.lo, o.hi, Some((o.ob, o.lo_pt)), Some((o.ob, o.hi_pt)), &mut iv);
            }
        }
        let b = self.bbox;
        for (dist, centre) in [(b.max.x - x.x, 0.0), (x.x - b.min.x, PI), (b.max.y - x.y, PI / 2.0), (x.y - b.min.y, -PI / 2.0)] {
            if dist < rr {
                let half = (dist / rr).clamp(-1.0, 1.0).acos() - MARGIN;
                if half > 0.0 {
                    push(centre - half, centre + half, None, None, &mut iv);
                }
            }
        }
        iv.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.2.cmp(&a.2)));
        let (mut cur, mut cur_closed, mut cur_end): (f64, bool, End) = (0.0, false, None);
        for (s, e, sc, ec, se, ee) in iv.iter().copied() {
            if !(s < cur || (s == cur && (sc || cur_closed))) {
                // A gap. Sealed scenes: a hair-width gap between two obstacles that touch on
                // the ray between them is closed.
                let bridged = s - cur < 3.0 * MARGIN
                    && matches!((cur_end, se), (Some((a, pa)), Some((b2, pb))) if self.seals(x, a, pa, b2, pb));
                if !bridged {
                    return false;
                }
            }
            if e > cur || (e == cur && ec) {
                cur = e;
                cur_closed = ec;
                cur_end = ee;
            }
            if cur > width || (cur == width && cur_closed) {
                return true;
            }
        }
        false
    }
}

/// An occluder: beyond distance `far`, directions strictly between `lo` and `hi` (radians,
/// shrunk by a margin) are hidden; `lo_pt`/`hi_pt` are the extreme vertices of obstacle `ob`.
pub(crate) struct Occ {
    far: f64,
    lo: f64,
    hi: f64,
    ob: u32,
    lo_pt: P2,
    hi_pt: P2,
}

/// A uniform grid over the vertices' bounding box: the vertices in each cell, and the
/// occluding (convex) obstacles whose bounding box meets each cell. Scanning rings of cells
/// around v visits vertices roughly by distance: after ring k, every unvisited vertex is at
/// least k·cs away.
struct CellGrid {
    x0: f64,
    y0: f64,
    cs: f64,
    nx: usize,
    ny: usize,
    node_start: Vec<u32>,
    node_items: Vec<u32>,
    ob_start: Vec<u32>,
    ob_items: Vec<u32>,
}

impl CellGrid {
    fn new(dom: &Domain, pts: &[P2], bbox: crate::geom::Aabb) -> CellGrid {
        let (w, h) = (bbox.width().max(1e-9), bbox.height().max(1e-9));
        let cs = ((w * h / pts.len().max(1) as f64) * 3.0).sqrt().max(w.max(h) / 4096.0).max(1e-9);
        let nx = ((w / cs).floor() as usize + 1).min(4096);
        let ny = ((h / cs).floor() as usize + 1).min(4096);
        let mut g = CellGrid { x0: bbox.min.x, y0: bbox.min.y, cs, nx, ny, node_start: vec![], node_items: vec![], ob_start: vec![], ob_items: vec![] };
        let cells: Vec<usize> = pts.iter().map(|&p| {
            let (i, j) = g.cell_of(p);
            j * nx + i
        }).collect();
        let (s, it) = csr(nx * ny, cells.iter().enumerate().map(|(k, &c)| (c, k as u32)));
        g.node_start = s;
        g.node_items = it;
        let mut pairs = vec![];
        for (k, ob) in dom.obs.iter().enumerate() {
            if ob.kind == super::visibility::ObKind::Frame || !ob.convex {
                continue;
            }
            let bb = crate::geom::Aabb::of_points(&ob.pts);
            let (i0, j0) = g.cell_of(bb.min);
            let (i1, j1) = g.cell_of(bb.max);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    pairs.push((j * nx + i, k as u32));
                }
            }
        }
        let (s, it) = csr(nx * ny, pairs.into_iter());
        g.ob_start = s;
        g.ob_items = it;
        g
    }
    #[inline]
    fn cell_of(&self, p: P2) -> (usize, usize) {
        let i = ((p.x - self.x0) / self.cs).floor().clamp(0.0, (self.nx - 1) as f64) as usize;
        let j = ((p.y - self.y0) / self.cs).floor().clamp(0.0, (self.ny - 1) as f64) as usize;
        (i, j)
    }
    fn max_ring(&self, i: usize, j: usize) -> usize {
        i.max(self.nx - 1 - i).max(j).max(self.ny - 1 - j)
    }
    #[inline]
    fn nodes_in(&self, c: usize) -> &[u32] {
        &self.node_items[self.node_start[c] as usize..self.node_start[c + 1] as usize]
    }
    #[inline]
    fn obs_in(&self, c: usize) -> &[u32] {
        &self.ob_items[self.ob_start[c] as usize..self.ob_start[c + 1] as usize]
    }
}

fn csr(n: usize, pairs: impl Iterator<Item = (usize, u32)>) -> (Vec<u32>, Vec<u32>) {
    let pairs: Vec<(usize, u32)> = pairs.collect();
    let mut start = vec![0u32; n + 1];
    for &(c, _) in &pairs {
        start[c + 1] += 1;
    }
    for c in 0..n {
        start[c + 1] += start[c];
    }
    let mut fill = start.clone();
    let mut items = vec![0u32; pairs.len()];
    for &(c, x) in &pairs {
        items[fill[c] as usize] = x;
        fill[c] += 1;
    }
    (start, items)
}
