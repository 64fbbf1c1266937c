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
    /// The obstacle's axis (§6): see [`outline_axis`]. Read from the revealed outline only.
    pub fn axis(&self) -> Axis {
        outline_axis(&self.outline)
    }
}

/// An obstacle's axis for §6: the direction whose angle with the x axis is the obstacle's angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    /// A longest edge (rectangle, §6.1) or a longest diagonal (convex polygon, §6.2), from
    /// `from` to `to`, two vertices of the outline.
    pub from: P2,
    pub to: P2,
    /// The outline is a rectangle: four vertices, consecutive edges exactly perpendicular
    /// (exact dot products; the §6 families build their rectangles so).
    pub rect: bool,
}

impl Axis {
    /// The angle in [0, π) of the axis with the x axis.
    pub fn angle(&self) -> f64 {
        let d = self.to.sub(self.from);
        let mut a = d.y.atan2(d.x);
        if a < 0.0 {
            a += std::f64::consts::PI;
        }
        if a >= std::f64::consts::PI {
            a -= std::f64::consts::PI;
        }
        a
    }
    /// Angled in [0, π/2] (the legal range of §6.1's room algorithm), decided exactly from the
    /// signs of the axis's coordinate differences.
    pub fn in_quarter(&self) -> bool {
        let d = self.to.sub(self.from);
        (d.x >= 0.0 && d.y >= 0.0) || (d.x <= 0.0 && d.y <= 0.0)
    }
}

/// The axis of an outline (counter-clockwise): for a rectangle, a longest edge ("the angle of a
/// rectangle is the angle of its longest edge", §6.1), the one with its angle in [0, π/2] when
/// the rectangle is a square; otherwise a longest diagonal (§6.2; a longest side for a
/// triangle, which has no diagonal). Ties: the first pair in vertex order. Lengths are
/// compared as squared distances of input vertices (exact for the families' grid coordinates).
pub fn outline_axis(v: &[P2]) -> Axis {
    let n = v.len();
    let rect = n == 4 && (0..4).all(|k| v[(k + 1) % 4].sub(v[k]).dot(v[(k + 2) % 4].sub(v[(k + 1) % 4])) == 0.0);
    if rect {
        let (e0, e1) = (v[1].sub(v[0]), v[2].sub(v[1]));
        let (l0, l1) = (e0.norm_2(), e1.norm_2());
        let quarter = |d: P2| (d.x >= 0.0 && d.y >= 0.0) || (d.x <= 0.0 && d.y <= 0.0);
        let first = if l0 > l1 {
            true
        } else if l1 > l0 {
            false
        } else {
            quarter(e0) || !quarter(e1)
        };
        return if first { Axis { from: v[0], to: v[1], rect } } else { Axis { from: v[1], to: v[2], rect } };
    }
    let mut best: Option<(f64, usize, usize)> = None;
    for i in 0..n {
        for j in i + 1..n {
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent && n > 3 {
                continue;
            }
            let d = v[i].dist_2(v[j]);
            if best.map_or(true, |b| d > b.0) {
                best = Some((d, i, j));
            }
        }
    }
    match best {
        Some((_, i, j)) => Axis { from: v[i], to: v[j], rect: false },
        None => Axis { from: v[0], to: v[n.min(2) - 1], rect: false },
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
