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
