//! The column-scene fast path (§8): a world for scenes that satisfy
//! `precondition::ColumnScene`, with §8's vision rule stated directly: a robot in the free gap
//! before a column sees that whole column (the general world's look gives exactly that on these
//! scenes: `tests/randomized_wall.rs` checks it at every stop). It moves the robot along axis-
//! parallel legs only (vertical inside a gap, horizontal anywhere), exactly: a horizontal leg at
//! height y is blocked by the first column it crosses whose obstacles' open y intervals hold y
//! (a segment's tip and a seam between touching obstacles pass, §1.1's squeeze rule).
//!
//! Why it exists: the general world's look scans every obstacle in sight, and from a gap the
//! robot sees far through the next columns' gaps, so a run costs about n² at n columns (8 s at
//! n = 4096). Here a look is one column, and a run costs about n log n plus the server
//! algorithm's work. `randomized-wall` runs on either ([`ColumnView`]); the differential test
//! in `tests/randomized_wall.rs` holds the two traces equal bit for bit.

use crate::geom::{p2, P2};
use crate::kserver::requests::{columns_of_scene, merge_open, Column};
use crate::motion::Stop;
use crate::robot::Robot;
use crate::scene::{Scene, Target};

/// The next column east of the robot, as a column-scene robot sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct SeenColumn {
    pub x: f64,
    pub right: f64,
    /// Its obstacles' y intervals [min y, max y].
    pub blocks: Vec<(f64, f64)>,
}

/// What `randomized-wall` needs from a world: where it is, the wall, a look at the next column,
/// and axis-parallel motions.
pub trait ColumnView {
    fn position(&self) -> P2;
    fn target(&self) -> &Target;
    fn reached(&self) -> bool;
    /// Look (vision), and return the next column east of the robot that it has seen (the least
    /// left x east of it), if any.
    fn next_column(&mut self) -> Option<SeenColumn>;
    fn move_to(&mut self, q: P2) -> Stop;
}

impl ColumnView for Robot<'_> {
    fn position(&self) -> P2 {
        Robot::position(self)
    }
    fn target(&self) -> &Target {
        Robot::target(self)
    }
    fn reached(&self) -> bool {
        Robot::reached(self)
    }
    fn next_column(&mut self) -> Option<SeenColumn> {
        let x = Robot::position(self).x;
        self.look();
        let boxes: Vec<_> = self.known().iter().map(|k| k.aabb()).filter(|b| b.min.x > x).collect();
        let cx = boxes.iter().map(|b| b.min.x).reduce(f64::min)?;
        let mut c = SeenColumn { x: cx, right: cx, blocks: vec![] };
        for b in boxes.iter().filter(|b| b.min.x == cx) {
            c.blocks.push((b.min.y, b.max.y));
            c.right = c.right.max(b.max.x);
        }
        Some(c)
    }
    fn move_to(&mut self, q: P2) -> Stop {
        Robot::move_to(self, q)
    }
}

/// The fast world for a column scene.
pub struct ColumnWorld {
    target: Target,
    wall_x: f64,
    cols: Vec<Column>,
    /// Each column's merged open intervals.
    open: Vec<Vec<(f64, f64)>>,
    pos: P2,
    trace: Vec<P2>,
    walked: f64,
    max_distance: f64,
    reached: bool,
}

impl ColumnWorld {
    /// The fast world of `scene`, which must satisfy the column-scene precondition (checked).
    pub fn new(scene: &Scene, max_distance: f64) -> crate::Result<ColumnWorld> {
        if let Some(why) = crate::precondition::Precondition::ColumnScene.check(scene) {
            return Err(crate::Error::Unsupported(format!("column fast path: {why}")));
        }
        let Target::Wall { point, .. } = &scene.target else { unreachable!("checked") };
        let cols = columns_of_scene(scene);
        let open = cols.iter().map(|c| merge_open(c.blocks.iter().map(|&(a, b)| (a, b)).collect())).collect();
        let s = scene.start2();
        Ok(ColumnWorld {
            target: scene.target.clone(),
            wall_x: point[0],
            cols,
            open,
            pos: s,
            trace: vec![s],
            walked: 0.0,
            max_distance,
            reached: false,
        })
    }
    pub fn trace(&self) -> &[P2] {
        &self.trace
    }
    pub fn walked(&self) -> f64 {
        self.walked
    }
    /// The first column whose left x is > x.
    fn first_after(&self, x: f64) -> usize {
        self.cols.partition_point(|c| c.x <= x)
    }
    fn step(&mut self, q: P2) {
        self.walked += self.pos.dist(q);
        self.pos = q;
        self.trace.push(q);
    }
}

impl ColumnView for ColumnWorld {
    fn position(&self) -> P2 {
        self.pos
    }
    fn target(&self) -> &Target {
        &self.target
    }
    fn reached(&self) -> bool {
        self.reached
    }
    fn next_column(&mut self) -> Option<SeenColumn> {
        let c = self.cols.get(self.first_after(self.pos.x))?;
        Some(SeenColumn { x: c.x, right: c.right, blocks: c.blocks.clone() })
    }
    /// Axis-parallel legs only: vertical inside a gap, horizontal eastward.
    fn move_to(&mut self, q: P2) -> Stop {
        let p = self.pos;
        if self.reached {
            return Stop::Target;
        }
        let left = self.max_distance - self.walked;
        let d = p.dist(q);
        if q.x == p.x {
            let i = self.first_after(p.x);
            let inside = i > 0 && self.cols[i - 1].right >= p.x;
            assert!(!inside, "column fast path: a vertical leg at x = {} inside a column", p.x);
            if d > left {
                let t = left / d;
                self.step(p2(p.x, p.y + (q.y - p.y) * t));
                return Stop::Budget;
            }
            self.step(q);
            return Stop::Arrived;
        }
        assert!(q.y == p.y && q.x > p.x, "column fast path: only vertical legs and legs due east");
        let goal_x = q.x.min(self.wall_x);
        let mut i = self.first_after(p.x);
        while i < self.cols.len() && self.cols[i].x <= goal_x {
            if self.open[i].iter().any(|&(a, b)| a < p.y && p.y < b) {
                let c = p2(self.cols[i].x, p.y);
                if c.x - p.x > left {
                    break;
                }
                self.step(c);
                return Stop::Contact(crate::sensor::Touch {
                    point: c,
                    tangent: p2(0.0, -1.0),
                    at_corner: false,
                    obstacle: None,
                    wall: false,
                });
            }
            i += 1;
        }
        let end = p2(goal_x, p.y);
        if end.x - p.x > left {
            self.step(p2(p.x + left, p.y));
            return Stop::Budget;
        }
        self.step(end);
        if goal_x >= self.wall_x {
            self.reached = true;
            return Stop::Target;
        }
        Stop::Arrived
    }
}
