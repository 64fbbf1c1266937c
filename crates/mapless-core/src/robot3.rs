//! The 3-D robot handle: the 3-D strategy's only door to the world (§7), as
//! [`crate::robot::Robot`] is in 2-D. It exposes the robot's position, the target, the room's
//! walls, its sensor, what the sensor has revealed, its odometer and budget, and the motions of
//! [`World3`]. The world it wraps is private: no method returns the hidden scene.
//!
//! **Views** ([`Robot3::view`]): the same robot seen in another [`Frame3`] (an axis permutation
//! with mirrors, exact: coordinates are only moved and negated), optionally with a *goal plane*
//! {local coordinate k = c} that stands in for the target: `target()` is that plane, `reached()`
//! is true on it, and `move_to`/`slide` stop there ([`Stop3::Target`]). Theorem 7.4's stages use
//! it: "w.l.o.g." frames for the greedy paths, and the spiral of §7.1 run unchanged to "the plane
//! of t's remaining coordinate", whichever axis that is. **Plane slices**
//! ([`Robot3::in_slice`]): a 2-D robot in a plane, see [`crate::world3::slice`].

use crate::error::Result;
use crate::geom3::{p3, Aabb3, Param, P3};
use crate::robot::Robot;
use crate::scene::{Obstacle, Shape};
use crate::sensor::SensorKind;
use crate::world3::slice::{SlicePlane, SliceReport};
use crate::world3::{KnownObstacle3, Stop3, Target3, Touch3, Until3, World3};

/// An exact change of frame: local coordinate i is `sign[i]` times world coordinate `perm[i]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame3 {
    pub perm: [usize; 3],
    pub sign: [f64; 3],
}

impl Frame3 {
    pub const ID: Frame3 = Frame3 { perm: [0, 1, 2], sign: [1.0, 1.0, 1.0] };
    pub fn new(perm: [usize; 3], sign: [f64; 3]) -> Frame3 {
        assert!(perm.contains(&0) && perm.contains(&1) && perm.contains(&2), "Frame3: not a permutation");
        Frame3 { perm, sign }
    }
    pub fn to_local(&self, w: P3) -> P3 {
        p3(self.sign[0] * w.get(self.perm[0]), self.sign[1] * w.get(self.perm[1]), self.sign[2] * w.get(self.perm[2]))
    }
    pub fn to_world(&self, l: P3) -> P3 {
        let mut w = p3(0.0, 0.0, 0.0);
        for i in 0..3 {
            w.set(self.perm[i], self.sign[i] * l.get(i));
        }
        w
    }
    /// The box [min, max] (world) in the local frame.
    pub fn box_local(&self, min: P3, max: P3) -> (P3, P3) {
        let (a, b) = (self.to_local(min), self.to_local(max));
        (p3(a.x.min(b.x), a.y.min(b.y), a.z.min(b.z)), p3(a.x.max(b.x), a.y.max(b.y), a.z.max(b.z)))
    }
    /// A known obstacle in the local frame: boxes always; a prism only in the identity frame
    /// (its axis must stay x), else `None` (the strategy then senses it as by touch).
    fn obstacle_local(&self, k: &KnownObstacle3) -> Option<KnownObstacle3> {
        if *self == Frame3::ID {
            return Some(k.clone());
        }
        match &k.obstacle.shape {
            Shape::Box { min, max } => {
                let (a, b) = self.box_local(P3::from_arr(*min), P3::from_arr(*max));
                Some(KnownObstacle3 { id: k.id, obstacle: Obstacle { shape: Shape::Box { min: a.arr(), max: b.arr() }, extra: k.obstacle.extra.clone() } })
            }
            _ => None,
        }
    }
    fn touch_local(&self, t: Touch3) -> Touch3 {
        Touch3 {
            point: self.to_local(t.point),
            normal: self.to_local(t.normal),
            normals: t.normals.iter().map(|&n| self.to_local(n)).collect(),
            on_edge: t.on_edge,
            wall: t.wall,
            obstacle: t.obstacle.as_ref().and_then(|k| self.obstacle_local(k)),
        }
    }
    fn stop_local(&self, s: Stop3) -> Stop3 {
        match s {
            Stop3::Contact(t) => Stop3::Contact(self.touch_local(t)),
            Stop3::LeftFace(t) => Stop3::LeftFace(self.touch_local(t)),
            Stop3::Corner(t) => Stop3::Corner(self.touch_local(t)),
            other => other,
        }
    }
}

pub struct Robot3<'w> {
    world: &'w mut World3,
    frame: Frame3,
    /// The goal plane (local axis, coordinate) standing in for the target.
    goal: Option<(usize, f64)>,
}

/// The result of [`Robot3::doubling_walk`].
#[derive(Clone, Debug, PartialEq)]
pub enum Doubling {
    /// The robot reached the face's edge, here, walking `leg` out from where it started on the
    /// face, in direction `dir`.
    Edge { at: P3, dir: P3, leg: f64, touch: Touch3 },
    /// No edge within `max_leg` in any of the directions: the robot is back where it started.
    NotFound,
    /// A motion stopped otherwise (a contact with another obstacle, the target, the budget);
    /// the robot is where that motion left it.
    Stopped(Stop3),
}

impl<'w> Robot3<'w> {
    pub fn new(world: &'w mut World3) -> Robot3<'w> {
        Robot3 { world, frame: Frame3::ID, goal: None }
    }
    /// The same robot in the frame `frame` (relative to the world, not to this view), with an
    /// optional goal plane {local coordinate k = c} as its target (see the module doc).
    pub fn view(&mut self, frame: Frame3, goal: Option<(usize, f64)>) -> Robot3<'_> {
        Robot3 { world: &mut *self.world, frame, goal }
    }
    pub fn frame(&self) -> Frame3 {
        self.frame
    }
    pub fn position(&self) -> P3 {
        self.frame.to_local(self.world.position())
    }
    /// The target (local frame); under a goal plane, that plane.
    pub fn target(&self) -> Target3 {
        if let Some((k, c)) = self.goal {
            let z = p3(0.0, 0.0, 0.0);
            return Target3::Wall { point: z.with(k, c), normal: z.with(k, 1.0) };
        }
        match self.world.target() {
            Target3::Point(t) => Target3::Point(self.frame.to_local(t)),
            Target3::Wall { point, normal } => Target3::Wall { point: self.frame.to_local(point), normal: self.frame.to_local(normal) },
        }
    }
    /// The room's walls (`bounds`), which the robot knows.
    pub fn bounds(&self) -> Option<Aabb3> {
        self.world.bounds().map(|b| {
            let (a, c) = self.frame.box_local(b.min, b.max);
            Aabb3::new(a, c)
        })
    }
    pub fn sensor(&self) -> SensorKind {
        self.world.sensor()
    }
    pub fn walked(&self) -> f64 {
        self.world.walked()
    }
    pub fn contacts(&self) -> u64 {
        self.world.contacts()
    }
    pub fn motions(&self) -> u64 {
        self.world.motions()
    }
    /// At the target (the world's), or on the view's goal plane.
    pub fn reached(&self) -> bool {
        self.world.reached() || self.on_goal()
    }
    fn on_goal(&self) -> bool {
        self.goal.map_or(false, |(k, c)| self.position().get(k) == c)
    }
    /// The world's target itself was reached (not only a view's goal plane).
    pub fn at_target(&self) -> bool {
        self.world.reached()
    }
    pub fn budget_exhausted(&self) -> bool {
        self.world.budget_hit()
    }
    pub fn distance_left(&self) -> f64 {
        (self.world.budget().max_distance - self.world.walked()).max(0.0)
    }
    /// The robot's own path so far (local frame).
    pub fn trace(&self) -> Vec<P3> {
        self.world.trace().iter().map(|&p| self.frame.to_local(p)).collect()
    }
    /// The number of points of the trace so far.
    pub fn trace_len(&self) -> usize {
        self.world.trace().len()
    }
    /// Trace point k (local frame).
    pub fn trace_point(&self, k: usize) -> P3 {
        self.frame.to_local(self.world.trace()[k])
    }
    pub fn in_contact(&self) -> bool {
        self.world.in_contact()
    }
    /// What the robot feels where it stands (point, face normals; the obstacle under vision).
    pub fn touch(&mut self) -> Option<Touch3> {
        let f = self.frame;
        self.world.touch().map(|t| f.touch_local(t))
    }
    /// Vision: what is newly visible from here. Tactile: nothing.
    pub fn look(&mut self) -> Vec<KnownObstacle3> {
        let f = self.frame;
        self.world.look().iter().filter_map(|k| f.obstacle_local(k)).collect()
    }
    /// Every obstacle revealed so far (vision; tactile: empty), in the local frame.
    pub fn known(&self) -> Vec<KnownObstacle3> {
        if self.world.sensor() == SensorKind::Vision {
            self.world.known().iter().filter_map(|k| self.frame.obstacle_local(k)).collect()
        } else {
            vec![]
        }
    }
    /// The goal plane cuts p→q: the point where it does (exact in coordinate k), else q.
    fn clip(&self, q: P3) -> P3 {
        let Some((k, c)) = self.goal else { return q };
        let p = self.position();
        let (a, b) = (p.get(k), q.get(k));
        if (a < c && c < b) || (b < c && c < a) {
            Param::Plane(k, c).point(p, q).with(k, c)
        } else {
            q
        }
    }
    fn after_goal(&self, s: Stop3) -> Stop3 {
        match s {
            Stop3::Arrived | Stop3::LeftFace(_) if self.on_goal() => Stop3::Target,
            other => other,
        }
    }
    /// Straight motion towards q.
    pub fn move_to(&mut self, q: P3) -> Stop3 {
        if self.on_goal() {
            return Stop3::Target;
        }
        let q = self.frame.to_world(self.clip(q));
        let s = self.world.move_to(q);
        let s = self.frame.stop_local(s);
        self.after_goal(s)
    }
    /// Slide on the touched face towards `goal` (see [`World3::slide`]).
    pub fn slide(&mut self, goal: P3) -> Stop3 {
        if self.on_goal() {
            return Stop3::Target;
        }
        let q = self.frame.to_world(self.clip(goal));
        let s = self.world.slide(q);
        let s = self.frame.stop_local(s);
        self.after_goal(s)
    }
    /// Walk along the touched edge in direction `dir` to its end (see [`World3::walk_edge`]).
    /// Under a goal plane the walk is refused (`NotInContact`): it could cross the plane.
    pub fn walk_edge(&mut self, dir: P3) -> Stop3 {
        if self.goal.is_some() {
            return Stop3::NotInContact;
        }
        let d = self.frame.to_world(dir);
        let s = self.world.walk_edge(d);
        self.frame.stop_local(s)
    }
    /// Go round the touched prism's cross-section at fixed x (see [`World3::follow_section`]).
    /// In the identity frame without a goal plane only (`NotInContact` otherwise).
    pub fn follow_section(&mut self, ccw: bool, until: &[Until3]) -> Stop3 {
        if self.frame != Frame3::ID || self.goal.is_some() {
            return Stop3::NotInContact;
        }
        self.world.follow_section(ccw, until)
    }
    /// Record strategy data in the run file (`strategy_record.KEY`). Write-only.
    pub fn record(&mut self, key: &str, value: serde_json::Value) {
        self.world.set_record(key, value);
    }
    /// Run `f` on a 2-D robot in the plane `pl` (given in the **world** frame), charging this run
    /// with what it does (see [`crate::world3::slice`]). Errors, with nothing moved, when the
    /// plane does not hold the robot and the target, or the scene is not all cuboids.
    pub fn in_slice<R>(&mut self, pl: &SlicePlane, f: impl FnOnce(&mut Robot) -> R) -> Result<(R, SliceReport)> {
        self.world.run_slice(pl, f)
    }

    /// §7.2's tactile tool (Baeza-Yates et al. [1]): from a point of a face, reach the face's
    /// nearest edge walking O(d) when it is at distance d, without knowing d or its direction.
    /// Legs of length 1, 2, 4, … (up to `max_leg`) are walked out and back in each of `dirs`
    /// (unit directions in the face's plane; for an axis-parallel rectangle face the four axis
    /// directions of the plane find the nearest edge exactly, a leg of length L reaching an edge
    /// at distance ≤ L), each leg a [`Robot3::slide`] that stops where the face ends. Cost: at
    /// most 2·|dirs|·(1 + 2 + … + 2^k) ≤ 4·|dirs|·2^k with 2^(k−1) < d ≤ 2^k, i.e. at most
    /// 8·|dirs|·d. For a prism's end with an oblique section, `dirs` of 8 directions finds an
    /// edge point within d/cos(π/8) on a convex section (the supporting line at the nearest
    /// point bounds the section); a non-convex section has no such bound (the walk still ends,
    /// at `max_leg`).
    pub fn doubling_walk(&mut self, dirs: &[P3], max_leg: f64) -> Doubling {
        let origin = self.position();
        let mut leg = 1.0f64;
        loop {
            let l = leg.min(max_leg);
            for &d in dirs {
                match self.slide(origin.add(d.scale(l))) {
                    Stop3::LeftFace(t) => {
                        let at = self.position();
                        return Doubling::Edge { at, dir: d, leg: at.dist(origin), touch: t };
                    }
                    Stop3::Arrived => {}
                    other => return Doubling::Stopped(other),
                }
                match self.slide(origin) {
                    Stop3::Arrived => {}
                    other => return Doubling::Stopped(other),
                }
            }
            if l >= max_leg {
                return Doubling::NotFound;
            }
            leg *= 2.0;
        }
    }
}
