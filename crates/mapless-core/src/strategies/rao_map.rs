//! `rao-map`: the map-building robot of Rao et al., as §9 of Blum, Raghavan & Schieber
//! describes it (after Theorem 9.1): it "explores a maze by building a map of the scene,
//! proceeding at each step to that unexplored vertex of the maze nearest to the vertices that
//! have already been visited"; the paper states a ratio of at most 2|V|.
//!
//! The map is the visibility graph seen so far: at each visited vertex the robot sees every
//! visible obstacle vertex ([`crate::robot::Robot::visible_vertices`]) and records an edge to
//! each. It walks only on shortest paths of its own map (Dijkstra over the recorded edges) and
//! stops at t. It records the map it built in the run file (`strategy_record.map`: `nodes`,
//! `edges` as node index pairs, `visited` in visiting order) for the viewer.
//!
//! Choices, where the description leaves them open:
//! - "nearest to the visited vertices" is the Euclidean length of the shortest recorded edge
//!   from a visited vertex (the Prim order); ties go to the one nearer the robot in its map,
//!   then to the lexicographically smaller point (x, then y).
//! - Cost (issue 14: |V| in the thousands): the unvisited vertices are kept ordered by that
//!   key, and each step's Dijkstra in the map stops once the tied vertices are settled
//!   ([`crate::shortest::Search`], stamped arrays), so a step costs what it visits, not the
//!   map's size; the choice and the path are those of a search of the whole map
//!   (`tests/rao_map_reference.rs`: the traces of the version that searched it all, bit for bit).
//! - As soon as t is visible from a visited vertex, t is in the map and the robot walks the
//!   map's shortest path to it.
//! - When every vertex of the map is visited and t was never seen, t is not reachable from s
//!   (every vertex reachable from s is visible from some vertex on the way): `unreachable`.
//! - Visibility edges are walked both ways (line of sight is symmetric under `squeeze`).

use crate::geom::P2;
use crate::motion::Stop;
use crate::params::Params;
use crate::precondition::Precondition;
use crate::robot::Robot;
use crate::sensor::SensorKind;
use crate::strategies::{no_theorem, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;
use serde_json::json;
use crate::shortest::Search;
use std::collections::{BTreeSet, HashMap};

/// The paper's bound for Rao et al.'s robot: ratio ≤ 2|V|.
pub const RATIO_PER_VERTEX: f64 = 2.0;

/// rao-map's default budget: the stated worst case 2|V|·d_st(S), d_st(S) bounded from the scene
/// ([`crate::strategies::cone_walk::d_upper`]); a deterministic bound, so no margin.
pub fn budget(scene: &crate::scene::Scene) -> crate::motion::Budget {
    crate::strategies::cone_walk::vertex_budget(scene, RATIO_PER_VERTEX, 1.0)
}

pub struct RaoMap;

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "rao-map",
        summary: "Rao et al.'s map builder: visit the unexplored vertex nearest the visited ones, walking shortest paths in its own visibility map",
        citation: "§9 (after Theorem 9.1: Rao et al. [28]); ratio ≤ 2|V|",
        sensors: &[SensorKind::Vision],
        params: vec![],
        // The bound is in |V|, not n: RATIO_PER_VERTEX, used by the §9 bench.
        theorem: no_theorem,
        build: |_: &Params| Box::new(RaoMap),
        preconditions: &[Precondition::PointTarget],
    }
}

/// The robot's own map: the vertices it has seen and the visibility edges it recorded.
#[derive(Default)]
struct Map {
    nodes: Vec<P2>,
    id: HashMap<(u64, u64), usize>,
    adj: Vec<Vec<usize>>,
    visited: Vec<bool>,
    order: Vec<usize>,
}

impl Map {
    fn node(&mut self, p: P2) -> usize {
        let key = (p.x.to_bits(), p.y.to_bits());
        if let Some(&i) = self.id.get(&key) {
            return i;
        }
        self.nodes.push(p);
        self.adj.push(vec![]);
        self.visited.push(false);
        self.id.insert(key, self.nodes.len() - 1);
        self.nodes.len() - 1
    }
    fn edge(&mut self, a: usize, b: usize) {
        if a != b && !self.adj[a].contains(&b) {
            self.adj[a].push(b);
            self.adj[b].push(a);
        }
    }
    fn to_value(&self) -> serde_json::Value {
        let mut edges = vec![];
        for (a, vs) in self.adj.iter().enumerate() {
            edges.extend(vs.iter().filter(|&&b| a < b).map(|&b| [a, b]));
        }
        json!({
            "nodes": self.nodes.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
            "edges": edges,
            "visited": self.order,
        })
    }
}

/// Walk the map's shortest path from `from` to `to` (`search` from `from`, `to` settled).
fn walk(robot: &mut Robot, map: &Map, search: &Search, from: usize, to: usize) -> Result<(), Outcome> {
    let mut path = vec![to];
    while *path.last().unwrap() != from {
        path.push(search.pred(*path.last().unwrap()));
    }
    for &k in path.iter().rev().skip(1) {
        match robot.move_to(map.nodes[k]) {
            Stop::Arrived => {}
            Stop::Target => return Err(Outcome::Reached),
            Stop::Budget => return Err(Outcome::Budget("distance or motion budget exhausted".into())),
            Stop::Contact(c) => {
                return Err(Outcome::Failed(format!("blocked at {:?} on a map edge believed free", c.point)))
            }
            other => return Err(Outcome::Failed(format!("unexpected stop {other:?}"))),
        }
    }
    Ok(())
}

impl Strategy for RaoMap {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        let t = robot.target_point().expect("precondition: a point target");
        let mut map = Map::default();
        let mut cur = map.node(robot.position());
        // best[w]: the shortest recorded edge from a visited vertex to w (Prim's key); the
        // frontier: the unvisited vertices by (key bits, node), so the least key's vertices are
        // its first entries (keys are positive lengths: their bits order as the numbers do).
        let mut best: Vec<f64> = vec![];
        let mut frontier: BTreeSet<(u64, usize)> = BTreeSet::new();
        let mut search = Search::default();
        let outcome = loop {
            if robot.reached() {
                break Outcome::Reached;
            }
            map.visited[cur] = true;
            map.order.push(cur);
            if let Some(&b) = best.get(cur) {
                frontier.remove(&(b.to_bits(), cur));
            }
            let view = robot.visible_vertices();
            let here = map.nodes[cur];
            for &v in &view.vertices {
                let k = map.node(v);
                map.edge(cur, k);
            }
            if view.target_visible {
                let k = map.node(t);
                map.edge(cur, k);
            }
            best.resize(map.nodes.len(), f64::INFINITY);
            for &k in &map.adj[cur] {
                let d = here.dist(map.nodes[k]);
                if d < best[k] && !map.visited[k] {
                    if best[k].is_finite() {
                        frontier.remove(&(best[k].to_bits(), k));
                    }
                    frontier.insert((d.to_bits(), k));
                }
                best[k] = best[k].min(d);
            }
            if let Some(&tk) = map.id.get(&(t.x.to_bits(), t.y.to_bits())) {
                search.run(&map.nodes, &map.adj, cur, &[tk]);
                if search.dist(tk).is_finite() {
                    break match walk(robot, &map, &search, cur, tk) {
                        Ok(()) | Err(Outcome::Reached) => Outcome::Reached,
                        Err(o) => o,
                    };
                }
            }
            // The unvisited vertices of least key; among them the nearest to the robot in its
            // map, then the lexicographically smaller (the search stops once all are settled:
            // their distances are then those of a search of the whole map).
            let Some(&(key, _)) = frontier.first() else {
                break Outcome::Unreachable(format!(
                    "visited all {} vertices reachable in its map; the target was never visible",
                    map.order.len() - 1
                ));
            };
            let ties: Vec<usize> = frontier.range((key, 0)..=(key, usize::MAX)).map(|&(_, k)| k).collect();
            search.run(&map.nodes, &map.adj, cur, &ties);
            let w = *ties
                .iter()
                .min_by(|&&a, &&b| {
                    search
                        .dist(a)
                        .partial_cmp(&search.dist(b))
                        .unwrap()
                        .then(map.nodes[a].x.partial_cmp(&map.nodes[b].x).unwrap())
                        .then(map.nodes[a].y.partial_cmp(&map.nodes[b].y).unwrap())
                })
                .unwrap();
            if let Err(o) = walk(robot, &map, &search, cur, w) {
                break o;
            }
            cur = w;
        };
        robot.record("map", map.to_value());
        outcome
    }
}
