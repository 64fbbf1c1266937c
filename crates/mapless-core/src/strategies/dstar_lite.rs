//! `dstar-lite`: Koenig and Likhachev's D* Lite (S. Koenig, M. Likhachev, "D* Lite", AAAI 2002;
//! "Fast replanning for navigation in unknown terrain", IEEE Trans. Robotics 21(3), 2005) with
//! the *freespace assumption*: plan a shortest path as if everything not known to be blocked
//! were free, move along it, and replan incrementally when the sensor reveals an obstacle. The
//! planner roboticists run in unknown terrain; a baseline here (no competitive guarantee).
//!
//! Two versions (`version=`):
//! - `grid` (default): an 8-connected grid of cell size `cell` anchored at the start, bounded
//!   by the room's walls when the scene has them, else by the box round the start and the goal
//!   grown by `margin`·n on each side (a choice: a grid must end somewhere). The goal is the
//!   target point (a wall target: the foot of the perpendicular from the start), linked to the
//!   four grid points of its cell. An edge costs its length unless it is known blocked:
//!   under vision, when it enters a known obstacle's interior; under either sensor, when a move
//!   along it was stopped by a contact (the robot then walks back to the grid point it came
//!   from). The search is the paper's optimised version (Fig. 4 of the 2002 paper: key
//!   modifier k_m, lazy queue), incremental across replans: only vertices whose costs changed
//!   are updated, and `ComputeShortestPath` repairs the rest.
//! - `any-angle` (vision only): the shortest path among the *known* obstacles, by the offline
//!   optimum's A* over the tangent visibility graph (`crate::optimum`), replanned from scratch
//!   from where the robot stands after each reveal (a choice: the optimum's search is not
//!   incremental; its nodes expanded are counted the same way). Under tactile nothing known has
//!   an outline, so this version refuses (fails at once, saying so).
//!
//! A grid path can miss a passage narrower than the grid sees; the run then fails ("no path on
//! the grid"), it does not claim the target unreachable.

use super::kit::goal_point;
use crate::geom::{p2, Aabb, P2};
use crate::motion::Stop;
use crate::params::{ParamSpec, Params};
use crate::robot::Robot;
use crate::scene::{Obstacle, Scene, Shape, Touching};
use crate::sensor::{KnownObstacle, SensorKind};
use crate::strategies::{no_theorem, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap, HashSet};

pub struct DStarLite {
    any_angle: bool,
    cell: f64,
    margin: f64,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "dstar-lite",
        summary: "Koenig-Likhachev D* Lite under the freespace assumption: 8-connected grid (incremental) or any-angle over the known obstacles",
        citation: "Koenig & Likhachev, D* Lite, AAAI 2002; IEEE T-RO 21(3) 2005 (baseline)",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![
            ParamSpec::choice("version", &["grid", "any-angle"], "grid", "grid: 8-connected D* Lite; any-angle: tangent graph of the known obstacles (vision)"),
            ParamSpec::float("cell", 1.0, Some(1e-3), None, "grid: cell size"),
            ParamSpec::float("margin", 1.0, Some(0.0), None, "grid without walls: the box round start and goal grown by margin·n"),
        ],
        theorem: no_theorem,
        build: |p: &Params| {
            Box::new(DStarLite { any_angle: p.str("version") == "any-angle", cell: p.f64("cell"), margin: p.f64("margin") })
        },
        preconditions: &[],
    }
}

/// The replanning work of a run, for the benchmark.
#[derive(Clone, Debug, Default)]
pub struct DStarStats {
    /// Vertices expanded by the first plan.
    pub initial: u64,
    /// Replans (after a reveal or a blocked move).
    pub replans: u64,
    /// Vertices expanded by all replans together.
    pub replan_expanded: u64,
}

impl Strategy for DStarLite {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        navigate_stats(robot, self.any_angle, self.cell, self.margin).0
    }
}

/// D* Lite with its replanning statistics.
pub fn navigate_stats(robot: &mut Robot, any_angle: bool, cell: f64, margin: f64) -> (Outcome, DStarStats) {
    if any_angle {
        any_angle_run(robot)
    } else {
        Grid::new(robot, cell, margin).run(robot)
    }
}

fn budget() -> Outcome {
    Outcome::Budget("distance or motion budget exhausted".into())
}

// ---- the known obstacles, bucketed for the edge-cost test

/// Is the segment a→b clear of obstacle o's interior (its boundary allowed)?
fn clear_of(o: &KnownObstacle, a: P2, b: P2) -> bool {
    use crate::geom::{orient_i, point_in_polygon, segments_cross_properly};
    let v = &o.outline;
    let m = if o.is_segment { 1 } else { v.len() };
    if (0..m).any(|k| segments_cross_properly(a, b, v[k], v[(k + 1) % v.len()])) {
        return false;
    }
    if o.is_segment {
        return true;
    }
    let d = b.sub(a);
    let mut ts = vec![0.0, 1.0];
    for &p in v {
        if orient_i(a, b, p) == 0 && crate::geom::between(a, b, p) && d.dot(d) > 0.0 {
            ts.push(p.sub(a).dot(d) / d.dot(d));
        }
    }
    ts.sort_by(|x, y| x.partial_cmp(y).unwrap());
    ts.windows(2).filter(|w| w[1] > w[0]).all(|w| point_in_polygon(v, a.lerp(b, 0.5 * (w[0] + w[1]))) != Some(true))
}

struct Buckets {
    size: f64,
    map: HashMap<(i64, i64), Vec<usize>>,
    obs: Vec<(KnownObstacle, Aabb)>,
}

impl Buckets {
    fn key(&self, p: P2) -> (i64, i64) {
        ((p.x / self.size).floor() as i64, (p.y / self.size).floor() as i64)
    }
    fn add(&mut self, o: KnownObstacle) {
        let b = o.aabb();
        let (lo, hi) = (self.key(b.min), self.key(b.max));
        let i = self.obs.len();
        for x in lo.0..=hi.0 {
            for y in lo.1..=hi.1 {
                self.map.entry((x, y)).or_default().push(i);
            }
        }
        self.obs.push((o, b));
    }
    fn clear(&self, a: P2, b: P2) -> bool {
        let (ka, kb) = (self.key(a), self.key(b));
        let mut seen: Vec<usize> = vec![];
        for x in ka.0.min(kb.0)..=ka.0.max(kb.0) {
            for y in ka.1.min(kb.1)..=ka.1.max(kb.1) {
                if let Some(v) = self.map.get(&(x, y)) {
                    seen.extend(v);
                }
            }
        }
        seen.sort_unstable();
        seen.dedup();
        let sb = Aabb::of_points(&[a, b]);
        seen.into_iter().all(|i| !self.obs[i].1.intersects(&sb) || clear_of(&self.obs[i].0, a, b))
    }
}

// ---- the grid version

type Node = (i64, i64);
/// The goal's node (not a grid point).
const GOAL: Node = (i64::MAX, i64::MAX);

#[derive(Clone, Copy, PartialEq)]
struct Key(f64, f64);
impl Eq for Key {}
impl Ord for Key {
    fn cmp(&self, o: &Key) -> Ordering {
        // Reversed: BinaryHeap is a max-heap and D* Lite pops the least key.
        o.0.total_cmp(&self.0).then(o.1.total_cmp(&self.1))
    }
}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Key) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
fn key_lt(a: Key, b: Key) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

struct Grid {
    origin: P2,
    cell: f64,
    lo: Node,
    hi: Node,
    goal: P2,
    goal_corners: [Node; 4],
    g: HashMap<Node, f64>,
    rhs: HashMap<Node, f64>,
    queue: BinaryHeap<(Key, Node)>,
    /// The key each queued node is queued with (lazy deletion: other heap entries are stale).
    queued: HashMap<Node, Key>,
    km: f64,
    start: Node,
    blocked: HashSet<(Node, Node)>,
    known: Buckets,
    expanded: u64,
}

impl Grid {
    fn new(robot: &Robot, cell: f64, margin: f64) -> Grid {
        let origin = robot.position();
        let goal = goal_point(robot, origin);
        let box_ = match robot.bounds() {
            Some(b) => b,
            None => {
                let m = margin * origin.dist(goal).max(1.0) + 2.0 * cell;
                let b = Aabb::of_points(&[origin, goal]);
                Aabb::new(p2(b.min.x - m, b.min.y - m), p2(b.max.x + m, b.max.y + m))
            }
        };
        let lo = (((box_.min.x - origin.x) / cell).ceil() as i64, ((box_.min.y - origin.y) / cell).ceil() as i64);
        let hi = (((box_.max.x - origin.x) / cell).floor() as i64, ((box_.max.y - origin.y) / cell).floor() as i64);
        let (gx, gy) = (((goal.x - origin.x) / cell).floor() as i64, ((goal.y - origin.y) / cell).floor() as i64);
        Grid {
            origin,
            cell,
            lo,
            hi,
            goal,
            goal_corners: [(gx, gy), (gx + 1, gy), (gx, gy + 1), (gx + 1, gy + 1)],
            g: HashMap::new(),
            rhs: HashMap::new(),
            queue: BinaryHeap::new(),
            queued: HashMap::new(),
            km: 0.0,
            start: (0, 0),
            blocked: HashSet::new(),
            known: Buckets { size: 8.0 * cell, map: HashMap::new(), obs: vec![] },
            expanded: 0,
        }
    }
    fn pos(&self, u: Node) -> P2 {
        if u == GOAL {
            self.goal
        } else {
            p2(self.origin.x + self.cell * u.0 as f64, self.origin.y + self.cell * u.1 as f64)
        }
    }
    fn inside(&self, u: Node) -> bool {
        u.0 >= self.lo.0 && u.0 <= self.hi.0 && u.1 >= self.lo.1 && u.1 <= self.hi.1
    }
    fn neighbours(&self, u: Node) -> Vec<Node> {
        if u == GOAL {
            return self.goal_corners.iter().copied().filter(|&c| self.inside(c)).collect();
        }
        let mut out = Vec::with_capacity(9);
        for dx in -1..=1 {
            for dy in -1..=1 {
                let v = (u.0 + dx, u.1 + dy);
                if (dx, dy) != (0, 0) && self.inside(v) {
                    out.push(v);
                }
            }
        }
        if self.goal_corners.contains(&u) {
            out.push(GOAL);
        }
        out
    }
    fn cost(&self, u: Node, v: Node) -> f64 {
        let e = if u <= v { (u, v) } else { (v, u) };
        if self.blocked.contains(&e) {
            return f64::INFINITY;
        }
        let (a, b) = (self.pos(u), self.pos(v));
        if !self.known.clear(a, b) {
            return f64::INFINITY;
        }
        a.dist(b)
    }
    fn g(&self, u: Node) -> f64 {
        *self.g.get(&u).unwrap_or(&f64::INFINITY)
    }
    fn rhs(&self, u: Node) -> f64 {
        if u == GOAL {
            0.0
        } else {
            *self.rhs.get(&u).unwrap_or(&f64::INFINITY)
        }
    }
    fn h(&self, a: Node, b: Node) -> f64 {
        self.pos(a).dist(self.pos(b))
    }
    fn key(&self, u: Node) -> Key {
        let m = self.g(u).min(self.rhs(u));
        Key(m + self.h(self.start, u) + self.km, m)
    }
    fn update_vertex(&mut self, u: Node) {
        if u != GOAL {
            let best = self.neighbours(u).into_iter().map(|s| self.cost(u, s) + self.g(s)).fold(f64::INFINITY, f64::min);
            self.rhs.insert(u, best);
        }
        self.queued.remove(&u);
        if self.g(u) != self.rhs(u) {
            let k = self.key(u);
            self.queued.insert(u, k);
            self.queue.push((k, u));
        }
    }
    fn top(&mut self) -> Option<(Key, Node)> {
        while let Some(&(k, u)) = self.queue.peek() {
            if self.queued.get(&u) == Some(&k) {
                return Some((k, u));
            }
            self.queue.pop();
        }
        None
    }
    fn compute_shortest_path(&mut self) {
        loop {
            let Some((k_old, u)) = self.top() else { break };
            let ks = self.key(self.start);
            if !(key_lt(k_old, ks) || self.rhs(self.start) > self.g(self.start)) {
                break;
            }
            self.queue.pop();
            self.queued.remove(&u);
            let k_new = self.key(u);
            if key_lt(k_old, k_new) {
                self.queued.insert(u, k_new);
                self.queue.push((k_new, u));
            } else if self.g(u) > self.rhs(u) {
                self.expanded += 1;
                self.g.insert(u, self.rhs(u));
                for s in self.neighbours(u) {
                    self.update_vertex(s);
                }
            } else {
                self.expanded += 1;
                self.g.insert(u, f64::INFINITY);
                self.update_vertex(u);
                for s in self.neighbours(u) {
                    self.update_vertex(s);
                }
            }
        }
    }
    /// The grid points whose edges a newly known obstacle may block.
    fn touched_by(&self, b: &Aabb) -> Vec<Node> {
        let c = self.cell;
        let lo = (((b.min.x - self.origin.x) / c).floor() as i64 - 1, ((b.min.y - self.origin.y) / c).floor() as i64 - 1);
        let hi = (((b.max.x - self.origin.x) / c).ceil() as i64 + 1, ((b.max.y - self.origin.y) / c).ceil() as i64 + 1);
        let mut out = vec![];
        for x in lo.0.max(self.lo.0)..=hi.0.min(self.hi.0) {
            for y in lo.1.max(self.lo.1)..=hi.1.min(self.hi.1) {
                out.push((x, y));
            }
        }
        out
    }

    fn run(mut self, robot: &mut Robot) -> (Outcome, DStarStats) {
        let mut st = DStarStats::default();
        let mut seen = 0usize;
        let learn = |grid: &mut Grid, robot: &Robot, seen: &mut usize| -> Vec<Node> {
            let known = robot.known();
            let mut changed = vec![];
            for o in &known[*seen..] {
                changed.extend(grid.touched_by(&o.aabb()));
                grid.known.add(o.clone());
            }
            *seen = known.len();
            changed
        };
        learn(&mut self, robot, &mut seen);
        self.queued.insert(GOAL, Key(self.h(self.start, GOAL), 0.0));
        self.queue.push((Key(self.h(self.start, GOAL), 0.0), GOAL));
        self.compute_shortest_path();
        st.initial = self.expanded;
        let mut last = self.start;
        let out = loop {
            if robot.reached() {
                break Outcome::Reached;
            }
            if self.start == GOAL {
                break Outcome::Failed("at the goal point without reaching the target".into());
            }
            if !self.rhs(self.start).is_finite() {
                break Outcome::Failed(format!("no path on the grid of cell {} under what is known", self.cell));
            }
            let u = self.start;
            let next = self
                .neighbours(u)
                .into_iter()
                .map(|s| (self.cost(u, s) + self.g(s), s))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|x| x.1)
                .expect("a finite rhs has a neighbour");
            let mut changed = vec![];
            match robot.move_to(self.pos(next)) {
                Stop::Target => break Outcome::Reached,
                Stop::Budget => break budget(),
                Stop::Arrived => self.start = next,
                Stop::Contact(_) => {
                    // The edge is blocked: learn it, walk back to the grid point.
                    self.blocked.insert(if u <= next { (u, next) } else { (next, u) });
                    changed.extend([u, next]);
                    match robot.move_to(self.pos(u)) {
                        Stop::Arrived => {}
                        Stop::Target => break Outcome::Reached,
                        Stop::Budget => break budget(),
                        other => break Outcome::Failed(format!("could not walk back along a free edge: {other:?}")),
                    }
                }
                other => break Outcome::Failed(format!("unexpected stop: {other:?}")),
            }
            changed.extend(learn(&mut self, robot, &mut seen));
            if !changed.is_empty() {
                self.km += self.h(last, self.start);
                last = self.start;
                let before = self.expanded;
                changed.sort_unstable();
                changed.dedup();
                for c in changed {
                    self.update_vertex(c);
                }
                self.compute_shortest_path();
                st.replans += 1;
                st.replan_expanded += self.expanded - before;
            }
        };
        (out, st)
    }
}

// ---- the any-angle version

fn obstacle_of(o: &KnownObstacle) -> Obstacle {
    let shape = if o.is_segment {
        Shape::Segment { from: o.outline[0], to: o.outline[1] }
    } else {
        Shape::Polygon { vertices: o.outline.clone(), reversed: false }
    };
    Obstacle::new(shape)
}

fn any_angle_run(robot: &mut Robot) -> (Outcome, DStarStats) {
    let mut st = DStarStats::default();
    if robot.sensor() != SensorKind::Vision {
        return (Outcome::Failed("version=any-angle needs vision (the tangent graph of known outlines)".into()), st);
    }
    let target = robot.target().clone();
    let bounds = robot.bounds().map(|b| (vec![b.min.x, b.min.y], vec![b.max.x, b.max.y]));
    let mut first = true;
    let mut seen = usize::MAX;
    let mut path: Vec<P2> = vec![];
    let mut stuck = 0;
    let out = loop {
        if robot.reached() {
            break Outcome::Reached;
        }
        let known = robot.known();
        if known.len() != seen || path.is_empty() {
            // Replan among the known obstacles from here (freespace elsewhere).
            seen = known.len();
            let x = robot.position();
            let scene = Scene {
                name: "known".into(),
                dim: 2,
                start: vec![x.x, x.y],
                target: target.clone(),
                bounds: bounds.clone(),
                obstacles: known.iter().map(obstacle_of).collect(),
                touching: Touching::Squeeze,
                extra: Default::default(),
            };
            let (p, expanded) = crate::optimum::plan(&scene);
            if first {
                st.initial = expanded as u64;
                first = false;
            } else {
                st.replans += 1;
                st.replan_expanded += expanded as u64;
            }
            match p {
                Some(p) if p.len() >= 2 => path = p[1..].to_vec(),
                _ => break Outcome::Failed("no path among the known obstacles".into()),
            }
        }
        let q = path.remove(0);
        match robot.move_to(q) {
            Stop::Target => break Outcome::Reached,
            Stop::Budget => break budget(),
            Stop::Arrived => stuck = 0,
            Stop::Contact(_) => {
                // Replan from the contact; a contact that taught nothing, twice running, is
                // a block the known obstacles cannot explain (a sealed seam): give up.
                if robot.known().len() == seen {
                    stuck += 1;
                    if stuck >= 2 {
                        break Outcome::Failed("blocked where no known obstacle blocks".into());
                    }
                }
                path.clear();
                seen = usize::MAX;
            }
            other => break Outcome::Failed(format!("unexpected stop: {other:?}")),
        }
        if path.is_empty() && robot.known().len() == seen && !robot.reached() {
            // At the path's end without reaching (a wall's foot a hair off): replan.
            seen = usize::MAX;
        }
    };
    (out, st)
}
