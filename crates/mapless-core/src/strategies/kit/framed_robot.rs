//! [`FramedRobot`]: the robot seen through a [`Frame`]. It is still only the robot's API
//! (position, motions, touch), nothing else; contacts come back as [`LocalContact`]s in the frame.

use super::frame::{Compass, Frame};
use super::halt::{fail, Halt, HaltOr};
use crate::geom::{p2, Aabb, P2};
use crate::robot::Robot;
use crate::sensor::SensorKind;
use crate::motion::{Side, Stop, Until};

/// What the robot feels at a contact, in the local frame.
#[derive(Clone, Debug)]
pub struct LocalContact {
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
pub enum MoveEnd {
    Arrived,
    Contact(LocalContact),
}


/// The robot seen through a frame.
pub struct FramedRobot<'a, 'w> {
    pub robot: &'a mut Robot<'w>,
    pub frame: Frame,
}

impl<'a, 'w> FramedRobot<'a, 'w> {
    pub fn new(robot: &'a mut Robot<'w>, frame: Frame) -> FramedRobot<'a, 'w> {
        FramedRobot { robot, frame }
    }
    /// The same robot through another frame (for a sub-algorithm).
    pub fn with<'b>(&'b mut self, frame: Frame) -> FramedRobot<'b, 'w> {
        FramedRobot { robot: &mut *self.robot, frame }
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

    fn feel_of(&self, t: crate::sensor::Touch) -> HaltOr<LocalContact> {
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
        if !(tangent.x == 0.0 || tangent.y == 0.0) {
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
        Ok(LocalContact { point: self.frame.to_local(t.point), tangent, at_corner: t.at_corner, rect, wall: t.wall })
    }

    /// What the robot feels where it stands, if it touches something.
    pub fn feel(&self) -> HaltOr<Option<LocalContact>> {
        match self.robot.touch() {
            Some(t) => self.feel_of(t).map(Some),
            None => Ok(None),
        }
    }

    /// Can the robot start moving in direction `d` from where it stands (a local feel, no
    /// distance walked)?
    pub fn free_along(&mut self, d: Compass) -> bool {
        let q = self.frame.to_world(self.pos().add(d.v()));
        self.robot.free_toward(q)
    }

    /// Straight motion towards q (local).
    pub fn move_to(&mut self, q: P2) -> HaltOr<MoveEnd> {
        match self.robot.move_to(self.frame.to_world(q)) {
            Stop::Arrived => Ok(MoveEnd::Arrived),
            Stop::Target => Err(Halt::Reached),
            Stop::Budget => Err(Halt::Budget),
            Stop::Contact(t) => Ok(MoveEnd::Contact(self.feel_of(t)?)),
            other => fail(format!("unexpected stop of a straight motion: {other:?}")),
        }
    }

    /// Move to a point known to be reachable (a point of a path the robot walked): a contact
    /// within the rounding tolerance of q counts as arrival.
    pub fn goto(&mut self, q: P2) -> HaltOr<()> {
        if self.pos() == q {
            return Ok(());
        }
        match self.move_to(q)? {
            MoveEnd::Arrived => Ok(()),
            MoveEnd::Contact(_) if self.pos() == q => Ok(()),
            MoveEnd::Contact(f) => fail(format!(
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
    pub fn follow(&mut self, side: Side, until: &[Until]) -> HaltOr<usize> {
        let w: Vec<Until> = until.iter().map(|&u| self.frame.until(u)).collect();
        match self.robot.follow(self.frame.side(side), &w) {
            Stop::Met(i, _) => Ok(i),
            Stop::Target => Err(Halt::Reached),
            Stop::Budget => Err(Halt::Budget),
            other => fail(format!("unexpected stop while following a boundary: {other:?}")),
        }
    }
}

/// The side to follow a boundary so that the robot walks in direction `d` along it. On an edge
/// the tangent (obstacle on the left) says it; at a corner, Left walks along the tangent and
/// Right along the reverse of the edge that arrives.
pub fn side_toward(f: &LocalContact, d: Compass) -> Side {
    // On an edge the two ways are ±tangent; at a convex corner Right walks the tangent turned a
    // quarter counter-clockwise (e.g. at a south-west corner: Left east, Right north).
    if f.tangent.dot(d.v()) > 0.5 {
        Side::Left
    } else {
        Side::Right
    }
}
