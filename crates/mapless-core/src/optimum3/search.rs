//! The two searches of the bracket: the upper path (A* over Steiner points, every leg tested
//! exactly) and the lower bound (a shortest path in a relaxation, see the module doc of
//! `optimum3`).

use super::exact::{dist, Box3, P3};
use super::problem::{Goal3, Problem};
use rstar::primitives::GeomWithData;
use rstar::{RTree, AABB};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

/// A piece of an obstacle edge (or of the target plane's cross-section with a box face or the
/// bounds): the segment a–b, its midpoint and a radius r with |x − mid| ≤ r for every x of it.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    pub a: P3,
    pub b: P3,
    pub mid: P3,
    pub r: f64,
    /// Reaching this piece is reaching the target (the target point, or a piece in the plane).
    pub goal: bool,
    /// The whole edge the piece lies on (for sliding a bend along it).
    pub edge: (P3, P3),
    /// The axis the piece runs along (None for a point).
    pub axis: Option<usize>,
}

impl Cell {
    pub fn point(p: P3, goal: bool) -> Cell {
        Cell { a: p, b: p, mid: p, r: 0.0, goal, edge: (p, p), axis: None }
    }

    /// The axis-parallel segment a–b (one coordinate differs) cut into `k` pieces; the pieces'
    /// end points are shared, so they cover the segment exactly.
    pub fn split_segment(a: P3, b: P3, k: usize, goal: bool, edge: (P3, P3), out: &mut Vec<Cell>) {
        let k = k.max(1);
        let mut prev = a;
        for i in 1..=k {
            let next = if i == k {
                b
            } else {
                let t = i as f64 / k as f64;
                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]
            };
            out.push(Cell::piece(prev, next, goal, edge));
            prev = next;
        }
    }

    pub fn piece(a: P3, b: P3, goal: bool, edge: (P3, P3)) -> Cell {
        let mid = [(a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5, (a[2] + b[2]) * 0.5];
        // r bounds |x − mid| for x on a–b: the larger end distance, rounded up with room for
        // the rounding of mid and of the distance itself.
        // (An oblique piece, on a prism's end outline, has rounded interior division points: the
        // margin 1e-15·max|coordinate| covers their distance from the true edge.)
        let big = a.iter().chain(b.iter()).fold(0.0f64, |m, x| m.max(x.abs()));
        let r = (dist(&a, &mid).max(dist(&b, &mid)) * (1.0 + 1e-12) + 1e-15 * big).next_up();
        let moving: Vec<usize> = (0..3).filter(|&k| a[k] != b[k]).collect();
        // the axis only for an axis-parallel piece (the "same line" rule and the slack need it)
        let axis = if moving.len() == 1 { Some(moving[0]) } else { None };
        Cell { a, b, mid, r, goal, edge, axis }
    }

    pub fn halves(&self, k: usize) -> Vec<Cell> {
        let mut out = vec![];
        Cell::split_segment(self.a, self.b, k, self.goal, self.edge, &mut out);
        out
    }
}

#[derive(PartialEq)]
struct Key(f64, usize);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> Ordering {
        // min-heap on the key, ties by index
        o.0.partial_cmp(&self.0).unwrap_or(Ordering::Equal).then_with(|| o.1.cmp(&self.1))
    }
}

type PointTree = RTree<GeomWithData<P3, usize>>;

fn point_tree(pts: impl Iterator<Item = (usize, P3)>) -> PointTree {
    RTree::bulk_load(pts.map(|(i, p)| GeomWithData::new(p, i)).collect())
}

/// The candidates u with |v u| + h(u) ≤ s. For a point target they lie in the ellipsoid with
/// foci v and t and major axis s: its bounding box (semi-axes a = s/2 along t − v, b =
/// √(a² − |vt|²/4) across; half-extent √(a²e_k² + b²(1 − e_k²)) on axis k, e the unit axis). For
/// an axis plane x_a = c, with Δ the progress of u towards the plane from v: h(u) ≥ h(v) − Δ, so
/// |vu| ≤ B + Δ with B = s − h(v); hence Δ ≥ −B/2, |vu| ≤ s, and the distance across the axis
/// is at most √(B² + 2B·s). Other planes: the ball about v of radius s (h ≥ 0). A float box
/// widened by a margin: it can only hold too much.
fn candidate_box(prob: &Problem, v: &P3, s: f64) -> Option<AABB<P3>> {
    if !s.is_finite() {
        return None;
    }
    let (lo, hi) = match &prob.goal {
        Goal3::Point(t) => {
            let c = [(v[0] + t[0]) * 0.5, (v[1] + t[1]) * 0.5, (v[2] + t[2]) * 0.5];
            let a = (s * 0.5).max(0.0);
            let f = dist(v, t);
            let b2 = (a * a - 0.25 * f * f).max(0.0);
            let mut lo = [0.0; 3];
            let mut hi = [0.0; 3];
            for k in 0..3 {
                let e = if f > 0.0 { (t[k] - v[k]) / f } else { 0.0 };
                let h = (a * a * e * e + b2 * (1.0 - e * e)).max(0.0).sqrt().min(a);
                lo[k] = c[k] - h;
                hi[k] = c[k] + h;
            }
            (lo, hi)
        }
        Goal3::Plane { p, axis: Some(ax), .. } => {
            let b = (s - prob.h(v)).max(0.0);
            let w = (b * b + 2.0 * b * s).sqrt().min(s);
            let mut lo = [v[0] - w, v[1] - w, v[2] - w];
            let mut hi = [v[0] + w, v[1] + w, v[2] + w];
            if p[*ax] >= v[*ax] {
                lo[*ax] = v[*ax] - 0.5 * b;
                hi[*ax] = v[*ax] + s;
            } else {
                lo[*ax] = v[*ax] - s;
                hi[*ax] = v[*ax] + 0.5 * b;
            }
            (lo, hi)
        }
        Goal3::Plane { .. } => ([v[0] - s, v[1] - s, v[2] - s], [v[0] + s, v[1] + s, v[2] + s]),
    };
    let big = lo.iter().chain(hi.iter()).fold(s.abs(), |m, x| m.max(x.abs()));
    let pad = big * 1e-9 + 1e-300;
    Some(AABB::from_corners([lo[0] - pad, lo[1] - pad, lo[2] - pad], [hi[0] + pad, hi[1] + pad, hi[2] + pad]))
}

/// What the lower search found: `bound` ≤ d(S) − h(start) (see the module doc), and the cells
/// of the relaxation's shortest path when it reached the goal.
pub(crate) struct LowerResult {
    pub bound: f64,
    pub path: Option<Vec<usize>>,
    pub expanded: usize,
    /// The cells settled (their key at most `bound`).
    pub settled: Vec<usize>,
}

/// The relaxation's shortest path, by Dijkstra on the potential-reduced costs (all ≥ 0):
/// node 0 is the start (radius 0), `cells` the pieces; the goal is reached from a goal piece,
/// or (plane target) from a piece whose shortened perpendicular clears the shrunk boxes.
/// `budget` prunes every partial path whose reduced cost exceeds it (U − h(s): no sequence of
/// the shortest path's pieces costs more). Stops after `max_expanded` expansions: the smallest
/// key still open is then the bound (Dijkstra's invariant).
pub(crate) fn lower_search(prob: &Problem, cells: &[Cell], budget: f64, max_expanded: usize) -> LowerResult {
    // States are (cell, flag): flag 1 when the cell was reached by an arc along its own line. A
    // shortest path has no straight bend (drop it), so no two consecutive legs on one line:
    // after an arc along a line the next arc leaves it (a run along an edge is one arc).
    let n = cells.len();
    let goal = 2 * n; // the virtual goal state
    let tree = point_tree(cells.iter().enumerate().map(|(i, c)| (i, c.mid)));
    let r_max = cells.iter().fold(0.0f64, |m, c| m.max(c.r));
    let hs: Vec<f64> = cells.iter().map(|c| prob.h(&c.mid)).collect();
    let lines: Vec<Option<(usize, u64, u64)>> = cells.iter().map(line_of).collect();
    let mut g = vec![f64::INFINITY; 2 * n + 1];
    let mut parent = vec![usize::MAX; 2 * n + 1];
    let mut closed = vec![false; 2 * n + 1];
    let mut heap = BinaryHeap::new();
    g[0] = 0.0;
    heap.push(Key(0.0, 0));
    let mut expanded = 0;
    let settled_cells = |closed: &[bool]| (0..n).filter(|&i| closed[2 * i] || closed[2 * i + 1]).collect::<Vec<_>>();
    while let Some(Key(k, sv)) = heap.pop() {
        if closed[sv] || k > g[sv] {
            continue;
        }
        if sv == goal {
            let mut path = vec![];
            let mut x = parent[goal];
            while x != usize::MAX {
                path.push(x / 2);
                x = parent[x];
            }
            path.reverse();
            return LowerResult { bound: k, path: Some(path), expanded, settled: settled_cells(&closed) };
        }
        if expanded >= max_expanded {
            return LowerResult { bound: k, path: None, expanded, settled: vec![] };
        }
        closed[sv] = true;
        expanded += 1;
        let (v, along) = (sv / 2, sv % 2 == 1);
        let cv = &cells[v];
        // the goal edge
        if k < g[goal] && (cv.goal || perpendicular_clears(prob, cv)) {
            g[goal] = k;
            parent[goal] = sv;
            heap.push(Key(k, goal));
        }
        let reach = budget - k + hs[v] + 2.0 * cv.r + 2.0 * r_max;
        let mut relax = |u: usize| {
            if u == v {
                return;
            }
            let same = lines[v].is_some() && lines[v] == lines[u];
            if same && along {
                return;
            }
            let su = 2 * u + same as usize;
            if closed[su] {
                return;
            }
            let cu = &cells[u];
            let c = (dist(&cv.mid, &cu.mid) + hs[u] - hs[v] - slack(prob, cv, cu)).max(0.0);
            let gu = k + c;
            if gu > budget || gu >= g[su] {
                return;
            }
            if prob.lower_blocked(&cv.mid, &cu.mid, cv.r, cu.r) {
                return;
            }
            g[su] = gu;
            parent[su] = sv;
            heap.push(Key(gu, su));
        };
        match candidate_box(prob, &cv.mid, reach) {
            Some(env) => {
                for it in tree.locate_in_envelope(&env) {
                    relax(it.data);
                }
            }
            None => {
                for u in 0..n {
                    relax(u);
                }
            }
        }
    }
    LowerResult { bound: f64::INFINITY, path: None, expanded, settled: vec![] }
}

/// The line a piece lies on: its axis and its two fixed coordinates (exact).
fn line_of(c: &Cell) -> Option<(usize, u64, u64)> {
    let k = c.axis?;
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    Some((k, (c.mid[i] + 0.0).to_bits(), (c.mid[j] + 0.0).to_bits()))
}

/// A bound on |F(p, q) − F(m_a, m_b)| over p in cell a, q in cell b, F(p, q) = |pq| + h(q) −
/// h(p): p moves by at most r_a along a's edge direction e_a, q by r_b along e_b, and the
/// derivative along e_a is e_a·(û(p − q) − ∇h(p)), each term at most 1 in size and, for
/// x = p − q with |x − x₀| ≤ ρ = r_a + r_b, |e·x|/|x| ≤ (|e·x₀| + ρ)/(|x₀| − ρ) (the same for
/// û(p − t) with ρ = r_a; ∇h = ±n̂ for a plane). So |ΔF| ≤ r_a·L_a + r_b·L_b ≤ 2r_a + 2r_b.
fn slack(prob: &Problem, a: &Cell, b: &Cell) -> f64 {
    let dir = |c: &Cell, x0: &P3, rho: f64| -> f64 {
        let ax = match c.axis {
            Some(k) => k,
            None => return 1.0,
        };
        let n = dist(x0, &[0.0; 3]);
        if n <= rho * 1.000001 {
            return 1.0;
        }
        (((x0[ax].abs() + rho) / (n - rho)) * (1.0 + 1e-9)).min(1.0)
    };
    let x0 = [a.mid[0] - b.mid[0], a.mid[1] - b.mid[1], a.mid[2] - b.mid[2]];
    let rho = a.r + b.r;
    let grad_h = |c: &Cell| -> f64 {
        match &prob.goal {
            Goal3::Point(t) => {
                let y0 = [c.mid[0] - t[0], c.mid[1] - t[1], c.mid[2] - t[2]];
                dir(c, &y0, c.r)
            }
            Goal3::Plane { n, norm, .. } => match c.axis {
                Some(k) => ((n[k].abs() / norm) * (1.0 + 1e-9)).min(1.0),
                None => 1.0,
            },
        }
    };
    let la = if a.r > 0.0 { dir(a, &x0, rho) + grad_h(a) } else { 0.0 };
    let lb = if b.r > 0.0 { dir(b, &x0, rho) + grad_h(b) } else { 0.0 };
    (a.r * la + b.r * lb) * (1.0 + 1e-9)
}

/// Plane targets: the perpendicular from the piece's midpoint, shortened by r, clears the boxes
/// shrunk by r. (If the shortest path's last leg is perpendicular from a point x of the piece,
/// that leg moved by mid − x is within r of it, so it clears the shrunk boxes, and it covers the
/// perpendicular from mid up to distance h(x) ≥ h(mid) − r.)
fn perpendicular_clears(prob: &Problem, c: &Cell) -> bool {
    let (p, k) = match &prob.goal {
        Goal3::Plane { p, axis: Some(k), .. } => (p, *k),
        _ => return false,
    };
    let m = c.mid;
    let left = (m[k] - p[k]).abs() - c.r;
    if left <= 0.0 {
        return true;
    }
    let mut e = m;
    // the end at distance ≤ left from m towards the plane, rounded towards m
    if m[k] > p[k] {
        e[k] = (m[k] - left).next_up().min(m[k]);
    } else {
        e[k] = (m[k] + left).next_down().max(m[k]);
    }
    !prob.lower_blocked(&m, &e, c.r, c.r)
}

/// A node of the upper search: a point, the edges it may slide along, and whether it lies on
/// the target.
#[derive(Clone, Debug)]
pub(crate) struct UNode {
    pub p: P3,
    pub edges: Vec<(P3, P3)>,
    pub on_goal: bool,
}

/// An upper path: its points from the start to the end on the target, with the edges each
/// interior point may slide along; `perpendicular` when the last leg is the foot of the point
/// before it (plane targets), otherwise the end is a node on the target.
#[derive(Clone, Debug)]
pub(crate) struct UPath {
    pub pts: Vec<P3>,
    pub slide: Vec<Vec<(P3, P3)>>,
    pub end_slide: Option<(P3, P3)>,
}

/// A* over `nodes` (node 0 the start), every leg tested exactly; the goal through
/// `Problem::goal_leg` or a node on the target. Only paths shorter than `cap` are kept.
pub(crate) fn upper_search(prob: &Problem, nodes: &[UNode], cap: f64, max_expanded: usize) -> Option<UPath> {
    let n = nodes.len();
    let goal = n;
    let tree = point_tree(nodes.iter().enumerate().map(|(i, c)| (i, c.p)));
    let hs: Vec<f64> = nodes.iter().map(|c| prob.h(&c.p)).collect();
    let mut g = vec![f64::INFINITY; n + 1];
    let mut parent = vec![usize::MAX; n + 1];
    let mut goal_end = [0.0; 3];
    let mut closed = vec![false; n + 1];
    let mut heap = BinaryHeap::new();
    g[0] = 0.0;
    heap.push(Key(hs[0], 0));
    let mut best = cap;
    let mut expanded = 0;
    while let Some(Key(f, v)) = heap.pop() {
        if closed[v] {
            continue;
        }
        if v == goal || f >= best || expanded >= max_expanded {
            break;
        }
        closed[v] = true;
        expanded += 1;
        let gv = g[v];
        let pv = nodes[v].p;
        let leg = if nodes[v].on_goal { Some((pv, 0.0)) } else { prob.goal_leg(&pv) };
        if let Some((end, len)) = leg {
            if gv + len < g[goal] && gv + len < best {
                g[goal] = gv + len;
                parent[goal] = v;
                goal_end = end;
                best = gv + len;
                heap.push(Key(gv + len, goal));
            }
        }
        let mut relax = |u: usize| {
            if closed[u] || u == v {
                return;
            }
            let gu = gv + dist(&pv, &nodes[u].p);
            if gu + hs[u] >= best || gu >= g[u] {
                return;
            }
            if !prob.leg_ok(&pv, &nodes[u].p) {
                return;
            }
            g[u] = gu;
            parent[u] = v;
            heap.push(Key(gu + hs[u], u));
        };
        match candidate_box(prob, &pv, best - gv) {
            Some(env) => {
                for it in tree.locate_in_envelope(&env) {
                    relax(it.data);
                }
            }
            None => {
                for u in 0..n {
                    relax(u);
                }
            }
        }
    }
    if parent[goal] == usize::MAX {
        return None;
    }
    Some(build_upath(prob, nodes, &parent, goal, goal_end))
}

fn build_upath(prob: &Problem, nodes: &[UNode], parent: &[usize], goal: usize, end: P3) -> UPath {
    let mut ids = vec![];
    let mut x = parent[goal];
    while x != usize::MAX {
        ids.push(x);
        x = parent[x];
    }
    ids.reverse();
    let seq: Vec<UNode> = ids.iter().map(|&i| nodes[i].clone()).collect();
    upath_of(prob, &seq, end)
}

/// The path through `seq` (seq[0] the start) ending at `end` on the target.
fn upath_of(prob: &Problem, seq: &[UNode], end: P3) -> UPath {
    let mut pts: Vec<P3> = seq.iter().map(|u| u.p).collect();
    let mut slide: Vec<Vec<(P3, P3)>> = seq.iter().skip(1).map(|u| u.edges.clone()).collect();
    let mut end_slide = None;
    if end == *pts.last().unwrap() {
        if seq.len() > 1 {
            let e = slide.pop().unwrap_or_default();
            end_slide = e.into_iter().find(|e| prob.on_goal(&e.0) && prob.on_goal(&e.1));
        }
    } else {
        pts.push(end);
    }
    UPath { pts, slide, end_slide }
}

/// The nearest boxes' corners and edge midpoints, read lazily: an A* that scales to large
/// scenes for the first upper path (from each node, the nodes of the `k` boxes nearest to it).
pub(crate) fn upper_knn(prob: &Problem, k: usize, max_expanded: usize) -> Option<UPath> {
    // obstacles: the boxes, then the prisms; obstacle o's nodes are ids offsets[o] + 1 ..
    // offsets[o + 1] + 1 (a box: 8 corners and 12 edge midpoints; a prism of k vertices: 2k
    // corners and 3k edge midpoints)
    let boxes = &prob.boxes.boxes;
    let prisms = &prob.prisms.prisms;
    let nb = boxes.len();
    let mut offsets = vec![0usize];
    for _ in boxes {
        offsets.push(offsets.last().unwrap() + 20);
    }
    for p in prisms {
        offsets.push(offsets.last().unwrap() + 5 * p.sec.len());
    }
    let env = |o: usize| if o < nb { boxes[o] } else { prisms[o - nb].aabb };
    let tree: RTree<BoxItem> = RTree::bulk_load((0..nb + prisms.len()).map(|i| BoxItem { i, b: env(i) }).collect());
    let mid = |e: &(P3, P3)| [(e.0[0] + e.1[0]) * 0.5, (e.0[1] + e.1[1]) * 0.5, (e.0[2] + e.1[2]) * 0.5];
    let node = |id: usize| -> UNode {
        let o = offsets.partition_point(|&x| x <= id - 1) - 1;
        let l = id - 1 - offsets[o];
        let (corners, edges): (Vec<P3>, Vec<(P3, P3)>) =
            if o < nb { (boxes[o].corners().to_vec(), boxes[o].edges().to_vec()) } else { (prisms[o - nb].corners(), prisms[o - nb].edges()) };
        if l < corners.len() {
            let c = corners[l];
            let at = edges.iter().filter(|e| e.0 == c || e.1 == c).copied().collect();
            UNode { p: c, edges: at, on_goal: prob.on_goal(&c) }
        } else {
            let e = edges[l - corners.len()];
            let m = mid(&e);
            UNode { p: m, edges: vec![e], on_goal: prob.on_goal(&m) }
        }
    };
    let start = UNode { p: prob.start, edges: vec![], on_goal: prob.on_goal(&prob.start) };
    let mut g: HashMap<usize, f64> = HashMap::new();
    let mut parent: HashMap<usize, usize> = HashMap::new();
    let mut closed: HashMap<usize, ()> = HashMap::new();
    let mut heap = BinaryHeap::new();
    const GOAL: usize = usize::MAX - 1;
    let mut goal_end = [0.0; 3];
    g.insert(0, 0.0);
    heap.push(Key(prob.h(&prob.start), 0));
    let mut expanded = 0;
    let mut best = f64::INFINITY;
    let get = |id: usize| if id == 0 { start.clone() } else { node(id) };
    while let Some(Key(f, v)) = heap.pop() {
        if closed.contains_key(&v) {
            continue;
        }
        if v == GOAL || f >= best || expanded >= max_expanded {
            break;
        }
        closed.insert(v, ());
        expanded += 1;
        let nv = get(v);
        let gv = g[&v];
        let leg = if nv.on_goal { Some((nv.p, 0.0)) } else { prob.goal_leg(&nv.p) };
        if let Some((end, len)) = leg {
            if gv + len < best {
                best = gv + len;
                g.insert(GOAL, best);
                parent.insert(GOAL, v);
                goal_end = end;
                heap.push(Key(best, GOAL));
            }
        }
        for item in tree.nearest_neighbor_iter(&nv.p).take(k) {
            for l in 0..offsets[item.i + 1] - offsets[item.i] {
                let u = 1 + offsets[item.i] + l;
                if closed.contains_key(&u) {
                    continue;
                }
                let nu = node(u);
                let gu = gv + dist(&nv.p, &nu.p);
                if gu + prob.h(&nu.p) >= best || gu >= *g.get(&u).unwrap_or(&f64::INFINITY) {
                    continue;
                }
                if !prob.leg_ok(&nv.p, &nu.p) {
                    continue;
                }
                g.insert(u, gu);
                parent.insert(u, v);
                heap.push(Key(gu + prob.h(&nu.p), u));
            }
        }
    }
    let mut x = *parent.get(&GOAL)?;
    let mut ids = vec![x];
    while let Some(&p) = parent.get(&x) {
        ids.push(p);
        x = p;
    }
    ids.reverse();
    let seq: Vec<UNode> = ids.iter().map(|&i| get(i)).collect();
    Some(upath_of(prob, &seq, goal_end))
}

struct BoxItem {
    i: usize,
    b: Box3,
}

impl rstar::RTreeObject for BoxItem {
    type Envelope = AABB<P3>;
    fn envelope(&self) -> AABB<P3> {
        AABB::from_corners(self.b.lo, self.b.hi)
    }
}

impl rstar::PointDistance for BoxItem {
    fn distance_2(&self, p: &P3) -> f64 {
        rstar::RTreeObject::envelope(self).distance_2(p)
    }
}
