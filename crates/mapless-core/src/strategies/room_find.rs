//! `room-find`: Algorithm Oriented-Room-Find for the room problem, §3 of the paper (Theorem 3.1;
//! the rectangular room and Theorem 3.2's start from a monotone path; tactile robot, §5).
//!
//! Invariant (§3): the robot knows a monotone obstacle-free path from (x0, n) to (n, y0),
//! 0 ≤ x0, y0 ≤ n, and stands on it. Each iteration raises x0 or y0 by at least m:
//! - **Step 1**: t̃ = (min{x0 + m·r, N}, min{y0 + m, n}); reach a point t' not inside an obstacle,
//!   north-east of t̃ and south-west of t (or a point on the obstacle containing both t̃ and t).
//!   Non-recursive: walk the path to height t̃.y, then a brute-force ⟨+x⟩ path to t̃ (or to the
//!   obstacle containing t̃, and along its boundary into the region). Recursive: the same problem,
//!   one size down, from the part of the path between height t̃.y and abscissa t̃.x.
//! - **Step 2**: a greedy ⟨+x,+y⟩ path from t' until x = N or y = n.
//! - **Step 3**: from (x̂, n) a greedy ⟨+x,−y⟩ path until (N, ŷ) or the old path; the new path is
//!   that greedy path (and the rest of the old one). Symmetrically ⟨+y,−x⟩ from (N, ŷ).
//!
//! Two versions (`version`): `nonrecursive`, m = √n, R(S) = O(n^{3/2}); `recursive`,
//! m = n / 2^√(3 log n), brute force for n ≤ 8, R(S) = O(n·2^√(3 log n)) (Theorem 3.1).
//!
//! ## Choices where the paper leaves one
//! - **Rectangular rooms** (§3 end): n is the smaller side and r = N/n ≥ 1; the frame is swapped
//!   when the rectangle is taller than wide. Each recursive call recomputes N, n and r from the
//!   part of the path it is given (the paper keeps r fixed; recomputing keeps the rule "n is the
//!   smaller side", which is what the base case "n ≤ 8 ⇒ brute force costs O(N)" needs).
//! - **Start anywhere in the room** (Theorem 3.1's remark): the robot first walks to the room
//!   corner nearest to it (greedy towards it, then along the wall), making that corner the
//!   south-west one of the frame; the initial path runs along the two walls from that corner.
//! - **Where on the path** Step 1 starts: the path's east-most point at height t̃.y; if that
//!   point is already east of t̃ it is itself a valid t'.
//! - **Target inside an obstacle** (recursive calls): the call ends on that obstacle's boundary.
//!   Vision recognises it from the outline; tactile uses Step 3's criterion (the greedy path ran
//!   along one obstacle's border from x = x̂ to the far side) and Step 1's brute-force path.
//! - **Tactile (§5)**: the brute-force path and Step 1's walk into the region use the doubling
//!   walk; everything else is greedy paths, which need touch only.

use super::kit::{
    brute_force, fail, follow_to_region, greedy, is_monotone_se, nearest_seg, outcome_of, path_at_x, path_at_y, walk_path, BruteEnd,
    Compass, Halt, Frame, GreedyEnd, Limits, FramedRobot, MoveEnd, PathPos, RegionEnd, HaltOr,
};
use crate::geom::{p2, Aabb, P2};
use crate::precondition::Precondition as Pre;
use crate::robot::Robot;
use crate::sensor::SensorKind;
use crate::motion::Side;
use crate::params::{ParamSpec, Params};
use crate::strategies::{SQRT_N, TWO_SQRT_3_LOG_N, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    NonRecursive,
    Recursive,
}

impl Version {
    pub fn parse(s: &str) -> Version {
        if s == "nonrecursive" {
            Version::NonRecursive
        } else {
            Version::Recursive
        }
    }
}

pub struct RoomFind {
    version: Version,
    n: f64,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "room-find",
        summary: "Oriented-Room-Find: advance a monotone path towards the target (recursive or m = √n)",
        citation: "§3, Theorems 3.1 and 3.2 (rectangular rooms); tactile §5",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![
            ParamSpec::choice(
                "version",
                &["recursive", "nonrecursive"],
                "recursive",
                "recursive: m = n/2^√(3 log n), brute force for n ≤ 8; nonrecursive: m = √n",
            ),
            ParamSpec::float("n", 0.0, Some(0.0), None, "the paper's n for m (0: the room's smaller half-side)"),
        ],
        theorem: |p: &Params| Some(if p.str("version") == "nonrecursive" { SQRT_N } else { TWO_SQRT_3_LOG_N }),
        build: |p: &Params| Box::new(RoomFind { version: Version::parse(p.str("version")), n: p.f64("n") }),
        preconditions: &[Pre::PointTarget, Pre::Room, Pre::OrientedRects, Pre::UnitDisc, Pre::SqueezeOrApart, Pre::StartAtCorner, Pre::TargetAtCentre],
    }
}

/// How a room call ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RoomEnd {
    /// At the call's target point.
    AtTarget,
    /// On the boundary of an obstacle that contains the call's target.
    OnObstacle,
}

/// Counters for tests and experiments.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RoomStats {
    pub iterations: u64,
    pub calls: u64,
    pub max_depth: u64,
    pub base_cases: u64,
    /// Iterations of the top-level call (the paper: at most 2⌈n/m⌉).
    pub top_iterations: u64,
    /// Largest distance walked in one top-level Step 1, and in one top-level Steps 2 + 3
    /// (the paper: at most n + 2N).
    pub max_step1: f64,
    pub max_steps23: f64,
    /// Top-level N, n and m.
    pub n_long: f64,
    pub n_short: f64,
    pub m: f64,
}

/// m of the paper for a room whose smaller side is n.
pub fn m_of(version: Version, n: f64) -> f64 {
    match version {
        Version::NonRecursive => n.sqrt(),
        Version::Recursive => {
            let l = n.max(2.0).log2();
            n / 2f64.powf((3.0 * l).sqrt())
        }
    }
}

pub struct Room {
    /// The open top-level iteration: walked at its start, and at the start of its Step 2 (for
    /// the statistics of an iteration that ends the call by a return).
    mark: Option<(f64, Option<f64>)>,
    pub version: Version,
    /// Override of n for the top-level m (0: from the room).
    pub n_override: f64,
    pub stats: RoomStats,
}

impl Room {
    pub fn new(version: Version, n_override: f64) -> Room {
        Room { mark: None, version, n_override, stats: RoomStats::default() }
    }

    /// Theorem 3.2: from a known monotone obstacle-free path `path` from (x0, T.y) to (T.x, y0)
    /// (local frame, x never decreasing, y never increasing), the robot standing on it at
    /// `at`, reach `t` (or the obstacle containing it).
    pub fn from_path(&mut self, nav: &mut FramedRobot, t: P2, path: Vec<P2>, at: PathPos, depth: u64) -> HaltOr<RoomEnd> {
        self.stats.calls += 1;
        self.stats.max_depth = self.stats.max_depth.max(depth);
        if path.len() < 2 {
            return fail("room: the monotone path needs two points");
        }
        let first = path[0];
        let last = *path.last().unwrap();
        let big_n = t.x - first.x;
        let small_n = t.y - last.y;
        if big_n < small_n {
            // Swap the axes so that the long side is x (r ≥ 1). The path is read backwards.
            let sw = Frame::new(false, false, true);
            let f2 = nav.frame.then(sw);
            let mut nav2 = nav.with(f2);
            let mut p2v: Vec<P2> = path.iter().map(|&q| p2(q.y, q.x)).collect();
            p2v.reverse();
            let pt = p2(at.pt.y, at.pt.x);
            let at2 = PathPos { seg: nearest_seg(&p2v, pt), pt };
            return self.solve(&mut nav2, p2(t.y, t.x), p2v, at2, depth);
        }
        self.solve(nav, t, path, at, depth)
    }

    fn solve(&mut self, nav: &mut FramedRobot, t: P2, path: Vec<P2>, at: PathPos, depth: u64) -> HaltOr<RoomEnd> {
        let r = self.solve_iterations(nav, t, path, at, depth);
        if depth == 0 {
            // The iteration that ended the call (at t, on the obstacle containing it, or by a
            // failure) counts in the statistics like the others.
            self.close_iteration(nav.walked());
        }
        r
    }

    /// Record the open top-level iteration's Step 1 (or Steps 2 + 3) up to `now`.
    fn close_iteration(&mut self, now: f64) {
        match self.mark.take() {
            Some((w_start, None)) => self.stats.max_step1 = self.stats.max_step1.max(now - w_start),
            Some((_, Some(w_step2))) => self.stats.max_steps23 = self.stats.max_steps23.max(now - w_step2),
            None => {}
        }
    }

    fn solve_iterations(&mut self, nav: &mut FramedRobot, t: P2, mut path: Vec<P2>, mut at: PathPos, depth: u64) -> HaltOr<RoomEnd> {
        let x_min = path[0].x;
        let y_min = path.last().unwrap().y;
        let big_n = (t.x - x_min).max(0.0);
        let n = (t.y - y_min).max(0.0);
        let n_for_m = if depth == 0 && self.n_override > 0.0 { self.n_override } else { n };
        let r = if n > 0.0 { big_n / n } else { 1.0 };
        let m = m_of(self.version, n_for_m).max(1e-6);
        if depth == 0 {
            self.stats.n_long = big_n;
            self.stats.n_short = n;
            self.stats.m = m;
        }
        let base = self.version == Version::Recursive && n <= 8.0;
        let max_iter = 4 * ((n / m).ceil() as u64 + 2) + 8;
        let mut iter = 0u64;
        loop {
            iter += 1;
            self.stats.iterations += 1;
            if depth == 0 {
                self.stats.top_iterations += 1;
            }
            if depth == 0 {
                self.mark = Some((nav.walked(), None));
            }
            if iter > max_iter {
                return fail(format!("room: no progress after {max_iter} iterations (n = {n}, m = {m})"));
            }
            // Exact comparisons throughout: the path's points are contacts on axis-parallel
            // edges or stops on `Until::X/Y` along them, exact input or derived coordinates.
            if !is_monotone_se(&path, 0.0) {
                return fail("room: the invariant's path is not monotone");
            }
            let x0 = path[0].x;
            let y0 = path.last().unwrap().y;
            if x0 >= t.x || y0 >= t.y {
                // The path passes through t: walk there.
                let to = if x0 >= t.x {
                    PathPos { seg: 0, pt: path[0] }
                } else {
                    PathPos { seg: path.len() - 2, pt: *path.last().unwrap() }
                };
                walk_path(nav, &path, at, to)?;
                return arrive(nav, t);
            }
            if self.on_obstacle_containing(nav, t)? {
                return Ok(RoomEnd::OnObstacle);
            }
            // ---- Step 1: t̃, then a point t' in the region [t̃, t].
            let tt = if base { t } else { p2((x0 + m * r).min(t.x), (y0 + m).min(t.y)) };
            let region = Aabb::new(tt, t);
            match self.step1(nav, t, tt, region, &path, at, depth, base)? {
                Some(e) => return Ok(e),
                None => {}
            }
            if depth == 0 {
                self.close_iteration(nav.walked());
                self.mark = Some((0.0, Some(nav.walked())));
            }
            if nav.pos() == t {
                return arrive(nav, t);
            }
            // ---- Step 2: greedy ⟨+x,+y⟩ from t' until x = N or y = n.
            greedy(nav, Compass::E, Compass::N, Limits { a: Some(t.x), b: Some(t.y), path: None, far: 0.0 })?;
            let p = nav.pos();
            if p == t {
                return arrive(nav, t);
            }
            if self.on_obstacle_containing(nav, t)? {
                return Ok(RoomEnd::OnObstacle);
            }
            // ---- Step 3.
            let north = p.y >= t.y; // hit y = n to the west of t
            if north {
                // Greedy ⟨+x,−y⟩ from (x̂, n) until (N, ŷ) or the old path.
                let h = greedy(nav, Compass::E, Compass::S, Limits { a: Some(t.x), b: None, path: Some(&path), far: 0.0 })?;
                let mut newp = h.points.clone();
                match h.end {
                    GreedyEnd::ALimit => {
                        if h.border_only && !nav.vision() {
                            // The walk along the edge to a t on it is not part of Steps 2-3
                            // (whose greedy paths are over): the iteration closes first.
                            if depth == 0 {
                                self.close_iteration(nav.walked());
                            }
                            if reach_along_edge(nav, t)? {
                                return arrive(nav, t);
                            }
                            return Ok(RoomEnd::OnObstacle);
                        }
                    }
                    GreedyEnd::Path { seg } => newp.extend_from_slice(&path[seg + 1..]),
                    GreedyEnd::BLimit => return fail("room: Step 3 stopped on a limit it does not have"),
                }
                path = clean(newp);
                at = PathPos { seg: nearest_seg(&path, nav.pos()), pt: nav.pos() };
            } else {
                // Greedy ⟨+y,−x⟩ from (N, ŷ) until (x̂, n) or the old path.
                let h = greedy(nav, Compass::N, Compass::W, Limits { a: Some(t.y), b: None, path: Some(&path), far: 0.0 })?;
                let mut rev = h.points.clone();
                rev.reverse();
                let newp = match h.end {
                    GreedyEnd::ALimit => {
                        if h.border_only && !nav.vision() {
                            // The walk along the edge to a t on it is not part of Steps 2-3
                            // (whose greedy paths are over): the iteration closes first.
                            if depth == 0 {
                                self.close_iteration(nav.walked());
                            }
                            if reach_along_edge(nav, t)? {
                                return arrive(nav, t);
                            }
                            return Ok(RoomEnd::OnObstacle);
                        }
                        rev
                    }
                    GreedyEnd::Path { seg } => {
                        let mut v = path[..=seg].to_vec();
                        v.extend_from_slice(&rev);
                        v
                    }
                    GreedyEnd::BLimit => return fail("room: Step 3 stopped on a limit it does not have"),
                };
                path = clean(newp);
                at = PathPos { seg: nearest_seg(&path, nav.pos()), pt: nav.pos() };
            }
            if depth == 0 {
                self.close_iteration(nav.walked());
            }
        }
    }

    /// Vision: is the robot on an obstacle that contains t? (Tactile answers `false`; it relies
    /// on Step 1 and Step 3's criteria.) Tie: "contains" is strict (§3's t̃ "inside an
    /// obstacle"): a t on the rectangle's boundary is a point the robot can stand on, and the
    /// call goes on to reach it.
    fn on_obstacle_containing(&self, nav: &FramedRobot, t: P2) -> HaltOr<bool> {
        Ok(match nav.feel()? {
            Some(f) => f.rect.map_or(false, |b| b.contains_strictly(t)),
            None => false,
        })
    }

    /// Step 1. Returns Some(end) when the call is over (the obstacle containing t̃ contains t).
    #[allow(clippy::too_many_arguments)]
    fn step1(
        &mut self,
        nav: &mut FramedRobot,
        t: P2,
        tt: P2,
        region: Aabb,
        path: &[P2],
        at: PathPos,
        depth: u64,
        base: bool,
    ) -> HaltOr<Option<RoomEnd>> {
        let a = match path_at_y(path, tt.y) {
            Some(a) => a,
            None => return fail("room: the path does not reach the height of t̃"),
        };
        if a.pt.x >= tt.x {
            // The path itself passes through the region at that height: t' is on it.
            walk_path(nav, path, at, a)?;
            return Ok(None);
        }
        let recursive = self.version == Version::Recursive && !base;
        let covered = if recursive {
            // The sub-problem: reach t̃ from the part of the path between a and b.
            let b = match path_at_x(path, tt.x) {
                Some(b) => b,
                None => return fail("room: the path does not reach the abscissa of t̃"),
            };
            if b.pt.y >= tt.y {
                walk_path(nav, path, at, b)?;
                return Ok(None);
            }
            let mut sub = vec![a.pt];
            for k in a.seg + 1..=b.seg {
                sub.push(path[k]);
            }
            sub.push(b.pt);
            let sub = clean(sub);
            walk_path(nav, path, at, a)?;
            let e = self.from_path(nav, tt, sub, PathPos { seg: 0, pt: a.pt }, depth + 1)?;
            e == RoomEnd::OnObstacle
        } else {
            if base {
                self.stats.base_cases += 1;
            }
            walk_path(nav, path, at, a)?;
            brute_force(nav, Compass::E, tt.x)? == BruteEnd::Covered
        };
        if !covered {
            return Ok(None);
        }
        // On the obstacle containing t̃: along its boundary into the region, unless it contains
        // t too (then the call is over).
        if tt == t {
            // The obstacle contains t̃ = t.
            return Ok(Some(RoomEnd::OnObstacle));
        }
        let side = match nav.feel()? {
            Some(f) => match f.rect {
                Some(rect) => {
                    if rect.contains_strictly(t) {
                        return Ok(Some(RoomEnd::OnObstacle));
                    }
                    choose_side(nav.pos(), &rect, &region)
                }
                None => continue_side(nav, &f),
            },
            None => return Ok(None),
        };
        match follow_to_region(nav, side, region)? {
            RegionEnd::Inside => Ok(None),
            RegionEnd::Contains => Ok(Some(RoomEnd::OnObstacle)),
        }
    }
}

/// Vision: the way round the rectangle that reaches the region sooner (north edge at x = t̃.x,
/// or east edge at y = t̃.y, whichever exists and is nearer along the boundary).
fn choose_side(p: P2, rect: &Aabb, region: &Aabb) -> Side {
    let on_west = p.x == rect.min.x;
    let top_ok = rect.max.y <= region.max.y;
    let east_ok = rect.max.x <= region.max.x;
    if on_west {
        // North first is clockwise (Right); south first is counter-clockwise (Left).
        let via_top = (rect.max.y - p.y) + (region.min.x - rect.min.x);
        let via_east = (p.y - rect.min.y) + rect.width() + (region.min.y - rect.min.y);
        match (top_ok, east_ok) {
            (true, false) => Side::Right,
            (false, true) => Side::Left,
            _ => {
                if via_top <= via_east {
                    Side::Right
                } else {
                    Side::Left
                }
            }
        }
    } else {
        // On the top or bottom edge (tactile-style position): keep going east.
        if p.y == rect.max.y {
            Side::Right
        } else {
            Side::Left
        }
    }
}

/// Tactile: after the brute-force path found that the edge beyond the corner passes t̃.x, keep
/// walking east on it (the side that walks east).
fn continue_side(_nav: &FramedRobot, f: &super::kit::LocalContact) -> Side {
    super::kit::side_toward(f, Compass::E)
}

/// Tactile, Step 3's "followed the border of a single obstacle" criterion, tie case: the robot
/// stopped on t's row or column (exactly: contacts and `Until` stops on axis-parallel edges are
/// exact), so t is either inside the obstacle or on the edge the robot stands on. It tries the
/// straight motion to t along that edge: arriving means t is on the boundary (§3's "containing"
/// is strict); a blocked first step means t is inside.
fn reach_along_edge(nav: &mut FramedRobot, t: P2) -> HaltOr<bool> {
    let p = nav.pos();
    if p.x != t.x && p.y != t.y {
        return Ok(false);
    }
    match nav.move_to(t)? {
        MoveEnd::Arrived => Ok(true),
        MoveEnd::Contact(_) if nav.pos() == p => Ok(false),
        MoveEnd::Contact(_) => fail("room: blocked part way along the edge towards t"),
    }
}

/// The call's target is within the rounding tolerance: step onto it exactly (the world judges
/// arrival by exact equality).
fn arrive(nav: &mut FramedRobot, t: P2) -> HaltOr<RoomEnd> {
    nav.goto(t)?;
    Ok(RoomEnd::AtTarget)
}

/// Drop repeated points.
fn clean(v: Vec<P2>) -> Vec<P2> {
    let mut out: Vec<P2> = Vec::with_capacity(v.len());
    for p in v {
        if out.last().map_or(true, |&q| q != p) {
            out.push(p);
        }
    }
    if out.len() == 1 {
        out.push(out[0]);
    }
    out
}

/// The room strategy with statistics (for tests and experiments).
pub fn navigate_stats(robot: &mut Robot, version: Version, n_param: f64) -> (Outcome, RoomStats) {
    let mut room = Room::new(version, n_param);
    let r = run_room(robot, &mut room);
    let out = outcome_of(robot, r, "room-find ended away from the target");
    (out, room.stats)
}

fn run_room(robot: &mut Robot, room: &mut Room) -> HaltOr<RoomEnd> {
    let t = match robot.target_point() {
        Some(t) => t,
        None => return fail("room-find needs a point target (§3)"),
    };
    let b = match robot.bounds() {
        Some(b) => b,
        None => return fail("room-find needs a room: the scene has no bounds (§3)"),
    };
    let s = robot.position();
    // The corner of the room nearest to the robot becomes the frame's south-west corner.
    let corners = b.corners();
    let c = corners.iter().copied().min_by(|a, b| a.dist(s).partial_cmp(&b.dist(s)).unwrap()).unwrap();
    let flip_x = c.x > t.x || (c.x == t.x && c.x == b.max.x);
    let flip_y = c.y > t.y || (c.y == t.y && c.y == b.max.y);
    let frame = Frame::new(flip_x, flip_y, false);
    let mut nav = FramedRobot::new(robot, frame);
    let cl = frame.to_local(c);
    let tl = frame.to_local(t);
    // Walk to the corner: greedy ⟨−x,−y⟩ to a wall, then along the wall.
    let p = nav.pos();
    if p != cl {
        greedy(&mut nav, Compass::W, Compass::S, Limits { a: Some(-cl.x), b: Some(-cl.y), path: None, far: 0.0 })?;
        let q = nav.pos();
        if q != cl {
            // On the west wall (x = c.x) or the south wall (y = c.y): slide along it.
            if q.x == cl.x {
                nav.goto(p2(cl.x, q.y))?;
            } else {
                nav.goto(p2(q.x, cl.y))?;
            }
            nav.goto(cl)?;
        }
    }
    let path = vec![p2(cl.x, tl.y), cl, p2(tl.x, cl.y)];
    let at = PathPos { seg: 0, pt: cl };
    let e = room.from_path(&mut nav, tl, path, at, 0)?;
    if !nav.robot.reached() {
        return Err(Halt::Failed(format!("room-find: the algorithm ended ({e:?}) but the world says not at the target")));
    }
    Ok(e)
}

impl Strategy for RoomFind {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        navigate_stats(robot, self.version, self.n).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn m_values() {
        assert!((m_of(Version::NonRecursive, 100.0) - 10.0).abs() < 1e-12);
        let m = m_of(Version::Recursive, 1024.0);
        assert!((m - 1024.0 / 2f64.powf(30f64.sqrt())).abs() < 1e-9);
    }
}
