//! `randomized-wall`: the randomized robot of §8 (Theorem 8.1: expected ratio
//! 2^{O(√(log n log log n))} for the wall problem with a vision robot, when the obstacles are
//! vertical segments at integral x, or obstacles 1–2 wide with their left walls on a lattice, so
//! that a robot in the open column before x = i sees every obstacle at x = i). Its server
//! algorithm is Randomized-Line (the appendix, Theorem 10.1: [`crate::kserver`]).
//!
//! The mapping (§8): k = n − 1 servers on n points; a window of y values of width W (first W =
//! n) is cut into n ranges of W/n, one per point; the hole is the robot's range, first the
//! centre's (the range of the start's y). At each new column the robot notes the points whose
//! ranges the column blocks completely and requests them until the server algorithm's hole is on
//! a free one; it walks to the hole's range and at most W/n within it to a point where +x is
//! free, and walks east through the column. When the offline server cost (from the hole's start
//! in this window, [`crate::kserver::WorkFunction`]) reaches W, W doubles and the server
//! algorithm restarts.
//!
//! ## Choices where the paper leaves one
//! - **Which requests, in which order**: the column's completely blocked points in ascending
//!   order, round after round, stopping as soon as the hole is on a free point. The rounds are
//!   fixed by the scene (an oblivious sequence, §8); the offline server pays nothing for the
//!   repeats once it sits on a free point. "Completely blocked": the closed range lies inside
//!   the union of the obstacles' open y intervals (a segment's tip and a seam between touching
//!   obstacles let the robot pass, §1.1); the robot passes at the point of the hole's range
//!   nearest its own y that no obstacle's open interval holds.
//! - **A column that blocks every range**: W doubles at once, without requests. The requests
//!   would raise the offline cost to W while the robot stands still (each round requests every
//!   point), and the server algorithm restarts at the doubling anyway, so only the rng draws
//!   differ, not their distribution.
//! - **The window** stays centred on the start's y; after a doubling the hole is the new range
//!   holding the robot's y (the lower one on a shared end), and the offline cost restarts from it.
//! - **Which n**: the start's distance to the wall, or the `n` parameter when positive; the
//!   number of points is n rounded (at least 2).
//! - **Where the robot stops**: in the middle of the gap after a column, at x = (r + ⌊r⌋ + 1)/2
//!   for the column's right extent r (the next column's left side is an integer > r); there it
//!   looks.
//! - **`server`**: `randomized` (the paper) or `deterministic` (lazy double coverage, the base
//!   case alone: a deterministic robot on the same mapping, for comparison).

use crate::geom::p2;
use crate::kserver::requests::{merge_open, passable_in, Window};
use crate::kserver::{Algorithm, HoleServer, WorkFunction};
use crate::motion::Stop;
use crate::params::{ParamSpec, Params};
use crate::precondition::Precondition as Pre;
use crate::robot::Robot;
use crate::scene::Target;
use crate::sensor::SensorKind;
use crate::strategies::{StrategyInfo, TWO_SQRT_LOG_LOGLOG};
use crate::strategy::{Outcome, Strategy};
use crate::world::columns::{ColumnView, ColumnWorld};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub struct RandomizedWall {
    n: f64,
    server: Algorithm,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "randomized-wall",
        summary: "the randomized wall robot: column scenes mapped to n − 1 servers on n points, Randomized-Line, window doubling",
        citation: "§8, Theorem 8.1 (server algorithm: appendix, Theorem 10.1)",
        sensors: &[SensorKind::Vision],
        params: vec![
            ParamSpec::float("n", 0.0, Some(0.0), None, "the paper's n (0: the distance from the start to the wall)"),
            ParamSpec::choice(
                "server",
                &["randomized", "deterministic"],
                "randomized",
                "the server algorithm: Randomized-Line (§8) or lazy double coverage (its deterministic base case)",
            ),
        ],
        theorem: |_| Some(TWO_SQRT_LOG_LOGLOG),
        build: |p: &Params| {
            Box::new(RandomizedWall { n: p.f64("n"), server: Algorithm::parse(p.str("server")).unwrap() })
        },
        preconditions: &[Pre::WallTarget, Pre::ColumnScene, Pre::NoRoom, Pre::SqueezeOrApart],
    }
}

/// What the robot measured (server costs in distance, i.e. points × W/n).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WallStats {
    pub columns: u64,
    pub requests: u64,
    /// The online server cost, summed over windows.
    pub online: f64,
    /// The offline server cost (fixed start), summed over windows.
    pub offline: f64,
    pub doublings: u64,
    pub w_final: f64,
    /// Vertical walking (to the hole's range and within it).
    pub vertical: f64,
    /// Every request, as (window number, point), when asked for.
    pub log: Option<Vec<(u32, u32)>>,
}

struct Server {
    window: Window,
    alg: Box<dyn HoleServer>,
    offline: WorkFunction,
}

impl Server {
    fn new(kind: Algorithm, window: Window, y: f64) -> Server {
        let hole = window.point_of(y);
        Server { window, alg: kind.build(window.points, hole), offline: WorkFunction::fixed_start(window.points, hole) }
    }
    fn unit(&self) -> f64 {
        self.window.width / self.window.points as f64
    }
    /// Add this window's server costs to the totals.
    fn close(&self, st: &mut WallStats) {
        st.online += self.alg.cost() as f64 * self.unit();
        st.offline += self.offline.min() as f64 * self.unit();
    }
}

impl Strategy for RandomizedWall {
    fn navigate(&mut self, robot: &mut Robot, rng: &mut ChaCha8Rng) -> Outcome {
        navigate(robot, rng, self.n, self.server, &mut WallStats::default())
    }
}

/// The strategy, recording [`WallStats`] (set `st.log = Some(vec![])` to record the requests),
/// on the general world (a [`Robot`]) or the column fast path ([`ColumnWorld`]).
pub fn navigate<V: ColumnView>(robot: &mut V, rng: &mut ChaCha8Rng, n_param: f64, kind: Algorithm, st: &mut WallStats) -> Outcome {
    let s = robot.position();
    let x_wall = match robot.target() {
        Target::Wall { point, normal } if normal[1] == 0.0 && point[0] > s.x => point[0],
        _ => return Outcome::Failed("randomized-wall: §8 needs a wall x = const east of the start".into()),
    };
    let n = if n_param > 0.0 { n_param } else { x_wall - s.x };
    let points = (n.round() as usize).max(2);
    let mut w = n;
    let mut sv = Server::new(kind, Window::centred(s.y, w, points), s.y);
    let mut windows = 0u32;
    let close = |sv: &Server, st: &mut WallStats| sv.close(st);
    // W doubles (the window stays centred on the start) and the server algorithm restarts from
    // the range holding the robot's y.
    let double = |sv: &mut Server, w: &mut f64, windows: &mut u32, st: &mut WallStats, y: f64| {
        sv.close(st);
        *w *= 2.0;
        st.doublings += 1;
        *windows += 1;
        *sv = Server::new(kind, Window::centred(s.y, *w, points), y);
    };
    loop {
        if robot.reached() {
            close(&sv, st);
            st.w_final = w;
            return Outcome::Reached;
        }
        let p = robot.position();
        // The next column: the least left x east of the robot among what it has seen.
        let Some(col) = robot.next_column().filter(|c| c.x < x_wall) else {
            let stop = robot.move_to(p2(x_wall, p.y));
            return finish(stop, robot.reached(), st, &sv, w, close);
        };
        let (cx, right) = (col.x, col.right);
        st.columns += 1;
        let merged = merge_open(col.blocks);
        // Requests until the hole is on a free point (doubling W when the offline cost reaches it).
        let mut rounds = 0u64;
        'requests: loop {
            let blocked = sv.window.blocked(&merged);
            if blocked.len() == points {
                double(&mut sv, &mut w, &mut windows, st, p.y);
                continue;
            }
            if blocked.binary_search(&sv.alg.hole()).is_err() {
                break;
            }
            rounds += 1;
            if rounds > 64 * points as u64 + 64 {
                return Outcome::Failed(format!("randomized-wall: {rounds} rounds of requests at the column x = {cx}"));
            }
            for &b in &blocked {
                sv.alg.serve(b, rng);
                sv.offline.request(b);
                st.requests += 1;
                if let Some(log) = st.log.as_mut() {
                    log.push((windows, b as u32));
                }
                if sv.offline.min() >= points as u64 {
                    // offline cost · W/n ≥ W
                    double(&mut sv, &mut w, &mut windows, st, p.y);
                    continue 'requests;
                }
                if blocked.binary_search(&sv.alg.hole()).is_err() {
                    break 'requests;
                }
            }
        }
        let (lo, hi) = sv.window.range(sv.alg.hole());
        let Some(y) = passable_in(&merged, lo, hi, p.y) else {
            return Outcome::Failed(format!("randomized-wall: the hole's range [{lo}, {hi}] is blocked at x = {cx}"));
        };
        if y != p.y {
            match robot.move_to(p2(p.x, y)) {
                Stop::Arrived => st.vertical += (y - p.y).abs(),
                other => return finish(other, robot.reached(), st, &sv, w, close),
            }
        }
        let x_stop = ((right + right.floor() + 1.0) / 2.0).min(x_wall);
        match robot.move_to(p2(x_stop, y)) {
            Stop::Arrived => {}
            Stop::Contact(t) => {
                return Outcome::Failed(format!(
                    "randomized-wall: blocked at ({}, {}) going east where the column at x = {cx} is free (not a column scene?)",
                    t.point.x, t.point.y
                ))
            }
            other => return finish(other, robot.reached(), st, &sv, w, close),
        }
    }
}

fn finish(stop: Stop, reached: bool, st: &mut WallStats, sv: &Server, w: f64, close: impl Fn(&Server, &mut WallStats)) -> Outcome {
    close(sv, st);
    st.w_final = w;
    match stop {
        Stop::Target => Outcome::Reached,
        _ if reached => Outcome::Reached,
        Stop::Budget => Outcome::Budget("distance or motion budget exhausted".into()),
        Stop::Contact(t) => Outcome::Failed(format!(
            "randomized-wall: blocked at ({}, {}) in the gap between columns (not a column scene?)",
            t.point.x, t.point.y
        )),
        other => Outcome::Failed(format!("randomized-wall: unexpected stop {other:?}")),
    }
}

/// A run on the column fast path ([`ColumnWorld`]): the same strategy, the same rng seeding as
/// `run::run` (ChaCha8 from `seed`), for scenes that satisfy the column-scene precondition.
#[derive(Clone, Debug)]
pub struct FastRun {
    pub outcome: Outcome,
    pub walked: f64,
    pub stats: WallStats,
    pub trace: Vec<crate::geom::P2>,
}

pub fn fast_run(scene: &crate::scene::Scene, kind: Algorithm, seed: u64, max_distance: Option<f64>) -> crate::Result<FastRun> {
    let budget = max_distance.unwrap_or_else(|| crate::run::default_budget(scene).max_distance);
    let mut w = ColumnWorld::new(scene, budget)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut stats = WallStats::default();
    let outcome = navigate(&mut w, &mut rng, 0.0, kind, &mut stats);
    Ok(FastRun { outcome, walked: w.walked(), stats, trace: w.trace().to_vec() })
}
