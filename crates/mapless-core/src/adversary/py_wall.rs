//! The PY wall adversary: the lower bound for the wall problem of Papadimitriou and
//! Yannakakis ([26] in the paper, §1.3: every deterministic strategy has ratio Ω(√n) for
//! oriented rectangles and a wall at distance n).

use super::AdversaryInfo;
use crate::error::{Error, Result};
use crate::geom::{p2, P2};
use crate::params::Params;
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use crate::sensor::SensorKind;
use crate::space::SolidSet;
use crate::world::Adversary;
use serde_json::Map;

pub fn info() -> AdversaryInfo {
    AdversaryInfo {
        name: "py-wall",
        summary: "Papadimitriou-Yannakakis' wall: a 1 × 2√n column committed wherever the robot first enters a strip, \
                  ratio Ω(√n) (§1.3, [26]); tactile only",
        params: vec![],
        sensors: &[SensorKind::Tactile],
        build: |n: f64, _: &Params, sensor: SensorKind| {
            let a = PyWall::new(p2(0.0, 0.0), n, sensor)?;
            Ok((a.scene(), Box::new(a) as Box<dyn Adversary>))
        },
    }
}

/// The PY wall adversary. The wall is x = x_s + n; the obstacle columns are the strips
/// x ∈ [x_s + 2k + 1, x_s + 2k + 2], k = 0, 1, … (columns at x = 1, 3, 5, … from the start),
/// each holding at most one obstacle, 1 wide and 2√n tall. The first time a straight motion
/// would enter a strip (crossing its west side), the adversary commits that strip's obstacle
/// centred on the y where the motion enters, so the robot is stopped at the middle of its west
/// face: √n from either corner, which it pays (at least) to pass the column. Offline, some
/// horizontal line crosses few of the obstacles, so d(S) stays O(n) while the robot pays
/// Ω(√n) per column: ratio Ω(√n).
///
/// **Soundness (tactile only).** The robot's trace never entered an unvisited strip's interior
/// (every entry from the west commits the strip, and boundary following only runs along
/// committed obstacles, inside their own strip), so a new obstacle there overlaps nothing the
/// robot has walked or touched, nor any other obstacle (strips are disjoint).
///
/// **Why not vision.** Under vision (§1.1) the robot sees every obstacle in its line of sight:
/// an empty strip in view *is* information (there is nothing there), and committing an obstacle
/// into it later would contradict what the robot saw. PY's vision construction needs a
/// different, more delicate scene; this adversary refuses vision with an error instead of being
/// unsound.
pub struct PyWall {
    start: P2,
    n: f64,
    half: f64,
    placed: std::collections::BTreeSet<i64>,
}

impl PyWall {
    pub fn new(start: P2, n: f64, sensor: SensorKind) -> Result<PyWall> {
        if sensor == SensorKind::Vision {
            return Err(Error::Unsupported(
                "the PY wall adversary is sound only for a tactile robot: under vision the robot sees the empty \
                 columns ahead, and placing an obstacle there later would contradict what it saw"
                    .into(),
            ));
        }
        if !(n.is_finite() && n >= 4.0) {
            return Err(Error::Config(format!("adversary py-wall: n must be at least 4, got {n}")));
        }
        Ok(PyWall { start, n, half: n.sqrt(), placed: Default::default() })
    }

    /// The number of columns between the start and the wall.
    pub fn columns(&self) -> i64 {
        ((self.n - 2.0) / 2.0).floor() as i64 + 1
    }

    /// The scene the robot starts in: empty, the wall at distance n to the east.
    pub fn scene(&self) -> Scene {
        Scene {
            name: format!("adversary:py-wall-n{}", self.n),
            dim: 2,
            start: vec![self.start.x, self.start.y],
            target: Target::Wall { point: vec![self.start.x + self.n, self.start.y], normal: vec![1.0, 0.0] },
            bounds: None,
            obstacles: vec![],
            touching: Touching::Squeeze,
            extra: Map::new(),
        }
    }
}

impl Adversary for PyWall {
    fn before_motion(&mut self, from: P2, to: P2, set: &mut SolidSet, committed: &mut Vec<Obstacle>) {
        if to.x <= from.x {
            return;
        }
        let x0 = self.start.x;
        // Strips whose west side x_w = x0 + 2k + 1 the motion crosses (from.x ≤ x_w < to.x).
        let kmin = (((from.x - x0 - 1.0) / 2.0).ceil() as i64).max(0);
        let kmax = self.columns() - 1;
        for k in kmin..=kmax {
            let xw = x0 + 2.0 * k as f64 + 1.0;
            if xw >= to.x {
                break;
            }
            if xw < from.x {
                continue;
            }
            if self.placed.contains(&k) {
                continue;
            }
            // First unvisited strip the motion enters: commit its obstacle, centred on the entry.
            let t = (xw - from.x) / (to.x - from.x);
            let y = from.y + (to.y - from.y) * t;
            let ob = Obstacle::new(Shape::Rect { min: p2(xw, y - self.half), max: p2(xw + 1.0, y + self.half) });
            let idx = committed.len();
            committed.push(ob.clone());
            set.push(&ob, idx);
            self.placed.insert(k);
            break;
        }
    }
}
