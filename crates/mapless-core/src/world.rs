//! The world owns the truth: the hidden obstacles, the robot's position, its trace, contacts,
//! reveal events and budget. Only the world reads the obstacles; a strategy sees them through
//! the [`crate::robot::Robot`] handle and the sensor.
//!
//! ## Exactness
//! Every combinatorial decision (does this motion enter that obstacle, at which feature, which
//! way does the boundary turn) is taken with the exact predicate [`orient`] on input points:
//! motion end points and obstacle vertices. Only the *location* of a contact on an edge that
//! the motion crosses transversally is computed in floating point; that point is then pulled
//! back towards the start until the exact predicate confirms it is not inside the obstacle
//! (for a zero-width `segment`, until it is strictly on the robot's side). Contacts, corners
//! and touching points are otherwise exact input coordinates.
//!
//! ## Solids
//! Each obstacle becomes a [`Solid`]: a polygon (counter-clockwise, interior on the left of
//! each edge), a segment (two "edges" a→b and b→a, no interior), and, when the scene has
//! `bounds`, the outside of the room as one more solid whose boundary runs clockwise so that
//! its interior (the outside) is on the left as well. One rule then serves everything.
//!
//! ## Touching
//! Under `squeeze` (the paper's model) a motion is blocked only by entering an interior (or
//! reaching a segment's relative interior from one side). Under `sealed`, also by passing
//! through a point where solids touch from one free sector to another, or by running along an
//! edge that solids share (the bounds count): the test looks at the boundary rays of all solids
//! at each touching point on the motion.

use crate::geom::{between, on_segment, orient, orient_i, p2, Aabb, IndexedBox, P2};
use crate::scene::{Obstacle, Scene, Target, Touching};
use crate::sensor::{KnownObstacle, SensorKind, Touch};
use rstar::RTree;
use std::cmp::Ordering;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering as AtomicOrdering};

/// Testing only: when set, every look also runs the former implementation
/// (`visible_solids` without pruning) and compares the visible sets; each comparison increments
/// [`LOOK_CHECKS`], each difference [`LOOK_MISMATCHES`] (and is printed to stderr).
#[doc(hidden)]
pub static LOOK_CHECK: AtomicBool = AtomicBool::new(false);
#[doc(hidden)]
pub static LOOK_CHECKS: AtomicUsize = AtomicUsize::new(0);
#[doc(hidden)]
pub static LOOK_MISMATCHES: AtomicUsize = AtomicUsize::new(0);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolidKind {
    Polygon,
    Segment,
    /// The outside of the room's bounds.
    Outside,
}

#[derive(Clone, Debug)]
pub struct Solid {
    pub kind: SolidKind,
    /// Boundary with the interior on the left of each edge (a segment: its two end points).
    pub verts: Vec<P2>,
    /// Index in the scene's obstacle list (`None` for the outside of the bounds).
    pub obstacle: Option<usize>,
    pub aabb: Aabb,
}

impl Solid {
    fn from_obstacle(ob: &Obstacle, idx: usize) -> Solid {
        let verts = ob.outline();
        let kind = if ob.is_segment() { SolidKind::Segment } else { SolidKind::Polygon };
        Solid { kind, aabb: Aabb::of_points(&verts), verts, obstacle: Some(idx) }
    }
    fn outside(b: Aabb) -> Solid {
        let verts = vec![b.min, p2(b.min.x, b.max.y), b.max, p2(b.max.x, b.min.y)];
        Solid { kind: SolidKind::Outside, verts, obstacle: None, aabb: b }
    }
    fn n(&self) -> usize {
        self.verts.len()
    }
    fn v(&self, k: usize) -> P2 {
        self.verts[k % self.verts.len()]
    }
    fn prev(&self, k: usize) -> P2 {
        self.verts[(k + self.verts.len() - 1) % self.verts.len()]
    }
    /// Strictly inside (exact); segments have no interior.
    pub fn contains_strictly(&self, c: P2) -> bool {
        match self.kind {
            SolidKind::Polygon => crate::geom::point_in_polygon(&self.verts, c) == Some(true),
            SolidKind::Segment => false,
            SolidKind::Outside => !self.aabb.contains(c),
        }
    }
}

/// Where on a solid's boundary the robot is, symbolically (its position may be a rounded
/// point next to an edge).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// On edge k (from vertex k to vertex k+1). For a segment, edge 0 is a→b, edge 1 is b→a:
    /// the robot is on the right of the edge it is on.
    Edge(usize),
    Vertex(usize),
}

/// A boundary ray from a point x: towards `to`, with which sides are solid.
#[derive(Clone, Copy, Debug)]
struct Ray {
    to: P2,
    solid_left: bool,
    solid_right: bool,
    /// The solid whose boundary this ray runs along.
    solid: usize,
    /// The other end of the edge the ray runs along (the ray goes from x towards `to` on the
    /// line `from`→`to`; x may be a rounded point a hair off that line).
    from: P2,
}

/// The interior of a solid near x: the open angular range from ray `r1` counter-clockwise to
/// `r2` (`None` for a segment, whose material near x is only its rays).
#[derive(Clone, Copy, Debug)]
struct Wedge {
    r1: P2,
    r2: P2,
}

/// The obstacles as solids, with a spatial index. Adversaries add solids while the robot moves.
pub struct SolidSet {
    solids: Vec<Solid>,
    tree: RTree<IndexedBox>,
    outside: Option<usize>,
    /// Median obstacle diameter: the first chunk length of incremental segment queries.
    chunk: f64,
    /// Bounding-volume tree over the solids `0..bvh_len` except the outside, for the pruned
    /// vision look (built at the first one; rebuilt when many solids were pushed since).
    bvh: Option<crate::bvh::Bvh>,
    bvh_len: usize,
}

impl SolidSet {
    pub fn from_scene(scene: &Scene) -> SolidSet {
        let mut solids: Vec<Solid> =
            scene.obstacles.iter().enumerate().map(|(i, o)| Solid::from_obstacle(o, i)).collect();
        let items: Vec<IndexedBox> = solids.iter().enumerate().map(|(idx, s)| IndexedBox::new(idx, &s.aabb)).collect();
        let tree = RTree::bulk_load(items);
        let mut diam: Vec<f64> = solids.iter().map(|s| s.aabb.width().max(s.aabb.height())).collect();
        let chunk = if diam.is_empty() {
            1.0
        } else {
            let m = diam.len() / 2;
            diam.select_nth_unstable_by(m, |a, b| a.partial_cmp(b).unwrap());
            diam[m].max(1e-9)
        };
        let outside = scene.bounds2().map(|b| {
            solids.push(Solid::outside(b));
            solids.len() - 1
        });
        SolidSet { solids, tree, outside, chunk, bvh: None, bvh_len: 0 }
    }

    /// Commit a new obstacle (adversaries). Returns its solid index.
    pub fn push(&mut self, ob: &Obstacle, scene_index: usize) -> usize {
        let s = Solid::from_obstacle(ob, scene_index);
        let idx = self.solids.len();
        self.tree.insert(IndexedBox::new(idx, &s.aabb));
        self.solids.push(s);
        idx
    }

    pub fn len(&self) -> usize {
        self.solids.len()
    }

    /// Build the look's tree if there is none or if the solids pushed since it was built
    /// (visited one by one) have become many.
    fn ensure_bvh(&mut self) {
        let n = self.solids.len();
        if self.bvh.is_some() && n - self.bvh_len <= 32 + self.bvh_len / 4 {
            return;
        }
        let ext: Vec<u32> = (0..n).filter(|&i| Some(i) != self.outside).map(|i| i as u32).collect();
        let boxes = ext.iter().map(|&i| (self.solids[i as usize].aabb.min, self.solids[i as usize].aabb.max)).collect();
        self.bvh = Some(crate::bvh::Bvh::build(boxes, ext, 4));
        self.bvh_len = n;
    }
    pub fn is_empty(&self) -> bool {
        self.solids.is_empty()
    }
    pub fn get(&self, i: usize) -> &Solid {
        &self.solids[i]
    }

    /// Solids whose boxes meet `b` (always including the outside of the bounds).
    fn near(&self, b: &Aabb, out: &mut Vec<usize>) {
        out.clear();
        out.extend(self.tree.locate_in_envelope_intersecting(&b.to_rstar()).map(|e| e.idx));
        if let Some(o) = self.outside {
            out.push(o);
        }
    }
}

/// A blocking event along a straight motion.
#[derive(Clone, Copy, Debug)]
struct Block {
    t: f64,
    solid: usize,
    feature: Feature,
    /// The block point is an exact input point (a vertex), not a rounded crossing.
    exact: Option<P2>,
}

/// First point where motion p→q enters solid s (squeeze rule). Exact decisions.
/// `seg_side`: for a segment the robot stands exactly on (on its line, touching it), the side
/// it is logically on (-1 right of a→b, +1 left), known from how it got there.
fn first_entry(s: &Solid, p: P2, q: P2, si: usize, seg_side: Option<i32>) -> Option<Block> {
    let mut best: Option<Block> = None;
    let mut consider = |b: Block| {
        if best.map_or(true, |c| b.t < c.t) {
            best = Some(b);
        }
    };
    match s.kind {
        SolidKind::Segment => {
            let (a, b) = (s.verts[0], s.verts[1]);
            let mut sp = orient_i(a, b, p);
            if sp == 0 {
                match seg_side {
                    Some(side) if on_segment(a, b, p) && p != a && p != b => {
                        // On the wall itself: moving to the other side (or along into its
                        // line from the robot's side) is a crossing at once.
                        let sq = orient_i(a, b, q);
                        if sq == -side {
                            return Some(Block { t: 0.0, solid: si, feature: Feature::Edge(if side < 0 { 0 } else { 1 }), exact: Some(p) });
                        }
                        return None;
                    }
                    _ => return None,
                }
            }
            if sp == 0 {
                sp = 0;
            }
            let oa = orient_i(p, q, a);
            let ob = orient_i(p, q, b);
            if oa * ob < 0 {
                let sq = orient_i(a, b, q);
                if sq == 0 || sq == -sp {
                    let t = crate::geom::line_param(p, q, a, b);
                    // Robot is on the right of the edge it faces: sp < 0 → edge a→b (0).
                    consider(Block { t, solid: si, feature: Feature::Edge(if sp < 0 { 0 } else { 1 }), exact: None });
                }
            }
        }
        SolidKind::Polygon | SolidKind::Outside => {
            let n = s.n();
            for k in 0..n {
                let (a, b) = (s.v(k), s.v(k + 1));
                let oa = orient_i(p, q, a);
                let ob = orient_i(p, q, b);
                if oa * ob < 0 {
                    let sp = orient_i(a, b, p);
                    let sq = orient_i(a, b, q);
                    if sp < 0 && sq > 0 {
                        let t = crate::geom::line_param(p, q, a, b).clamp(0.0, 1.0);
                        consider(Block { t, solid: si, feature: Feature::Edge(k), exact: axis_parallel_contact(p, q, a, b, t) });
                    } else if sp == 0 && sq > 0 {
                        consider(Block { t: 0.0, solid: si, feature: Feature::Edge(k), exact: Some(p) });
                    }
                }
                // Vertex k on the motion, before q.
                if oa == 0 && between(p, q, a) && a != q {
                    if wedge_contains(s.prev(k), a, b, q) {
                        let t = crate::geom::project_param(p, q, a);
                        consider(Block { t, solid: si, feature: Feature::Vertex(k), exact: Some(a) });
                    }
                }
            }
        }
    }
    best
}

/// The contact rule on an axis-parallel edge a→b crossed transversally by the motion p→q at
/// parameter t: the coordinate across the edge is the edge's own (an input number, exact); the
/// coordinate along it is p's when the motion is axis-parallel (then the contact is exact), and
/// otherwise the rounded crossing, clamped into the edge's span (so the point lies on the edge
/// itself, never strictly inside the solid, and within an ulp or so of the motion's line).
/// `None` for an edge that is not axis-parallel: that contact is interpolated and pulled back
/// until the exact orientation test puts it on the free side ([`World::pull_back`]).
fn axis_parallel_contact(p: P2, q: P2, a: P2, b: P2, t: f64) -> Option<P2> {
    let x = p.lerp(q, t);
    if a.x == b.x {
        let y = if p.y == q.y { p.y } else { x.y.clamp(a.y.min(b.y), a.y.max(b.y)) };
        Some(p2(a.x, y))
    } else if a.y == b.y {
        let xx = if p.x == q.x { p.x } else { x.x.clamp(a.x.min(b.x), a.x.max(b.x)) };
        Some(p2(xx, a.y))
    } else {
        None
    }
}

/// Is direction v→d strictly inside the interior wedge at vertex v of a boundary u→v→w whose
/// interior is on the left? Exact.
fn wedge_contains(u: P2, v: P2, w: P2, d: P2) -> bool {
    let turn = orient_i(u, v, w);
    let lw = orient_i(v, w, d); // d left of v→w
    let lu = orient_i(v, u, d); // d left of v→u
    match turn {
        1 => lw > 0 && lu < 0,
        -1 => !(lu >= 0 && lw <= 0),
        _ => lw > 0,
    }
}

/// Compare directions x→a and x→b by counter-clockwise angle measured from x→base, in (0, 2π]:
/// a direction equal to base counts as 2π (a full turn). Exact.
fn cmp_from(x: P2, base: P2, a: P2, b: P2) -> Ordering {
    let key = |u: P2| -> (u8, P2) {
        let o = orient_i(x, base, u);
        let same_dir = o == 0 && same_direction(x, base, u);
        if same_dir {
            (2, u)
        } else if o > 0 || (o == 0) {
            // o == 0 and not same direction: opposite, angle π: first half ends at π.
            (if o > 0 { 0 } else { 1 }, u)
        } else {
            (1, u)
        }
    };
    let (ha, _) = key(a);
    let (hb, _) = key(b);
    if ha != hb {
        return ha.cmp(&hb);
    }
    if ha == 2 {
        return Ordering::Equal;
    }
    // Same half: a before b iff b is left of x→a. The opposite direction (angle π) is the
    // first element of half 1.
    let oa_opp = orient_i(x, base, a) == 0;
    let ob_opp = orient_i(x, base, b) == 0;
    if ha == 1 && (oa_opp || ob_opp) {
        return match (oa_opp, ob_opp) {
            (true, true) => Ordering::Equal,
            (true, false) => Ordering::Less,
            _ => Ordering::Greater,
        };
    }
    match orient(x, a, b) {
        Ordering::Greater => Ordering::Less,
        Ordering::Less => Ordering::Greater,
        Ordering::Equal => Ordering::Equal,
    }
}

/// For u collinear with x→base: does x→u point the same way as x→base? Exact.
fn same_direction(x: P2, base: P2, u: P2) -> bool {
    let sx = (base.x - x.x).signum() * (u.x - x.x).signum();
    let sy = (base.y - x.y).signum() * (u.y - x.y).signum();
    sx >= 0.0 && sy >= 0.0 && !(u.x == x.x && u.y == x.y)
}

/// Is direction x→u strictly inside the open arc from x→a counter-clockwise to x→b? Exact.
fn in_open_arc(x: P2, a: P2, b: P2, u: P2) -> bool {
    // angle(u) from a in (0, 2π), strictly less than angle(b) from a.
    let ua = orient_i(x, a, u) == 0 && same_direction(x, a, u);
    if ua {
        return false;
    }
    cmp_from(x, a, u, b) == Ordering::Less
}

/// Boundary rays and wedges of solid s at point x. `hint` says where the robot is when x is a
/// rounded point next to an edge.
fn rays_at(s: &Solid, si: usize, x: P2, hint: Option<Feature>, rays: &mut Vec<Ray>, wedges: &mut Vec<Wedge>) {
    match s.kind {
        SolidKind::Segment => {
            let (a, b) = (s.verts[0], s.verts[1]);
            if x == a {
                rays.push(Ray { to: b, solid_left: true, solid_right: true, solid: si, from: a });
            } else if x == b {
                rays.push(Ray { to: a, solid_left: true, solid_right: true, solid: si, from: b });
            } else if on_segment(a, b, x) || matches!(hint, Some(Feature::Edge(_))) {
                rays.push(Ray { to: a, solid_left: true, solid_right: true, solid: si, from: b });
                rays.push(Ray { to: b, solid_left: true, solid_right: true, solid: si, from: a });
            }
        }
        SolidKind::Polygon | SolidKind::Outside => {
            let n = s.n();
            let mut found = false;
            for k in 0..n {
                let (a, b) = (s.v(k), s.v(k + 1));
                if a == x {
                    rays.push(Ray { to: b, solid_left: true, solid_right: false, solid: si, from: a });
                    rays.push(Ray { to: s.prev(k), solid_left: false, solid_right: true, solid: si, from: a });
                    wedges.push(Wedge { r1: b, r2: s.prev(k) });
                    found = true;
                } else if b != x && on_segment(a, b, x) {
                    rays.push(Ray { to: b, solid_left: true, solid_right: false, solid: si, from: a });
                    rays.push(Ray { to: a, solid_left: false, solid_right: true, solid: si, from: b });
                    wedges.push(Wedge { r1: b, r2: a });
                    found = true;
                }
            }
            // The hint serves a rounded point a hair off its edge, nothing farther.
            let near_hint = |k: usize, b: usize| {
                crate::geom::dist_point_segment(s.v(k), s.v(b), x) <= 1e-9 * x.mag()
            };
            let hint = match hint {
                Some(Feature::Edge(k)) if near_hint(k, k + 1) => hint,
                Some(Feature::Vertex(k)) if s.v(k).dist(x) <= 1e-9 * x.mag() => hint,
                _ => None,
            };
            if !found {
                match hint {
                    Some(Feature::Edge(k)) => {
                        let (a, b) = (s.v(k), s.v(k + 1));
                        rays.push(Ray { to: b, solid_left: true, solid_right: false, solid: si, from: a });
                        rays.push(Ray { to: a, solid_left: false, solid_right: true, solid: si, from: b });
                        wedges.push(Wedge { r1: b, r2: a });
                    }
                    Some(Feature::Vertex(k)) => {
                        rays.push(Ray { to: s.v(k + 1), solid_left: true, solid_right: false, solid: si, from: s.v(k) });
                        rays.push(Ray { to: s.prev(k), solid_left: false, solid_right: true, solid: si, from: s.v(k) });
                        wedges.push(Wedge { r1: s.v(k + 1), r2: s.prev(k) });
                    }
                    None => {}
                }
            }
        }
    }
}

/// Is there solid material in the open arc from x→a counter-clockwise to x→b?
fn material_in_arc(x: P2, a: P2, b: P2, rays: &[Ray], wedges: &[Wedge]) -> bool {
    // Zero-width walls: a ray strictly inside the arc.
    for r in rays {
        if in_open_arc(x, a, b, r.to) {
            return true;
        }
    }
    for w in wedges {
        if in_open_arc(x, w.r1, w.r2, a) || in_open_arc(x, w.r1, w.r2, b) {
            return true;
        }
        let same = |u: P2, v: P2| orient_i(x, u, v) == 0 && same_direction(x, u, v);
        if same(w.r1, a) && same(w.r2, b) {
            return true;
        }
    }
    false
}

/// How a follow motion goes round the boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Obstacle on the robot's left: counter-clockwise round a convex obstacle.
    Left,
    /// Obstacle on the robot's right: clockwise.
    Right,
}

impl Side {
    pub fn flip(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

/// A direction for [`Until::Opens`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Heading {
    /// Towards a point.
    Toward(P2),
    /// A fixed direction vector.
    Dir(P2),
}

/// Stop conditions for boundary following. The first one met stops the motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Until {
    /// A corner of the boundary (a vertex where it turns).
    Corner,
    /// The path reaches x = value.
    X(f64),
    /// The path reaches y = value.
    Y(f64),
    /// The path crosses or reaches the infinite line through two points.
    Line(P2, P2),
    /// The path comes back to (within a relative 1e-9 of) this point.
    Point(P2),
    /// At a corner, the heading opens: moving that way no longer runs into the boundary being
    /// followed.
    Opens(Heading),
    /// The robot is back where this follow motion started.
    FullLoop,
    /// The follow motion has walked this distance.
    Distance(f64),
}

/// Why a motion stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Stop {
    /// `move_to` reached its point.
    Arrived,
    /// The robot is at the target (or on the target wall); the run is over.
    Target,
    /// `move_to` was blocked; what the robot feels there.
    Contact(Touch),
    /// A follow condition was met (the index in the `until` list and the condition).
    Met(usize, Until),
    /// The distance or motion budget ran out.
    Budget,
    /// `follow` was called while the robot touches nothing.
    NotInContact,
}

/// Limits that guarantee every run ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    pub max_distance: f64,
    pub max_motions: u64,
}

/// Something that builds the scene while the robot moves (the lower-bound adversaries). It is
/// asked before every straight piece of motion and may commit obstacles that the robot has not
/// sensed yet; it must never contradict what the robot already knows.
pub trait Adversary {
    fn before_motion(&mut self, from: P2, to: P2, set: &mut SolidSet, committed: &mut Vec<Obstacle>);
}

/// A reveal event: obstacle `obstacle` became known when the trace had `trace_index + 1` points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reveal {
    pub trace_index: usize,
    pub obstacle: usize,
}

pub struct World {
    set: SolidSet,
    touching: Touching,
    sensor: SensorKind,
    target: Target,
    target2: Option<P2>,
    bounds: Option<Aabb>,
    pos: P2,
    trace: Vec<P2>,
    walked: f64,
    contacts: u64,
    /// The trace index of each contact (the point where a motion was blocked), in order.
    contact_at: Vec<usize>,
    motions: u64,
    budget: Budget,
    reached: bool,
    budget_hit: bool,
    /// The solid the robot is touching and where.
    contact: Option<(usize, Feature)>,
    known: Vec<bool>,
    known_list: Vec<KnownObstacle>,
    reveals: Vec<Reveal>,
    adversary: Option<Box<dyn Adversary>>,
    /// The scene's obstacles plus any that an adversary committed.
    committed: Vec<Obstacle>,
    scratch: Vec<usize>,
    /// Vision range (infinite by default).
    vision_range: f64,
    /// Where boundary following left a `Point`/`FullLoop` point, and the heading it took
    /// there: coming back to a vertex, the robot has looped only if it would leave the same
    /// way (at a point where solids touch it may pass through again from another sector).
    marks: Vec<(P2, P2)>,
}

impl World {
    pub fn new(scene: &Scene, sensor: SensorKind, budget: Budget) -> crate::Result<World> {
        if scene.dim != 2 {
            return Err(crate::Error::Unsupported("the 2-D world cannot run a 3-D scene".into()));
        }
        let set = SolidSet::from_scene(scene);
        let target2 = match &scene.target {
            Target::Point(t) => Some(p2(t[0], t[1])),
            _ => None,
        };
        let n = scene.obstacles.len();
        let mut w = World {
            set,
            touching: scene.touching,
            sensor,
            target: scene.target.clone(),
            target2,
            bounds: scene.bounds2(),
            pos: scene.start2(),
            trace: vec![scene.start2()],
            walked: 0.0,
            contacts: 0,
            contact_at: Vec::new(),
            motions: 0,
            budget,
            reached: false,
            budget_hit: false,
            contact: None,
            known: vec![false; n],
            known_list: vec![],
            reveals: vec![],
            adversary: None,
            committed: scene.obstacles.clone(),
            scratch: vec![],
            vision_range: f64::INFINITY,
            marks: vec![],
        };
        w.reached = w.on_target(w.pos);
        // The start may be on a boundary.
        w.contact = w.find_contact_at(w.pos);
        if sensor == SensorKind::Vision {
            w.look();
        }
        Ok(w)
    }

    /// The first contact on the segment p→q (point, scene obstacle index; `None` for the
    /// bounds), without moving the robot. For benchmarks and tests: strategies never hold a
    /// `World`.
    pub fn first_contact(&mut self, p: P2, q: P2) -> Option<(P2, Option<usize>)> {
        let b = self.first_block(p, q, None)?;
        let x = match b.exact {
            Some(x) => x,
            None => self.pull_back(p, q, b),
        };
        Some((x, self.set.get(b.solid).obstacle))
    }

    /// Put the robot at a free point, clearing its contact (benchmarks only; the trace and
    /// odometer record a jump, so never use it in a run).
    #[doc(hidden)]
    pub fn bench_teleport(&mut self, p: P2) {
        self.pos = p;
        self.trace.push(p);
        self.contact = self.find_contact_at(p);
        self.reached = false;
    }

    pub fn with_adversary(mut self, a: Box<dyn Adversary>) -> World {
        self.adversary = Some(a);
        self
    }

    pub fn set_vision_range(&mut self, r: f64) {
        self.vision_range = r;
    }

    // ---- read-outs (the run result; the robot exposes a subset) ----
    pub fn position(&self) -> P2 {
        self.pos
    }
    pub fn trace(&self) -> &[P2] {
        &self.trace
    }
    pub fn walked(&self) -> f64 {
        self.walked
    }
    pub fn contacts(&self) -> u64 {
        self.contacts
    }
    /// Where each contact happened: the index into [`World::trace`] of the blocked motion's end.
    pub fn contact_indices(&self) -> &[usize] {
        &self.contact_at
    }
    pub fn motions(&self) -> u64 {
        self.motions
    }
    pub fn reached(&self) -> bool {
        self.reached
    }
    pub fn budget_hit(&self) -> bool {
        self.budget_hit
    }
    pub fn reveals(&self) -> &[Reveal] {
        &self.reveals
    }
    pub fn sensor(&self) -> SensorKind {
        self.sensor
    }
    pub fn target(&self) -> &Target {
        &self.target
    }
    pub fn bounds(&self) -> Option<Aabb> {
        self.bounds
    }
    pub fn budget(&self) -> Budget {
        self.budget
    }
    pub fn known(&self) -> &[KnownObstacle] {
        &self.known_list
    }
    /// The obstacles of the scene as it ended (with an adversary's committed obstacles).
    pub fn committed(&self) -> &[Obstacle] {
        &self.committed
    }
    pub fn touching(&self) -> Touching {
        self.touching
    }

    fn on_target(&self, x: P2) -> bool {
        match &self.target {
            Target::Point(_) => self.target2 == Some(x),
            Target::Wall { point, normal } => wall_side(x, point, normal) == 0.0,
        }
    }

    fn find_contact_at(&mut self, x: P2) -> Option<(usize, Feature)> {
        let b = Aabb::new(x, x);
        let mut near = std::mem::take(&mut self.scratch);
        self.set.near(&b, &mut near);
        let mut res = None;
        for &i in &near {
            let s = self.set.get(i);
            let (mut r, mut w) = (vec![], vec![]);
            rays_at(s, i, x, None, &mut r, &mut w);
            if !r.is_empty() {
                let f = feature_at(s, x);
                res = Some((i, f));
                break;
            }
        }
        self.scratch = near;
        res
    }

    fn reveal_solid(&mut self, si: usize) {
        if let Some(ob) = self.set.get(si).obstacle {
            if ob < self.known.len() && !self.known[ob] {
                self.known[ob] = true;
                self.reveals.push(Reveal { trace_index: self.trace.len() - 1, obstacle: ob });
                let s = self.set.get(si);
                self.known_list.push(KnownObstacle {
                    id: ob,
                    outline: s.verts.clone(),
                    is_segment: s.kind == SolidKind::Segment,
                });
            }
        }
    }

    fn ensure_known_len(&mut self) {
        let n = self.committed.len();
        if self.known.len() < n {
            self.known.resize(n, false);
        }
    }

    /// Record a piece of motion.
    fn walk_to(&mut self, x: P2) {
        if x != self.pos {
            self.walked += self.pos.dist(x);
            self.pos = x;
            self.trace.push(x);
        }
    }

    fn remaining(&self) -> f64 {
        (self.budget.max_distance - self.walked).max(0.0)
    }

    fn start_motion(&mut self) -> Option<Stop> {
        if self.reached {
            return Some(Stop::Target);
        }
        if self.motions >= self.budget.max_motions || self.remaining() <= 0.0 {
            self.budget_hit = true;
            return Some(Stop::Budget);
        }
        self.motions += 1;
        None
    }

    /// First block on p→q among all solids (squeeze entry; sealed pinches and shared edges).
    fn first_block(&mut self, p: P2, q: P2, prev: Option<P2>) -> Option<Block> {
        if p == q {
            return None;
        }
        let len = p.dist(q);
        let mut near = std::mem::take(&mut self.scratch);
        let mut best: Option<Block> = None;
        // Incremental chunks of doubling length: a block found in a chunk is the first one.
        let mut t0 = 0.0f64;
        let mut step = (self.set.chunk / len).max(1.0 / 1048576.0);
        loop {
            let t1 = (t0 + step).min(1.0);
            let a = p.lerp(q, t0);
            let b = p.lerp(q, t1);
            let mut bb = Aabb::of_points(&[a, b]);
            let pad = 1e-9 * a.mag().max(b.mag());
            bb.min = bb.min.sub(p2(pad, pad));
            bb.max = bb.max.add(p2(pad, pad));
            self.set.near(&bb, &mut near);
            for &i in &near {
                let seg_side = match self.contact {
                    Some((ci, Feature::Edge(e))) if ci == i && e < 2 && self.set.get(i).kind == SolidKind::Segment => {
                        Some(if e == 0 { -1 } else { 1 })
                    }
                    _ => None,
                };
                if let Some(bl) = first_entry(self.set.get(i), p, q, i, seg_side) {
                    if best.map_or(true, |c| bl.t < c.t) {
                        best = Some(bl);
                    }
                }
            }
            if self.touching == Touching::Sealed {
                if let Some(bl) = self.sealed_block(p, q, prev, &near) {
                    if best.map_or(true, |c| bl.t < c.t) {
                        best = Some(bl);
                    }
                }
            }
            if best.map_or(false, |b| b.t <= t1) || t1 >= 1.0 {
                break;
            }
            t0 = t1;
            step *= 2.0;
        }
        self.scratch = near;
        best
    }

    /// Sealed-mode blocks: at each touching point on p→q (vertices of nearby solids on the
    /// motion, and p itself), the motion must keep one side free.
    fn sealed_block(&self, p: P2, q: P2, prev: Option<P2>, near: &[usize]) -> Option<Block> {
        let mut points: Vec<(f64, P2, usize, Feature)> = vec![];
        for &i in near {
            let s = self.set.get(i);
            for (k, &v) in s.verts.iter().enumerate() {
                if v != q && on_segment(p, q, v) {
                    points.push((crate::geom::project_param(p, q, v), v, i, Feature::Vertex(k)));
                }
            }
        }
        points.push((0.0, p, usize::MAX, Feature::Vertex(0)));
        points.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        for &(t, x, si, f) in &points {
            let (mut rays, mut wedges) = (vec![], vec![]);
            for &i in near {
                let hint = if x == p { self.contact.filter(|c| c.0 == i).map(|c| c.1) } else { None };
                rays_at(self.set.get(i), i, x, hint, &mut rays, &mut wedges);
            }
            if rays.is_empty() {
                continue;
            }
            let back = if x == p { prev } else { Some(p) };
            let blocked = match back {
                Some(bk) => material_in_arc(x, q, bk, &rays, &wedges) && material_in_arc(x, bk, q, &rays, &wedges),
                None => {
                    // No history: blocked when running along a shared edge.
                    let same = |u: P2| orient_i(x, q, u) == 0 && same_direction(x, q, u);
                    wedges.iter().any(|w| same(w.r1)) && wedges.iter().any(|w| same(w.r2))
                }
            };
            if blocked {
                let (solid, feature) = if si == usize::MAX {
                    self.contact.unwrap_or((near.first().copied().unwrap_or(0), Feature::Vertex(0)))
                } else {
                    (si, f)
                };
                return Some(Block { t, solid, feature, exact: Some(x) });
            }
        }
        None
    }

    /// Target on p→q: parameter of the first point of the target.
    fn target_param(&self, p: P2, q: P2) -> Option<(f64, P2)> {
        match &self.target {
            Target::Point(_) => {
                let t = self.target2.unwrap();
                if on_segment(p, q, t) {
                    Some((crate::geom::project_param(p, q, t), t))
                } else {
                    None
                }
            }
            Target::Wall { point, normal } => {
                let sp = wall_side(p, point, normal);
                let sq = wall_side(q, point, normal);
                if sp == 0.0 {
                    Some((0.0, p))
                } else if sq == 0.0 || sp.signum() != sq.signum() {
                    let t = sp / (sp - sq);
                    let x = if sq == 0.0 { q } else { p.lerp(q, t) };
                    // Snap axis-parallel walls exactly onto the wall.
                    let x = snap_to_wall(x, point, normal);
                    Some((t, x))
                } else {
                    None
                }
            }
        }
    }

    /// Move straight towards q: stops at the first contact, at the target, or at q.
    pub fn move_to(&mut self, q: P2) -> Stop {
        if let Some(s) = self.start_motion() {
            return s;
        }
        if !q.is_finite() {
            return Stop::Arrived;
        }
        let p = self.pos;
        self.marks.clear();
        if let Some(adv) = self.adversary.as_mut() {
            adv.before_motion(p, q, &mut self.set, &mut self.committed);
            self.ensure_known_len();
        }
        // Budget: truncate the motion.
        let len = p.dist(q);
        let rem = self.remaining();
        let (q_eff, truncated) = if len > rem { (p.lerp(q, rem / len), true) } else { (q, false) };
        let prev = self.prev_point();
        let block = self.first_block(p, q_eff, prev);
        let tgt = self.target_param(p, q_eff);
        if let Some((tt, tx)) = tgt {
            if block.map_or(true, |b| tt <= b.t) {
                self.walk_to(tx);
                self.reached = true;
                self.contact = None;
                self.after_motion();
                return Stop::Target;
            }
        }
        match block {
            Some(b) => {
                let x = match b.exact {
                    Some(x) => x,
                    None => self.pull_back(p, q_eff, b),
                };
                self.walk_to(x);
                self.contacts += 1;
                self.contact_at.push(self.trace.len() - 1);
                self.contact = Some((b.solid, b.feature));
                self.reveal_solid(b.solid);
                self.after_motion();
                Stop::Contact(self.touch())
            }
            None => {
                self.walk_to(q_eff);
                self.contact = self.find_contact_at(q_eff);
                self.after_motion();
                if truncated {
                    self.budget_hit = true;
                    Stop::Budget
                } else {
                    Stop::Arrived
                }
            }
        }
    }

    fn prev_point(&self) -> Option<P2> {
        self.trace.iter().rev().find(|&&t| t != self.pos).copied()
    }

    /// The contact point of a transversal crossing, pulled back towards p until the exact
    /// predicate confirms it is not inside (segment: strictly on p's side).
    fn pull_back(&self, p: P2, q: P2, b: Block) -> P2 {
        let s = self.set.get(b.solid);
        let ok = |x: P2| -> bool {
            match s.kind {
                SolidKind::Segment => {
                    let sp = orient_i(s.verts[0], s.verts[1], p);
                    orient_i(s.verts[0], s.verts[1], x) == sp
                }
                _ => {
                    if let Feature::Edge(k) = b.feature {
                        orient_i(s.v(k), s.v(k + 1), x) <= 0
                    } else {
                        !s.contains_strictly(x)
                    }
                }
            }
        };
        let x = p.lerp(q, b.t);
        if ok(x) {
            return x;
        }
        let (mut lo, mut hi) = (0.0f64, b.t);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid == lo || mid == hi {
                break;
            }
            if ok(p.lerp(q, mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        p.lerp(q, lo)
    }

    /// What the robot feels where it stands (if touching).
    pub fn touch(&self) -> Touch {
        let (si, f) = match self.contact {
            Some(c) => c,
            None => {
                return Touch { point: self.pos, tangent: p2(0.0, 0.0), at_corner: false, obstacle: None, wall: false }
            }
        };
        let s = self.set.get(si);
        let (tangent, at_corner) = match (s.kind, f) {
            (SolidKind::Segment, Feature::Edge(e)) => {
                let (a, b) = if e != 1 { (s.verts[0], s.verts[1]) } else { (s.verts[1], s.verts[0]) };
                (b.sub(a).unit(), false)
            }
            (SolidKind::Segment, Feature::Vertex(k)) => (s.verts[1 - k.min(1)].sub(s.verts[k.min(1)]).unit(), true),
            (_, Feature::Edge(k)) => (s.v(k + 1).sub(s.v(k)).unit(), false),
            (_, Feature::Vertex(k)) => {
                let turn = orient_i(s.prev(k), s.v(k), s.v(k + 1)) != 0;
                (s.v(k + 1).sub(s.v(k)).unit(), turn)
            }
        };
        let obstacle = if self.sensor == SensorKind::Vision {
            s.obstacle.map(|id| KnownObstacle { id, outline: s.verts.clone(), is_segment: s.kind == SolidKind::Segment })
        } else {
            None
        };
        Touch { point: self.pos, tangent, at_corner, obstacle, wall: s.kind == SolidKind::Outside }
    }

    pub fn in_contact(&self) -> bool {
        self.contact.is_some()
    }

    /// Does the direction towards q run into the boundary the robot is touching, locally (what
    /// a tactile robot feels of the surface under it)? Other obstacles are not considered.
    pub fn into_touched(&self, q: P2) -> bool {
        let (ci, cf) = match self.contact {
            Some(c) => c,
            None => return false,
        };
        let x = self.pos;
        if q == x {
            return false;
        }
        let (mut rays, mut wedges) = (vec![], vec![]);
        rays_at(self.set.get(ci), ci, x, Some(cf), &mut rays, &mut wedges);
        let s = self.set.get(ci);
        if s.kind == SolidKind::Segment {
            // Into a zero-width wall: crossing its line from the robot's side.
            let (a, b) = (s.verts[0], s.verts[1]);
            let mut sx = orient_i(a, b, x);
            if sx == 0 {
                if let Feature::Edge(e) = cf {
                    if e < 2 {
                        sx = if e == 0 { -1 } else { 1 };
                    }
                }
            }
            let sq = orient_i(a, b, q);
            return sx != 0 && sq != sx && !(x == a || x == b);
        }
        wedges.iter().any(|w| in_open_arc(x, w.r1, w.r2, q))
    }

    /// Can the robot start moving towards q from where it stands? A local test (what a
    /// tactile robot feels at its contact): blocked only if the motion is blocked within a
    /// relative 1e-9 of its start. Costs no distance and no motion.
    pub fn free_toward(&mut self, q: P2) -> bool {
        let p = self.pos;
        if p == q {
            return true;
        }
        let prev = self.prev_point();
        let len = p.dist(q);
        match self.first_block(p, q, prev) {
            None => true,
            Some(b) => b.t * len > 1e-9 * p.mag(),
        }
    }

    /// The solids that a follow motion goes round: the touched one (squeeze), or every solid
    /// (sealed: touching obstacles are one solid).
    fn follow_rays(&self, x: P2, rays: &mut Vec<Ray>, wedges: &mut Vec<Wedge>, near: &mut Vec<usize>) {
        rays.clear();
        wedges.clear();
        let (ci, cf) = self.contact.unwrap();
        match self.touching {
            Touching::Squeeze => {
                let hint = if x == self.pos { Some(cf) } else { None };
                rays_at(self.set.get(ci), ci, x, hint, rays, wedges);
            }
            Touching::Sealed => {
                self.set.near(&Aabb::new(x, x), near);
                // A rounded contact point may lie a hair outside its solid's box.
                if !near.contains(&ci) {
                    near.push(ci);
                }
                for &i in near.iter() {
                    let hint = if x == self.pos && i == ci { Some(cf) } else { None };
                    rays_at(self.set.get(i), i, x, hint, rays, wedges);
                }
            }
        }
    }

    /// Choose the heading at x. The robot stands in one free sector around x, the one it came
    /// into from `back`; the sector is bounded clockwise by a ray with solid on its right and
    /// counter-clockwise by a ray with solid on its left. Following with the solid on the left
    /// walks along the counter-clockwise bound, on the right along the clockwise bound. If the
    /// robot came along a boundary ray (back lies on it), the solid side of that ray says on
    /// which side of it the sector lies, and the ray itself may be the bound (the robot turns
    /// back). Otherwise rotate from back through free space to the first bound.
    fn choose_heading(x: P2, back: P2, side: Side, rays: &[Ray]) -> Option<Ray> {
        let along_back = |r: &Ray| orient_i(x, back, r.to) == 0 && same_direction(x, back, r.to);
        let back_rays: Vec<&Ray> = rays.iter().filter(|r| along_back(r)).collect();
        let back_solid_left = back_rays.iter().any(|r| r.solid_left);
        let back_solid_right = back_rays.iter().any(|r| r.solid_right);
        if back_solid_left != back_solid_right {
            // Solid on the left of the back ray: the sector is clockwise of it, so the back
            // ray is the sector's counter-clockwise bound (and vice versa).
            let bound_here = match side {
                Side::Left => back_solid_left,
                Side::Right => back_solid_right,
            };
            if bound_here {
                return back_rays
                    .iter()
                    .find(|r| match side {
                        Side::Left => r.solid_left,
                        Side::Right => r.solid_right,
                    })
                    .map(|r| **r);
            }
        }
        let mut best: Option<Ray> = None;
        for r in rays {
            let ok = match side {
                Side::Left => r.solid_left,
                Side::Right => r.solid_right,
            };
            if !ok {
                continue;
            }
            best = match best {
                None => Some(*r),
                Some(b) => {
                    // Left: smallest ccw angle from back; Right: smallest cw angle, i.e. the
                    // largest ccw angle (a ray equal to back counts as a full turn either way).
                    let c = cmp_from(x, back, r.to, b.to);
                    let better = match side {
                        Side::Left => c == Ordering::Less,
                        Side::Right => {
                            let rb = orient_i(x, back, r.to) == 0 && same_direction(x, back, r.to);
                            let bb = orient_i(x, back, b.to) == 0 && same_direction(x, back, b.to);
                            if rb != bb {
                                bb // the one equal to back is a full turn: worse
                            } else {
                                c == Ordering::Greater
                            }
                        }
                    };
                    if better {
                        Some(*r)
                    } else {
                        Some(b)
                    }
                }
            };
        }
        best
    }

    /// Follow the boundary of the obstacle in contact until a condition is met.
    pub fn follow(&mut self, side: Side, until: &[Until]) -> Stop {
        if let Some(s) = self.start_motion() {
            return s;
        }
        if self.contact.is_none() {
            self.motions -= 1;
            return Stop::NotInContact;
        }
        let start = self.pos;
        let mut dist = 0.0f64;
        let mut rays = vec![];
        let mut wedges = vec![];
        let mut near = vec![];
        let tol = |p: P2| 1e-9 * p.mag();
        let mut back = match self.prev_point() {
            Some(b) => b,
            None => {
                self.follow_rays(self.pos, &mut rays, &mut wedges, &mut near);
                // No history: rotate from a ray whose free side faces the way we turn.
                match rays.iter().find(|r| match side {
                    Side::Left => r.solid_right && !r.solid_left,
                    Side::Right => r.solid_left && !r.solid_right,
                }) {
                    Some(r) => r.to,
                    None => match rays.first() {
                        Some(r) => r.to,
                        None => return Stop::NotInContact,
                    },
                }
            }
        };
        let mut heading_dir: Option<P2> = None;
        let mut pieces = 0u64;
        loop {
            pieces += 1;
            if pieces > 10_000_000 {
                self.budget_hit = true;
                return Stop::Budget;
            }
            let x = self.pos;
            self.follow_rays(x, &mut rays, &mut wedges, &mut near);
            let ray = match Self::choose_heading(x, back, side, &rays) {
                Some(r) => r,
                None => return Stop::NotInContact,
            };
            // Returns to a vertex: a loop only if the robot would leave the same way.
            for (i, u) in until.iter().enumerate() {
                let pt = match u {
                    Until::Point(pt) => *pt,
                    Until::FullLoop => start,
                    _ => continue,
                };
                if x.dist(pt) > tol(pt) {
                    continue;
                }
                let same_dir = |m: &(P2, P2)| orient_i(x, m.1, ray.to) == 0 && same_direction(x, m.1, ray.to);
                let any_mark = self.marks.iter().any(|m| m.0.dist(pt) <= tol(pt));
                let same = self.marks.iter().any(|m| m.0.dist(pt) <= tol(pt) && same_dir(m));
                let arrived = pieces > 1 && !(matches!(u, Until::FullLoop) && dist == 0.0);
                if arrived && (!any_mark || same) {
                    self.settle_contact_at(x);
                    self.after_motion();
                    return Stop::Met(i, *u);
                }
                if !same {
                    self.marks.push((pt, ray.to));
                }
            }
            // Vertex conditions at x (not at the very start).
            if pieces > 1 {
                let turned = match heading_dir {
                    Some(h) => !(orient_i(x, x.add(h), ray.to) == 0 && h.dot(ray.to.sub(x)) > 0.0),
                    None => false,
                };
                for (i, u) in until.iter().enumerate() {
                    let met = match u {
                        Until::Corner => turned,
                        Until::Opens(h) => {
                            let d = match h {
                                Heading::Toward(t) => *t,
                                Heading::Dir(v) => x.add(*v),
                            };
                            d != x && !wedges.iter().any(|w| in_open_arc(x, w.r1, w.r2, d)) && {
                                // Not straight back into the followed boundary along a ray.
                                true
                            }
                        }
                        _ => false,
                    };
                    if met {
                        self.settle_contact_at(x);
                        self.after_motion();
                        return Stop::Met(i, *u);
                    }
                }
            }
            // Walk from x towards ray.to, stopping at the first event on the piece.
            let mut z = ray.to;
            let mut z_feature: Option<(usize, Feature)> = None;
            if self.touching == Touching::Sealed {
                let bb = Aabb::of_points(&[x, z]);
                self.set.near(&bb, &mut near);
                let mut best_t = 1.0;
                for &i in near.iter() {
                    let s = self.set.get(i);
                    for (k, &v) in s.verts.iter().enumerate() {
                        // On the edge (exactly, on the edge's own line: x may be rounded),
                        // strictly ahead of x.
                        let ahead = || {
                            crate::geom::project_param(ray.from, ray.to, v)
                                > crate::geom::project_param(ray.from, ray.to, x)
                        };
                        if v != x && on_segment(ray.from, ray.to, v) && ahead() {
                            let t = crate::geom::project_param(x, ray.to, v);
                            if t < best_t {
                                best_t = t;
                                z = v;
                                z_feature = Some((i, Feature::Vertex(k)));
                            }
                        }
                    }
                }
            }
            let plen = x.dist(z);
            // Continuous conditions on the piece x→z: the smallest parameter wins.
            let mut stop_t = f64::INFINITY;
            let mut stop_what: Option<(usize, Until)> = None;
            let mut tgt_hit: Option<(f64, P2)> = None;
            if let Some((tt, tx)) = self.target_param(x, z) {
                if tt > 0.0 || pieces == 1 {
                    tgt_hit = Some((tt, tx));
                    stop_t = tt;
                }
            }
            for (i, u) in until.iter().enumerate() {
                let t = match *u {
                    Until::X(v) => cross_param(x.x - v, z.x - v),
                    Until::Y(v) => cross_param(x.y - v, z.y - v),
                    Until::Line(a, b) => {
                        let sx = orient_i(a, b, x);
                        let sz = orient_i(a, b, z);
                        if sx != 0 && (sz == 0 || sz != sx) {
                            let t = crate::geom::line_param(x, z, a, b);
                            if t.is_finite() { Some(t.clamp(0.0, 1.0)) } else { Some(1.0) }
                        } else {
                            None
                        }
                    }
                    // A point at the piece's end is judged at the top of the next piece.
                    Until::Point(pt) => point_param(x, z, pt, tol(pt))
                        .filter(|_| self.same_side_of_wall(x, z, pt, side) && z.dist(pt) > tol(pt)),
                    Until::FullLoop => {
                        if dist > 0.0 || pieces > 1 {
                            point_param(x, z, start, tol(start))
                                .filter(|_| self.same_side_of_wall(x, z, start, side) && z.dist(start) > tol(start))
                        } else {
                            None
                        }
                    }
                    Until::Distance(d) => {
                        let left = d - dist;
                        if left <= plen {
                            Some(if plen > 0.0 { (left / plen).max(0.0) } else { 0.0 })
                        } else {
                            None
                        }
                    }
                    _ => None,
                };
                if let Some(t) = t {
                    // Conditions are met strictly after the start of the follow.
                    // The first piece's conditions must be met away from the start point (the
                    // start may be a rounded point a hair off a line or a coordinate).
                    let away = pieces > 1 || t * plen > 1e-9 * x.mag();
                    // A return to a point wins over any other condition met within the
                    // tolerance of it (a hit point is also on the line it was hit from).
                    let is_return = matches!(u, Until::Point(_) | Until::FullLoop);
                    let close = stop_t.is_finite() && (t - stop_t).abs() * plen <= 1e-9 * x.mag().max(z.mag());
                    let cur_return = stop_what.map_or(false, |(_, w)| matches!(w, Until::Point(_) | Until::FullLoop));
                    let better = if close && is_return != cur_return { is_return } else { t < stop_t };
                    if away && (t > 0.0 || (pieces > 1 && !is_return)) && better {
                        stop_t = t;
                        stop_what = Some((i, *u));
                        tgt_hit = tgt_hit.filter(|h| h.0 <= t);
                    }
                }
            }
            if let Some((tt, tx)) = tgt_hit {
                if tt <= stop_t {
                    let tx = if tt >= 1.0 { z } else { tx };
                    if self.budget_cut(x, tx, &mut dist, side) {
                        return Stop::Budget;
                    }
                    self.walk_to(tx);
                    self.reached = true;
                    self.after_motion();
                    return Stop::Target;
                }
            }
            if let Some((i, u)) = stop_what {
                let y = if stop_t >= 1.0 {
                    z
                } else if let Until::Point(pt) = u {
                    if pt.dist(x.lerp(z, stop_t)) <= tol(pt) && self.point_on_boundary_ok(pt) { pt } else { x.lerp(z, stop_t) }
                } else if let Until::FullLoop = u {
                    start
                } else {
                    match u {
                        // On an axis-parallel piece the crossing is exact: the piece's own
                        // coordinate and the condition's (no interpolation, so a later motion
                        // along that line does not start a hair off it).
                        Until::Y(v) if x.x == z.x => p2(x.x, v),
                        Until::X(v) if x.y == z.y => p2(v, x.y),
                        _ => self.nudge_on_piece(x, z, stop_t, side),
                    }
                };
                if self.budget_cut(x, y, &mut dist, side) {
                    return Stop::Budget;
                }
                self.walk_to(y);
                self.update_follow_contact(x, y, z, z_feature, side, ray.solid);
                self.after_motion();
                return Stop::Met(i, u);
            }
            if self.budget_cut(x, z, &mut dist, side) {
                return Stop::Budget;
            }
            self.walk_to(z);
            dist += plen;
            self.update_follow_contact(x, z, z, z_feature, side, ray.solid);
            heading_dir = Some(z.sub(x));
            back = x;
        }
    }

    /// Following a zero-width wall, the robot walks exactly on its line on both of its sides;
    /// a point a hair to one side matches only while the robot is on that side.
    fn same_side_of_wall(&self, x: P2, z: P2, pt: P2, side: Side) -> bool {
        let (ci, _) = match self.contact {
            Some(c) => c,
            None => return true,
        };
        let s = self.set.get(ci);
        if s.kind != SolidKind::Segment {
            return true;
        }
        let (a, b) = (s.verts[0], s.verts[1]);
        let ps = orient_i(a, b, pt);
        if ps == 0 || orient_i(a, b, x) != 0 || orient_i(a, b, z) != 0 {
            return true;
        }
        let along = z.sub(x).dot(b.sub(a)) > 0.0;
        // Obstacle on the left while walking a→b: the robot is on the right of a→b (-1).
        let robot_side = match (side, along) {
            (Side::Left, true) | (Side::Right, false) => -1,
            _ => 1,
        };
        ps == robot_side
    }

    fn point_on_boundary_ok(&self, pt: P2) -> bool {
        match self.contact {
            Some((i, _)) => !self.set.get(i).contains_strictly(pt),
            None => true,
        }
    }

    /// Stop partway when the distance budget runs out on this piece.
    fn budget_cut(&mut self, x: P2, y: P2, dist: &mut f64, side: Side) -> bool {
        let rem = self.remaining();
        let l = x.dist(y);
        if l > rem {
            let yb = if l > 0.0 { self.nudge_on_piece(x, y, rem / l, side) } else { x };
            *dist += x.dist(yb);
            self.walk_to(yb);
            self.budget_hit = true;
            return true;
        }
        false
    }

    /// A rounded point on the boundary piece x→z (which runs along the followed boundary). If
    /// rounding put it strictly inside the followed solid, move it by a few units in the last
    /// place to the nearest float point that is not inside (exact test): along the piece would
    /// not help, every point of it is as close to the boundary.
    fn nudge_on_piece(&self, x: P2, z: P2, t: f64, side: Side) -> P2 {
        let y = x.lerp(z, t);
        let solid = match self.contact {
            Some((i, _)) => self.set.get(i),
            None => return y,
        };
        // For a zero-width wall: the robot must stay on the side it walks on.
        let wall_side = if solid.kind == SolidKind::Segment {
            let (a, b) = (solid.verts[0], solid.verts[1]);
            if orient_i(a, b, x) == 0 && orient_i(a, b, z) == 0 {
                let along = z.sub(x).dot(b.sub(a)) > 0.0;
                Some(match (side, along) {
                    (Side::Left, true) | (Side::Right, false) => -1,
                    _ => 1,
                })
            } else {
                None
            }
        } else {
            None
        };
        let bad = |c: P2| -> bool {
            match wall_side {
                Some(ws) => {
                    let o = orient_i(solid.verts[0], solid.verts[1], c);
                    o != 0 && o != ws
                }
                None => solid.contains_strictly(c),
            }
        };
        if !bad(y) {
            return y;
        }
        for k in [1i64, 2, 4, 8, 16, 64, 256, 1024] {
            let mut best: Option<(f64, P2)> = None;
            for dx in [-k, 0, k] {
                for dy in [-k, 0, k] {
                    let c = p2(ulp_step(y.x, dx), ulp_step(y.y, dy));
                    if !bad(c) {
                        let d = c.dist_2(y);
                        if best.map_or(true, |b| d < b.0) {
                            best = Some((d, c));
                        }
                    }
                }
            }
            if let Some((_, c)) = best {
                return c;
            }
        }
        x
    }

    /// After a follow piece: which solid and feature the robot is on now.
    fn update_follow_contact(
        &mut self,
        x: P2,
        y: P2,
        z: P2,
        z_feature: Option<(usize, Feature)>,
        side: Side,
        walked_on: usize,
    ) {
        // The piece ran along `walked_on`'s boundary: that is the solid in contact now.
        if let Some((ci, f)) = self.contact {
            if ci != walked_on {
                self.contact = Some((walked_on, f));
                self.reveal_solid(walked_on);
            }
        }
        let (ci0, _) = self.contact.unwrap();
        let s0 = self.set.get(ci0);
        if s0.kind == SolidKind::Segment && z_feature.is_none() {
            let (a, b) = (s0.verts[0], s0.verts[1]);
            if y != a && y != b {
                // Which side of the wall the robot walks on, from its direction of travel.
                let along = z.sub(x).dot(b.sub(a)) > 0.0;
                let e = match (side, along) {
                    (Side::Left, true) | (Side::Right, false) => 0,
                    _ => 1,
                };
                self.contact = Some((ci0, Feature::Edge(e)));
                return;
            }
        }
        if y == z {
            if let Some(f) = z_feature {
                self.contact = Some(f);
                self.reveal_solid(f.0);
                return;
            }
        }
        let (ci, _) = self.contact.unwrap();
        let s = self.set.get(ci);
        let f = feature_at(s, y);
        self.contact = Some((ci, f));
    }

    fn settle_contact_at(&mut self, x: P2) {
        if let Some((ci, _)) = self.contact {
            let f = feature_at(self.set.get(ci), x);
            self.contact = Some((ci, f));
        }
    }

    /// Vision: reveal every obstacle of which some probe point (a vertex or an edge midpoint)
    /// is in the robot's line of sight from where it stands. Returns the obstacles visible now.
    pub fn look(&mut self) -> Vec<KnownObstacle> {
        self.look_impl(true)
    }

    /// Candidates are visited nearest first; the search stops at the *horizon*: once convex
    /// obstacles nearer than the next candidate cover every direction (open angular intervals,
    /// so a seam where two obstacles touch never counts as covered), nothing farther can be
    /// seen. `all`: test known obstacles too (for the returned list); otherwise only unknown
    /// ones are tested (the automatic look after each motion only reveals).
    fn look_impl(&mut self, all: bool) -> Vec<KnownObstacle> {
        if self.sensor != SensorKind::Vision {
            return vec![];
        }
        let visible = self.visible_solids(all, true);
        if LOOK_CHECK.load(AtomicOrdering::Relaxed) {
            let mut a = visible.clone();
            let mut b = self.visible_solids(all, false);
            a.sort_unstable();
            b.sort_unstable();
            LOOK_CHECKS.fetch_add(1, AtomicOrdering::Relaxed);
            if a != b {
                LOOK_MISMATCHES.fetch_add(1, AtomicOrdering::Relaxed);
                eprintln!("look mismatch at {:?} (all = {all}): new {a:?}, reference {b:?}", self.pos);
            }
        }
        let mut out = vec![];
        for i in visible {
            self.reveal_solid(i);
            let s = self.set.get(i);
            if let Some(id) = s.obstacle {
                out.push(KnownObstacle { id, outline: s.verts.clone(), is_segment: s.kind == SolidKind::Segment });
            }
        }
        out
    }

    /// The solids visible from the robot (unknown ones only unless `all`), without revealing.
    /// Candidates nearest first up to the horizon; with `prune`, a candidate is skipped
    /// without ray casts when every probe point of it lies in a direction hidden by occluder
    /// pieces nearer than the candidate (see [`crate::occlude`]): a tall obstacle hides the
    /// directions towards its near part long before its far end is reached.
    /// With `prune` the walk is best-first over the solids' tree and skips hidden subtrees whole
    /// (`visible_solids_pruned`). `prune = false` is the former implementation (R-tree order,
    /// horizon only, ray casts for every candidate before it), kept as the reference of the
    /// differential test (see [`LOOK_CHECK`]).
    fn visible_solids(&mut self, all: bool, prune: bool) -> Vec<usize> {
        if prune {
            return self.visible_solids_pruned(all);
        }
        let x = self.pos;
        let r = self.vision_range;
        let order: Vec<(usize, f64)> = self
            .set
            .tree
            .nearest_neighbor_iter_with_distance_2(&x.to_array())
            .map(|(e, d2)| (e.idx, d2.sqrt()))
            .take_while(|&(_, d)| d <= r)
            .collect();
        let mut horizon = Horizon::default();
        let mut visible = vec![];
        for (i, dmin) in order {
            if horizon.reached(dmin) {
                break;
            }
            let s = self.set.get(i);
            horizon.add(x, s);
            let known = s.obstacle.map_or(true, |o| o < self.known.len() && self.known[o]);
            if known && !all {
                continue;
            }
            if self.sees(x, i, r) {
                visible.push(i);
            }
        }
        visible
    }

    /// The pruned [`World::visible_solids`]: a best-first walk of the solids' tree by box
    /// distance (a node's box is never farther than what it holds, so solids come nearest
    /// first as from the R-tree), with the same horizon, occluders and per-candidate test, and
    /// a whole subtree skipped when every direction towards its box is hidden by the occluder
    /// pieces activated so far (all nearer than the box). A skipped solid never becomes an
    /// occluder or part of the horizon: that only prunes less.
    fn visible_solids_pruned(&mut self, all: bool) -> Vec<usize> {
        use crate::bvh::box_d2;
        use std::collections::BinaryHeap;
        self.set.ensure_bvh();
        let x = self.pos;
        let r = self.vision_range;
        let mut horizon = Horizon::default();
        let mut visible = vec![];
        let mut occ = crate::occlude::Occlusion::new(x);
        let mut heap: BinaryHeap<LookItem> = BinaryHeap::new();
        let bvh = self.set.bvh.take().expect("built");
        if !bvh.nodes.is_empty() {
            heap.push(LookItem { d2: bvh.box_d2(0, x), node: true, id: 0 });
        }
        // Solids pushed since the tree was built.
        for i in self.set.bvh_len..self.set.len() {
            if Some(i) != self.set.outside {
                let b = &self.set.get(i).aabb;
                heap.push(LookItem { d2: box_d2(b.min, b.max, x), node: false, id: i as u32 });
            }
        }
        while let Some(LookItem { d2, node, id }) = heap.pop() {
            let dmin = d2.sqrt();
            if !(dmin <= r) {
                break;
            }
            if node {
                // Everything in the box is at least dmin away: activate the pieces nearer.
                occ.advance(dmin);
                let bn = &bvh.nodes[id as usize];
                if d2 > 0.0 && occ.hides_box(bn.min, bn.max) {
                    continue;
                }
                if bn.leaf {
                    for &it in &bvh.items[bn.a as usize..bn.b as usize] {
                        let i = bvh.ext[it as usize];
                        let b = &self.set.get(i as usize).aabb;
                        heap.push(LookItem { d2: box_d2(b.min, b.max, x), node: false, id: i });
                    }
                } else {
                    for ch in [bn.a, bn.b] {
                        heap.push(LookItem { d2: bvh.box_d2(ch as usize, x), node: true, id: ch });
                    }
                }
                continue;
            }
            let i = id as usize;
            if horizon.reached(dmin) {
                break;
            }
            occ.advance(dmin);
            let s = self.set.get(i);
            if horizon.add(x, s) {
                occ.add(s);
            }
            let known = s.obstacle.map_or(true, |o| o < self.known.len() && self.known[o]);
            if known && !all {
                continue;
            }
            if occ.hides(s, r) {
                continue;
            }
            if self.sees(x, i, r) {
                visible.push(i);
            }
        }
        self.set.bvh = Some(bvh);
        visible
    }

    /// Is some probe point of solid i in the line of sight from x (within range r)?
    fn sees(&mut self, x: P2, i: usize, r: f64) -> bool {
        let s = self.set.get(i);
        let mut probes: Vec<P2> = s.verts.clone();
        let n = s.verts.len();
        for k in 0..n {
            probes.push(s.v(k).lerp(s.v(k + 1), 0.5));
        }
        for y in probes {
            if y.dist(x) > r {
                continue;
            }
            if y == x {
                return true;
            }
            // Line of sight: nothing blocks x→y before i does (if i itself blocks first, the
            // blocking point of i is visible).
            let hold = self.touching;
            self.touching = Touching::Squeeze;
            let b = self.first_block(x, y, None);
            self.touching = hold;
            match b {
                None => return true,
                Some(b) if b.solid == i || b.t >= 1.0 => return true,
                _ => {}
            }
        }
        false
    }

    fn after_motion(&mut self) {
        if self.sensor == SensorKind::Vision {
            self.look_impl(false);
        }
    }
}

/// An entry of the pruned look's walk: a tree node (by box distance) or a solid (by the
/// distance of its box, as in the R-tree). Nearest first; ties by kind and id.
#[derive(PartialEq)]
struct LookItem {
    d2: f64,
    node: bool,
    id: u32,
}
impl Eq for LookItem {}
impl PartialOrd for LookItem {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for LookItem {
    fn cmp(&self, o: &Self) -> Ordering {
        o.d2.total_cmp(&self.d2).then(o.node.cmp(&self.node)).then(o.id.cmp(&self.id))
    }
}

/// The horizon of a look: once convex solids whose far side is nearer than the next candidate
/// cover every direction (open angular intervals, so a seam where two solids touch never
/// counts as covered), nothing farther can be seen.
struct Horizon {
    /// (farthest vertex distance, lo, hi) of convex solids not yet known to be nearer.
    covering: Vec<(f64, f64, f64)>,
    cover: Vec<(f64, f64)>,
    next_check: usize,
}

impl Default for Horizon {
    fn default() -> Self {
        Horizon { covering: vec![], cover: vec![], next_check: 8 }
    }
}

impl Horizon {
    /// Is everything at distance `dmin` or more hidden? (Checked when the number of recorded
    /// solids has doubled since the last check, so the cost stays linear.)
    fn reached(&mut self, dmin: f64) -> bool {
        if self.covering.len() + self.cover.len() < self.next_check {
            return false;
        }
        // Move covering solids whose far side is nearer than this candidate.
        self.covering.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
        while let Some(&(dmax, lo, hi)) = self.covering.last() {
            if dmax < dmin {
                self.cover.push((lo, hi));
                self.covering.pop();
            } else {
                break;
            }
        }
        if covers_circle(&mut self.cover) {
            return true;
        }
        self.next_check = (self.covering.len() + self.cover.len()) * 2;
        false
    }

    /// Record solid `s` seen from x; returns whether it is convex (it can hide what is behind it).
    fn add(&mut self, x: P2, s: &Solid) -> bool {
        let convex = match s.kind {
            SolidKind::Segment => true,
            SolidKind::Polygon => is_convex(&s.verts),
            SolidKind::Outside => false,
        };
        if convex {
            if let Some((lo, hi)) = angular_extent(x, &s.verts) {
                let dmax = s.verts.iter().map(|v| v.dist(x)).fold(0.0, f64::max);
                self.covering.push((dmax, lo, hi));
            }
        }
        convex
    }
}

fn is_convex(v: &[P2]) -> bool {
    let n = v.len();
    (0..n).all(|k| orient_i(v[k], v[(k + 1) % n], v[(k + 2) % n]) >= 0)
}

/// Open angular interval (radians, lo < hi, possibly beyond ±π) of a convex outline seen from
/// x, shrunk by a margin so that it is conservative. `None` if x is inside or too close.
fn angular_extent(x: P2, verts: &[P2]) -> Option<(f64, f64)> {
    let c = verts.iter().fold(p2(0.0, 0.0), |a, v| a.add(*v)).scale(1.0 / verts.len() as f64);
    let d = c.sub(x);
    if d.norm() == 0.0 {
        return None;
    }
    let base = d.y.atan2(d.x);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in verts {
        let w = v.sub(x);
        if w.norm() == 0.0 {
            continue;
        }
        let a = d.cross(w).atan2(d.dot(w));
        lo = lo.min(a);
        hi = hi.max(a);
    }
    let margin = 1e-9;
    if !(hi - lo > 2.0 * margin) || hi - lo >= std::f64::consts::PI - margin {
        // Degenerate, or x on the outline (a half-plane or more): do not use it for coverage.
        if !(hi - lo > 2.0 * margin) {
            return None;
        }
    }
    Some((base + lo + margin, base + hi - margin))
}

/// Do the open intervals cover the whole circle? Sorts and merges `cover` in place.
fn covers_circle(cover: &mut Vec<(f64, f64)>) -> bool {
    use std::f64::consts::TAU;
    if cover.is_empty() {
        return false;
    }
    let mut iv: Vec<(f64, f64)> = vec![];
    for &(lo, hi) in cover.iter() {
        let l = lo.rem_euclid(TAU);
        let h = l + (hi - lo);
        iv.push((l, h));
        iv.push((l - TAU, h - TAU));
    }
    iv.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    // Need coverage of [0, TAU] by open intervals: each point strictly inside some interval.
    let mut reach = f64::NEG_INFINITY;
    let mut covered_from: Option<f64> = None;
    for &(l, h) in &iv {
        if l < reach {
            reach = reach.max(h);
        } else {
            if reach > TAU && covered_from.map_or(false, |c| c < 0.0) {
                return true;
            }
            covered_from = Some(l);
            reach = h;
        }
        if covered_from.map_or(false, |c| c < 0.0) && reach > TAU {
            return true;
        }
    }
    false
}

fn feature_at(s: &Solid, x: P2) -> Feature {
    for (k, &v) in s.verts.iter().enumerate() {
        if v == x {
            return Feature::Vertex(k);
        }
    }
    match s.kind {
        // On the wall with no history: either side (edge 2 means "not known").
        SolidKind::Segment => Feature::Edge(2),
        _ => {
            for k in 0..s.n() {
                if on_segment(s.v(k), s.v(k + 1), x) {
                    return Feature::Edge(k);
                }
            }
            // A rounded point: the nearest edge.
            let mut best = (f64::INFINITY, 0);
            for k in 0..s.n() {
                let d = crate::geom::dist_point_segment(s.v(k), s.v(k + 1), x);
                if d < best.0 {
                    best = (d, k);
                }
            }
            Feature::Edge(best.1)
        }
    }
}

/// `v` moved by `k` units in the last place (towards +inf for k > 0).
fn ulp_step(v: f64, k: i64) -> f64 {
    let mut r = v;
    for _ in 0..k.unsigned_abs() {
        r = if k > 0 { r.next_up() } else { r.next_down() };
    }
    r
}

/// Parameter in [0, 1] where a quantity going from a to b reaches zero (not counting a == 0).
fn cross_param(a: f64, b: f64) -> Option<f64> {
    if a == 0.0 {
        return None;
    }
    if b == 0.0 {
        return Some(1.0);
    }
    if a.signum() != b.signum() {
        Some((a / (a - b)).clamp(0.0, 1.0))
    } else {
        None
    }
}

fn point_param(x: P2, z: P2, pt: P2, tol: f64) -> Option<f64> {
    if crate::geom::dist_point_segment(x, z, pt) <= tol {
        Some(crate::geom::project_param(x, z, pt).clamp(0.0, 1.0))
    } else {
        None
    }
}

/// Signed (unnormalised) side of x relative to a target wall.
pub fn wall_side(x: P2, point: &[f64], normal: &[f64]) -> f64 {
    (x.x - point[0]) * normal[0] + (x.y - point[1]) * normal[1]
}

fn snap_to_wall(x: P2, point: &[f64], normal: &[f64]) -> P2 {
    if normal[1] == 0.0 {
        p2(point[0], x.y)
    } else if normal[0] == 0.0 {
        p2(x.x, point[1])
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cmp_from_orders_counter_clockwise_from_base() {
        let x = p2(0., 0.);
        let base = p2(-1., 0.); // west
        let s = p2(0., -1.);
        let e = p2(1., 0.);
        let n = p2(0., 1.);
        assert_eq!(cmp_from(x, base, s, e), Ordering::Less);
        assert_eq!(cmp_from(x, base, e, n), Ordering::Less);
        assert_eq!(cmp_from(x, base, n, base), Ordering::Less); // base itself is a full turn
        assert_eq!(cmp_from(x, base, e, p2(2., 0.)), Ordering::Equal);
        // From north: west is π/2, south (the opposite) π, east 3π/2.
        assert_eq!(cmp_from(x, p2(0., 1.), p2(0., -1.), p2(1., 0.)), Ordering::Less);
        assert_eq!(cmp_from(x, p2(0., 1.), p2(-1., 0.), p2(0., -1.)), Ordering::Less);
    }

    #[test]
    fn wedge_contains_convex_reflex_and_straight() {
        // Convex corner (0,0) of the unit square: interior towards +x+y.
        assert!(wedge_contains(p2(0., 1.), p2(0., 0.), p2(1., 0.), p2(1., 1.)));
        assert!(!wedge_contains(p2(0., 1.), p2(0., 0.), p2(1., 0.), p2(1., 0.)));
        // Reflex corner: interior is 270 degrees.
        assert!(wedge_contains(p2(1., 0.), p2(0., 0.), p2(0., 1.), p2(-1., -1.)));
        assert!(!wedge_contains(p2(1., 0.), p2(0., 0.), p2(0., 1.), p2(1., 1.)));
    }
}
