//! `point-to-point`: §4 of the paper, Theorem 4.1 (ratio O(√n) for point targets among oriented
//! rectangles); tactile robot, §5.
//!
//! With t = (n, n) north-east of s (any other position by mirroring the frame):
//! 1. a greedy ⟨+x,+y⟩ path from s to a point s' sharing a coordinate with t (say y);
//! 2. the wall sweep of §2 from s' to a point (n, y0) on the line x = n through t;
//! 3. (mirrored so that y0 ≥ n) a greedy ⟨−y,−x⟩ path P from (n, y0) back to a point (x0, n);
//!    "the path from s' to (n, y0) … never decreases in x", so P reaches y = n at x0 ≥ x(s');
//! 4. the room algorithm of Theorem 3.2 with P as the monotone path (the "room walls").
//!
//! ## Choices where the paper leaves one
//! - **The sweep's n** is the distance from s' to the line x = n (the wall problem it solves),
//!   at least 1; W_f then bounds the room's height as in the proof.
//! - **s' on x = n instead** (the greedy path met t's abscissa first): the frame is swapped, so the
//!   sweep goes north to the line y = n; the rest is the same by symmetry.
//! - **The room version** is a parameter (`version`, default recursive as in Theorem 3.2).

use super::kit::{fail, greedy, outcome_of, Compass, Frame, GreedyEnd, Limits, FramedRobot, PathPos, HaltOr};
use super::room_find::{Room, RoomStats, Version};
use super::wall_sweep::{sweep, SweepGoal, SweepStats};
use crate::geom::{p2, P2};
use crate::precondition::Precondition as Pre;
use crate::robot::Robot;
use crate::sensor::SensorKind;
use crate::params::{ParamSpec, Params};
use crate::strategies::{SQRT_N, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;

pub struct PointToPoint {
    version: Version,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "point-to-point",
        summary: "greedy to s', wall sweep to t's line, greedy back (a monotone path), then the room algorithm",
        citation: "§4, Theorem 4.1 (uses §2 and §3, Theorem 3.2); tactile §5",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![ParamSpec::choice(
            "version",
            &["recursive", "nonrecursive"],
            "recursive",
            "the room algorithm's version (§3)",
        )],
        theorem: |_| Some(SQRT_N),
        build: |p: &Params| Box::new(PointToPoint { version: Version::parse(p.str("version")) }),
        preconditions: &[Pre::PointTarget, Pre::OrientedRects, Pre::UnitDisc, Pre::SqueezeOrApart, Pre::NoRoom],
    }
}

/// What the four phases measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct P2pStats {
    pub greedy1: f64,
    pub sweep: f64,
    pub greedy2: f64,
    pub room: f64,
    pub sweep_stats: SweepStats,
    pub room_stats: RoomStats,
    /// The room's sides (x extent, y extent) in the room's frame.
    pub room_size: (f64, f64),
}

pub fn navigate_stats(robot: &mut Robot, version: Version) -> (Outcome, P2pStats) {
    let mut st = P2pStats::default();
    let r = run_p2p(robot, version, &mut st);
    let out = outcome_of(robot, r, "point-to-point ended away from the target");
    (out, st)
}

fn run_p2p(robot: &mut Robot, version: Version, st: &mut P2pStats) -> HaltOr<()> {
    let tw = match robot.target_point() {
        Some(t) => t,
        None => return fail("point-to-point needs a point target (§4)"),
    };
    let sw = robot.position();
    // Frame F1: t north-east of s.
    let f1 = Frame::new(tw.x < sw.x, tw.y < sw.y, false);
    let mut nav = FramedRobot::new(robot, f1);
    let t = f1.to_local(tw);
    // 1. Greedy ⟨+x,+y⟩ to s'.
    let w0 = nav.walked();
    let g = greedy(&mut nav, Compass::E, Compass::N, Limits { a: Some(t.x), b: Some(t.y), path: None, far: 0.0 });
    st.greedy1 = nav.walked() - w0;
    let g = g?;
    // F2: the sweep walks "east" to t's line; in F2, s' has t's y.
    let f2 = match g.end {
        GreedyEnd::BLimit => f1,
        _ => f1.swapped(),
    };
    let mut nav2 = nav.with(f2);
    let t2 = f2.to_local(tw);
    let s2 = nav2.pos();
    if s2.y != t2.y {
        return fail(format!("point-to-point: s' = ({}, {}) is not on t's line", s2.x, s2.y));
    }
    // 2. The wall sweep to x = t.x.
    let w1 = nav2.walked();
    let n_sweep = (t2.x - s2.x).max(1.0);
    let mut ss = SweepStats::default();
    let r = sweep(&mut nav2, n_sweep, s2.y, SweepGoal { x_goal: Some(t2.x), tilt: None }, 4.0 * n_sweep, &mut ss);
    st.sweep = nav2.walked() - w1;
    st.sweep_stats = ss;
    r?;
    // 3. Mirror so that y0 ≥ n; greedy ⟨−y,−x⟩ back to y = n.
    let p = nav2.pos();
    let f3 = if p.y < t2.y { f2.mirror_y() } else { f2 };
    let mut nav3 = nav2.with(f3);
    let t3 = f3.to_local(tw);
    let w2 = nav3.walked();
    let back = greedy(&mut nav3, Compass::S, Compass::W, Limits { a: Some(-t3.y), b: None, path: None, far: 0.0 });
    st.greedy2 = nav3.walked() - w2;
    let back = back?;
    // 4. The room of Theorem 3.2: mirror y so that t is north-east of P; P read from (x0, n).
    let f4 = f3.mirror_y();
    let mut nav4 = nav3.with(f4);
    let t4 = f4.to_local(tw);
    let mut path: Vec<P2> = back.points.iter().map(|&q| p2(q.x, -q.y)).collect();
    path.reverse();
    let path = dedup(path);
    let first = path[0];
    st.room_size = (t4.x - first.x, t4.y - path.last().unwrap().y);
    let mut room = Room::new(version, 0.0);
    let w3 = nav4.walked();
    let at = PathPos { seg: 0, pt: nav4.pos() };
    let r = room.from_path(&mut nav4, t4, path, at, 0);
    st.room = nav4.walked() - w3;
    st.room_stats = room.stats;
    r?;
    Ok(())
}

/// The path without repeated consecutive points (at least two points: a lone point twice).
pub fn dedup(v: Vec<P2>) -> Vec<P2> {
    let mut out: Vec<P2> = vec![];
    for p in v {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    if out.len() == 1 {
        out.push(out[0]);
    }
    out
}

impl Strategy for PointToPoint {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        navigate_stats(robot, self.version).0
    }
}
