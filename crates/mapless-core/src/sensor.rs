//! Sensors: what a strategy may learn. The world turns what it found into these percepts; a
//! strategy never sees anything else.

use crate::geom::P2;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SensorKind {
    /// §1.1: when any part of an obstacle comes into the robot's line of sight, the whole
    /// obstacle (shape, size, position) becomes known.
    Vision,
    /// §5: the robot learns only what it touches: the contact point and the direction of the
    /// boundary there; walking along an edge tells it when it reaches a corner.
    Tactile,
}

impl SensorKind {
    pub fn name(&self) -> &'static str {
        match self {
            SensorKind::Vision => "vision",
            SensorKind::Tactile => "tactile",
        }
    }
    pub fn parse(s: &str) -> crate::Result<SensorKind> {
        match s {
            "vision" => Ok(SensorKind::Vision),
            "tactile" => Ok(SensorKind::Tactile),
            _ => Err(crate::Error::Config(format!("unknown sensor {s:?} (known: vision, tactile)"))),
        }
    }
}

/// An obstacle as a vision robot knows it: the whole outline.
#[derive(Clone, Debug, PartialEq)]
pub struct KnownObstacle {
    /// Index of the obstacle in the scene (an opaque name; it reveals no geometry).
    pub id: usize,
    /// Counter-clockwise outline (two points for a segment).
    pub outline: Vec<P2>,
    pub is_segment: bool,
}

impl KnownObstacle {
    /// Axis-aligned bounding box (for rects, the rect itself).
    pub fn aabb(&self) -> crate::Aabb {
        crate::Aabb::of_points(&self.outline)
    }
}

/// What the robot feels where it touches a boundary.
#[derive(Clone, Debug, PartialEq)]
pub struct Touch {
    /// Where the robot stands.
    pub point: P2,
    /// Unit direction of the boundary at the contact, oriented so that the obstacle is on the
    /// left (walking this way goes counter-clockwise round the obstacle). At a corner, the
    /// direction of the edge that leaves the corner counter-clockwise.
    pub tangent: P2,
    /// The robot is at a corner of the obstacle.
    pub at_corner: bool,
    /// Under vision, the obstacle touched (its id and outline). `None` under tactile.
    pub obstacle: Option<KnownObstacle>,
    /// The contact is with the room's walls (`bounds`), not an obstacle.
    pub wall: bool,
}
