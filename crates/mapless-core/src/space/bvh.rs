//! A bounding-volume tree over axis-aligned boxes and the one best-first walk over it, shared
//! by the optimum's visibility scan (`optimum/search.rs`) and the vision look
//! (`world/look.rs`): entries come nearest first by box distance, and the caller's prune
//! predicate may skip a node's box whole (its directions are hidden, see
//! [`crate::space::occlusion`]).
use crate::geom::{p2, P2};
use std::collections::BinaryHeap;

/// Squared distance from x to the closed box [bmin, bmax] (0 inside).
#[inline]
pub(crate) fn box_d2(bmin: P2, bmax: P2, x: P2) -> f64 {
    let dx = (bmin.x - x.x).max(x.x - bmax.x).max(0.0);
    let dy = (bmin.y - x.y).max(x.y - bmax.y).max(0.0);
    dx * dx + dy * dy
}

pub(crate) struct BNode {
    pub(crate) min: P2,
    pub(crate) max: P2,
    /// Leaf: items[a..b]; else the two children.
    pub(crate) a: u32,
    pub(crate) b: u32,
    pub(crate) leaf: bool,
}

/// A bounding-volume tree (median split on the wider axis of the box centres): visited
/// best-first by distance, it reads items roughly by distance however they are
/// distributed, and a box whose directions are hidden is skipped whole.
pub(crate) struct Bvh {
    pub(crate) nodes: Vec<BNode>,
    /// Item numbers (into `boxes` and `ext`), leaves' runs contiguous.
    pub(crate) items: Vec<u32>,
    /// Item number → the caller's index (a visibility node, an obstacle, a solid).
    pub(crate) ext: Vec<u32>,
}

impl Bvh {
    pub(crate) fn build(boxes: Vec<(P2, P2)>, ext: Vec<u32>, leaf: usize) -> Bvh {
        let mut items: Vec<u32> = (0..boxes.len() as u32).collect();
        let mut nodes = Vec::new();
        if !boxes.is_empty() {
            bvh_rec(&boxes, &mut items, &mut nodes, 0, boxes.len(), leaf.max(1));
        }
        Bvh { nodes, items, ext }
    }
    #[inline]
    pub(crate) fn box_d2(&self, node: usize, x: P2) -> f64 {
        let n = &self.nodes[node];
        box_d2(n.min, n.max, x)
    }
}

fn bvh_rec(boxes: &[(P2, P2)], items: &mut [u32], nodes: &mut Vec<BNode>, lo: usize, hi: usize, leaf: usize) -> u32 {
    let (mut mn, mut mx) = (p2(f64::INFINITY, f64::INFINITY), p2(f64::NEG_INFINITY, f64::NEG_INFINITY));
    let (mut cmn, mut cmx) = (mn, mx);
    for &it in &items[lo..hi] {
        let (a, b) = boxes[it as usize];
        mn = p2(mn.x.min(a.x), mn.y.min(a.y));
        mx = p2(mx.x.max(b.x), mx.y.max(b.y));
        let c = p2(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
        cmn = p2(cmn.x.min(c.x), cmn.y.min(c.y));
        cmx = p2(cmx.x.max(c.x), cmx.y.max(c.y));
    }
    let id = nodes.len();
    nodes.push(BNode { min: mn, max: mx, a: lo as u32, b: hi as u32, leaf: true });
    if hi - lo <= leaf {
        return id as u32;
    }
    let xaxis = cmx.x - cmn.x >= cmx.y - cmn.y;
    let key = |it: u32| {
        let (a, b) = boxes[it as usize];
        if xaxis {
            a.x + b.x
        } else {
            a.y + b.y
        }
    };
    let mid = (lo + hi) / 2;
    items[lo..hi].select_nth_unstable_by(mid - lo, |&p, &q| key(p).total_cmp(&key(q)));
    let l = bvh_rec(boxes, items, nodes, lo, mid, leaf);
    let r = bvh_rec(boxes, items, nodes, mid, hi, leaf);
    nodes[id] = BNode { min: mn, max: mx, a: l, b: r, leaf: false };
    id as u32
}

/// The clockwise-most and counter-clockwise-most corners of the box [bmin, bmax] seen from x:
/// the box's directions from x are those from x→cw counter-clockwise to x→ccw (less than a half
/// turn). `None` when x is in the closed box.
pub(crate) fn box_silhouette(x: P2, bmin: P2, bmax: P2) -> Option<(P2, P2)> {
    let (left, right, below, above) = (x.x < bmin.x, x.x > bmax.x, x.y < bmin.y, x.y > bmax.y);
    Some(if below {
        if left {
            (p2(bmax.x, bmin.y), p2(bmin.x, bmax.y))
        } else if right {
            (p2(bmax.x, bmax.y), p2(bmin.x, bmin.y))
        } else {
            (p2(bmax.x, bmin.y), p2(bmin.x, bmin.y))
        }
    } else if above {
        if left {
            (p2(bmin.x, bmin.y), p2(bmax.x, bmax.y))
        } else if right {
            (p2(bmin.x, bmax.y), p2(bmax.x, bmin.y))
        } else {
            (p2(bmin.x, bmax.y), p2(bmax.x, bmax.y))
        }
    } else if left {
        (p2(bmin.x, bmin.y), p2(bmin.x, bmax.y))
    } else if right {
        (p2(bmax.x, bmax.y), p2(bmax.x, bmin.y))
    } else {
        return None;
    })
}

/// The directions from x towards the closed box [bmin, bmax], as (start angle, counter-clockwise
/// extent) in radians, the start in [-pi, pi] (floating point, from the exact silhouette
/// corners). `None` when x is in the closed box.
#[inline]
pub(crate) fn box_arc(x: P2, bmin: P2, bmax: P2) -> Option<(f64, f64)> {
    let (cw, ccw) = box_silhouette(x, bmin, bmax)?;
    let t1 = (cw.y - x.y).atan2(cw.x - x.x);
    let t2 = (ccw.y - x.y).atan2(ccw.x - x.x);
    let mut len = t2 - t1;
    if len < 0.0 {
        len += 2.0 * std::f64::consts::PI;
    }
    if len > 1.5 * std::f64::consts::PI {
        len = 0.0; // a rounding-negative extent (the span is below pi)
    }
    Some((t1, len))
}

/// An entry of a best-first walk: a tree node or a caller's item, by squared box distance.
/// Nearest first; ties: smaller `tag` first (items have tag [`ITEM`], tree `t`'s nodes tag
/// `t + 1`), then smaller id.
#[derive(PartialEq, Clone, Copy, Debug)]
pub(crate) struct Entry {
    pub(crate) d2: f64,
    pub(crate) tag: u8,
    pub(crate) id: u32,
}
heap_order!(Entry, |a, b| b.d2.total_cmp(&a.d2).then(b.tag.cmp(&a.tag)).then(b.id.cmp(&a.id)));

/// The tag of a caller's item in a walk.
pub(crate) const ITEM: u8 = 0;

/// What a walk's cursor shows next.
pub(crate) enum Step<'t> {
    /// A node of tree `tree` at squared distance `d2`: the caller prunes it (does nothing) or
    /// opens it ([`Walk::open`]).
    Node { tree: u8, node: &'t BNode, id: u32, d2: f64 },
    /// An item the caller pushed ([`Walk::push_item`]), at `d2`.
    Item { id: u32, d2: f64 },
}

/// The one best-first walk over trees from x, as a cursor: entries come nearest first (ties:
/// items, then by tree, then by id) from [`Walk::next`]; the caller's prune predicate is its
/// choice not to [`Walk::open`] a node, and it stops by not asking for more. (A cursor rather
/// than a callback: the caller's loop keeps its state in registers.)
pub(crate) struct Walk<'t, 'h> {
    trees: &'t [&'t Bvh],
    x: P2,
    heap: &'h mut BinaryHeap<Entry>,
}

impl<'t, 'h> Walk<'t, 'h> {
    /// Start at the roots of `trees` (tree `t` gets tag `t + 1`); `heap` may hold items pushed
    /// beforehand.
    #[inline]
    pub(crate) fn new(trees: &'t [&'t Bvh], x: P2, heap: &'h mut BinaryHeap<Entry>) -> Walk<'t, 'h> {
        for (t, tree) in trees.iter().enumerate() {
            if !tree.nodes.is_empty() {
                heap.push(Entry { d2: tree.box_d2(0, x), tag: t as u8 + 1, id: 0 });
            }
        }
        Walk { trees, x, heap }
    }

    #[inline]
    #[allow(clippy::should_implement_trait)]
    pub(crate) fn next(&mut self) -> Option<Step<'t>> {
        let e = self.heap.pop()?;
        if e.tag == ITEM {
            return Some(Step::Item { id: e.id, d2: e.d2 });
        }
        let t = e.tag - 1;
        Some(Step::Node { tree: t, node: &self.trees[t as usize].nodes[e.id as usize], id: e.id, d2: e.d2 })
    }

    /// Open a node: an inner node's children are queued; a leaf's items are returned (the
    /// caller's indices are `bvh.ext[it]` for `it` in them).
    #[inline]
    pub(crate) fn open(&mut self, tree: u8, node: &'t BNode) -> Option<(&'t Bvh, &'t [u32])> {
        let bvh = self.trees[tree as usize];
        if node.leaf {
            return Some((bvh, &bvh.items[node.a as usize..node.b as usize]));
        }
        for ch in [node.a, node.b] {
            self.heap.push(Entry { d2: bvh.box_d2(ch as usize, self.x), tag: tree + 1, id: ch });
        }
        None
    }

    /// Queue a caller's item by its squared distance.
    #[inline]
    pub(crate) fn push_item(&mut self, d2: f64, id: u32) {
        self.heap.push(Entry { d2, tag: ITEM, id });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::orient;
    use std::cmp::Ordering;

    /// From every point outside the box (all eight regions, and the lines through its sides), each
    /// corner of the box lies in the arc from x→cw counter-clockwise to x→ccw, exactly.
    #[test]
    fn silhouette_corners_bound_every_corner() {
        let (bmin, bmax) = (p2(2.0, -1.0), p2(5.0, 3.0));
        let corners = [bmin, p2(bmax.x, bmin.y), bmax, p2(bmin.x, bmax.y)];
        let mut seen = 0;
        for i in -4..=12 {
            for j in -6..=10 {
                let x = p2(i as f64 * 0.5, j as f64 * 0.5);
                let inside = x.x >= bmin.x && x.x <= bmax.x && x.y >= bmin.y && x.y <= bmax.y;
                match box_silhouette(x, bmin, bmax) {
                    None => assert!(inside, "{x:?}"),
                    Some((cw, ccw)) => {
                        assert!(!inside, "{x:?}");
                        // Less than a half turn from cw to ccw.
                        assert_eq!(orient(x, cw, ccw), Ordering::Greater, "{x:?}: {cw:?} {ccw:?}");
                        for c in corners {
                            assert_ne!(orient(x, cw, c), Ordering::Less, "{x:?}: {c:?} before cw {cw:?}");
                            assert_ne!(orient(x, c, ccw), Ordering::Less, "{x:?}: {c:?} after ccw {ccw:?}");
                        }
                        seen += 1;
                    }
                }
            }
        }
        assert!(seen > 200);
    }
}
