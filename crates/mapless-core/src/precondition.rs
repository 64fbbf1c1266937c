//! What each strategy's guarantee needs from the scene, declared in its `StrategyInfo` and
//! checked by the runner on the scene before the first motion (never inside the strategy,
//! which sees only what its sensor reveals).
//!
//! A `Refuse` precondition is one without which the strategy cannot run as the paper states
//! it: the run is refused with `Error::Unsupported` naming it (CLI: one line, exit 2). An
//! `Assume` precondition is one the proof needs but without which the strategy still
//! terminates: the run goes ahead with `assumptions_met: false` and names it.

use crate::geom::p2;
use crate::scene::{Scene, Shape, Target, Touching};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Refuse,
    Assume,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precondition {
    /// §2: the target is a wall.
    WallTarget,
    /// §3, §4: the target is a point.
    PointTarget,
    /// §3: the scene is a rectangular room (it has bounds).
    Room,
    /// §2, §4: the plane is unbounded (no room walls to hit).
    NoRoom,
    /// §2–§5: every obstacle is an oriented (axis-parallel) rectangle.
    OrientedRects,
    /// §1.1: every obstacle contains a disc of unit diameter.
    UnitDisc,
    /// §1.1: the robot squeezes between touching obstacles (under `sealed`, touching
    /// rectangles make one obstacle that is not a rectangle).
    SqueezeOrApart,
    /// §3 (Theorem 3.1): the start is a corner of the room.
    StartAtCorner,
    /// §3 (Theorem 3.1): the target is the room's centre.
    TargetAtCentre,
    /// §6.1: every obstacle is a convex polygon (a rotated rectangle or, §6.2, any convex
    /// polygon) angled in [0, π/2]: its longest edge (rectangles) or a longest diagonal.
    ConvexQuarter,
    /// §6: every obstacle is a convex polygon (a rectangle at any angle included).
    Convex,
    /// §8 (Theorem 8.1): a column scene: the wall is x = const east of the start; every obstacle
    /// is a vertical segment or an axis-parallel rectangle with its left side at an integral x;
    /// obstacles with the same left x form a column, and consecutive columns leave a free gap
    /// between them (so a robot in the gap sees the whole next column, §8); the start is west of
    /// the first column.
    ColumnScene,
}

impl Precondition {
    pub fn name(self) -> &'static str {
        match self {
            Precondition::WallTarget => "wall-target",
            Precondition::PointTarget => "point-target",
            Precondition::Room => "room",
            Precondition::NoRoom => "unbounded-plane",
            Precondition::OrientedRects => "oriented-rectangles",
            Precondition::UnitDisc => "unit-disc",
            Precondition::SqueezeOrApart => "squeeze-or-apart",
            Precondition::StartAtCorner => "start-at-corner",
            Precondition::TargetAtCentre => "target-at-centre",
            Precondition::ConvexQuarter => "convex-angled-in-quarter",
            Precondition::Convex => "convex",
            Precondition::ColumnScene => "column-scene",
        }
    }

    pub fn severity(self) -> Severity {
        match self {
            Precondition::WallTarget
            | Precondition::PointTarget
            | Precondition::Room
            | Precondition::OrientedRects
            | Precondition::ConvexQuarter
            | Precondition::Convex
            | Precondition::ColumnScene => Severity::Refuse,
            _ => Severity::Assume,
        }
    }

    /// None when it holds; otherwise why not (one line, naming the place).
    pub fn check(self, s: &Scene) -> Option<String> {
        let b = s.bounds2();
        match self {
            Precondition::WallTarget => {
                matches!(s.target, Target::Point(_)).then(|| "the target is a point; §2 needs a wall target".into())
            }
            Precondition::PointTarget => {
                matches!(s.target, Target::Wall { .. }).then(|| "the target is a wall; this strategy needs a point".into())
            }
            Precondition::Room => b.is_none().then(|| "the scene has no bounds; §3 needs a rectangular room".into()),
            Precondition::NoRoom => b.is_some().then(|| "the scene has bounds; §2 assumes an unbounded plane".into()),
            Precondition::OrientedRects => s.obstacles.iter().position(|o| !is_oriented_rect(&o.shape)).map(|i| {
                format!("obstacles[{i}] is a {} that is not an oriented rectangle (§2–§5)", s.obstacles[i].kind())
            }),
            Precondition::UnitDisc => s
                .obstacles
                .iter()
                .position(|o| !o.holds_unit_disc())
                .map(|i| format!("obstacles[{i}] holds no disc of unit diameter (§1.1)")),
            Precondition::SqueezeOrApart => {
                if s.touching != Touching::Sealed {
                    return None;
                }
                let bx: Vec<_> = s.obstacles.iter().map(|o| o.aabb()).collect();
                let meet = |a: &crate::geom::Aabb, c: &crate::geom::Aabb| {
                    a.min.x <= c.max.x && c.min.x <= a.max.x && a.min.y <= c.max.y && c.min.y <= a.max.y
                };
                for i in 0..bx.len() {
                    for j in 0..i {
                        if meet(&bx[i], &bx[j]) {
                            return Some(format!("obstacles[{j}] and obstacles[{i}] touch under `sealed` (§1.1: the robot squeezes)"));
                        }
                    }
                    if let Some(r) = b {
                        let o = &bx[i];
                        if o.min.x == r.min.x || o.min.y == r.min.y || o.max.x == r.max.x || o.max.y == r.max.y {
                            return Some(format!("obstacles[{i}] touches the room's walls under `sealed` (§1.1)"));
                        }
                    }
                }
                None
            }
            Precondition::ConvexQuarter | Precondition::Convex => {
                for (i, o) in s.obstacles.iter().enumerate() {
                    let v = o.outline();
                    if o.is_segment() || !is_convex(&v) {
                        return Some(format!("obstacles[{i}] is a {} that is not a convex polygon (§6)", o.kind()));
                    }
                    let ax = crate::sensor::outline_axis(&v);
                    if self == Precondition::ConvexQuarter && !ax.in_quarter() {
                        return Some(format!(
                            "obstacles[{i}] is angled at {:.4} rad, outside [0, π/2] (§6.1: {})",
                            ax.angle(),
                            if ax.rect { "its longest edge" } else { "a longest diagonal" }
                        ));
                    }
                }
                None
            }
            Precondition::StartAtCorner => {
                let r = b?;
                let st = s.start2();
                (!r.corners().contains(&st)).then(|| format!("the start ({}, {}) is not a corner of the room", st.x, st.y))
            }
            Precondition::ColumnScene => column_scene(s),
            Precondition::TargetAtCentre => {
                let r = b?;
                let c = p2((r.min.x + r.max.x) / 2.0, (r.min.y + r.max.y) / 2.0);
                match &s.target {
                    Target::Point(t) if t[0] == c.x && t[1] == c.y => None,
                    Target::Point(t) => Some(format!("the target ({}, {}) is not the room's centre ({}, {})", t[0], t[1], c.x, c.y)),
                    Target::Wall { .. } => None,
                }
            }
        }
    }
}

/// [`Precondition::ColumnScene`]: None when it holds, else the first place it fails.
fn column_scene(s: &Scene) -> Option<String> {
    let st = s.start2();
    match &s.target {
        Target::Wall { point, normal } if normal[1] == 0.0 && normal[0] != 0.0 && point[0] > st.x => {}
        _ => return Some("§8 needs a wall x = const east of the start".into()),
    }
    let mut cols: Vec<(f64, f64, usize)> = vec![]; // (left x, right extent, an obstacle index)
    for (i, o) in s.obstacles.iter().enumerate() {
        let (x0, x1) = match &o.shape {
            Shape::Segment { from, to } if from.x == to.x => (from.x, from.x),
            Shape::Rect { min, max } => (min.x, max.x),
            _ => return Some(format!("obstacles[{i}] is a {}, not a vertical segment or a rectangle (§8)", o.kind())),
        };
        if x0.fract() != 0.0 {
            return Some(format!("obstacles[{i}] has its left side at x = {x0}, not an integer (§8)"));
        }
        cols.push((x0, x1, i));
    }
    cols.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64, usize)> = vec![];
    for c in cols {
        match merged.last_mut() {
            Some(m) if m.0 == c.0 => m.1 = m.1.max(c.1),
            _ => merged.push(c),
        }
    }
    if let Some(f) = merged.first() {
        if st.x >= f.0 {
            return Some(format!("the start x = {} is not west of the first column (x = {}, obstacles[{}])", st.x, f.0, f.2));
        }
    }
    for w in merged.windows(2) {
        if w[0].1 >= w[1].0 {
            return Some(format!(
                "the column at x = {} reaches x = {}, leaving no free gap before the column at x = {} (obstacles[{}], §8)",
                w[0].0, w[0].1, w[1].0, w[1].2
            ));
        }
    }
    None
}

fn is_oriented_rect(s: &Shape) -> bool {
    match s {
        Shape::Rect { .. } => true,
        Shape::Polygon { vertices: v, .. } => {
            v.len() == 4 && (0..4).all(|k| {
                let (a, c) = (v[k], v[(k + 1) % 4]);
                (a.x == c.x) != (a.y == c.y)
            })
        }
        _ => false,
    }
}

/// A counter-clockwise outline is convex: no clockwise turn (exact), at least three vertices.
fn is_convex(v: &[crate::geom::P2]) -> bool {
    let n = v.len();
    n >= 3 && (0..n).all(|k| crate::geom::orient(v[k], v[(k + 1) % n], v[(k + 2) % n]) != crate::geom::Orientation::Cw)
}

/// One precondition of a strategy on a scene.
#[derive(Clone, Debug)]
pub struct Checked {
    pub precondition: Precondition,
    /// None: it holds.
    pub broken: Option<String>,
}

impl Checked {
    pub fn to_value(&self) -> serde_json::Value {
        serde_json::json!({
            "name": self.precondition.name(),
            "severity": match self.precondition.severity() { Severity::Refuse => "refuse", Severity::Assume => "assume" },
            "holds": self.broken.is_none(),
            "detail": self.broken.clone().unwrap_or_default(),
        })
    }
}

/// Every declared precondition of a strategy, checked on the scene.
pub fn check(scene: &Scene, declared: &[Precondition]) -> Vec<Checked> {
    declared.iter().map(|&p| Checked { precondition: p, broken: p.check(scene) }).collect()
}

/// The runner's verdict before the first motion: an error naming the first broken `Refuse`
/// precondition, or the names of the broken `Assume` ones.
pub fn gate(strategy: &str, scene: &Scene, declared: &[Precondition]) -> crate::Result<Vec<String>> {
    let checked = check(scene, declared);
    if let Some(c) = checked.iter().find(|c| c.broken.is_some() && c.precondition.severity() == Severity::Refuse) {
        return Err(crate::Error::Unsupported(format!(
            "{strategy}: precondition {} does not hold: {}",
            c.precondition.name(),
            c.broken.as_deref().unwrap_or("")
        )));
    }
    Ok(checked.into_iter().filter(|c| c.broken.is_some()).map(|c| c.precondition.name().to_string()).collect())
}
