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
    /// A sensor with its options: `vision`, `tactile`, or `vision:range=R` (vision that reveals
    /// only what lies within distance R of the robot, R ≥ 0, `inf` allowed: today's vision).
    /// Returns the kind and the range (`None`: unlimited).
    pub fn parse_spec(s: &str) -> crate::Result<(SensorKind, Option<f64>)> {
        if let Some(rest) = s.strip_prefix("vision:") {
            let bad = || crate::Error::Config(format!("sensor {s:?}: expected vision:range=R with R a number >= 0"));
            let r: f64 = rest.strip_prefix("range=").ok_or_else(bad)?.trim().parse().map_err(|_| bad())?;
            if r.is_nan() || r < 0.0 {
                return Err(bad());
            }
            return Ok((SensorKind::Vision, Some(r)));
        }
        SensorKind::parse(s).map(|k| (k, None))
    }
    /// The spec's name back: `vision:range=R` for a limited range, else [`SensorKind::name`].
    pub fn spec_name(kind: SensorKind, range: Option<f64>) -> String {
        match range {
            Some(r) if kind == SensorKind::Vision => format!("vision:range={r}"),
            _ => kind.name().to_string(),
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

/// §9's percept (Theorem 9.3's robot): from where the robot stands, the nearest visible
/// obstacle vertex in each of the twelve cones [πi/6, π(i+1)/6) (angles counter-clockwise from
/// +x), and whether the target is visible. Visible: the open segment misses every obstacle
/// interior (`world/cones.rs` states the rule and its touching cases). Computed by the world
/// from the hidden scene; the strategy gets only this.
#[derive(Clone, Debug, PartialEq)]
pub struct ConeView {
    /// Where the robot stood.
    pub from: P2,
    /// `cones[i]`: the nearest visible vertex in cone i, if any.
    pub cones: [Option<P2>; 12],
    /// The (point) target is visible from here.
    pub target_visible: bool,
}

impl ConeView {
    /// The vertices seen, with their distances, in cone order.
    pub fn seen(&self) -> Vec<(P2, f64)> {
        self.cones.iter().flatten().map(|&v| (v, v.dist(self.from))).collect()
    }
}

/// Rao et al.'s percept (§9): every obstacle vertex visible from where the robot stands,
/// nearest first, and whether the target is visible (the same visibility as [`ConeView`]).
#[derive(Clone, Debug, PartialEq)]
pub struct VertexView {
    pub from: P2,
    pub vertices: Vec<P2>,
    pub target_visible: bool,
}
