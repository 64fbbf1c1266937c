//! The 3-D world (§7): the hidden obstacles (a [`SolidSet3`]), the robot's position, trace,
//! contacts, reveal events and budget, and the motions the 3-D strategies need:
//! - [`World3::move_to`]: straight motion, stopping at the first contact (exact contact point
//!   where `space3` says so), at the target, or at the goal;
//! - [`World3::slide`]: motion in the plane of the face being touched towards a goal, stopping
//!   where it leaves the face (at the face's edge), at a contact, at the target or the goal;
//! - [`World3::walk_edge`]: along an edge of the touched solid to its end (the corner);
//! - [`World3::follow_section`]: going round a prism's cross-section at fixed x (a yz-plane walk
//!   along the section outline), until a stop condition (a corner, a distance, a ray from a
//!   centre: the spiral's angle, a point, a full loop).
//! The doubling walk on a face (§7.2's tactile variant, Baeza-Yates et al.) is composed of
//! slides by [`crate::robot3::Robot3::doubling_walk`]: it needs no knowledge of the scene.
//!
//! Only the world reads the obstacles; a strategy holds a [`crate::robot3::Robot3`]. Every motion
//! counts towards the budget (distance and number of motions), so every run terminates and says
//! why.
//!
//! Vision (§1.1, in 3-D): after each motion (and at the start) an obstacle becomes known, whole,
//! when one of its probe points ([`crate::space3::Solid3::probes`]: a box's 26 corner, edge-centre
//! and face-centre points; a prism's section vertices and edge midpoints at both ends) is in the
//! line of sight: the segment to it enters no obstacle's interior (the exact box test). This is
//! *conservative-sound*: it can only reveal less than the paper's continuous vision (an obstacle
//! seen only through a gap that shows no probe point is revealed later), never more.
//!
//! Touching: `squeeze` only (§1.1: the robot walks along a face two solids share). A scene with
//! `"touching": "sealed"` is refused with one line (`Error::Unsupported`) rather than run under
//! squeeze, which could walk a seam the sealed optimum (optimum3) forbids. Why not built: issue 12
//! asks for touching cuboids under the paper's model only, no 3-D family or adversary writes a
//! sealed scene (sealed is the 2-D grid-map convention of MovingAI/GPPC), and the 3-D rule needs
//! its own definition (which shared faces, edges and corners block which motions) and tests.

pub mod slice;

use crate::geom::P2;
use crate::geom3::{p3, Param, P3};
use crate::motion::Budget;
use crate::scene::{Obstacle, Scene, Target};
use crate::sensor::SensorKind;
use crate::space3::{At, Block3, Entry3, Face, Shape3, SolidSet3};
use std::cmp::Ordering;

/// The robot's target in 3-D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target3 {
    Point(P3),
    /// The plane {x : (x − point)·normal = 0}.
    Wall { point: P3, normal: P3 },
}

/// Something that builds a 3-D scene while the robot moves (Theorem 7.1's cuboid adversary).
/// Asked before every straight piece of motion (from, to); it may commit obstacles the robot has
/// not sensed, pushing them to the set and to `committed`, and must never contradict what the
/// robot already knows.
pub trait Adversary3 {
    fn before_motion(&mut self, from: P3, to: P3, set: &mut SolidSet3, committed: &mut Vec<Obstacle>);
}

/// An obstacle as a vision robot knows it: the whole obstacle (a 3-D `box` or `prism`).
#[derive(Clone, Debug, PartialEq)]
pub struct KnownObstacle3 {
    /// Index of the obstacle in the scene (an opaque name).
    pub id: usize,
    pub obstacle: Obstacle,
}

/// What the robot feels where it touches a boundary.
#[derive(Clone, Debug, PartialEq)]
pub struct Touch3 {
    pub point: P3,
    /// Outward unit normal of the face touched (the face the motion was blocked by; on an edge
    /// or a corner, the first of `normals`).
    pub normal: P3,
    /// The outward normals of every face of the touched solid that holds the point (one on a
    /// face, two on an edge, three at a box corner).
    pub normals: Vec<P3>,
    /// The robot is on an edge or at a corner of the solid.
    pub on_edge: bool,
    /// The contact is with the room's walls.
    pub wall: bool,
    /// Under vision, the obstacle touched; `None` under tactile.
    pub obstacle: Option<KnownObstacle3>,
}

/// Why a 3-D motion stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Stop3 {
    /// The motion reached its goal.
    Arrived,
    /// The robot is at the target; the run is over.
    Target,
    /// Blocked; what the robot feels there.
    Contact(Touch3),
    /// `slide`: the robot reached the edge of the face it slid on (the motion would leave the
    /// face there, or its goal is on the face's edge).
    LeftFace(Touch3),
    /// `walk_edge`, `follow_section` with `Until3::Corner`: the robot is at a corner.
    Corner(Touch3),
    /// `follow_section`: a stop condition was met (its index and the condition).
    Met(usize, Until3),
    /// The distance or motion budget ran out.
    Budget,
    /// The motion needs a contact (a face, an edge, a prism's outline) that the robot does not
    /// have; nothing moved.
    NotInContact,
}

/// Stop conditions for [`World3::follow_section`] (in the yz-plane).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Until3 {
    /// A vertex of the section.
    Corner,
    /// This distance walked by the motion.
    Distance(f64),
    /// The walk reaches (within a relative 1e-9) this yz point.
    Point(P2),
    /// The walk crosses the ray from `center` in direction `dir` (yz): the spiral's angle.
    Ray { center: P2, dir: P2 },
    /// Back where the motion started.
    FullLoop,
}

/// A reveal event: obstacle `obstacle` became known when the trace had `trace_index + 1` points.
pub use crate::world::Reveal;

pub struct World3 {
    set: SolidSet3,
    sensor: SensorKind,
    target: Target3,
    pos: P3,
    trace: Vec<P3>,
    walked: f64,
    contacts: u64,
    contact_at: Vec<usize>,
    motions: u64,
    budget: Budget,
    reached: bool,
    budget_hit: bool,
    /// The solid touched (`None`: the room's walls) and the face the contact was made on.
    contact: Option<(Option<usize>, Face)>,
    known: Vec<bool>,
    known_list: Vec<KnownObstacle3>,
    reveals: Vec<Reveal>,
    adversary: Option<Box<dyn Adversary3>>,
    committed: Vec<Obstacle>,
    record: serde_json::Map<String, serde_json::Value>,
    faces: Vec<Face>,
}

impl World3 {
    pub fn new(scene: &Scene, sensor: SensorKind, budget: Budget) -> crate::Result<World3> {
        if scene.dim != 3 {
            return Err(crate::Error::Unsupported("the 3-D world runs 3-D scenes only".into()));
        }
        if scene.touching == crate::scene::Touching::Sealed {
            // Refused, not squeezed: a squeezing robot could pass a seam the sealed optimum forbids
            // (walked < d(S)). Neither issue 12 nor the 3-D families need sealed: see the module doc.
            return Err(crate::Error::Unsupported(
                "touching: the 3-D world implements \"squeeze\" only (§1.1's model); this scene says \"sealed\"".into(),
            ));
        }
        let target = match &scene.target {
            Target::Point(t) => Target3::Point(P3::from_slice(t)),
            Target::Wall { point, normal } => Target3::Wall { point: P3::from_slice(point), normal: P3::from_slice(normal) },
        };
        let start = P3::from_slice(&scene.start);
        let mut w = World3 {
            set: SolidSet3::from_scene(scene),
            sensor,
            target,
            pos: start,
            trace: vec![start],
            walked: 0.0,
            contacts: 0,
            contact_at: vec![],
            motions: 0,
            budget,
            reached: false,
            budget_hit: false,
            contact: None,
            known: vec![false; scene.obstacles.len()],
            known_list: vec![],
            reveals: vec![],
            adversary: None,
            committed: scene.obstacles.clone(),
            record: Default::default(),
            faces: vec![],
        };
        w.reached = w.on_target(start);
        w.contact = w.find_contact_at(start);
        if sensor == SensorKind::Vision {
            w.look();
        }
        Ok(w)
    }

    pub fn with_adversary(mut self, a: Box<dyn Adversary3>) -> World3 {
        self.adversary = Some(a);
        self
    }

    // ----- state -----
    pub fn position(&self) -> P3 {
        self.pos
    }
    pub fn target(&self) -> Target3 {
        self.target
    }
    pub fn bounds(&self) -> Option<crate::geom3::Aabb3> {
        self.set.bounds
    }
    pub fn sensor(&self) -> SensorKind {
        self.sensor
    }
    pub fn walked(&self) -> f64 {
        self.walked
    }
    pub fn contacts(&self) -> u64 {
        self.contacts
    }
    pub fn contact_indices(&self) -> &[usize] {
        &self.contact_at
    }
    pub fn motions(&self) -> u64 {
        self.motions
    }
    pub fn budget(&self) -> Budget {
        self.budget
    }
    pub fn reached(&self) -> bool {
        self.reached
    }
    pub fn budget_hit(&self) -> bool {
        self.budget_hit
    }
    pub fn trace(&self) -> &[P3] {
        &self.trace
    }
    pub fn reveals(&self) -> &[Reveal] {
        &self.reveals
    }
    pub fn known(&self) -> &[KnownObstacle3] {
        &self.known_list
    }
    pub fn committed(&self) -> &[Obstacle] {
        &self.committed
    }
    pub fn record(&self) -> &serde_json::Map<String, serde_json::Value> {
        &self.record
    }
    pub fn set_record(&mut self, k: &str, v: serde_json::Value) {
        self.record.insert(k.into(), v);
    }
    pub fn in_contact(&self) -> bool {
        self.contact.is_some()
    }

    /// The first contact on p→q (point, scene obstacle index; `None` for the room's walls),
    /// without moving the robot. For benchmarks and tests: strategies never hold a world.
    pub fn first_contact(&mut self, p: P3, q: P3) -> Option<(P3, Option<usize>)> {
        let b = self.set.first_block(p, q, None)?;
        let c = self.set.contact_point(p, q, &b);
        Some((c, b.solid.map(|i| self.set.get(i).obstacle)))
    }

    fn on_target(&self, x: P3) -> bool {
        match self.target {
            Target3::Point(t) => x == t,
            Target3::Wall { point, normal } => x.sub(point).dot(normal) == 0.0 || self.wall_axis().map_or(false, |(k, m)| x.get(k) == m),
        }
    }

    /// The target wall as a coordinate plane (axis, coordinate) when its normal is a multiple
    /// of an axis.
    fn wall_axis(&self) -> Option<(usize, f64)> {
        match self.target {
            Target3::Wall { point, normal } => {
                let nz: Vec<usize> = (0..3).filter(|&k| normal.get(k) != 0.0).collect();
                (nz.len() == 1).then(|| (nz[0], point.get(nz[0])))
            }
            _ => None,
        }
    }

    /// The first parameter where p→q reaches the target, if it does.
    fn target_hit(&self, p: P3, q: P3) -> Option<At> {
        match self.target {
            Target3::Point(t) => {
                // On the segment: collinear in every coordinate projection, between p and q.
                let on = (0..3).all(|a| {
                    let b = (a + 1) % 3;
                    crate::geom::orient(crate::geom::p2(p.get(a), p.get(b)), crate::geom::p2(q.get(a), q.get(b)), crate::geom::p2(t.get(a), t.get(b)))
                        == crate::geom::Orientation::Collinear
                }) && (0..3).all(|k| t.get(k) >= p.get(k).min(q.get(k)) && t.get(k) <= p.get(k).max(q.get(k)));
                if !on {
                    return None;
                }
                let k = (0..3).max_by(|&a, &b| (q.get(a) - p.get(a)).abs().partial_cmp(&(q.get(b) - p.get(b)).abs()).unwrap())?;
                if q.get(k) == p.get(k) {
                    return (p == t).then_some(At::Sym(Param::Start));
                }
                Some(At::Sym(Param::Plane(k, t.get(k))))
            }
            Target3::Wall { point, normal } => {
                if let Some((k, m)) = self.wall_axis() {
                    let (a, b) = (p.get(k), q.get(k));
                    if (a <= m && m <= b) || (b <= m && m <= a) {
                        if a == m {
                            return Some(At::Sym(Param::Start));
                        }
                        return Some(At::Sym(Param::Plane(k, m)));
                    }
                    return None;
                }
                let (sa, sb) = (p.sub(point).dot(normal), q.sub(point).dot(normal));
                if sa == 0.0 {
                    return Some(At::T(0.0));
                }
                if (sa < 0.0) != (sb < 0.0) || sb == 0.0 {
                    return Some(At::T((sa / (sa - sb)).clamp(0.0, 1.0)));
                }
                None
            }
        }
    }

    /// The contact at x, if x is on a boundary: the first solid (lowest index) holding x on its
    /// boundary, and its first face there; else the room's walls.
    fn find_contact_at(&mut self, x: P3) -> Option<(Option<usize>, Face)> {
        let mut cand = vec![];
        self.set.near(&crate::geom3::Aabb3::new(x, x), &mut cand);
        cand.sort_unstable();
        for &i in &cand {
            self.set.get(i).faces_at(x, &mut self.faces);
            if let Some(&f) = self.faces.first() {
                return Some((Some(i), f));
            }
        }
        if let Some(b) = self.set.bounds {
            for axis in 0..3 {
                if x.get(axis) == b.min.get(axis) {
                    return Some((None, Face::Bound { axis, high: false }));
                }
                if x.get(axis) == b.max.get(axis) {
                    return Some((None, Face::Bound { axis, high: true }));
                }
            }
        }
        None
    }

    /// The contact at x after a motion: the solid touched before if x is still on its boundary
    /// (where solids touch, the robot keeps feeling the one it was on), else [`Self::find_contact_at`].
    fn contact_after(&mut self, x: P3) -> Option<(Option<usize>, Face)> {
        if let Some((Some(i), f)) = self.contact {
            let s = self.set.get(i);
            if s.on_face(f, x) {
                return Some((Some(i), f));
            }
            s.faces_at(x, &mut self.faces);
            if let Some(&g) = self.faces.first() {
                return Some((Some(i), g));
            }
        }
        self.find_contact_at(x)
    }

    /// What the robot feels at its position, given its contact.
    pub fn touch(&mut self) -> Option<Touch3> {
        let (s, f) = self.contact?;
        let x = self.pos;
        Some(match s {
            None => {
                let n = self.bound_normal(f);
                Touch3 { point: x, normal: n, normals: vec![n], on_edge: false, wall: true, obstacle: None }
            }
            Some(i) => {
                let solid = self.set.get(i);
                solid.faces_at(x, &mut self.faces);
                let mut normals: Vec<P3> = self.faces.iter().map(|&g| solid.normal(g)).collect();
                if normals.is_empty() {
                    // A rounded point beside an oblique prism side: the face of the contact.
                    normals.push(solid.normal(f));
                }
                let on_edge = normals.len() > 1;
                let id = solid.obstacle;
                let obstacle = (self.sensor == SensorKind::Vision)
                    .then(|| KnownObstacle3 { id, obstacle: self.committed[id].clone() });
                Touch3 { point: x, normal: solid.normal(f), normals, on_edge, wall: false, obstacle }
            }
        })
    }

    fn bound_normal(&self, f: Face) -> P3 {
        match f {
            Face::Bound { axis, high } => p3(0.0, 0.0, 0.0).with(axis, if high { -1.0 } else { 1.0 }),
            _ => p3(0.0, 0.0, 0.0),
        }
    }

    // ----- motions -----

    /// Straight motion towards q (§1.1): stops at the first contact, the target, or q.
    pub fn move_to(&mut self, q: P3) -> Stop3 {
        self.straight(q, None)
    }

    /// Slide in the plane of the face being touched towards `goal` (projected onto that plane):
    /// stops where the robot leaves the face (on its edge: [`Stop3::LeftFace`]), at a contact,
    /// the target or the goal. The face must be a coordinate plane (a box face, a prism's end,
    /// a wall of the room); on a prism's side face use `move_to` along x. Exact on box faces;
    /// the exit from a prism's end is rounded onto the section's boundary, never inside.
    pub fn slide(&mut self, goal: P3) -> Stop3 {
        let Some((si, f0)) = self.contact else { return Stop3::NotInContact };
        // The face to slide on: a face of the touched solid at the robot's point whose plane
        // holds the motion (a box face or prism end with the goal in its plane, a prism side for
        // a motion along x), else the contact face (the goal projected onto its plane).
        let f = match si {
            Some(i) => {
                let solid = self.set.get(i);
                solid.faces_at(self.pos, &mut self.faces);
                let p = self.pos;
                self.faces
                    .iter()
                    .copied()
                    .find(|&g| match solid.face_plane(g) {
                        Some((axis, m)) => goal.get(axis) == m,
                        None => matches!(g, Face::PrismSide(_)) && goal.yz() == p.yz(),
                    })
                    .unwrap_or(f0)
            }
            None => f0,
        };
        if let (Some(i), Face::PrismSide(_)) = (si, f) {
            // Along x on a prism's side: the face ends at the prism's ends (exact).
            let Shape3::Prism { x, .. } = self.set.get(i).shape else { return Stop3::NotInContact };
            let p = self.pos;
            if goal.yz() != p.yz() || goal.x == p.x {
                return Stop3::NotInContact;
            }
            let end = if goal.x > p.x { x[1] } else { x[0] };
            let beyond = if goal.x > p.x { goal.x >= end } else { goal.x <= end };
            let g = if beyond { p.with(0, end) } else { goal };
            return match self.straight(g, None) {
                Stop3::Arrived if beyond => {
                    self.contact = self.contact_after(self.pos).or(Some((si, f)));
                    match self.touch() {
                        Some(t) => Stop3::LeftFace(t),
                        None => Stop3::Arrived,
                    }
                }
                other => other,
            };
        }
        let plane = match si {
            Some(i) => self.set.get(i).face_plane(f),
            None => match f {
                Face::Bound { axis, high } => {
                    let b = self.set.bounds.unwrap();
                    Some((axis, if high { b.max.get(axis) } else { b.min.get(axis) }))
                }
                _ => None,
            },
        };
        let Some((axis, m)) = plane else { return Stop3::NotInContact };
        let p = self.pos;
        if p.get(axis) != m {
            return Stop3::NotInContact;
        }
        let g = goal.with(axis, m);
        if g == p {
            return Stop3::Arrived;
        }
        // Where the motion leaves the face's closed region.
        let exit: Option<P3> = match si.map(|i| &self.set.get(i).shape) {
            None => None, // a wall of the room is unbounded within the room
            Some(Shape3::Box { min, max }) => {
                let mut best: Option<Param> = None;
                for j in (0..3).filter(|&j| j != axis) {
                    let (a, b) = (p.get(j), g.get(j));
                    let lim = if b > a { max.get(j) } else { min.get(j) };
                    if (b > a && b > lim) || (b < a && b < lim) {
                        let pr = Param::Plane(j, lim);
                        if best.map_or(true, |x| pr.cmp(x, p, g) == Ordering::Less) {
                            best = Some(pr);
                        }
                    }
                }
                best.map(|pr| {
                    let mut c = pr.point(p, g);
                    for j in 0..3 {
                        c.set(j, c.get(j).clamp(min.get(j), max.get(j)));
                    }
                    c
                })
            }
            Some(Shape3::Prism { section, .. }) => crate::space3::polygon_exit(&section.verts, p.yz(), g.yz()).map(|t| {
                let c = p.yz().lerp(g.yz(), t);
                let c = crate::space3::nudge_out(&section.verts, c, g.yz().sub(p.yz()).unit());
                P3::from_x_yz(m, c)
            }),
        };
        match exit {
            Some(e) => match self.straight(e, None) {
                Stop3::Arrived => {
                    self.contact = self.contact_after(self.pos).or(Some((si, f)));
                    if let (Some(i), Face::PrismEnd { .. }) = (si, f) {
                        // The exit from a prism's end is rounded (an oblique section edge holds
                        // few float points): the robot is on the side face of the edge it crossed,
                        // the nearest one, within rounding (a sliding robot knows which edge it
                        // went over).
                        if let Shape3::Prism { section, .. } = &self.set.get(i).shape {
                            let y = self.pos.yz();
                            let k = (0..section.n())
                                .min_by(|&a, &b| {
                                    let (a0, a1) = section.edge(a);
                                    let (b0, b1) = section.edge(b);
                                    crate::geom::seg_d2(a0, a1, y).partial_cmp(&crate::geom::seg_d2(b0, b1, y)).unwrap()
                                })
                                .unwrap();
                            let on = self.set.get(i).faces_at_count(self.pos);
                            if on == 0 {
                                self.contact = Some((Some(i), Face::PrismSide(k)));
                            }
                        }
                    }
                    match self.touch() {
                        Some(t) => Stop3::LeftFace(t),
                        None => Stop3::Arrived,
                    }
                }
                other => other,
            },
            None => match self.straight(g, None) {
                // Arriving exactly on the face's edge is reaching it.
                Stop3::Arrived if self.on_face_edge(si, f) => match self.touch() {
                    Some(t) => Stop3::LeftFace(t),
                    None => Stop3::Arrived,
                },
                other => other,
            },
        }
    }

    /// Is the robot on the boundary of face f's region (exact: a box face's rectangle; a prism
    /// end's section outline)?
    fn on_face_edge(&self, si: Option<usize>, f: Face) -> bool {
        let x = self.pos;
        match (si.map(|i| &self.set.get(i).shape), f) {
            (Some(Shape3::Box { min, max }), Face::Box { axis, .. }) => {
                (0..3).filter(|&j| j != axis).any(|j| x.get(j) == min.get(j) || x.get(j) == max.get(j))
            }
            (Some(Shape3::Prism { section, .. }), Face::PrismEnd { .. }) => {
                crate::geom::point_in_polygon(&section.verts, x.yz()).is_none()
            }
            _ => false,
        }
    }

    /// Walk along an edge of the touched solid in direction `dir` to the edge's end (a corner).
    /// The robot must be on an edge parallel to `dir`: on a box, two faces whose axes are not
    /// `dir`'s (dir a ±axis); on a prism, an end's outline (dir along the section edge it is on)
    /// or a lateral edge (dir ±x at a section vertex).
    pub fn walk_edge(&mut self, dir: P3) -> Stop3 {
        let Some((Some(i), _)) = self.contact else { return Stop3::NotInContact };
        let x = self.pos;
        let solid = self.set.get(i);
        solid.faces_at(x, &mut self.faces);
        let end: Option<P3> = match &solid.shape {
            Shape3::Box { min, max } => {
                let nz: Vec<usize> = (0..3).filter(|&k| dir.get(k) != 0.0).collect();
                if nz.len() != 1 {
                    None
                } else {
                    let k = nz[0];
                    let fixed: Vec<usize> = self.faces.iter().filter_map(|f| if let Face::Box { axis, .. } = f { Some(*axis) } else { None }).filter(|&a| a != k).collect();
                    let mut fx = fixed.clone();
                    fx.sort_unstable();
                    fx.dedup();
                    (fx.len() >= 2).then(|| x.with(k, if dir.get(k) > 0.0 { max.get(k) } else { min.get(k) }))
                }
            }
            Shape3::Prism { x: xr, section } => {
                if dir.y == 0.0 && dir.z == 0.0 && dir.x != 0.0 {
                    // A lateral edge: the robot's yz is a section vertex.
                    section.verts.contains(&x.yz()).then(|| x.with(0, if dir.x > 0.0 { xr[1] } else { xr[0] }))
                } else if dir.x == 0.0 && (x.x == xr[0] || x.x == xr[1]) {
                    // Along the outline of an end: the section edge holding the robot's yz whose
                    // direction points the way of `dir`.
                    let y = x.yz();
                    let d = dir.yz();
                    let mut best = None;
                    for k in 0..section.n() {
                        let (a, b) = section.edge(k);
                        if !crate::geom::on_segment(a, b, y) {
                            continue;
                        }
                        let e = b.sub(a);
                        if e.cross(d).abs() > 1e-12 * e.norm() * d.norm() {
                            continue;
                        }
                        let to = if e.dot(d) > 0.0 { b } else { a };
                        if to != y {
                            best = Some(P3::from_x_yz(x.x, to));
                            break;
                        }
                    }
                    best
                } else {
                    None
                }
            }
        };
        let Some(e) = end else { return Stop3::NotInContact };
        if e == x {
            return match self.touch() {
                Some(t) => Stop3::Corner(t),
                None => Stop3::NotInContact,
            };
        }
        match self.straight(e, None) {
            Stop3::Arrived => {
                self.contact = self.contact_after(self.pos).or(self.contact);
                match self.touch() {
                    Some(t) => Stop3::Corner(t),
                    None => Stop3::Arrived,
                }
            }
            other => other,
        }
    }

    /// Go round the touched prism's cross-section at the robot's x (a yz-plane walk along the
    /// section's outline), counter-clockwise in (y, z) when `ccw`, until a condition in `until`
    /// is met (the first one), a contact with another obstacle, the target, or the budget. The
    /// robot must stand on the section's outline (on a side face, or the edge of an end face).
    pub fn follow_section(&mut self, ccw: bool, until: &[Until3]) -> Stop3 {
        let Some((Some(i), _)) = self.contact else { return Stop3::NotInContact };
        let verts = match &self.set.get(i).shape {
            Shape3::Prism { section, .. } => section.verts.clone(),
            _ => return Stop3::NotInContact,
        };
        let n = verts.len();
        let x0 = self.pos.x;
        let start = self.pos.yz();
        let Some(mut k) = (0..n).find(|&k| crate::geom::on_segment(verts[k], verts[(k + 1) % n], start)) else {
            return Stop3::NotInContact;
        };
        let mut walked = 0.0;
        let mut y = start;
        for _step in 0..(2 * n + 2) {
            // Next vertex in the walking direction.
            let next = if ccw {
                verts[(k + 1) % n]
            } else if y == verts[k] {
                verts[(k + n - 1) % n]
            } else {
                verts[k]
            };
            if ccw && y == next {
                k = (k + 1) % n;
                continue;
            }
            // Cut the piece y→next at the first condition met on it.
            let len = y.dist(next);
            let mut cut: Option<(f64, usize)> = None;
            for (ui, u) in until.iter().enumerate() {
                let t = match *u {
                    Until3::Distance(d) => ((d - walked) / len).max(0.0),
                    Until3::Point(pt) => {
                        if crate::geom::on_segment(y, next, pt) && pt != y {
                            crate::geom::project_param(y, next, pt)
                        } else {
                            2.0
                        }
                    }
                    Until3::Ray { center, dir } => {
                        let far = center.add(dir.scale(1e6 * (1.0 + center.mag() + y.mag() + next.mag())));
                        let (a, b) = (crate::geom::orient(center, far, y), crate::geom::orient(center, far, next));
                        if a != b && b != crate::geom::Orientation::Collinear
                            || (b == crate::geom::Orientation::Collinear && a != b)
                        {
                            let t = crate::geom::crossing_param(y, next, center, far);
                            // Only the ray's side of the line.
                            let c = y.lerp(next, t);
                            if c.sub(center).dot(dir) >= 0.0 { t.clamp(0.0, 1.0) } else { 2.0 }
                        } else {
                            2.0
                        }
                    }
                    Until3::FullLoop => {
                        if walked > 0.0 && crate::geom::on_segment(y, next, start) && start != y {
                            crate::geom::project_param(y, next, start)
                        } else {
                            2.0
                        }
                    }
                    Until3::Corner => 1.0,
                };
                if t <= 1.0 && cut.map_or(true, |(c, _)| t < c) {
                    cut = Some((t, ui));
                }
            }
            let (t, which) = cut.unwrap_or((1.0, usize::MAX));
            let goal = if t >= 1.0 { next } else { y.lerp(next, t) };
            let goal3 = P3::from_x_yz(x0, goal);
            let before = self.walked;
            match self.straight(goal3, Some(i)) {
                Stop3::Arrived => {}
                other => return other,
            }
            walked += self.walked - before;
            self.contact = self.contact_after(self.pos).or(self.contact);
            if which != usize::MAX {
                if until[which] == Until3::Corner {
                    return match self.touch() {
                        Some(tt) => Stop3::Corner(tt),
                        None => Stop3::Met(which, until[which]),
                    };
                }
                return Stop3::Met(which, until[which]);
            }
            y = goal;
            if ccw {
                k = (k + 1) % n;
            } else {
                k = (k + n - 1) % n;
                if y != verts[(k + 1) % n] {
                    k = (k + 1) % n;
                }
            }
        }
        Stop3::Met(until.len(), Until3::FullLoop)
    }

    /// One straight piece from the robot's position towards q: the adversary, the budget, the
    /// first block (skipping solid `skip` for a walk along its own outline), the target.
    fn straight(&mut self, q: P3, skip: Option<usize>) -> Stop3 {
        if self.reached {
            return Stop3::Target;
        }
        if self.budget_hit || self.motions >= self.budget.max_motions {
            self.budget_hit = true;
            return Stop3::Budget;
        }
        self.motions += 1;
        let p = self.pos;
        if !q.is_finite() {
            return Stop3::Arrived;
        }
        let mut q = q;
        let mut cut_by_budget = false;
        let left = self.budget.max_distance - self.walked;
        let len = p.dist(q);
        if len > left {
            q = p.lerp(q, (left / len).max(0.0));
            cut_by_budget = true;
        }
        if let Some(a) = self.adversary.as_mut() {
            let before = self.committed.len();
            a.before_motion(p, q, &mut self.set, &mut self.committed);
            self.known.resize(self.committed.len().max(before), false);
        }
        let block: Option<Block3> = if p == q { None } else { self.set.first_block(p, q, skip) };
        let hit = if p == q { None } else { self.target_hit(p, q) };
        // Target first when it is reached no later than the block.
        let target_first = match (hit, block.as_ref()) {
            (Some(h), Some(b)) => h.cmp(b.entry.at, p, q) != Ordering::Greater,
            (Some(_), None) => true,
            _ => false,
        };
        if target_first {
            let h = hit.unwrap();
            let mut c = match h {
                At::Sym(s) => s.point(p, q),
                At::T(t) => p.lerp(q, t),
            };
            if let Target3::Point(t) = self.target {
                c = t;
            }
            if let Some((k, m)) = self.wall_axis() {
                c.set(k, m);
            }
            self.go(c);
            self.reached = true;
            self.contact = self.find_contact_at(c);
            self.after_stop();
            return Stop3::Target;
        }
        if let Some(b) = block {
            let c = self.set.contact_point(p, q, &b);
            self.go(c);
            self.contacts += 1;
            self.contact_at.push(self.trace.len() - 1);
            self.contact = Some((b.solid, b.entry.face));
            self.after_stop();
            let mut t = self.touch().expect("in contact");
            if let (Some(i), Entry3 { face, .. }) = (b.solid, b.entry) {
                t.normal = self.set.get(i).normal(face);
            }
            return Stop3::Contact(t);
        }
        self.go(q);
        self.contact = self.contact_after(q);
        self.after_stop();
        if cut_by_budget {
            self.budget_hit = true;
            return Stop3::Budget;
        }
        Stop3::Arrived
    }

    fn go(&mut self, c: P3) {
        let d = self.pos.dist(c);
        self.walked += d;
        self.pos = c;
        if self.trace.last() != Some(&c) {
            self.trace.push(c);
        }
    }

    fn after_stop(&mut self) {
        if self.sensor == SensorKind::Vision {
            self.look();
        }
    }

    /// Vision: reveal every obstacle with a probe point in the line of sight from here (see the
    /// module doc). Returns the obstacles newly revealed. Tactile: nothing.
    pub fn look(&mut self) -> Vec<KnownObstacle3> {
        if self.sensor != SensorKind::Vision {
            return vec![];
        }
        let x = self.pos;
        let mut new = vec![];
        for i in 0..self.set.len() {
            let id = self.set.get(i).obstacle;
            if self.known.get(id).copied().unwrap_or(false) {
                continue;
            }
            let probes = self.set.get(i).probes();
            let seen = probes.iter().any(|&pr| pr == x || self.set.first_block(x, pr, None).map_or(true, |b| b.solid.is_none()));
            if seen {
                if self.known.len() <= id {
                    self.known.resize(id + 1, false);
                }
                self.known[id] = true;
                let k = KnownObstacle3 { id, obstacle: self.committed[id].clone() };
                self.known_list.push(k.clone());
                self.reveals.push(Reveal { trace_index: self.trace.len() - 1, obstacle: id });
                new.push(k);
            }
        }
        new
    }
}
