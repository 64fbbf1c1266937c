//! `greedy`: head for the target; on contact, go round the obstacle the shorter way until the
//! heading towards the target opens, then resume. It can fail (a trap, a non-convex pocket), and
//! then it says so. The baseline the paper's strategies are measured against.
//!
//! Choices: "the shorter way" is computed on the whole outline under vision (the boundary
//! distance to the first corner from which the target heading is open); under tactile the robot
//! cannot know it and takes the way that turns least from the target heading. It gives up when
//! it hits the same point twice (a loop) or goes all the way round an obstacle.

use super::kit::{goal_heading, goal_point, shorter_side, tactile_side};
use crate::robot::Robot;
use crate::sensor::SensorKind;
use crate::motion::{Stop, Until};
use crate::params::{ParamSpec, Params};
use crate::strategies::{no_theorem, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand_chacha::ChaCha8Rng;

pub struct Greedy {
    max_hits: i64,
}

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "greedy",
        summary: "head for the target; go round each obstacle the shorter way and resume",
        citation: "baseline (§1.3: the simple heuristics the paper's strategies improve on)",
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        params: vec![ParamSpec::int("max_hits", 100000, Some(1.0), None, "give up after this many contacts")],
        theorem: no_theorem,
        build: |p: &Params| Box::new(Greedy { max_hits: p.i64("max_hits") }),
        preconditions: &[],
    }
}

impl Strategy for Greedy {
    fn navigate(&mut self, robot: &mut Robot, _rng: &mut ChaCha8Rng) -> Outcome {
        let mut hits: Vec<crate::geom::P2> = vec![];
        loop {
            if robot.reached() {
                return Outcome::Reached;
            }
            let goal = goal_point(robot, robot.position());
            match robot.move_to(goal) {
                Stop::Target => return Outcome::Reached,
                Stop::Budget => return Outcome::Budget("distance or motion budget exhausted".into()),
                Stop::Arrived => {
                    if robot.reached() {
                        return Outcome::Reached;
                    }
                    continue;
                }
                Stop::Contact(touch) => {
                    // A loop is the same contact point exactly. Exact equality is enough: the
                    // robot leaves a boundary only at a vertex (`Opens` is met at vertices, which
                    // are input coordinates), so going round a loop it starts the same motion
                    // from the same point towards the same goal, and the world computes the same
                    // contact bit for bit. (A relative allowance, 1e-9·|x|, made far-apart hits
                    // "the same" once |x| ≈ 2^40.)
                    let x = touch.point;
                    if hits.contains(&x) {
                        return Outcome::Failed("loop: hit the same point twice".into());
                    }
                    if hits.len() as i64 >= self.max_hits {
                        return Outcome::Failed(format!("gave up after {} contacts", self.max_hits));
                    }
                    hits.push(x);
                    let side = match (&touch.obstacle, robot.sensor()) {
                        (Some(ob), SensorKind::Vision) => shorter_side(ob, x, goal),
                        _ => tactile_side(touch.tangent, x, goal),
                    };
                    let heading = goal_heading(robot);
                    match robot.follow(side, &[Until::Opens(heading), Until::FullLoop]) {
                        Stop::Target => return Outcome::Reached,
                        Stop::Budget => return Outcome::Budget("distance or motion budget exhausted".into()),
                        Stop::Met(_, Until::FullLoop) => {
                            return Outcome::Failed("went all the way round an obstacle".into())
                        }
                        Stop::Met(..) => {}
                        other => return Outcome::Failed(format!("unexpected stop while following: {other:?}")),
                    }
                }
                other => return Outcome::Failed(format!("unexpected stop: {other:?}")),
            }
        }
    }
}
