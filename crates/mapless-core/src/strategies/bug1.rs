//! `bug1`: Lumelsky and Stepanov's Bug1 (V. J. Lumelsky and A. A. Stepanov, "Path-planning
//! strategies for a point mobile automaton moving amidst unknown obstacles of arbitrary shape",
//! Algorithmica 2 (1987) 403–430; [21] in the paper, §1.3). The robot heads straight for the
//! target; on a hit at H it goes round the *whole* obstacle back to H, remembering the point L of
//! the boundary closest to the target, returns to L the shorter way round, and leaves there
//! towards the target. If the way to the target at L runs into the obstacle, the target is
//! unreachable. Bound (their Theorem 1): walked ≤ D + 1.5·Σ pᵢ over the obstacles met, D the
//! start–target distance and pᵢ their perimeters (one full loop, then at most half of it back).
//!
//! It needs only touch, so vision and tactile runs walk the same path.
//! Choices: the robot turns left (or `turn=right`, fixed once as the original's "local
//! direction"); L is the first point of the loop (in walking order) at the least distance; it
//! is found on the robot's own trace of the loop (the robot remembers where it walked). For a
//! wall target the distance is the distance to the wall and the straight way is the wall's
//! normal. Of points tied at the least distance (a zero-width wall's two sides), one with the
//! target on the walk's free side wins.
//!
//! Known limit: Lumelsky and Stepanov's obstacles have interiors. On a zero-width wall
//! (`segment`) reached from the far side of the target, the return the short way can end on
//! the wall's near side and the run then reports the target unreachable
//! (`tests/world_seam.rs::bug1_zero_width_wall_twin`, ignored; tests/world_property.rs counts
//! these runs on scenes with segments).

use super::kit::{goal_heading, goal_point};
use crate::geom::{orient_i, p2, P2};
use crate::motion::{Heading, Side, Stop, Until};
use crate::params::{ParamSpec, Params};
use crate::robot::Robot;
use crate::scene::Target;
use crate::sensor::SensorKind;
use crate::strategies::{no_theorem, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;

pub struct Bug1 {
    side: Side,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "bug1",
        summary: "Lumelsky-Stepanov Bug1: go round each obstacle met, leave at its point closest to the target",
        citation: "Lumelsky & Stepanov 1987, Algorithmica 2 ([21] in the paper, §1.3); bound D + 1.5 Σ p_i",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![ParamSpec::choice("turn", &["left", "right"], "left", "which hand keeps the obstacle")],
        theorem: no_theorem,
        build: |p: &Params| Box::new(Bug1 { side: if p.str("turn") == "left" { Side::Left } else { Side::Right } }),
        preconditions: &[],
    }
}

/// Distance from `x` to the target (point, or wall).
fn goal_dist(robot: &Robot, x: P2) -> f64 {
    match robot.target() {
        Target::Point(t) => x.dist(p2(t[0], t[1])),
        Target::Wall { point, normal } => {
            (crate::motion::wall_side(x, point, normal) / p2(normal[0], normal[1]).norm()).abs()
        }
    }
}

/// The point of segment a→b closest to the target, exact in the coordinate across an
/// axis-parallel segment (its own); for a wall target, the nearer end (the distance is linear).
/// Computed from the segment's ends in a fixed order (the smaller first), so that a segment
/// walked both ways (a zero-width wall's two sides) gives the same point bit for bit.
fn closest_on(robot: &Robot, a: P2, b: P2) -> P2 {
    let (a, b) = if (a.x, a.y) <= (b.x, b.y) { (a, b) } else { (b, a) };
    let Some(t) = robot.target_point() else {
        return if goal_dist(robot, b) < goal_dist(robot, a) { b } else { a };
    };
    if a.x == b.x {
        return p2(a.x, t.y.clamp(a.y.min(b.y), a.y.max(b.y)));
    }
    if a.y == b.y {
        return p2(t.x.clamp(a.x.min(b.x), a.x.max(b.x)), a.y);
    }
    let d = b.sub(a);
    let u = (t.sub(a).dot(d) / d.dot(d)).clamp(0.0, 1.0);
    if u <= 0.0 {
        a
    } else if u >= 1.0 {
        b
    } else {
        a.lerp(b, u)
    }
}

fn budget() -> Outcome {
    Outcome::Budget("distance or motion budget exhausted".into())
}

impl Strategy for Bug1 {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        loop {
            if robot.reached() {
                return Outcome::Reached;
            }
            let goal = goal_point(robot, robot.position());
            match robot.move_to(goal) {
                Stop::Target => return Outcome::Reached,
                Stop::Budget => return budget(),
                Stop::Arrived => {
                    if robot.reached() {
                        return Outcome::Reached;
                    }
                    continue; // a wall's foot computed a hair off the wall: head again
                }
                Stop::Contact(_) => {}
                other => return Outcome::Failed(format!("unexpected stop: {other:?}")),
            }
            // The whole loop round the obstacle, back to the hit point.
            let start = robot.trace().len() - 1;
            match robot.follow(self.side, &[Until::FullLoop]) {
                Stop::Target => return Outcome::Reached,
                Stop::Budget => return budget(),
                Stop::Met(_, Until::FullLoop) => {}
                other => return Outcome::Failed(format!("unexpected stop while going round: {other:?}")),
            }
            let lap: Vec<P2> = robot.trace()[start..].to_vec();
            // L: the first point of the lap at the least distance to the target, and its arc
            // position along the lap. A zero-width wall's two sides tie (the same points): of
            // tied points, one where the target lies on the free side of the walk wins (the
            // obstacle is on the walk's `side`), so that the way to the target is open there.
            let obstacle_side = if self.side == Side::Left { 1 } else { -1 };
            let open_at = |robot: &Robot, a: P2, b: P2, c: P2| orient_i(a, b, goal_point(robot, c)) != obstacle_side;
            // Ties are exact: the distances are computed the same way from the same points (a
            // segment walked both ways gives the same point, `closest_on`), so equal is equal.
            let (mut best, mut best_d, mut best_s, mut best_open, mut s) = (lap[0], goal_dist(robot, lap[0]), 0.0, false, 0.0);
            let mut best_piece: Option<(P2, P2)> = None;
            for w in lap.windows(2) {
                if w[0] == w[1] {
                    continue;
                }
                let c = closest_on(robot, w[0], w[1]);
                let dc = goal_dist(robot, c);
                let open = open_at(robot, w[0], w[1], c);
                if dc < best_d || (dc == best_d && open && !best_open) {
                    (best, best_d, best_s, best_open) = (c, dc, s + w[0].dist(c), open);
                    best_piece = Some((w[0], w[1]));
                }
                s += w[0].dist(w[1]);
            }
            let perimeter = s;
            if let Some((a, b)) = best_piece {
                if best != a && best != b {
                    // L interpolated on an oblique piece of the lap is a rounding off the edge's
                    // line: the world records it on that piece's edge, and the return to L below
                    // is decided by feature (issue 9), not within a distance of it.
                    robot.place_on_walked_piece(a, b, best);
                }
            }
            if best_s > 0.0 {
                // Back to L the shorter way round (the lap's own direction or the other).
                let side = if best_s <= perimeter - best_s { self.side } else { self.side.flip() };
                match robot.follow(side, &[Until::Point(best)]) {
                    Stop::Target => return Outcome::Reached,
                    Stop::Budget => return budget(),
                    Stop::Met(..) => {}
                    other => return Outcome::Failed(format!("unexpected stop while returning to the leave point: {other:?}")),
                }
            }
            if robot.reached() {
                return Outcome::Reached;
            }
            // At L the straight way to the target runs into the obstacle: unreachable
            // (Lumelsky and Stepanov's test).
            // Both local feels must say so: at a zero-width wall reached from its other side
            // the touched surface is the wall's line either way, and the free feel decides.
            let goal = match goal_heading(robot) {
                Heading::Toward(t) => t,
                Heading::Dir(d) => robot.position().add(d),
            };
            let blocked = |robot: &mut Robot| robot.into_touched(goal) && !robot.free_toward(goal);
            if blocked(robot) {
                return Outcome::Unreachable("the way to the target from the obstacle's closest point runs into it".into());
            }
        }
    }
}
