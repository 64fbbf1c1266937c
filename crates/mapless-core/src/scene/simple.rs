//! Is a closed polygonal chain simple? A Shamos–Hoey sweep (Shamos and Hoey, *Geometric
//! intersection problems*, FOCS 1976): O(n log n) whatever the shape, with every decision an
//! exact orientation test on the input coordinates.
//!
//! The sweep answers only "is there a violation"; the validator then finds and names the first
//! violating pair in edge order with its exact pairwise tests, so a message never depends on the
//! sweep. A violation is: two non-adjacent edges that share a point (crossing, touching, or a
//! vertex on an edge), two adjacent edges that fold back along each other, or a vertex repeated.
//!
//! The sweep line is the lexicographic order of points ((x, y), a line turned by an
//! infinitesimal angle), so vertical edges need no special case: every edge runs forward from
//! its lexicographically smaller end `l` to its larger end `r`, and "above" in the status is
//! "left of an edge directed forward". While no violation has been met, the active edges are
//! pairwise disjoint except for the common vertex of adjacent edges, so that order is a total
//! order on them that does not depend on the sweep's position: the status can be a `BTreeSet`.
//! At a point, insertions come before removals, so an edge that starts on the end of another is
//! compared with it.

use crate::geom::{orient, segments_intersect, Orientation, P2};
use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::ops::Bound::{Excluded, Unbounded};

fn lex(a: P2, b: P2) -> Ordering {
    a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y))
}

#[derive(Clone, Copy)]
struct Edge {
    k: usize,
    l: P2,
    r: P2,
}

impl Edge {
    fn new(v: &[P2], k: usize) -> Edge {
        let (p, q) = (v[k], v[(k + 1) % v.len()]);
        if lex(p, q) == Ordering::Greater {
            Edge { k, l: q, r: p }
        } else {
            Edge { k, l: p, r: q }
        }
    }
}

impl PartialEq for Edge {
    fn eq(&self, o: &Edge) -> bool {
        self.k == o.k
    }
}
impl Eq for Edge {}
impl PartialOrd for Edge {
    fn partial_cmp(&self, o: &Edge) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Edge {
    /// Below (`Less`) or above (`Greater`) in the sweep's status. The edge whose left end comes
    /// first is the reference: the other's left end (or, if that lies on the reference's line,
    /// its right end) is left (above) or right (below) of it. Collinear to the end: by index,
    /// so that two distinct edges are never `Equal` (a set would merge them); the pair is then a
    /// violation or a straight continuation, and the neighbour tests decide.
    fn cmp(&self, o: &Edge) -> Ordering {
        if self.k == o.k {
            return Ordering::Equal;
        }
        if lex(self.l, o.l) == Ordering::Greater {
            return o.cmp(self).reverse();
        }
        for p in [o.l, o.r] {
            match orient(self.l, self.r, p) {
                Orientation::Ccw => return Ordering::Less,
                Orientation::Cw => return Ordering::Greater,
                Orientation::Collinear => {}
            }
        }
        self.k.cmp(&o.k)
    }
}

/// May edges `a` and `b` of the closed chain `v` stand together in a simple polygon?
fn compatible(v: &[P2], a: usize, b: usize) -> bool {
    let n = v.len();
    let (a0, a1) = (v[a], v[(a + 1) % n]);
    let (b0, b1) = (v[b], v[(b + 1) % n]);
    let (shared, other_a, other_b) = if (a + 1) % n == b {
        (a1, a0, b1)
    } else if (b + 1) % n == a {
        (a0, a1, b0)
    } else {
        return !segments_intersect(a0, a1, b0, b1);
    };
    // Adjacent: they meet at `shared`; they may not fold back along each other.
    !(orient(other_a, shared, other_b) == Orientation::Collinear && other_a.sub(shared).dot(other_b.sub(shared)) > 0.0)
}

/// True if the closed chain `v` (at least 3 distinct consecutive vertices) is a simple polygon
/// boundary: no violation as defined in the module doc.
pub(crate) fn is_simple(v: &[P2]) -> bool {
    let n = v.len();
    // A vertex repeated at two places (four edges meet there): a direct check, before the sweep.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_unstable_by(|&i, &j| lex(v[i], v[j]));
    if order.windows(2).any(|w| v[w[0]] == v[w[1]]) {
        return false;
    }
    let edges: Vec<Edge> = (0..n).map(|k| Edge::new(v, k)).collect();
    // Events: (point, 0 = insert | 1 = remove, edge), inserts first at a point.
    let mut events: Vec<(P2, u8, usize)> = Vec::with_capacity(2 * n);
    for e in &edges {
        events.push((e.l, 0, e.k));
        events.push((e.r, 1, e.k));
    }
    events.sort_unstable_by(|a, b| lex(a.0, b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut status: BTreeSet<Edge> = BTreeSet::new();
    for &(_, kind, k) in &events {
        let e = edges[k];
        let below = status.range(..e).next_back().copied();
        let above = status.range((Excluded(e), Unbounded)).next().copied();
        if kind == 0 {
            for nb in [below, above].into_iter().flatten() {
                if !compatible(v, nb.k, k) {
                    return false;
                }
            }
            status.insert(e);
        } else {
            if !status.remove(&e) {
                return false; // the order broke: only a violation can do that
            }
            if let (Some(b), Some(a)) = (below, above) {
                if !compatible(v, b.k, a.k) {
                    return false;
                }
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::p2;
    use rand::{Rng, SeedableRng};

    /// Every pair, the definition itself.
    fn brute(v: &[P2]) -> bool {
        let n = v.len();
        (0..n).all(|a| (a + 1..n).all(|b| compatible(v, a, b)))
    }

    /// Closed chains on a small lattice, where collinear edges, vertices on edges, touching and
    /// repeated vertices are the common case: the sweep agrees with all pairs on every one.
    #[test]
    fn sweep_agrees_with_all_pairs_on_lattice_chains() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(19);
        let (mut simple, mut not) = (0, 0);
        for _ in 0..300_000 {
            let n = rng.gen_range(3..10);
            let w = rng.gen_range(2..6);
            let mut v: Vec<P2> = Vec::new();
            while v.len() < n {
                let p = p2(rng.gen_range(0..w) as f64, rng.gen_range(0..w) as f64);
                if v.last() != Some(&p) {
                    v.push(p);
                }
            }
            if v[0] == v[n - 1] {
                continue;
            }
            let want = brute(&v);
            assert_eq!(is_simple(&v), want, "{v:?}");
            if want {
                simple += 1
            } else {
                not += 1
            }
        }
        assert!(simple > 10_000 && not > 10_000, "{simple} simple, {not} not");
    }

    #[test]
    fn named_degenerate_chains() {
        let sq = |pts: &[(f64, f64)]| pts.iter().map(|&(x, y)| p2(x, y)).collect::<Vec<_>>();
        assert!(is_simple(&sq(&[(0., 0.), (2., 0.), (2., 2.), (0., 2.)])));
        // a collinear vertex in the middle of an edge: straight continuation, simple
        assert!(is_simple(&sq(&[(0., 0.), (1., 0.), (2., 0.), (2., 2.), (0., 2.)])));
        // a vertex on a non-adjacent edge (touching from inside)
        assert!(!is_simple(&sq(&[(0., 0.), (4., 0.), (4., 4.), (2., 0.), (0., 4.)])));
        // a spike folding back along its own edge
        assert!(!is_simple(&sq(&[(0., 0.), (4., 0.), (4., 4.), (4., 2.), (0., 4.)])));
        // a bow tie
        assert!(!is_simple(&sq(&[(0., 0.), (2., 2.), (2., 0.), (0., 2.)])));
        // a vertex repeated at two places (two squares meeting at a corner)
        assert!(!is_simple(&sq(&[(0., 0.), (1., 0.), (1., 1.), (2., 1.), (2., 2.), (1., 2.), (1., 1.), (0., 1.)])));
        // vertical edges stacked on one x
        assert!(is_simple(&sq(&[(0., 0.), (1., 1.), (0., 2.), (0., 3.), (-1., 1.5)])));
        // near 1e9 with unit features
        let b = 1e9;
        assert!(is_simple(&sq(&[(b, b), (b + 2., b), (b + 2., b + 2.), (b + 1., b + 1.), (b, b + 2.)])));
        assert!(!is_simple(&sq(&[(b, b), (b + 2., b + 2.), (b + 2., b), (b, b + 2.)])));
    }
}
