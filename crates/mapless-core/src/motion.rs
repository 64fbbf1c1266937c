//! The robot's vocabulary: how a follow motion goes round ([`Side`]), when it stops
//! ([`Until`], [`Heading`]), why a motion stopped ([`Stop`]), the run's limits ([`Budget`]), and
//! the side of a target wall ([`wall_side`]). Strategies speak it through [`crate::robot::Robot`];
//! the world executes it.

use crate::geom::P2;
use crate::sensor::Touch;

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
    /// `follow` was called while the robot touches nothing (or, under `sealed`, stands inside
    /// the union of touching solids, where there is no free direction to follow from).
    NotInContact,
}

/// Limits that guarantee every run ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    pub max_distance: f64,
    pub max_motions: u64,
}

/// Something that builds the scene while the robot moves (the lower-bound adversaries). It is

/// Signed (unnormalised) side of x relative to a target wall.
pub fn wall_side(x: P2, point: &[f64], normal: &[f64]) -> f64 {
    (x.x - point[0]) * normal[0] + (x.y - point[1]) * normal[1]
}
