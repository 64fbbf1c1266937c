//! Request sequences: random, adversarial against the deterministic base case, the sequences
//! the navigation mapping of §8 produces from a column scene, and a drifting corridor. Every
//! generator is a fixed function of its arguments (and of the rng it is handed), so a sequence
//! is fixed before any randomized algorithm runs on it: an oblivious adversary (§8).
//!
//! Also the mapping's geometry, shared with the `randomized-wall` strategy: a [`Window`] of y
//! values cut into n ranges (the server problem's points), which ranges a column blocks
//! completely, and where in a range the robot can pass.

use super::{DoubleCoverage, HoleServer};
use crate::scene::{Scene, Shape};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// `len` requests uniform on the n points.
pub fn uniform(n: usize, len: usize, rng: &mut ChaCha8Rng) -> Vec<usize> {
    (0..len).map(|_| rng.gen_range(0..n)).collect()
}

/// `len` requests, each on the hole of (lazy) double coverage started at `start`: every request
/// costs it at least 1 (the classical lower-bound adversary for a deterministic algorithm on
/// k + 1 points). The sequence is fixed once built, so it is an oblivious choice against any
/// other algorithm.
pub fn against_double_coverage(n: usize, start: usize, len: usize) -> Vec<usize> {
    let mut dc = DoubleCoverage::new(n, start);
    let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0);
    (0..len)
        .map(|_| {
            let r = dc.hole();
            dc.serve(r, &mut rng);
            r
        })
        .collect()
}

/// The navigation mapping on a corridor scene: `columns` columns, each blocking every point but
/// a corridor of `width` points, requested in ascending order; the corridor starts at `start`
/// (its lowest point) and drifts by one point per column, turning at the ends of the line.
pub fn corridor(n: usize, columns: usize, width: usize, start: usize) -> Vec<usize> {
    assert!(width >= 1 && width < n && start + width <= n);
    let mut out = vec![];
    let (mut c, mut up) = (start, true);
    for _ in 0..columns {
        out.extend((0..n).filter(|&p| p < c || p >= c + width));
        if up && c + width == n || !up && c == 0 {
            up = !up;
        }
        if up {
            c += 1
        } else {
            c -= 1
        }
    }
    out
}

/// A window of y values [lo, lo + width] cut into `points` closed ranges of width/points (the
/// server problem's points; adjacent ranges share their end).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    pub lo: f64,
    pub width: f64,
    pub points: usize,
}

impl Window {
    pub fn centred(yc: f64, width: f64, points: usize) -> Window {
        Window { lo: yc - width / 2.0, width, points }
    }
    /// The y of the boundary below range j (j = points: the window's top).
    pub fn edge(&self, j: usize) -> f64 {
        self.lo + j as f64 * (self.width / self.points as f64)
    }
    /// Range j as [lo, hi].
    pub fn range(&self, j: usize) -> (f64, f64) {
        (self.edge(j), self.edge(j + 1))
    }
    /// The range that holds y (the lower one on a shared end; clamped into the window).
    pub fn point_of(&self, y: f64) -> usize {
        let step = self.width / self.points as f64;
        let mut j = (((y - self.lo) / step).floor().max(0.0) as usize).min(self.points - 1);
        while j > 0 && self.edge(j) >= y {
            j -= 1;
        }
        while j + 1 < self.points && self.edge(j + 1) < y {
            j += 1;
        }
        j
    }
    /// The ranges that `merged` (disjoint open intervals, ascending: [`merge_open`]) block
    /// completely: [lo_j, hi_j] inside some (a, b), i.e. a < lo_j and hi_j < b. Ascending.
    pub fn blocked(&self, merged: &[(f64, f64)]) -> Vec<usize> {
        let mut out = vec![];
        let step = self.width / self.points as f64;
        for &(a, b) in merged {
            let mut j = ((((a - self.lo) / step).floor() - 1.0).max(0.0) as usize).min(self.points);
            while j < self.points && self.edge(j) <= a {
                j += 1;
            }
            while j < self.points && self.edge(j + 1) < b {
                out.push(j);
                j += 1;
            }
        }
        out
    }
}

/// The union of open intervals (a, b) as disjoint open intervals, ascending. Intervals that only
/// touch stay apart: their common end is not blocked (the robot passes a segment's tip, and
/// squeezes between touching obstacles, §1.1).
pub fn merge_open(mut iv: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    iv.retain(|&(a, b)| a < b);
    iv.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out: Vec<(f64, f64)> = vec![];
    for (a, b) in iv {
        match out.last_mut() {
            Some(last) if a < last.1 => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// The point of [lo, hi] nearest y that no interval of `merged` contains, if there is one.
pub fn passable_in(merged: &[(f64, f64)], lo: f64, hi: f64, y: f64) -> Option<f64> {
    let y0 = y.clamp(lo, hi);
    let inside = merged.iter().find(|&&(a, b)| a < y0 && y0 < b);
    let Some(&(a, b)) = inside else { return Some(y0) };
    let mut best: Option<f64> = None;
    for c in [a, b] {
        if c >= lo && c <= hi && best.is_none_or(|p| (c - y).abs() < (p - y).abs()) {
            best = Some(c);
        }
    }
    best
}

/// A column of a column scene: the left x shared by its obstacles, its right extent, and the
/// open y intervals its obstacles block.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    pub x: f64,
    pub right: f64,
    pub blocks: Vec<(f64, f64)>,
}

/// The columns of a scene of vertical segments and axis-parallel rectangles, grouped by left
/// x, ascending (no check of the column-scene precondition: see `precondition::ColumnScene`).
pub fn columns_of_scene(scene: &Scene) -> Vec<Column> {
    let mut obs: Vec<(f64, f64, f64, f64)> = scene
        .obstacles
        .iter()
        .filter_map(|o| {
            let b = o.aabb();
            matches!(o.shape, Shape::Rect { .. } | Shape::Segment { .. } | Shape::Polygon { .. })
                .then_some((b.min.x, b.max.x, b.min.y, b.max.y))
        })
        .collect();
    obs.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out: Vec<Column> = vec![];
    for (x0, x1, y0, y1) in obs {
        match out.last_mut() {
            Some(c) if c.x == x0 => {
                c.right = c.right.max(x1);
                c.blocks.push((y0, y1));
            }
            _ => out.push(Column { x: x0, right: x1, blocks: vec![(y0, y1)] }),
        }
    }
    out
}

/// The requests the navigation mapping makes on a column scene for a fixed window (the first
/// one, W = n centred on the start, n points for n = the start's distance to the wall, rounded):
/// each column's completely blocked ranges, ascending, `rounds` times. (The strategy stops a
/// column's requests once its hole is free; this is the oblivious sequence it reads a prefix of
/// per column.)
pub fn navigation(scene: &Scene, rounds: usize) -> (Window, Vec<usize>) {
    let st = scene.start2();
    let n = match &scene.target {
        crate::scene::Target::Wall { point, .. } => (point[0] - st.x).abs(),
        crate::scene::Target::Point(p) => (p[0] - st.x).abs(),
    };
    let pts = (n.round() as usize).max(2);
    let w = Window::centred(st.y, n, pts);
    let mut out = vec![];
    for c in columns_of_scene(scene) {
        let b = w.blocked(&merge_open(c.blocks));
        for _ in 0..rounds {
            out.extend_from_slice(&b);
        }
    }
    (w, out)
}
