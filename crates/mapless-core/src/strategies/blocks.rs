//! Building blocks shared by the strategies. Each is written once and used everywhere.

use crate::geom::{orient_i, P2};
use crate::robot::Robot;
use crate::scene::Target;
use crate::sensor::KnownObstacle;
use crate::motion::{Heading, Side};

/// The point the robot heads for: the target point, or the foot of the perpendicular from `from`
/// on the target wall.
pub fn goal_point(robot: &Robot, from: P2) -> P2 {
    match robot.target() {
        Target::Point(t) => crate::geom::p2(t[0], t[1]),
        Target::Wall { point, normal } => {
            let n = crate::geom::p2(normal[0], normal[1]);
            let s = crate::motion::wall_side(from, point, normal) / n.norm_2();
            from.sub(n.scale(s))
        }
    }
}

/// The heading towards the target from anywhere: towards the point, or along the wall's normal
/// (towards the wall).
pub fn goal_heading(robot: &Robot) -> Heading {
    match robot.target() {
        Target::Point(t) => Heading::Toward(crate::geom::p2(t[0], t[1])),
        Target::Wall { .. } => {
            let from = robot.position();
            let g = goal_point(robot, from);
            Heading::Dir(g.sub(from))
        }
    }
}

/// Walking round a known outline (vision) from the contact point at `x`: the boundary distance,
/// going each way, to the first corner where the heading towards `goal` is open (no longer into
/// the obstacle). Returns the side with the shorter distance. For a segment, each way leads to one
/// end point.
pub fn shorter_side(ob: &KnownObstacle, x: P2, goal: P2) -> Side {
    let v = &ob.outline;
    let n = v.len();
    // The edge the robot is on (nearest), as index k: from v[k] to v[k+1].
    let mut best = (f64::INFINITY, 0usize);
    let m = if ob.is_segment { 1 } else { n };
    for k in 0..m {
        let d = crate::geom::dist_point_segment(v[k], v[(k + 1) % n], x);
        if d < best.0 {
            best = (d, k);
        }
    }
    let k = best.1;
    if ob.is_segment {
        let a = v[0];
        let b = v[1];
        let da = x.dist(a);
        let db = x.dist(b);
        // Robot on the right of the edge it faces: left-following walks "forward" along it.
        let side_of_x = orient_i(a, b, x);
        let forward_to_b = side_of_x <= 0; // on the right of a→b, Left-following heads to b
        return if (db <= da) == forward_to_b { Side::Left } else { Side::Right };
    }
    let open_at = |j: usize| -> bool {
        let u = v[(j + n - 1) % n];
        let w = v[(j + 1) % n];
        let c = v[j];
        let turn = orient_i(u, c, w);
        let lw = orient_i(c, w, goal);
        let lu = orient_i(c, u, goal);
        let inside = match turn {
            1 => lw > 0 && lu < 0,
            -1 => !(lu >= 0 && lw <= 0),
            _ => lw > 0,
        };
        !inside
    };
    // Counter-clockwise (Left): x → v[k+1] → v[k+2] ...
    let mut dl = x.dist(v[(k + 1) % n]);
    let mut j = (k + 1) % n;
    for _ in 0..n {
        if open_at(j) {
            break;
        }
        dl += v[j].dist(v[(j + 1) % n]);
        j = (j + 1) % n;
    }
    // Clockwise (Right): x → v[k] → v[k-1] ...
    let mut dr = x.dist(v[k]);
    let mut j = k;
    for _ in 0..n {
        if open_at(j) {
            break;
        }
        dr += v[j].dist(v[(j + n - 1) % n]);
        j = (j + n - 1) % n;
    }
    if dl <= dr {
        Side::Left
    } else {
        Side::Right
    }
}

/// Tactile choice of side: the way along the boundary that turns least from the heading to the goal.
pub fn tactile_side(tangent: P2, x: P2, goal: P2) -> Side {
    if tangent.dot(goal.sub(x)) >= 0.0 {
        Side::Left
    } else {
        Side::Right
    }
}

// =============================================================================================
// The axis-parallel building blocks of §2–§5, written once.
//
// Every strategy of §2–§5 is stated for one orientation (the wall to the east; the target to
// the north-east of the start). A [`Frame`] is a signed permutation of the axes (mirror in x,
// mirror in y, swap x and y): it is exact in floating point (it only negates and swaps
// coordinates, no translation), so a strategy written in its local frame lands on exactly the
// world coordinates it means. [`Nav`] is the robot seen through a frame; it is still only the
// robot's API (position, motions, touch), nothing else.
// =============================================================================================

use crate::geom::{p2, Aabb};
use crate::sensor::SensorKind;
use crate::motion::{Stop, Until};

/// Why a building block (or a whole strategy) stopped early. `?` carries these up: the world
/// saying "target" ends every loop at once.
#[derive(Clone, Debug, PartialEq)]
pub enum End {
    /// The world reports the robot on the target.
    Reached,
    /// The distance or motion budget ran out.
    Budget,
    /// A precondition of the paper failed, or an invariant broke; the reason says which.
    Failed(String),
}

pub type Step<T> = std::result::Result<T, End>;

impl End {
    pub fn outcome(self) -> crate::strategy::Outcome {
        use crate::strategy::Outcome;
        match self {
            End::Reached => Outcome::Reached,
            End::Budget => Outcome::Budget("distance or motion budget exhausted".into()),
            End::Failed(s) => Outcome::Failed(s),
        }
    }
}

pub fn fail<T>(s: impl Into<String>) -> Step<T> {
    Err(End::Failed(s.into()))
}

/// The outcome of a whole strategy run: the world decides arrival; a run that returned without
/// reaching the target failed with `unfinished` as the reason.
pub fn outcome_of<T>(robot: &Robot, r: Step<T>, unfinished: &str) -> crate::strategy::Outcome {
    match r {
        Ok(_) if robot.reached() => crate::strategy::Outcome::Reached,
        Ok(_) => crate::strategy::Outcome::Failed(unfinished.into()),
        Err(e) => e.outcome(),
    }
}

/// A signed permutation of the axes: world = M · local, M orthogonal with entries 0, ±1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    m: [[f64; 2]; 2],
}

impl Frame {
    pub const IDENTITY: Frame = Frame { m: [[1.0, 0.0], [0.0, 1.0]] };
    /// `swap` first exchanges the local axes, then `flip_x`/`flip_y` negate world x / y.
    pub fn new(flip_x: bool, flip_y: bool, swap: bool) -> Frame {
        let sx = if flip_x { -1.0 } else { 1.0 };
        let sy = if flip_y { -1.0 } else { 1.0 };
        if swap {
            Frame { m: [[0.0, sx], [sy, 0.0]] }
        } else {
            Frame { m: [[sx, 0.0], [0.0, sy]] }
        }
    }
    /// All eight frames, identity first.
    pub fn all() -> Vec<Frame> {
        let mut v = vec![];
        for swap in [false, true] {
            for fy in [false, true] {
                for fx in [false, true] {
                    v.push(Frame::new(fx, fy, swap));
                }
            }
        }
        v
    }
    fn mul(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
        let mut r = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
            }
        }
        r
    }
    /// The frame whose local coordinates are `inner`'s local coordinates read in `self`:
    /// world = self · inner · local.
    pub fn then(self, inner: Frame) -> Frame {
        Frame { m: Frame::mul(self.m, inner.m) }
    }
    /// Mirror the local y axis (y → −y) on top of this frame.
    pub fn mirror_y(self) -> Frame {
        self.then(Frame::new(false, true, false))
    }
    /// Exchange the local axes on top of this frame.
    pub fn swapped(self) -> Frame {
        self.then(Frame::new(false, false, true))
    }
    fn ap(m: &[[f64; 2]; 2], v: P2) -> P2 {
        // Entries are 0 or ±1: each coordinate is exactly ±v.x or ±v.y.
        let pick = |a: f64, b: f64| if a != 0.0 { a * v.x } else { b * v.y };
        p2(pick(m[0][0], m[0][1]), pick(m[1][0], m[1][1]))
    }
    pub fn to_world(&self, l: P2) -> P2 {
        Frame::ap(&self.m, l)
    }
    pub fn to_local(&self, w: P2) -> P2 {
        let t = [[self.m[0][0], self.m[1][0]], [self.m[0][1], self.m[1][1]]];
        Frame::ap(&t, w)
    }
    /// Does the frame reverse orientation (so that "obstacle on the left" swaps sides)?
    pub fn reflects(&self) -> bool {
        self.m[0][0] * self.m[1][1] - self.m[0][1] * self.m[1][0] < 0.0
    }
    fn side(&self, s: Side) -> Side {
        if self.reflects() {
            s.flip()
        } else {
            s
        }
    }
    fn until(&self, u: Until) -> Until {
        match u {
            Until::X(v) => {
                // Local x axis maps to world column 0.
                if self.m[0][0] != 0.0 {
                    Until::X(self.m[0][0] * v)
                } else {
                    Until::Y(self.m[1][0] * v)
                }
            }
            Until::Y(v) => {
                if self.m[1][1] != 0.0 {
                    Until::Y(self.m[1][1] * v)
                } else {
                    Until::X(self.m[0][1] * v)
                }
            }
            Until::Line(a, b) => Until::Line(self.to_world(a), self.to_world(b)),
            Until::Point(p) => Until::Point(self.to_world(p)),
            Until::Opens(Heading::Toward(p)) => Until::Opens(Heading::Toward(self.to_world(p))),
            Until::Opens(Heading::Dir(v)) => Until::Opens(Heading::Dir(self.to_world(v))),
            other => other,
        }
    }
}

/// The four axis directions of the paper ("north"/"south"/"east"/"west", §1.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dir {
    E,
    N,
    W,
    S,
}

impl Dir {
    pub fn v(self) -> P2 {
        match self {
            Dir::E => p2(1.0, 0.0),
            Dir::N => p2(0.0, 1.0),
            Dir::W => p2(-1.0, 0.0),
            Dir::S => p2(0.0, -1.0),
        }
    }
    pub fn opp(self) -> Dir {
        match self {
            Dir::E => Dir::W,
            Dir::N => Dir::S,
            Dir::W => Dir::E,
            Dir::S => Dir::N,
        }
    }
    pub fn horizontal(self) -> bool {
        matches!(self, Dir::E | Dir::W)
    }
    /// The two directions perpendicular to this one.
    pub fn perp(self) -> [Dir; 2] {
        if self.horizontal() {
            [Dir::N, Dir::S]
        } else {
            [Dir::E, Dir::W]
        }
    }
    /// The coordinate of p along this direction (exact: ±p.x or ±p.y).
    pub fn coord(self, p: P2) -> f64 {
        match self {
            Dir::E => p.x,
            Dir::N => p.y,
            Dir::W => -p.x,
            Dir::S => -p.y,
        }
    }
    /// p with its coordinate along this direction set to c (the other coordinate unchanged).
    pub fn with_coord(self, p: P2, c: f64) -> P2 {
        match self {
            Dir::E => p2(c, p.y),
            Dir::N => p2(p.x, c),
            Dir::W => p2(-c, p.y),
            Dir::S => p2(p.x, -c),
        }
    }
    /// The follow condition "the coordinate along this direction reaches c".
    pub fn until(self, c: f64) -> Until {
        match self {
            Dir::E => Until::X(c),
            Dir::N => Until::Y(c),
            Dir::W => Until::X(-c),
            Dir::S => Until::Y(-c),
        }
    }
    /// The farthest coordinate of a box along this direction.
    pub fn far(self, b: &Aabb) -> f64 {
        match self {
            Dir::E => b.max.x,
            Dir::N => b.max.y,
            Dir::W => -b.min.x,
            Dir::S => -b.min.y,
        }
    }
}

/// What the robot feels at a contact, in the local frame.
#[derive(Clone, Debug)]
pub struct Feel {
    pub point: P2,
    /// Unit direction of the boundary with the obstacle on the left (local frame).
    pub tangent: P2,
    pub at_corner: bool,
    /// Vision only: the touched obstacle as a local box (it is an oriented rectangle; checked).
    pub rect: Option<Aabb>,
    pub wall: bool,
}

/// A motion's result in the local frame (the target and the budget end the run through `?`).
#[derive(Clone, Debug)]
pub enum Mv {
    Arrived,
    Contact(Feel),
}

/// Relative tolerance for "the robot is at this coordinate" after a rounded contact.
pub fn tol_at(p: P2) -> f64 {
    1e-7 * p.mag()
}

/// The robot seen through a frame.
pub struct Nav<'a, 'w> {
    pub robot: &'a mut Robot<'w>,
    pub frame: Frame,
}

impl<'a, 'w> Nav<'a, 'w> {
    pub fn new(robot: &'a mut Robot<'w>, frame: Frame) -> Nav<'a, 'w> {
        Nav { robot, frame }
    }
    /// The same robot through another frame (for a sub-algorithm).
    pub fn with<'b>(&'b mut self, frame: Frame) -> Nav<'b, 'w> {
        Nav { robot: &mut *self.robot, frame }
    }
    pub fn pos(&self) -> P2 {
        self.frame.to_local(self.robot.position())
    }
    pub fn walked(&self) -> f64 {
        self.robot.walked()
    }
    pub fn sensor(&self) -> SensorKind {
        self.robot.sensor()
    }
    pub fn vision(&self) -> bool {
        self.robot.sensor() == SensorKind::Vision
    }
    pub fn trace_len(&self) -> usize {
        self.robot.trace().len()
    }
    /// Trace points from index k on, local.
    pub fn trace_from(&self, k: usize) -> Vec<P2> {
        self.robot.trace()[k.min(self.robot.trace().len())..].iter().map(|&p| self.frame.to_local(p)).collect()
    }
    /// Σ|dx| and Σ|dy| (local axes) of the trace from index k on.
    pub fn xy_from(&self, k: usize) -> (f64, f64) {
        let t = self.trace_from(k.saturating_sub(1));
        let mut h = 0.0;
        let mut v = 0.0;
        for w in t.windows(2) {
            h += (w[1].x - w[0].x).abs();
            v += (w[1].y - w[0].y).abs();
        }
        (h, v)
    }

    fn feel_of(&self, t: crate::sensor::Touch) -> Step<Feel> {
        // The world's tangent keeps the obstacle on the left in world orientation. A reflecting
        // frame swaps left and right: on an edge, the local tangent is the reverse; at a (convex)
        // corner it is the other edge, the one the world's clockwise walk takes: the world
        // tangent turned a quarter counter-clockwise.
        let tangent = if !self.frame.reflects() {
            self.frame.to_local(t.tangent)
        } else if t.at_corner {
            self.frame.to_local(p2(-t.tangent.y, t.tangent.x))
        } else {
            self.frame.to_local(t.tangent).scale(-1.0)
        };
        if !(tangent.x.abs() < 1e-12 || tangent.y.abs() < 1e-12) {
            return fail(format!(
                "precondition: touched an edge that is not axis-parallel at ({}, {}); §2–§5 assume oriented rectangles",
                t.point.x, t.point.y
            ));
        }
        let rect = match &t.obstacle {
            Some(ob) => {
                let b = ob.aabb();
                let rect_ok = !ob.is_segment
                    && ob.outline.len() == 4
                    && ob.outline.iter().all(|v| (v.x == b.min.x || v.x == b.max.x) && (v.y == b.min.y || v.y == b.max.y));
                if !rect_ok {
                    return fail(format!("precondition: obstacle {} is not an oriented rectangle (§2–§5)", ob.id));
                }
                if b.width() < 1.0 || b.height() < 1.0 {
                    return fail(format!(
                        "precondition: obstacle {} is {}×{}, too thin for a unit-diameter disc (§1.1)",
                        ob.id,
                        b.width(),
                        b.height()
                    ));
                }
                let (a, c) = (self.frame.to_local(b.min), self.frame.to_local(b.max));
                Some(Aabb::of_points(&[a, c]))
            }
            None => None,
        };
        Ok(Feel { point: self.frame.to_local(t.point), tangent, at_corner: t.at_corner, rect, wall: t.wall })
    }

    /// What the robot feels where it stands, if it touches something.
    pub fn feel(&self) -> Step<Option<Feel>> {
        match self.robot.touch() {
            Some(t) => self.feel_of(t).map(Some),
            None => Ok(None),
        }
    }

    /// Straight motion towards q (local).
    pub fn move_to(&mut self, q: P2) -> Step<Mv> {
        match self.robot.move_to(self.frame.to_world(q)) {
            Stop::Arrived => Ok(Mv::Arrived),
            Stop::Target => Err(End::Reached),
            Stop::Budget => Err(End::Budget),
            Stop::Contact(t) => Ok(Mv::Contact(self.feel_of(t)?)),
            other => fail(format!("unexpected stop of a straight motion: {other:?}")),
        }
    }

    /// Move to a point known to be reachable (a point of a path the robot walked): a contact
    /// within the rounding tolerance of q counts as arrival.
    pub fn goto(&mut self, q: P2) -> Step<()> {
        if self.pos() == q {
            return Ok(());
        }
        match self.move_to(q)? {
            Mv::Arrived => Ok(()),
            Mv::Contact(_) if self.pos().dist(q) <= tol_at(q) => Ok(()),
            Mv::Contact(f) => fail(format!(
                "blocked at ({}, {}) on a path believed free, {} short of ({}, {})",
                f.point.x,
                f.point.y,
                self.pos().dist(q),
                q.x,
                q.y
            )),
        }
    }

    /// Follow the touched boundary; returns the index of the condition met.
    pub fn follow(&mut self, side: Side, until: &[Until]) -> Step<usize> {
        let w: Vec<Until> = until.iter().map(|&u| self.frame.until(u)).collect();
        match self.robot.follow(self.frame.side(side), &w) {
            Stop::Met(i, _) => Ok(i),
            Stop::Target => Err(End::Reached),
            Stop::Budget => Err(End::Budget),
            other => fail(format!("unexpected stop while following a boundary: {other:?}")),
        }
    }
}

/// The side to follow a boundary so that the robot walks in direction `d` along it. On an edge
/// the tangent (obstacle on the left) says it; at a corner, Left walks along the tangent and
/// Right along the reverse of the edge that arrives.
pub fn side_toward(f: &Feel, d: Dir) -> Side {
    // On an edge the two ways are ±tangent; at a convex corner Right walks the tangent turned a
    // quarter counter-clockwise (e.g. at a south-west corner: Left east, Right north).
    if f.tangent.dot(d.v()) > 0.5 {
        Side::Left
    } else {
        Side::Right
    }
}

/// First point where the segment p→q comes within `tol` of the polyline `path`: (parameter on
/// p→q, index of the path segment, the point on p→q).
pub fn first_hit(p: P2, q: P2, path: &[P2], tol: f64) -> Option<(f64, usize, P2)> {
    let mut best: Option<(f64, usize)> = None;
    let mut take = |t: f64, k: usize| {
        let t = t.clamp(0.0, 1.0);
        if best.map_or(true, |b| t < b.0) {
            best = Some((t, k));
        }
    };
    let d = q.sub(p);
    let len2 = d.norm_2();
    for k in 0..path.len().saturating_sub(1) {
        let (u, v) = (path[k], path[k + 1]);
        if crate::geom::dist_point_segment(u, v, p) <= tol {
            take(0.0, k);
            continue;
        }
        if len2 == 0.0 {
            continue;
        }
        for c in [u, v] {
            if crate::geom::dist_point_segment(p, q, c) <= tol {
                take(crate::geom::project_param(p, q, c), k);
            }
        }
        let e = v.sub(u);
        let den = d.cross(e);
        if den != 0.0 {
            let w = u.sub(p);
            let t = w.cross(e) / den;
            let s = w.cross(d) / den;
            if (0.0..=1.0).contains(&t) && (-1e-12..=1.0 + 1e-12).contains(&s) {
                take(t, k);
            }
        }
        if crate::geom::dist_point_segment(u, v, q) <= tol {
            take(1.0, k);
        }
    }
    best.map(|(t, k)| (t, k, exact_on_axis(p, q, t, path, k)))
}

/// The point at parameter t on p→q; exact when the motion is axis-parallel and the path
/// segment it meets is perpendicular to it and spans the motion's line, or when the meeting
/// point is a vertex of the path (then the point takes the vertex's coordinate along the
/// motion): a later motion along the path then starts exactly on it, not a rounding error off
/// it (which, next to an obstacle edge on the same line, would read as entering the obstacle).
/// The snapped coordinate is kept within the motion (never behind p or beyond q).
fn exact_on_axis(p: P2, q: P2, t: f64, path: &[P2], k: usize) -> P2 {
    if t <= 0.0 {
        return p;
    }
    if t >= 1.0 {
        return q;
    }
    let y = p.lerp(q, t);
    let vertical = p.x == q.x;
    if !vertical && p.y != q.y {
        return y;
    }
    // Coordinates along the motion and across it.
    let along = |a: P2| if vertical { a.y } else { a.x };
    let across = |a: P2| if vertical { a.x } else { a.y };
    let (u, v) = (path[k], path[k + 1]);
    let line = across(p);
    let snap = if along(u) == along(v) && across(u).min(across(v)) <= line && line <= across(u).max(across(v)) {
        Some(along(u)) // perpendicular piece crossing the motion's line
    } else {
        [u, v].into_iter().map(along).find(|&c| (c - along(y)).abs() <= 1e-9 * c.abs().max(1.0))
    };
    match snap {
        Some(c) => {
            let c = c.clamp(along(p).min(along(q)), along(p).max(along(q)));
            if vertical {
                crate::geom::p2(p.x, c)
            } else {
                crate::geom::p2(c, p.y)
            }
        }
        None => y,
    }
}

/// The segment of a polyline nearest to p.
pub fn nearest_seg(path: &[P2], p: P2) -> usize {
    let mut best = (f64::INFINITY, 0);
    for k in 0..path.len().saturating_sub(1) {
        let d = crate::geom::dist_point_segment(path[k], path[k + 1], p);
        if d < best.0 {
            best = (d, k);
        }
    }
    best.1
}

/// Distance from p to a polyline.
pub fn dist_to_path(p: P2, path: &[P2]) -> f64 {
    if path.len() == 1 {
        return p.dist(path[0]);
    }
    path.windows(2).map(|w| crate::geom::dist_point_segment(w[0], w[1], p)).fold(f64::INFINITY, f64::min)
}

/// Where a greedy path stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum GreedyEnd {
    /// The coordinate along the first direction reached its limit.
    ALimit,
    /// The coordinate along the second direction reached its limit.
    BLimit,
    /// The path met the given polyline, on its segment `seg`.
    Path { seg: usize },
}

/// Limits of a greedy path: coordinates along the two directions at which it stops, and a
/// known polyline at which it stops (Step 3 of Oriented-Room-Find).
#[derive(Clone, Copy, Debug, Default)]
pub struct Limits<'p> {
    pub a: Option<f64>,
    pub b: Option<f64>,
    pub path: Option<&'p [P2]>,
    /// How far to aim a motion along `a` when `a` has no limit (the world's target stops it).
    pub far: f64,
}

#[derive(Clone, Debug)]
pub struct GreedyRun {
    pub end: GreedyEnd,
    /// The path walked, from where the greedy path started to where it stopped (local).
    pub points: Vec<P2>,
    /// No straight motion of positive length through free space: the whole path ran along the
    /// border of the obstacle the robot touched at its start (Step 3's "followed the border of a
    /// single obstacle").
    pub border_only: bool,
}

fn path_cond(nav: &Nav, d: Dir, path: Option<&[P2]>, reach: f64) -> Option<(Until, f64)> {
    let p = nav.pos();
    let path = path?;
    let q = d.with_coord(p, d.coord(p) + reach);
    first_hit(p, q, path, tol_at(p)).map(|(_, _, h)| (d.until(d.coord(h)), d.coord(h)))
}

/// A greedy ⟨a, b⟩ path (§3: "travels in the first direction if possible and otherwise the
/// second"). Precisely: move in direction `a`; on contact the obstacle blocks `a`, so slide
/// along it in direction `b` (keeping it on the side that walks `b`) until `a` opens at its
/// corner; then walk along the obstacle's next edge in direction `a` to its far corner, and
/// move on in direction `a` through free space. Stops at the limits or at the polyline. Under
/// the paper's squeeze model (§1.1) sliding along one obstacle never runs into another, so a
/// greedy path never gets stuck. It is monotone (§3: "a greedy path is always monotone").
pub fn greedy(nav: &mut Nav, a: Dir, b: Dir, lim: Limits) -> Step<GreedyRun> {
    let k0 = nav.trace_len();
    let mut border_only = true;
    let mut guard = 0u64;
    let far = if lim.far > 0.0 { lim.far } else { 1e6 };
    let end = 'outer: loop {
        guard += 1;
        if guard > 1_000_000 {
            return fail("greedy path: too many steps");
        }
        let p = nav.pos();
        let tl = tol_at(p);
        if let Some(path) = lim.path {
            if let Some((_, k, _)) = first_hit(p, p, path, tl) {
                break GreedyEnd::Path { seg: k };
            }
        }
        if lim.a.map_or(false, |al| a.coord(p) >= al - tl) {
            break GreedyEnd::ALimit;
        }
        if lim.b.map_or(false, |bl| b.coord(p) >= bl - tl) {
            break GreedyEnd::BLimit;
        }
        let mut q = match lim.a {
            Some(al) => a.with_coord(p, al),
            None => a.with_coord(p, a.coord(p) + far),
        };
        let mut hit = None;
        if let Some(path) = lim.path {
            if let Some((_, k, h)) = first_hit(p, q, path, tl) {
                q = a.with_coord(p, a.coord(h));
                hit = Some(k);
            }
        }
        match nav.move_to(q)? {
            Mv::Arrived => {
                if nav.pos() != p {
                    border_only = false;
                }
                if let Some(k) = hit {
                    break GreedyEnd::Path { seg: k };
                }
            }
            Mv::Contact(f) => {
                if nav.pos().dist(p) > tl {
                    border_only = false;
                }
                if let Some(k) = hit {
                    if nav.pos().dist(q) <= tol_at(q) {
                        break GreedyEnd::Path { seg: k };
                    }
                }
                // Slide along the obstacle in direction b until direction a opens.
                let side = side_toward(&f, b);
                let reach_b = lim.b.map_or(far, |bl| bl - b.coord(nav.pos()));
                let mut conds = vec![Until::Opens(Heading::Dir(a.v())), Until::Corner];
                if let Some(bl) = lim.b {
                    conds.push(b.until(bl));
                }
                let pc = path_cond(nav, b, lim.path, reach_b.max(0.0));
                if let Some((u, _)) = pc {
                    conds.push(u);
                }
                let i = nav.follow(side, &conds)?;
                if i == 1 {
                    // A corner where a does not open: not an oriented rectangle.
                    return fail("greedy path: a corner where the first direction stays blocked (not an oriented rectangle?)");
                }
                if i >= 2 {
                    if lim.b.is_some() && i == 2 {
                        break GreedyEnd::BLimit;
                    }
                    break GreedyEnd::Path { seg: nearest_seg(lim.path.unwrap(), nav.pos()) };
                }
                // At the corner: walk the obstacle's next edge in direction a to its far corner.
                let reach_a = lim.a.map_or(far, |al| al - a.coord(nav.pos()));
                let mut conds = vec![Until::Corner];
                if let Some(al) = lim.a {
                    conds.push(a.until(al));
                }
                let pc = path_cond(nav, a, lim.path, reach_a.max(0.0));
                if let Some((u, _)) = pc {
                    conds.push(u);
                }
                let i = nav.follow(side, &conds)?;
                if i == 0 {
                    continue 'outer;
                }
                if lim.a.is_some() && i == 1 {
                    break GreedyEnd::ALimit;
                }
                break GreedyEnd::Path { seg: nearest_seg(lim.path.unwrap(), nav.pos()) };
            }
        }
    };
    let mut points = nav.trace_from(k0.saturating_sub(1));
    if points.is_empty() {
        points.push(nav.pos());
    }
    Ok(GreedyRun { end, points, border_only })
}

/// A corner found by the doubling walk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    /// Which way along the edge it lies from the start point.
    pub dir: Dir,
    /// Its distance from the start point.
    pub dist: f64,
    /// The side the robot followed to get there (continuing on it turns the corner).
    pub side: Side,
}

/// Baeza-Yates, Culberson and Rawlins' doubling walk to a corner of the edge the robot
/// touches (§5): walk 1 unit one way, turn back and walk 2 past the start, then 4 past it the
/// first way, ..., 2^(i−1) past it on the i-th leg, until a corner is reached; at most 9d + 2
/// for a nearest corner at distance d. `first` is the way of the first leg (it must lie along
/// the edge). `caps` bound the exploration in the `first` and the opposite direction: once both
/// sides are explored to their caps without a corner, it returns `None` (the robot stands at the
/// cap of the last leg). With infinite caps it always finds a corner of a bounded edge.
///
/// Choice: the paper's optional "walk an equal distance the other way to make sure this corner
/// is the nearest" is not done: every caller needs *a* corner within a constant factor of the
/// nearest (Rule 1 needs one closer than τ; the brute-force path needs one within O(d)).
pub fn doubling_corner(nav: &mut Nav, first: Dir, caps: [f64; 2]) -> Step<Option<Corner>> {
    let f = match nav.feel()? {
        Some(f) => f,
        None => return fail("doubling walk: not touching an obstacle"),
    };
    if f.tangent.dot(first.v()).abs() < 0.5 {
        return fail("doubling walk: the first direction does not run along the touched edge");
    }
    let p = nav.pos();
    let dirs = [first, first.opp()];
    let mut explored = [0.0f64, 0.0f64];
    let mut r = 1.0f64;
    let mut i = 0usize;
    loop {
        if explored[0] >= caps[0] && explored[1] >= caps[1] {
            return Ok(None);
        }
        let k = i % 2;
        let d = dirs[k];
        let reach = r.min(caps[k]);
        if reach > explored[k] {
            let f = nav.feel()?.ok_or_else(|| End::Failed("doubling walk: lost contact".into()))?;
            let side = side_toward(&f, d);
            let c = d.coord(p) + reach;
            let met = nav.follow(side, &[Until::Corner, d.until(c)])?;
            let at_corner = met == 0 || nav.feel()?.map_or(false, |f| f.at_corner);
            if at_corner {
                let dist = (d.coord(nav.pos()) - d.coord(p)).abs();
                return Ok(Some(Corner { dir: d, dist, side }));
            }
            explored[k] = reach;
        }
        i += 1;
        r *= 2.0;
        if i > 2200 {
            return fail("doubling walk: no corner found (unbounded edge?)");
        }
    }
}

/// How a brute-force path ended.
#[derive(Clone, Debug, PartialEq)]
pub enum BruteEnd {
    /// At the goal coordinate.
    Arrived,
    /// Blocked by an obstacle that covers the goal point (the robot is on its boundary).
    Covered,
}

/// A brute-force ⟨a⟩ path (§3): "travels due east, going around obstacles in its way along the
/// shorter direction, but otherwise maintaining a constant y coordinate", until the coordinate
/// along `a` equals `goal`, or an obstacle containing the goal point is met.
///
/// Vision: the shorter way is read off the obstacle (nearer corner). Tactile (§5): the
/// doubling walk finds a corner; the robot then walks the edge beyond it and stops if that
/// edge passes the goal coordinate (the obstacle contains the goal point).
pub fn brute_force(nav: &mut Nav, a: Dir, goal: f64) -> Step<BruteEnd> {
    let mut guard = 0;
    loop {
        guard += 1;
        if guard > 1_000_000 {
            return fail("brute-force path: too many steps");
        }
        let p = nav.pos();
        if a.coord(p) >= goal - tol_at(p) {
            return Ok(BruteEnd::Arrived);
        }
        let q = a.with_coord(p, goal);
        let f = match nav.move_to(q)? {
            Mv::Arrived => return Ok(BruteEnd::Arrived),
            Mv::Contact(f) => f,
        };
        let [u, d] = a.perp();
        let line = u.coord(nav.pos()); // the constant coordinate, read along u
        match &f.rect {
            Some(rect) => {
                if a.far(rect) > goal {
                    return Ok(BruteEnd::Covered);
                }
                let du = u.far(rect) - line;
                let dd = d.far(rect) + line; // d.coord = -u.coord
                let via = if du <= dd { u } else { d };
                nav.follow(side_toward(&f, via), &[u.until(line)])?;
            }
            None => {
                let c = match doubling_corner(nav, u, [f64::INFINITY, f64::INFINITY])? {
                    Some(c) => c,
                    None => return fail("brute-force path: no corner"),
                };
                let met = nav.follow(c.side, &[Until::Corner, a.until(goal)])?;
                if met == 1 {
                    return Ok(BruteEnd::Covered);
                }
                nav.follow(c.side, &[u.until(line)])?;
            }
        }
    }
}

/// How [`follow_to_region`] ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RegionEnd {
    /// The robot stands on the boundary, inside the closed box.
    Inside,
    /// The touched rectangle contains the whole box (its boundary never enters it).
    Contains,
}

/// Follow the touched rectangle's boundary to a point in the closed box `r` (Oriented-Room-Find
/// Step 1: "follow the obstacle boundary to a point in the desired region"). The robot starts
/// on `side`; if it finds itself walking away beyond the box's far x (below it) or far y (to its
/// west), it turns back once. Five corners without entering the box: the rectangle contains it.
pub fn follow_to_region(nav: &mut Nav, side: Side, r: Aabb) -> Step<RegionEnd> {
    let mut side = side;
    let mut corners = 0;
    let mut turned = false;
    for _ in 0..64 {
        let p = nav.pos();
        let t = tol_at(p);
        let inside = p.x >= r.min.x - t && p.x <= r.max.x + t && p.y >= r.min.y - t && p.y <= r.max.y + t;
        if inside {
            return Ok(RegionEnd::Inside);
        }
        if p.x >= r.max.x - t && p.y >= r.max.y - t {
            // A boundary point of a rectangle that contains r.min lies north-east of r.max:
            // the rectangle contains r.max too.
            return Ok(RegionEnd::Contains);
        }
        if !turned && ((p.x >= r.max.x - t && p.y < r.min.y) || (p.y >= r.max.y - t && p.x < r.min.x)) {
            side = side.flip();
            turned = true;
            corners = 0;
        }
        if corners >= 5 {
            return Ok(RegionEnd::Contains);
        }
        let conds = [Until::X(r.min.x), Until::X(r.max.x), Until::Y(r.min.y), Until::Y(r.max.y), Until::Corner];
        let i = nav.follow(side, &conds)?;
        if i == 4 {
            corners += 1;
        }
    }
    fail("follow to region: did not converge")
}

/// A monotone path (§3: "does not both increase and decrease in any coordinate") from its
/// first point (x0, Y) to its last (X, y0): x never decreases, y never increases.
pub fn is_monotone_se(path: &[P2], tol: f64) -> bool {
    path.windows(2).all(|w| w[1].x >= w[0].x - tol && w[1].y <= w[0].y + tol)
}

/// A position on a polyline: segment index and the point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPos {
    pub seg: usize,
    pub pt: P2,
}

/// Walk along a known obstacle-free polyline from one position on it to another.
pub fn walk_path(nav: &mut Nav, path: &[P2], from: PathPos, to: PathPos) -> Step<()> {
    if from.seg < to.seg {
        for k in from.seg + 1..=to.seg {
            nav.goto(path[k])?;
        }
    } else if from.seg > to.seg {
        for k in (to.seg + 1..=from.seg).rev() {
            nav.goto(path[k])?;
        }
    }
    nav.goto(to.pt)
}

/// The point of a south-east monotone path at height y with the largest x (None if y is
/// outside the path's range). Interpolates on a crossing segment; keeps a segment's own x when it
/// is vertical (so that the point stays on the segment exactly).
pub fn path_at_y(path: &[P2], y: f64) -> Option<PathPos> {
    let mut best: Option<PathPos> = None;
    for k in 0..path.len().saturating_sub(1) {
        let (u, v) = (path[k], path[k + 1]);
        let (lo, hi) = (u.y.min(v.y), u.y.max(v.y));
        if y < lo || y > hi {
            continue;
        }
        let pt = if u.y == v.y {
            if u.x >= v.x { u } else { v }
        } else if y == u.y {
            u
        } else if y == v.y {
            v
        } else if u.x == v.x {
            p2(u.x, y)
        } else {
            p2(u.x + (v.x - u.x) * (y - u.y) / (v.y - u.y), y)
        };
        if best.map_or(true, |b| pt.x >= b.pt.x) {
            best = Some(PathPos { seg: k, pt });
        }
    }
    best
}

/// The point of a south-east monotone path at abscissa x with the largest y.
pub fn path_at_x(path: &[P2], x: f64) -> Option<PathPos> {
    let mut best: Option<PathPos> = None;
    for k in 0..path.len().saturating_sub(1) {
        let (u, v) = (path[k], path[k + 1]);
        let (lo, hi) = (u.x.min(v.x), u.x.max(v.x));
        if x < lo || x > hi {
            continue;
        }
        let pt = if u.x == v.x {
            if u.y >= v.y { u } else { v }
        } else if x == u.x {
            u
        } else if x == v.x {
            v
        } else if u.y == v.y {
            p2(x, u.y)
        } else {
            p2(x, u.y + (v.y - u.y) * (x - u.x) / (v.x - u.x))
        };
        if best.map_or(true, |b| pt.y >= b.pt.y) {
            best = Some(PathPos { seg: k, pt });
        }
    }
    best
}
