//! Dijkstra on a graph of points with Euclidean edge lengths, once: G(S)'s ℓ_st
//! ([`crate::cone_graph`]) and rao-map's walks in its own map ([`crate::strategies::rao_map`]).

use crate::geom::P2;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Shortest distances and predecessors from `src` over `adj` (node i's neighbours), edge
/// lengths |p_i p_j|; `usize::MAX` for no predecessor. With `stop`, the search ends when that
/// node is settled (its distance is then final; others may not be).
pub fn dijkstra(points: &[P2], adj: &[Vec<usize>], src: usize, stop: Option<usize>) -> (Vec<f64>, Vec<usize>) {
    let n = points.len();
    let (mut dist, mut pred) = (vec![f64::INFINITY; n], vec![usize::MAX; n]);
    let mut heap = BinaryHeap::new();
    dist[src] = 0.0;
    heap.push(Item(0.0, src));
    while let Some(Item(d, u)) = heap.pop() {
        if d > dist[u] {
            continue;
        }
        if Some(u) == stop {
            break;
        }
        for &v in &adj[u] {
            let nd = d + points[u].dist(points[v]);
            if nd < dist[v] {
                dist[v] = nd;
                pred[v] = u;
                heap.push(Item(nd, v));
            }
        }
    }
    (dist, pred)
}

/// A heap entry ordered by distance, nearest first (ties: by node).
#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.partial_cmp(&self.0).unwrap().then(o.1.cmp(&self.1))
    }
}

/// A reusable Dijkstra that stops once given nodes are settled, for searches repeated on a
/// growing graph (rao-map's map): its arrays are stamped, so a search costs what it visits, not
/// the graph's size. Pops come in the order of [`dijkstra`] (distance, then node), so the
/// distances and predecessors of the nodes it settles are exactly those [`dijkstra`] computes.
#[derive(Default)]
pub struct Search {
    dist: Vec<f64>,
    pred: Vec<usize>,
    stamp: Vec<u32>,
    done: Vec<u32>,
    want: Vec<u32>,
    gen: u32,
    heap: BinaryHeap<Item>,
}

impl Search {
    /// Search from `src` until every node of `targets` is settled (or nothing is left).
    pub fn run(&mut self, points: &[P2], adj: &[Vec<usize>], src: usize, targets: &[usize]) {
        let n = points.len();
        if self.dist.len() < n {
            self.dist.resize(n, f64::INFINITY);
            self.pred.resize(n, usize::MAX);
            self.stamp.resize(n, 0);
            self.done.resize(n, 0);
            self.want.resize(n, 0);
        }
        self.gen = self.gen.wrapping_add(1);
        if self.gen == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.done.iter_mut().for_each(|s| *s = 0);
            self.want.iter_mut().for_each(|s| *s = 0);
            self.gen = 1;
        }
        let g = self.gen;
        self.heap.clear();
        self.set(src, 0.0, usize::MAX);
        self.heap.push(Item(0.0, src));
        let mut left = 0;
        for &t in targets {
            if t < n && self.want[t] != g {
                self.want[t] = g;
                left += 1;
            }
        }
        while let Some(Item(d, u)) = self.heap.pop() {
            if d > self.dist(u) {
                continue;
            }
            self.done[u] = g;
            if self.want[u] == g {
                left -= 1;
                if left == 0 {
                    break;
                }
            }
            for &v in &adj[u] {
                let nd = d + points[u].dist(points[v]);
                if nd < self.dist(v) {
                    self.set(v, nd, u);
                    self.heap.push(Item(nd, v));
                }
            }
        }
    }
    fn set(&mut self, v: usize, d: f64, p: usize) {
        self.stamp[v] = self.gen;
        self.dist[v] = d;
        self.pred[v] = p;
    }
    /// The distance found to v (final once v is settled; infinite if not reached).
    pub fn dist(&self, v: usize) -> f64 {
        if self.stamp.get(v) == Some(&self.gen) {
            self.dist[v]
        } else {
            f64::INFINITY
        }
    }
    /// v's predecessor on its shortest path (`usize::MAX` for the source or not reached).
    pub fn pred(&self, v: usize) -> usize {
        if self.stamp.get(v) == Some(&self.gen) {
            self.pred[v]
        } else {
            usize::MAX
        }
    }
    /// Was v settled by the last search?
    pub fn settled(&self, v: usize) -> bool {
        self.done.get(v) == Some(&self.gen)
    }
}
