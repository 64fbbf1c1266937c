//! Walls drawn on a unit grid and turned into simple polygons: the §9 maze families
//! (`perfect-maze`, `spiral`) draw their walls as sets of unit cells; each 4-connected set
//! without holes becomes one non-convex polygon, its outline traced exactly on the integers.

use crate::geom::{p2, P2};
use crate::scene::{Obstacle, Shape};
use std::collections::{BTreeMap, BTreeSet};

/// A set of unit cells [i, i+1] × [j, j+1].
pub type Cells = BTreeSet<(i64, i64)>;

/// The 4-connected components of `cells`, each in a stable order.
pub fn components(cells: &Cells) -> Vec<Cells> {
    let mut left = cells.clone();
    let mut out = vec![];
    while let Some(&first) = left.iter().next() {
        let mut comp = Cells::new();
        let mut stack = vec![first];
        left.remove(&first);
        while let Some((i, j)) = stack.pop() {
            comp.insert((i, j));
            for c in [(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)] {
                if left.remove(&c) {
                    stack.push(c);
                }
            }
        }
        out.push(comp);
    }
    out
}

/// The counter-clockwise outline of a 4-connected set of cells without holes, collinear
/// vertices dropped. Where the set touches itself at a corner (two cells meeting only
/// diagonally) the trace turns left, so the outline stays one simple closed curve only if no
/// such pinch exists: the callers draw walls 1 thick on a pitch of 3, which has none, and
/// this is checked (None).
pub fn outline(cells: &Cells) -> Option<Vec<P2>> {
    // Directed boundary edges, interior on the left: (from, to) on the integer lattice.
    let mut next: BTreeMap<(i64, i64), Vec<(i64, i64)>> = BTreeMap::new();
    let mut count = 0usize;
    for &(i, j) in cells {
        let has = |a, b| cells.contains(&(a, b));
        let mut edge = |a: (i64, i64), b: (i64, i64)| {
            next.entry(a).or_default().push(b);
            count += 1;
        };
        if !has(i, j - 1) {
            edge((i, j), (i + 1, j));
        }
        if !has(i + 1, j) {
            edge((i + 1, j), (i + 1, j + 1));
        }
        if !has(i, j + 1) {
            edge((i + 1, j + 1), (i, j + 1));
        }
        if !has(i - 1, j) {
            edge((i, j + 1), (i, j));
        }
    }
    if next.values().any(|v| v.len() != 1) {
        return None; // a pinch
    }
    let start = *next.keys().next()?;
    let mut pts = vec![start];
    let mut cur = next[&start][0];
    while cur != start {
        pts.push(cur);
        cur = next.get(&cur)?[0];
        if pts.len() > count {
            return None;
        }
    }
    if pts.len() != count {
        return None; // more than one boundary curve: a hole
    }
    // Drop collinear vertices.
    let n = pts.len();
    let keep: Vec<(i64, i64)> = (0..n)
        .filter(|&k| {
            let (a, b, c) = (pts[(k + n - 1) % n], pts[k], pts[(k + 1) % n]);
            (b.0 - a.0) * (c.1 - b.1) - (b.1 - a.1) * (c.0 - b.0) != 0
        })
        .map(|k| pts[k])
        .collect();
    Some(keep.into_iter().map(|(x, y)| p2(x as f64, y as f64)).collect())
}

/// One obstacle per component of `cells` (a rect where the outline has four vertices).
pub fn obstacles(cells: &Cells) -> Vec<Obstacle> {
    components(cells)
        .iter()
        .map(|c| {
            let v = outline(c).expect("walls drawn 1 thick on a pitch of 3 have no pinch and no hole");
            if v.len() == 4 {
                let (lo, hi) = (v.iter().fold(v[0], |a, p| p2(a.x.min(p.x), a.y.min(p.y))), v.iter().fold(v[0], |a, p| p2(a.x.max(p.x), a.y.max(p.y))));
                Obstacle::new(Shape::Rect { min: lo, max: hi })
            } else {
                Obstacle::new(Shape::Polygon { vertices: v, reversed: false })
            }
        })
        .collect()
}

/// The cells of the closed axis-parallel segment of cells from (i0, j0) to (i1, j1) (one
/// coordinate equal).
pub fn line(cells: &mut Cells, (i0, j0): (i64, i64), (i1, j1): (i64, i64)) {
    for i in i0.min(i1)..=i0.max(i1) {
        for j in j0.min(j1)..=j0.max(j1) {
            cells.insert((i, j));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn an_l_tromino_is_a_ccw_hexagon() {
        let c: Cells = [(0, 0), (1, 0), (0, 1)].into_iter().collect();
        let v = outline(&c).unwrap();
        assert_eq!(v.len(), 6);
        let area2: f64 = (0..6).map(|k| v[k].x * v[(k + 1) % 6].y - v[(k + 1) % 6].x * v[k].y).sum();
        assert_eq!(area2, 6.0); // three unit cells, counter-clockwise
    }
    #[test]
    fn a_diagonal_pinch_and_a_ring_are_refused() {
        let pinch: Cells = [(0, 0), (1, 1)].into_iter().collect();
        assert!(outline(&pinch).is_none());
        let mut ring = Cells::new();
        line(&mut ring, (0, 0), (2, 0));
        line(&mut ring, (0, 2), (2, 2));
        line(&mut ring, (0, 0), (0, 2));
        line(&mut ring, (2, 0), (2, 2));
        assert!(outline(&ring).is_none());
    }
}
