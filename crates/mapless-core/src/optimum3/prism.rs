//! Prisms (§7.1's general cylinders along x) in the 3-D optimum: the exact leg test, their edges
//! and corners (Steiner points), and the lower bound's tapered test.
//!
//! A prism is P = [x0, x1] × S with S a simple polygon in the (y, z)-plane, stored
//! counter-clockwise; its interior (open) is (x0, x1) × int S.
//!
//! # The exact leg test
//! The closed segment p→q meets the open prism iff its part over the open slab x0 < x < x1 has
//! a yz-projection that meets int S. That part is the segment between two points A and B of pq,
//! each either p, q, or the point of pq at x = x0 or x = x1 (a rational point, never rounded: it is
//! kept symbolic, `SPt::AtX`). Its projection is a closed segment [A, B] of the yz-line ℓ of pq
//! (the slab end points are excluded from the open slab, but int S is open, so a closed segment
//! with A ≠ B meets int S iff the open one does). When the motion is along x (same yz) the
//! question is whether p's yz is strictly inside S. Otherwise [A, B] meets int S iff
//! (a) A or B is strictly inside S; or (b) it crosses an edge properly (the edge's ends strictly
//! on either side of ℓ, A and B strictly on either side of the edge's line); or (c) it passes
//! through a vertex w strictly between A and B with ±d (d the direction of ℓ) strictly inside
//! the interior angle at w; or (d) A (B) lies on S's boundary and d (−d) points strictly into
//! int S there. (Complete: walk from a point of [A, B] inside S towards A; the first boundary
//! point met is A itself (d), or an edge point crossed properly (b) — the segment is not along
//! that edge there, else the boundary would have been met earlier — or a vertex (c).)
//!
//! Every sign is an exact predicate on the input coordinates:
//! - the side of A = (point at x = xa) of the line uv: with a = (xa, u), b = (xa, v),
//!   det[b − a; p − a; q − a] = O_p (q_x − xa) + O_q (xa − p_x) = O(u, v, A)·(q_x − p_x), where
//!   O_w = orient2d(u, v, w); the determinant is −`robust::orient3d(a, b, p, q)`, exact;
//! - a coordinate of A against a value w: (A_c − w)(q_x − p_x) = −orient2d((p_x, p_c),
//!   (q_x, q_c), (xa, w)), exact;
//! - the side of ℓ's direction against an edge vector v − u: cross(v − u, d) = O_q − O_p =
//!   −det[(0, v − u); (1, p − u); (1, q − u)] = `robust::orient3d((0,u), (0,v), (1,p), (1,q))`;
//! - the side of a vertex of ℓ: orient2d(p_yz, q_yz, w).
//!
//! # The lower bound
//! The tapered test ("is some point of the segment m_a–m_b, at λ, strictly inside the prism shrunk
//! by (1−λ)r_a + λr_b?", see the module doc of `optimum3`) is answered on the triangles of an ear
//! clipping of S: each triangular prism is convex, the intersection of five half-spaces, and a
//! ball is inside it iff its centre is at least its radius inside each; each condition is linear
//! in λ, evaluated in floats against a margin far above their rounding. A point found is inside a
//! triangle's prism shrunk by ρ, so the ball of radius ρ about it is inside the open prism: "blocked"
//! is never said wrongly. (The triangles need not cover S: fewer triangles only block less, so the
//! bound stays sound; it is tighter when they do.) A convex section is one piece. A non-convex
//! one also gets a direct witness search, since a segment along a seam of the triangulation
//! is inside no shrunk triangle: the candidates are the λ where the segment's yz crosses a
//! seam's line and the middle of the slab's λ-range (a segment along a seam). A candidate
//! counts only when verified at that single λ: x inside the slab by
//! ρ + m, yz strictly inside S (exact point-in-polygon of the rounded point) at distance more
//! than ρ + m from every edge (m a margin far above the rounding of X(λ) and the distances).
//! The search may miss a witness (the bound is then weaker), never invent one.

use super::exact::{along, Box3, Indexed, P3};
use rstar::RTree;

type P2 = [f64; 2];

#[derive(Clone, Debug)]
pub struct Prism3 {
    pub x0: f64,
    pub x1: f64,
    /// Counter-clockwise in (y, z).
    pub sec: Vec<P2>,
    /// Convex pieces of `sec` (vertex indices, counter-clockwise): `sec` itself when it is
    /// convex, else the triangles of an ear clipping.
    pub tris: Vec<Vec<usize>>,
    /// The diagonals between the pieces (vertex index pairs).
    pub seams: Vec<(usize, usize)>,
    pub aabb: Box3,
}

fn o2(a: P2, b: P2, c: P2) -> f64 {
    robust::orient2d(robust::Coord { x: a[0], y: a[1] }, robust::Coord { x: b[0], y: b[1] }, robust::Coord { x: c[0], y: c[1] })
}

fn o3(a: P3, b: P3, c: P3, d: P3) -> f64 {
    let k = |p: P3| robust::Coord3D { x: p[0], y: p[1], z: p[2] };
    robust::orient3d(k(a), k(b), k(c), k(d))
}

fn sgn(x: f64) -> i32 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

fn yz(p: &P3) -> P2 {
    [p[1], p[2]]
}

impl Prism3 {
    pub fn new(x0: f64, x1: f64, sec: Vec<P2>) -> Prism3 {
        let k = sec.len();
        let convex = (0..k).all(|i| o2(sec[(i + k - 1) % k], sec[i], sec[(i + 1) % k]) >= 0.0);
        let tris = if convex { vec![(0..k).collect()] } else { ear_clip(&sec).into_iter().map(|t| t.to_vec()).collect() };
        let (mut lo, mut hi) = ([x0, f64::INFINITY, f64::INFINITY], [x1, f64::NEG_INFINITY, f64::NEG_INFINITY]);
        for v in &sec {
            for k in 0..2 {
                lo[k + 1] = lo[k + 1].min(v[k]);
                hi[k + 1] = hi[k + 1].max(v[k]);
            }
        }
        let mut seams = vec![];
        for t in &tris {
            for e in 0..t.len() {
                let (i, j) = (t[e], t[(e + 1) % t.len()]);
                let side = j == (i + 1) % k || i == (j + 1) % k;
                if !side && i < j {
                    seams.push((i, j));
                }
            }
        }
        Prism3 { x0, x1, sec, tris, seams, aabb: Box3::new(lo, hi) }
    }

    fn at(&self, x: f64, i: usize) -> P3 {
        let v = self.sec[i];
        [x, v[0], v[1]]
    }

    /// The 2k corners: the section's vertices at x0, then at x1.
    pub fn corners(&self) -> Vec<P3> {
        let k = self.sec.len();
        (0..k).map(|i| self.at(self.x0, i)).chain((0..k).map(|i| self.at(self.x1, i))).collect()
    }

    /// The 3k edges: the lateral edges (along x, one at each vertex), the outline at x0, the
    /// outline at x1.
    pub fn edges(&self) -> Vec<(P3, P3)> {
        let k = self.sec.len();
        let mut out: Vec<(P3, P3)> = (0..k).map(|i| (self.at(self.x0, i), self.at(self.x1, i))).collect();
        for x in [self.x0, self.x1] {
            out.extend((0..k).map(|i| (self.at(x, i), self.at(x, (i + 1) % k))));
        }
        out
    }

    /// Is the yz point X (given by the predicates of `Seg`) strictly inside S (1), on its
    /// boundary (0) or outside (−1)?
    fn pip(&self, s: &Seg, x: SPt) -> i32 {
        let k = self.sec.len();
        let mut wn = 0i32;
        for i in 0..k {
            let (u, v) = (self.sec[i], self.sec[(i + 1) % k]);
            let side = s.side(u, v, x);
            if side == 0 {
                let inb = |c: usize| {
                    let (lo, hi) = if u[c] <= v[c] { (u[c], v[c]) } else { (v[c], u[c]) };
                    s.coord(x, c, lo) >= 0 && s.coord(x, c, hi) <= 0
                };
                if inb(0) && inb(1) {
                    return 0;
                }
            }
            let (au, av) = (s.coord(x, 1, u[1]) < 0, s.coord(x, 1, v[1]) < 0);
            // X_z < u_z, X_z < v_z: the edge crosses the horizontal line through X when these differ
            if au != av {
                if av && side > 0 {
                    wn += 1; // upward edge with X on its left
                } else if au && side < 0 {
                    wn -= 1;
                }
            }
        }
        if wn != 0 {
            1
        } else {
            -1
        }
    }

    /// Does ±d (sign `s` of d) point strictly into the interior angle at vertex i?
    fn into(&self, seg: &Seg, i: usize, s: i32) -> bool {
        let k = self.sec.len();
        let (a, w, b) = (self.sec[(i + k - 1) % k], self.sec[i], self.sec[(i + 1) % k]);
        let c1 = s * seg.dir_cross(a, w);
        let c2 = s * seg.dir_cross(w, b);
        match sgn(o2(a, w, b)) {
            1 => c1 > 0 && c2 > 0,
            -1 => !(c1 <= 0 && c2 <= 0),
            _ => c1 > 0,
        }
    }

    /// Does the closed segment p→q meet the open prism? Exact (module doc).
    pub fn segment_meets(&self, p: &P3, q: &P3) -> bool {
        let (x0, x1) = (self.x0, self.x1);
        let (a, b) = if q[0] == p[0] {
            if !(p[0] > x0 && p[0] < x1) {
                return false;
            }
            (SPt::P, SPt::Q)
        } else if q[0] > p[0] {
            if !(x1 > p[0] && x0 < q[0]) {
                return false;
            }
            (if p[0] >= x0 { SPt::P } else { SPt::AtX(x0) }, if q[0] <= x1 { SPt::Q } else { SPt::AtX(x1) })
        } else {
            if !(x0 < p[0] && x1 > q[0]) {
                return false;
            }
            (if p[0] <= x1 { SPt::P } else { SPt::AtX(x1) }, if q[0] >= x0 { SPt::Q } else { SPt::AtX(x0) })
        };
        let seg = Seg { p: *p, q: *q };
        if yz(p) == yz(q) {
            return self.pip(&seg, SPt::P) > 0;
        }
        // (a)
        if self.pip(&seg, a) > 0 || self.pip(&seg, b) > 0 {
            return true;
        }
        let k = self.sec.len();
        let ls: Vec<i32> = self.sec.iter().map(|w| sgn(o2(yz(p), yz(q), *w))).collect();
        // a yz coordinate along which ℓ moves (0 = y, 1 = z)
        let c = if p[1] != q[1] { 0 } else { 1 };
        for i in 0..k {
            let j = (i + 1) % k;
            let (u, v) = (self.sec[i], self.sec[j]);
            // (b) a proper crossing of edge uv
            if ls[i] * ls[j] < 0 && seg.side(u, v, a) * seg.side(u, v, b) < 0 {
                return true;
            }
            let w = self.sec[i];
            if ls[i] == 0 {
                let (ca, cb) = (seg.coord(a, c, w[c]), seg.coord(b, c, w[c]));
                // (c) through vertex w strictly between A and B
                if ca * cb < 0 && (self.into(&seg, i, 1) || self.into(&seg, i, -1)) {
                    return true;
                }
                // (d) A or B at the vertex w
                if (ca == 0 && self.into(&seg, i, 1)) || (cb == 0 && self.into(&seg, i, -1)) {
                    return true;
                }
            }
            // (d) A or B on the open edge uv, d (−d) pointing inwards
            let ce = if u[0] != v[0] { 0 } else { 1 };
            let cr = seg.dir_cross(u, v);
            for (x, s) in [(a, 1), (b, -1)] {
                if s * cr > 0 && seg.side(u, v, x) == 0 && seg.coord(x, ce, u[ce]) * seg.coord(x, ce, v[ce]) < 0 {
                    return true;
                }
            }
        }
        false
    }

    /// Is some point (1−λ)p + λq strictly inside one of the triangles' prisms shrunk by
    /// (1−λ)ra + λrb, λ ∈ [0, 1]? (Module doc: never "blocked" wrongly.)
    pub fn blocked_tapered(&self, p: &P3, q: &P3, ra: f64, rb: f64) -> bool {
        let scale = [p, q].iter().flat_map(|v| v.iter()).fold(ra.max(rb), |m, x| m.max(x.abs()));
        let scale = self.sec.iter().flat_map(|v| v.iter()).fold(scale.max(self.x0.abs()).max(self.x1.abs()), |m, x| m.max(x.abs()));
        let m = scale * 1e-9 + 1e-300;
        let dr = rb - ra;
        let dx = q[0] - p[0];
        // a0 + λ·a1 > 0 for every condition
        let mut base: Vec<(f64, f64)> = vec![(p[0] - ra - self.x0 - m, dx - dr), (self.x1 - m - p[0] - ra, -dx - dr)];
        let n0 = base.len();
        'tri: for t in &self.tris {
            base.truncate(n0);
            for e in 0..t.len() {
                let (u, v) = (self.sec[t[e]], self.sec[t[(e + 1) % t.len()]]);
                let (ey, ez) = (v[0] - u[0], v[1] - u[1]);
                let len = (ey * ey + ez * ez).sqrt();
                if len == 0.0 {
                    continue;
                }
                // inward (left) unit normal of the ccw edge
                let (ny, nz) = (-ez / len, ey / len);
                let a0 = ny * (p[1] - u[0]) + nz * (p[2] - u[1]) - ra - m;
                let a1 = ny * (q[1] - p[1]) + nz * (q[2] - p[2]) - dr;
                base.push((a0, a1));
            }
            let (mut l0, mut l1) = (0.0f64, 1.0f64);
            for &(a0, a1) in &base {
                if a1 == 0.0 {
                    if a0 <= 0.0 {
                        continue 'tri;
                    }
                } else if a1 > 0.0 {
                    l0 = l0.max(-a0 / a1);
                } else {
                    l1 = l1.min(-a0 / a1);
                }
                if l0 >= l1 {
                    continue 'tri;
                }
            }
            // a margin on λ too (the divisions round)
            if l1 - l0 > 1e-12 {
                return true;
            }
        }
        // A non-convex section: the pieces miss the points near their seams. Search a witness
        // λ directly: each edge's λ-set where the disc of radius ρ(λ) about X(λ) reaches it is an
        // interval (distance to a segment minus a linear ρ is convex in λ); a candidate in the
        // gaps between them is then verified by itself (module doc).
        self.tris.len() > 1 && self.witness(p, q, ra, rb, m)
    }

    /// A point X(λ) (λ ∈ [0, 1]) of p→q whose x is inside the slab by ρ(λ) + m and whose yz is
    /// strictly inside S at distance > ρ(λ) + m from every edge: found among candidates (the
    /// crossings with the seams' lines, the slab range's middle), each verified by direct
    /// evaluation at that one λ (so the search can only miss a witness, never invent one).
    fn witness(&self, p: &P3, q: &P3, ra: f64, rb: f64, m: f64) -> bool {
        let x = |l: f64| [p[0] + l * (q[0] - p[0]), p[1] + l * (q[1] - p[1]), p[2] + l * (q[2] - p[2])];
        let rho = |l: f64| ra + l * (rb - ra);
        let k = self.sec.len();
        let dseg = |y: [f64; 2], i: usize| -> f64 {
            let (u, v) = (self.sec[i], self.sec[(i + 1) % k]);
            let (ey, ez) = (v[0] - u[0], v[1] - u[1]);
            let ll = ey * ey + ez * ez;
            let t = if ll > 0.0 { (((y[0] - u[0]) * ey + (y[1] - u[1]) * ez) / ll).clamp(0.0, 1.0) } else { 0.0 };
            ((y[0] - u[0] - t * ey).powi(2) + (y[1] - u[1] - t * ez).powi(2)).sqrt()
        };
        let verify = |l: f64| -> bool {
            let xl = x(l);
            let r = rho(l) + m;
            if !(xl[0] - r > self.x0 && xl[0] + r < self.x1) {
                return false;
            }
            let y = [xl[1], xl[2]];
            if (0..k).any(|i| dseg(y, i) <= r) {
                return false;
            }
            let s = Seg { p: xl, q: xl };
            self.pip(&s, SPt::P) > 0
        };
        // the x-slab's λ-range
        let (mut l0, mut l1) = (0.0f64, 1.0f64);
        let dx = q[0] - p[0];
        let dr = rb - ra;
        for (a0, a1) in [(p[0] - ra - self.x0 - m, dx - dr), (self.x1 - m - p[0] - ra, -dx - dr)] {
            if a1 == 0.0 {
                if a0 <= 0.0 {
                    return false;
                }
            } else if a1 > 0.0 {
                l0 = l0.max(-a0 / a1);
            } else {
                l1 = l1.min(-a0 / a1);
            }
        }
        if l0 >= l1 {
            return false;
        }
        // candidates: where the segment's yz crosses a seam's line (a point on a seam is the
        // case the pieces miss), and the middle of the slab's range (a segment along a seam)
        let mut cands = vec![0.5 * (l0 + l1)];
        for &(i, j) in &self.seams {
            let (u, v) = (self.sec[i], self.sec[j]);
            let f = |y: f64, z: f64| (v[0] - u[0]) * (z - u[1]) - (v[1] - u[1]) * (y - u[0]);
            let (f0, f1) = (f(p[1], p[2]), f(q[1], q[2]));
            if f0 != f1 {
                let l = f0 / (f0 - f1);
                if l > l0 && l < l1 {
                    cands.push(l);
                }
            }
        }
        cands.into_iter().any(verify)
    }
}

/// Prisms with an R-tree over their bounding boxes.
pub struct PrismSet {
    pub prisms: Vec<Prism3>,
    tree: RTree<Indexed>,
}

impl PrismSet {
    pub fn new(prisms: Vec<Prism3>) -> PrismSet {
        let tree = RTree::bulk_load(prisms.iter().enumerate().map(|(i, p)| Indexed::new(i, &p.aabb)).collect());
        PrismSet { prisms, tree }
    }

    /// Does p→q meet the interior of some prism? Exact.
    pub fn blocked(&self, p: &P3, q: &P3) -> bool {
        along(&self.tree, p, q).any(|it| self.prisms[it.idx].segment_meets(p, q))
    }

    /// The lower bound's tapered test over every prism (never "blocked" wrongly).
    pub fn blocked_tapered(&self, p: &P3, q: &P3, ra: f64, rb: f64) -> bool {
        along(&self.tree, p, q).any(|it| self.prisms[it.idx].blocked_tapered(p, q, ra, rb))
    }
}

/// A point of the segment p→q, kept symbolic.
#[derive(Clone, Copy, Debug)]
enum SPt {
    P,
    Q,
    /// The point of pq at x = xa (q_x ≠ p_x).
    AtX(f64),
}

struct Seg {
    p: P3,
    q: P3,
}

impl Seg {
    /// sign of orient2d(u, v, X_yz): 1 when X is left of u→v.
    fn side(&self, u: P2, v: P2, x: SPt) -> i32 {
        match x {
            SPt::P => sgn(o2(u, v, yz(&self.p))),
            SPt::Q => sgn(o2(u, v, yz(&self.q))),
            SPt::AtX(xa) => {
                let (a, b) = ([xa, u[0], u[1]], [xa, v[0], v[1]]);
                let det = -sgn(o3(a, b, self.p, self.q));
                let dx = if self.q[0] > self.p[0] { 1 } else { -1 };
                det * dx
            }
        }
    }

    /// sign of X_c − w, c = 0 (y) or 1 (z).
    fn coord(&self, x: SPt, c: usize, w: f64) -> i32 {
        match x {
            SPt::P => sgn(self.p[c + 1] - w),
            SPt::Q => sgn(self.q[c + 1] - w),
            SPt::AtX(xa) => {
                let o = o2([self.p[0], self.p[c + 1]], [self.q[0], self.q[c + 1]], [xa, w]);
                let dx = if self.q[0] > self.p[0] { 1 } else { -1 };
                -sgn(o) * dx
            }
        }
    }

    /// sign of cross(v − u, d), d = q_yz − p_yz.
    fn dir_cross(&self, u: P2, v: P2) -> i32 {
        sgn(o3([0.0, u[0], u[1]], [0.0, v[0], v[1]], [1.0, self.p[1], self.p[2]], [1.0, self.q[1], self.q[2]]))
    }
}

/// Ear clipping of a counter-clockwise simple polygon, exact: an ear is a strictly convex vertex
/// whose closed triangle holds no other vertex. Collinear and stuck remainders are dropped (the
/// triangles are used where fewer is sound, module doc).
fn ear_clip(sec: &[P2]) -> Vec<[usize; 3]> {
    let mut idx: Vec<usize> = (0..sec.len()).collect();
    let mut out = vec![];
    while idx.len() >= 3 {
        let m = idx.len();
        let mut found = None;
        for e in 0..m {
            let (a, b, c) = (idx[(e + m - 1) % m], idx[e], idx[(e + 1) % m]);
            if o2(sec[a], sec[b], sec[c]) <= 0.0 {
                continue;
            }
            let blocked = idx.iter().any(|&o| {
                o != a && o != b && o != c && {
                    let w = sec[o];
                    o2(sec[a], sec[b], w) >= 0.0 && o2(sec[b], sec[c], w) >= 0.0 && o2(sec[c], sec[a], w) >= 0.0
                }
            });
            if !blocked {
                found = Some((e, [a, b, c]));
                break;
            }
        }
        match found {
            Some((e, t)) => {
                out.push(t);
                idx.remove(e);
            }
            None => {
                // only collinear vertices (or a stuck remainder) left: drop a collinear one, or stop
                match (0..m).find(|&e| o2(sec[idx[(e + m - 1) % m]], sec[idx[e]], sec[idx[(e + 1) % m]]) == 0.0) {
                    Some(e) => {
                        idx.remove(e);
                    }
                    None => break,
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l_prism() -> Prism3 {
        // an L: (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), x in [0, 1]
        Prism3::new(0.0, 1.0, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]])
    }

    /// The L's open interior, independently: the union of its two open rectangles.
    fn inside_ref(x: &P3) -> bool {
        let (y, z) = (x[1], x[2]);
        x[0] > 0.0 && x[0] < 1.0 && ((y > 0.0 && y < 2.0 && z > 0.0 && z < 1.0) || (y > 0.0 && y < 1.0 && z > 0.0 && z < 2.0))
    }

    #[test]
    fn predicates_agree_with_float_on_small_integers() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let mut r = || rng.gen_range(-4i32..=4) as f64;
            let p = [r(), r(), r()];
            let q = [r(), r(), r()];
            let (u, v) = ([r(), r()], [r(), r()]);
            let xa = r();
            let s = Seg { p, q };
            // the point at x = xa, by float (exact on these small numbers after scaling by dx)
            let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let cr = (v[0] - u[0]) * d[2] - (v[1] - u[1]) * d[1];
            assert_eq!(s.dir_cross(u, v), sgn(cr));
            if d[0] == 0.0 {
                continue;
            }
            // X·dx = p·dx + (xa − px)·d: compare in the scaled integers
            let xs = [p[1] * d[0] + (xa - p[0]) * d[1], p[2] * d[0] + (xa - p[0]) * d[2]];
            let sx = sgn(d[0]);
            // orient2d(u, v, X)·dx = cross(v − u, X·dx − u·dx)
            let o = (v[0] - u[0]) * (xs[1] - u[1] * d[0]) - (v[1] - u[1]) * (xs[0] - u[0] * d[0]);
            assert_eq!(s.side(u, v, SPt::AtX(xa)), sgn(o) * sx, "{p:?} {q:?} {u:?} {v:?} {xa}");
            for c in 0..2 {
                let w = r();
                // (X_c − w)·dx
                let e = xs[c] - w * d[0];
                assert_eq!(s.coord(SPt::AtX(xa), c, w), sgn(e) * sx);
            }
        }
    }

    #[test]
    fn agrees_with_dense_sampling_on_lattice_segments() {
        let pr = l_prism();
        let coords = [-1.0, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0];
        let mut pts = vec![];
        for &x in &[-1.0, 0.0, 0.5, 1.0, 2.0] {
            for &y in &coords {
                for &z in &coords {
                    pts.push([x, y, z]);
                }
            }
        }
        let mut n = 0;
        let mut met = 0;
        for (a, p) in pts.iter().enumerate() {
            for q in pts.iter().skip(a + 1).step_by(4) {
                let mut sampled = false;
                // samples at t = s/1024: exact on these half-integer coordinates
                for s in 0..=1024 {
                    let f = s as f64;
                    let x = [p[0] + f * (q[0] - p[0]) / 1024.0, p[1] + f * (q[1] - p[1]) / 1024.0, p[2] + f * (q[2] - p[2]) / 1024.0];
                    if inside_ref(&x) {
                        sampled = true;
                        break;
                    }
                }
                assert_eq!(pr.segment_meets(p, q), sampled, "{p:?} -> {q:?}");
                n += 1;
                met += sampled as usize;
            }
        }
        assert!(n > 5000 && met > 500 && n - met > 500, "{n} {met}");
    }

    #[test]
    fn degenerate_legs_by_name() {
        let pr = l_prism();
        // along the reflex lateral edge (y, z) = (1, 1): boundary only
        assert!(!pr.segment_meets(&[-1.0, 1.0, 1.0], &[2.0, 1.0, 1.0]));
        // along the end face x = 0 across the section: not in the open slab
        assert!(!pr.segment_meets(&[0.0, 0.5, 0.5], &[0.0, 1.5, 0.5]));
        // at x = 0.5 straight through the reflex vertex, continuing along the edge (1,1)-(2,1)
        // direction from (0,1): into the interior past the vertex? (0,1)→(1,1) is inside the L
        assert!(pr.segment_meets(&[0.5, 0.0, 1.0], &[0.5, 1.0, 1.0]));
        // outside the L, ending at the reflex vertex from the notch: (2,2) → (1,1)
        assert!(!pr.segment_meets(&[0.5, 2.0, 2.0], &[0.5, 1.0, 1.0]));
        // through the reflex vertex from the notch into the L: (2,2) → (0,0)
        assert!(pr.segment_meets(&[0.5, 2.0, 2.0], &[0.5, 0.0, 0.0]));
        // oblique, crossing x = 0 at the corner (0, 0, 0) only
        assert!(!pr.segment_meets(&[-1.0, -1.0, -1.0], &[0.0, 0.0, 0.0]));
        // oblique, entering through the end face x = 0
        assert!(pr.segment_meets(&[-1.0, 0.5, 0.5], &[0.5, 0.5, 0.5]));
        // oblique at fixed z, reaching the slab at x = 0 with y = 2 (the outline's corner (2, 0.5)
        // is at y = 2): from x = 0 to 1 the yz runs from (2, 0.5) to (1, 0.5), inside for y < 2
        assert!(pr.segment_meets(&[-1.0, 3.0, 0.5], &[1.0, 1.0, 0.5]));
        // the same line stopped at x = 0: touches the end outline only
        assert!(!pr.segment_meets(&[-1.0, 3.0, 0.5], &[0.0, 2.0, 0.5]));
        // a point inside; a point on a face
        assert!(pr.segment_meets(&[0.5, 0.5, 0.5], &[0.5, 0.5, 0.5]));
        assert!(!pr.segment_meets(&[0.5, 0.0, 0.5], &[0.5, 0.0, 0.5]));
    }

    #[test]
    fn tapered_never_blocks_a_free_segment() {
        let pr = l_prism();
        assert_eq!(pr.tris.len(), 4);
        // a free segment along the notch, and its tapered test with radii: never blocked
        assert!(!pr.blocked_tapered(&[0.5, 1.5, 1.5], &[0.5, 3.0, 3.0], 0.0, 0.0));
        assert!(!pr.blocked_tapered(&[-1.0, 0.5, 0.5], &[-0.1, 0.5, 0.5], 0.05, 0.05));
        // in the notch (outside the L) at x = 0.5: never blocked, whatever the radius
        assert!(!pr.blocked_tapered(&[0.5, 1.2, 1.2], &[0.5, 1.9, 1.9], 0.0, 0.0));
        // through the middle of a convex section (one piece): blocked with a small radius, not
        // with one above the distance to the nearest face
        let sq = Prism3::new(0.0, 1.0, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
        assert_eq!(sq.tris.len(), 1);
        assert!(sq.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.1, 0.1));
        assert!(sq.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.45, 0.45));
        assert!(!sq.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.55, 0.55));
        // the L's triangles: a segment across its foot, inside by 0.5 everywhere
        assert!(pr.blocked_tapered(&[0.5, -1.0, 0.5], &[0.5, 3.0, 0.5], 0.1, 0.1));
        // along x through (0.5, 0.5): on the seam (0,0)-(1,1) of the L's triangulation; the
        // witness search finds it (distance 0.5 to the boundary), not with radius 0.55
        assert!(pr.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.1, 0.1));
        assert!(pr.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.45, 0.45));
        assert!(!pr.blocked_tapered(&[-1.0, 0.5, 0.5], &[2.0, 0.5, 0.5], 0.55, 0.55));
        // x-slab too short for the radius: x ∈ [0, 1] and ρ = 0.55 > 0.5
        assert!(!pr.blocked_tapered(&[0.5, 0.5, 0.5], &[0.5, 0.5, 0.6], 0.55, 0.55));
    }
}
