//! `wall-sweep`: the sweep algorithm for the wall problem, §2 of the paper (Theorems 2.1,
//! 2.2, Corollary 2.3; tilted walls, Theorem 2.4; tactile robot, §5).
//!
//! The target is an infinite wall at distance n; the obstacles are oriented rectangles. The
//! robot keeps four variables (§2): the window size W (initially n), the threshold τ = W/√n,
//! a sweep direction (initially south) and a sweep counter (initially 0). It walks due east;
//! at each obstacle it applies
//! - **Rule 1**: nearest corner closer than τ: go round (to that corner, along the width, back
//!   along the height to (x + w, y)) and go on east;
//! - **Rule 2**: the obstacle extends past both sides of the window: W, τ ← 2W, 2τ; counter ← 0;
//!   direction ← south;
//! - **Rule 3**: otherwise walk along it in the sweep direction to its corner (then go on east)
//!   or to the window's edge (counter += 1, flip the direction, and if counter > √n: counter ← 0,
//!   W, τ ← 2W, 2τ).
//!
//! Theorem 2.1: the robot walks O(W_f √n); Theorem 2.2: d(S) = Ω(W_f); so the ratio is O(√n).
//! [`SweepStats`] records the three components of Theorem 2.1's proof so tests can hold them to
//! the proof's constants.
//!
//! ## Choices where the paper leaves one
//! - **n not a perfect square** ("trivially adapted"): τ = W/√n with the real √n, and the window
//!   doubles when the counter exceeds the real √n, i.e. after ⌊√n⌋ + 1 sweeps. Why: Theorem 2.2
//!   needs (number of sweeps)·τ ≥ W, which holds since ⌊√n⌋ + 1 > √n, and Theorem 2.1 needs at
//!   most √n + 1 sweeps per window, which also holds. Rounding √n itself would break one of the
//!   two by a factor up to 1 + 1/√n.
//! - **After Rule 2 or a Rule-3 flip** the robot is still at the obstacle; the rules are applied
//!   again from where it stands (the paper's Fig. 1(c) continues the new sweep there).
//! - **The window is centred on the start's y** (the paper puts s at the origin).
//! - **Which n**: the scene's perpendicular distance from the start to the wall, or the `n`
//!   parameter when it is positive.
//! - **Orientation**: the algorithm is written for a wall to the east running from south-west to
//!   north-east (Theorem 2.4's case) and run in a mirrored/swapped frame for the other seven.
//! - **Tactile (§5)**: "the decision is essentially based on the distance to the nearest corner";
//!   the robot uses the doubling walk, exploring at most τ against the sweep direction and at most
//!   min(τ, distance to the window's edge) along it. A corner found closer than τ: Rule 1 through
//!   it. None: Rule 3 along the sweep direction; at the window's edge it walks back to the other
//!   edge — reaching it means the obstacle spans the window (Rule 2), meeting a corner means it
//!   does not (the flip of Rule 3, and the robot is already at the corner the next sweep would
//!   walk to). Theorem 2.2 still holds: a Rule-3 obstacle extends at least τ against the sweep
//!   direction, which is what its proof uses. The Rule 2 test costs at most 2W per sweep, so
//!   Theorem 2.1 keeps its order.

use super::kit::{doubling_resume, fail, Doubling, greedy, outcome_of, side_toward, Compass, Halt, Frame, Limits, MoveEnd, FramedRobot, HaltOr};
use crate::motion::Side;
use crate::geom::{p2, P2};
use crate::precondition::Precondition as Pre;
use crate::robot::Robot;
use crate::scene::Target;
use crate::sensor::SensorKind;
use crate::motion::Until;
use crate::params::{ParamSpec, Params};
use crate::strategies::{SQRT_N, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;

pub struct WallSweep {
    n: f64,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "wall-sweep",
        summary: "the sweep algorithm for the wall problem: window W, threshold W/√n, Rules 1-3 (tilted walls too)",
        citation: "§2, Theorems 2.1, 2.2, 2.4 (Corollary 2.3: ratio O(√n)); tactile §5",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![ParamSpec::float(
            "n",
            0.0,
            Some(0.0),
            None,
            "the paper's n (0: the distance from the start to the wall)",
        )],
        theorem: |_| Some(SQRT_N),
        build: |p: &Params| Box::new(WallSweep { n: p.f64("n") }),
        preconditions: &[Pre::WallTarget, Pre::OrientedRects, Pre::UnitDisc, Pre::SqueezeOrApart, Pre::NoRoom],
    }
}

/// What the sweep measured: the window and the three components of Theorem 2.1's proof.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SweepStats {
    pub n: f64,
    /// Final window W_f and threshold τ_f.
    pub w_final: f64,
    pub tau_final: f64,
    /// (1) horizontal walking (all of it, including along obstacles' widths).
    pub horizontal: f64,
    /// (2) vertical walking of Rule 1 (to the corner and back), excluding the tactile search.
    pub rule1: f64,
    /// (3) vertical walking of Rule 3 (and, tactile, of its Rule-2 test).
    pub rule3: f64,
    /// Tactile: the doubling walks that decide between the rules, and how many there were (one
    /// per application of the rules: a contact, and again after each Rule 2 or flip there).
    pub search: f64,
    pub searches: u64,
    pub contacts: u64,
    pub rule1_count: u64,
    pub rule2_count: u64,
    pub rule3_count: u64,
    /// Completed sweeps (Rule 3 reaching the window's edge).
    pub sweeps: u64,
    pub doublings: u64,
    /// Theorem 2.4: 0 vertical wall, 1 greedy east-south (sin θ ≥ 1/√n), 2 sweep then greedy.
    pub tilt_case: u8,
    /// Why W_f has its value: "initial", "rule2", "sweeps".
    pub last_doubling: &'static str,
}

/// Where a sweep stops besides the world's target.
#[derive(Clone, Copy, Debug, Default)]
pub struct SweepGoal {
    /// Stop on reaching local x = this (§4 sweeps to the line x = n through the target).
    pub x_goal: Option<f64>,
    /// Theorem 2.4 case 2: the wall is x = x_w(y) = c0 + k·y (local, k ≥ 0); stop at the first
    /// point (x0, y0) with x0 ≥ x_w(yc − W/2).
    pub tilt: Option<(f64, f64)>,
}

struct State {
    n: f64,
    sqrt_n: f64,
    yc: f64,
    w: f64,
    tau: f64,
    south: bool,
    counter: u64,
}

impl State {
    fn double(&mut self, st: &mut SweepStats, why: &'static str) {
        self.w *= 2.0;
        self.tau *= 2.0;
        st.doublings += 1;
        st.last_doubling = why;
    }
    fn top(&self) -> f64 {
        self.yc + self.w / 2.0
    }
    fn bot(&self) -> f64 {
        self.yc - self.w / 2.0
    }
}

fn cap_x(s: &State, goal: &SweepGoal) -> f64 {
    let mut c = goal.x_goal.unwrap_or(f64::INFINITY);
    if let Some((c0, k)) = goal.tilt {
        c = c.min(c0 + k * s.bot());
    }
    c
}

/// Run the sweep (local frame: walk east) until the world's target, `goal.x_goal`, or the
/// Theorem 2.4 switch point. `far` is how far east to aim when no cap applies.
pub fn sweep(nav: &mut FramedRobot, n: f64, yc: f64, goal: SweepGoal, far: f64, st: &mut SweepStats) -> HaltOr<()> {
    sweep_window(nav, n, yc, n, goal, far, st)
}

/// [`sweep`] with the first window `w0` (the paper's W = n is `w0 = n`; τ = W/√n as always).
/// `hybrid-wall` resumes the sweep of its start's line from where greedy stopped with w0 the
/// smallest n·2^k whose window holds the robot (its proof in hybrid_wall.rs).
pub fn sweep_window(nav: &mut FramedRobot, n: f64, yc: f64, w0: f64, goal: SweepGoal, far: f64, st: &mut SweepStats) -> HaltOr<()> {
    let n = n.max(1e-9);
    let w0 = w0.max(n);
    let mut s = State { n, sqrt_n: n.sqrt(), yc, w: w0, tau: w0 / n.sqrt(), south: true, counter: 0 };
    st.n = n;
    st.last_doubling = "initial";
    let k0 = nav.trace_len();
    let r = sweep_inner(nav, &mut s, goal, far, st);
    st.w_final = s.w;
    st.tau_final = s.tau;
    st.horizontal = nav.xy_from(k0).0;
    r
}

fn sweep_inner(nav: &mut FramedRobot, s: &mut State, goal: SweepGoal, far: f64, st: &mut SweepStats) -> HaltOr<()> {
    let mut last_passed: Option<P2> = None;
    loop {
        let p = nav.pos();
        let cap = cap_x(s, &goal);
        if p.x >= cap {
            return Ok(());
        }
        let q = if cap.is_finite() { p2(cap, p.y) } else { p2(p.x + far, p.y) };
        match nav.move_to(q)? {
            MoveEnd::Arrived => continue,
            MoveEnd::Contact(f) => {
                st.contacts += 1;
                if nav.pos() == p && st.contacts > 1 && last_passed == Some(p) {
                    return fail("wall-sweep: blocked going east where the rules let the robot pass (outside the model of §1.1?)");
                }
                last_passed = Some(nav.pos());
                if f.wall {
                    return fail("wall-sweep: hit the room's walls; §2 assumes an unbounded plane");
                }
                if at_obstacle(nav, s, &goal, st)? {
                    return Ok(());
                }
            }
        }
    }
}

/// τ compared exactly: d < τ = W/√n ⟺ d²·n < W² (no square root rounded; d, n and W are input
/// or exactly derived numbers, so on the lattice every product is exact).
fn below_tau(d: f64, s: &State) -> bool {
    d * d * s.n < s.w * s.w
}

/// d ≤ τ, compared as [`below_tau`] is.
fn within_tau(d: f64, s: &State) -> bool {
    d * d * s.n <= s.w * s.w
}

/// Apply Rules 1–3 at the obstacle the robot has just hit, until it can go on east. Returns
/// true when a goal (the cap) was reached meanwhile.
///
/// Ties, each decided by the paper's words (§2) and compared exactly:
/// - Rule 1 "less than τ": a nearest corner at exactly τ is not Rule 1 ([`below_tau`]);
/// - Rule 2 "greater than W/2 ... less than −W/2": an obstacle reaching exactly to a window
///   edge does not extend past it;
/// - Rule 3 "until either it hits the obstacle's corner or it reaches the window boundary":
///   a corner exactly on the window edge is the first case (the robot goes on east; no sweep
///   is counted), since it has reached the corner.
/// The window edges yc ± W/2 are exact (W = n·2^k, halved).
fn at_obstacle(nav: &mut FramedRobot, s: &mut State, goal: &SweepGoal, st: &mut SweepStats) -> HaltOr<bool> {
    let mut search: Option<Doubling> = None;
    for _ in 0..100_000 {
        let p = nav.pos();
        if p.x >= cap_x(s, goal) {
            return Ok(true);
        }
        let f = match nav.feel()? {
            Some(f) => f,
            None => return Ok(false),
        };
        let sweep_dir = if s.south { Compass::S } else { Compass::N };
        let (edge_lo, edge_hi) = (s.bot(), s.top());
        match f.rect {
            Some(rect) => {
                // Vision: the whole rectangle is known; the robot stands on its west edge.
                let dn = rect.max.y - p.y;
                let ds = p.y - rect.min.y;
                if below_tau(dn.min(ds), s) {
                    // Rule 1: to the nearest corner (tie: north), along the width, back along
                    // the height to (x + w, y).
                    st.rule1_count += 1;
                    let cy = if dn <= ds { rect.max.y } else { rect.min.y };
                    let k = nav.trace_len();
                    let via = if dn <= ds { Compass::N } else { Compass::S };
                    let res = go_round(nav, side_toward(&f, via), p, cy, cap_x(s, goal));
                    st.rule1 += nav.xy_from(k).1;
                    return res;
                }
                if rect.max.y > edge_hi && rect.min.y < edge_lo {
                    // Rule 2.
                    st.rule2_count += 1;
                    s.double(st, "rule2");
                    s.counter = 0;
                    s.south = true;
                    continue;
                }
                // Rule 3: to the corner if it lies within the closed window, else to the edge.
                st.rule3_count += 1;
                let (corner, bound) = if s.south { (rect.min.y, edge_lo) } else { (rect.max.y, edge_hi) };
                let to_corner = if s.south { corner >= bound } else { corner <= bound };
                let k = nav.trace_len();
                let res = if p.y == if to_corner { corner } else { bound } {
                    Ok(0)
                } else {
                    nav.follow(side_toward(&f, sweep_dir), &[if to_corner { Until::Corner } else { Until::Y(bound) }])
                };
                st.rule3 += nav.xy_from(k).1;
                res?;
                if to_corner {
                    return Ok(false); // at the corner: go on east
                }
                end_of_sweep(s, st);
                continue;
            }
            None => {
                // Tactile (§5): the doubling walk decides between the rules. One walk per
                // obstacle, resumed with the larger caps after a Rule 2 that the walk itself
                // decided (so the tall obstacle costs one doubling walk, not one per window).
                let walk = search.get_or_insert_with(|| Doubling::new(p, sweep_dir));
                let o = walk.origin;
                let (to_lo, to_hi) = ((o.y - edge_lo).max(0.0), (edge_hi - o.y).max(0.0));
                let (to_sweep, to_against) = if s.south { (to_lo, to_hi) } else { (to_hi, to_lo) };
                // Caps: τ against the sweep, min(τ, the window's edge) along it.
                let cap_of = |d: Compass| if d == sweep_dir { s.tau.min(to_sweep) } else { s.tau };
                let caps = [cap_of(walk.dirs[0]), cap_of(walk.dirs[1])];
                let k = nav.trace_len();
                let c = if caps[0] > 0.0 || caps[1] > 0.0 { doubling_resume(nav, walk, caps) } else { Ok(None) };
                st.search += nav.xy_from(k).1;
                st.searches += 1;
                let c = c?;
                if let Some(c) = c {
                    if below_tau(c.dist, s) {
                        // Rule 1 through the corner found; back to (x + w, y of the contact).
                        st.rule1_count += 1;
                        let k = nav.trace_len();
                        let cx = cap_x(s, goal);
                        let res = tactile_round(nav, c.side, o.y, cx);
                        let (_, v) = nav.xy_from(k);
                        st.rule1 += v + c.dist;
                        st.search -= c.dist;
                        return res;
                    }
                } else if within_tau(to_sweep, s) && within_tau(to_against, s) {
                    // Rule 2 decided by the walk: no corner within τ ≥ the distance to either
                    // window edge, so the obstacle extends past both (a corner exactly at a cap
                    // is a corner, see the doubling walk).
                    st.rule2_count += 1;
                    s.double(st, "rule2");
                    s.counter = 0;
                    s.south = true;
                    continue;
                }
                search = None;
                // Rule 3 along the sweep direction, from wherever the search left the robot.
                st.rule3_count += 1;
                let bound = if s.south { edge_lo } else { edge_hi };
                let k = nav.trace_len();
                let here = nav.pos();
                let beyond = if s.south { here.y <= bound } else { here.y >= bound };
                let reached_edge = if beyond {
                    true
                } else {
                    let f = nav.feel()?.ok_or_else(|| Halt::Failed("wall-sweep: lost contact".into()))?;
                    let res = nav.follow(side_toward(&f, sweep_dir), &[Until::Corner, Until::Y(bound)]);
                    if res.is_err() {
                        st.rule3 += nav.xy_from(k).1;
                    }
                    res? == 1
                };
                // Tie: a corner exactly on the window edge is Rule 3's first case (the way
                // east is then free).
                if !reached_edge || nav.free_along(Compass::E) {
                    st.rule3 += nav.xy_from(k).1;
                    return Ok(false);
                }
                // At the window's edge: does the obstacle extend past the other edge (Rule 2)?
                let other = if s.south { edge_hi } else { edge_lo };
                let f = nav.feel()?.ok_or_else(|| Halt::Failed("wall-sweep: lost contact".into()))?;
                let res = nav.follow(side_toward(&f, sweep_dir.opp()), &[Until::Corner, Until::Y(other)]);
                st.rule3 += nav.xy_from(k).1;
                let i = res?;
                // Tie: "extends past" is strict (Rule 2): reaching the other edge at a corner
                // (the way east free there) is a corner short of past it.
                if i == 1 && !nav.free_along(Compass::E) {
                    st.rule2_count += 1;
                    s.double(st, "rule2");
                    s.counter = 0;
                    s.south = true;
                    continue;
                }
                // A corner short of (or on) the other edge: the sweep is complete (Rule 3,
                // second case), and the robot stands at the corner the next sweep walks to.
                end_of_sweep(s, st);
                return Ok(false);
            }
        }
    }
    fail("wall-sweep: the rules did not let the robot pass an obstacle")
}

/// Vision Rule 1: from p on the west edge to the corner at height `cy` (following on `side`),
/// then as the tactile robot from its corner ([`tactile_round`]).
fn go_round(nav: &mut FramedRobot, side: Side, p: P2, cy: f64, cx: f64) -> HaltOr<bool> {
    if cy != p.y {
        nav.follow(side, &[Until::Corner])?;
    }
    tactile_round(nav, side, p.y, cx)
}

/// Tactile Rule 1 from the corner the doubling walk reached: along the width to the far corner
/// (or to the cap `cx`, then true), then back along the height to the contact's height `y`.
/// Two legs, each stopped by a condition that crosses it (the width leg at the far corner, the
/// height leg at y), so no `Until::Y` runs along an edge on its own y.
fn tactile_round(nav: &mut FramedRobot, side: Side, y: f64, cx: f64) -> HaltOr<bool> {
    let mut conds = vec![Until::Corner];
    if cx.is_finite() {
        conds.push(Until::X(cx));
    }
    if nav.follow(side, &conds)? == 1 {
        return Ok(true);
    }
    if nav.pos().y == y {
        return Ok(false);
    }
    let mut conds = vec![Until::Y(y)];
    if cx.is_finite() {
        conds.push(Until::X(cx));
    }
    Ok(nav.follow(side, &conds)? == 1)
}

fn end_of_sweep(s: &mut State, st: &mut SweepStats) {
    s.counter += 1;
    st.sweeps += 1;
    s.south = !s.south;
    if s.counter as f64 > s.sqrt_n {
        s.counter = 0;
        s.double(st, "sweeps");
    }
}

/// The frame in which the wall lies to the east and runs south-west to north-east, at most
/// 45° from north (Theorem 2.4's case), and the wall in that frame: (point, normal) local.
pub fn wall_frame(start: P2, point: P2, normal: P2) -> (Frame, P2, P2) {
    let side = (start.x - point.x) * normal.x + (start.y - point.y) * normal.y;
    // Direction from the start towards the wall.
    let towards = if side <= 0.0 { normal } else { normal.scale(-1.0) };
    for f in Frame::all() {
        let d = f.to_local(towards);
        if d.x > 0.0 && d.x >= d.y.abs() && d.y <= 0.0 {
            return (f, f.to_local(point), f.to_local(towards));
        }
    }
    (Frame::IDENTITY, point, towards)
}

/// The wall strategy with its statistics (for tests and experiments).
pub fn navigate_stats(robot: &mut Robot, n_param: f64) -> (Outcome, SweepStats) {
    let mut st = SweepStats::default();
    let r = run_wall(robot, n_param, &mut st);
    let out = outcome_of(robot, r, "wall-sweep stopped before the wall");
    (out, st)
}

fn run_wall(robot: &mut Robot, n_param: f64, st: &mut SweepStats) -> HaltOr<()> {
    let (point, normal) = match robot.target() {
        Target::Wall { point, normal } => (p2(point[0], point[1]), p2(normal[0], normal[1])),
        Target::Point(_) => return fail("wall-sweep needs a wall target (§2); use point-to-point for a point"),
    };
    let start = robot.position();
    let (frame, pl, dl) = wall_frame(start, point, normal);
    let mut nav = FramedRobot::new(robot, frame);
    let s = nav.pos();
    // Distance from s to the wall (the paper's n).
    let dist = ((pl.x - s.x) * dl.x + (pl.y - s.y) * dl.y) / dl.norm();
    let n = if n_param > 0.0 { n_param } else { dist.max(1e-9) };
    let sin_theta = (dl.y / dl.norm()).abs();
    let far = 4.0 * dist.max(1.0) + 10.0;
    // The wall in the local frame: x = c0 + k·y with k = −d.y/d.x ≥ 0.
    let k = -dl.y / dl.x;
    let c0 = pl.x + (pl.y) * (dl.y / dl.x);
    if sin_theta == 0.0 {
        // Vertical wall: §2 as written; the world stops the robot on the wall.
        st.tilt_case = 0;
        return sweep(&mut nav, n, s.y, SweepGoal { x_goal: Some(pl.x), tilt: None }, far, st);
    }
    if sin_theta >= 1.0 / n.sqrt() {
        // Theorem 2.4, case 1: the greedy east-south path.
        st.tilt_case = 1;
        greedy(&mut nav, Compass::E, Compass::S, Limits { far, ..Default::default() })?;
        return fail("greedy east-south path ended without reaching the wall");
    }
    // Case 2: sweep until (x0, −W/2) is on or beyond the wall, then the greedy east-south path.
    st.tilt_case = 2;
    sweep(&mut nav, n, s.y, SweepGoal { x_goal: None, tilt: Some((c0, k)) }, far, st)?;
    greedy(&mut nav, Compass::E, Compass::S, Limits { far, ..Default::default() })?;
    fail("greedy east-south path ended without reaching the wall")
}

impl Strategy for WallSweep {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        navigate_stats(robot, self.n).0
    }
}
