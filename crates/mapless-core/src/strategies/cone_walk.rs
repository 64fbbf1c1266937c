//! `cone-walk`: the memoryless random walk of §9, Theorem 9.3 (Blum, Raghavan & Schieber).
//!
//! At each node the robot looks out for the nearest visible obstacle vertex in each of the
//! twelve cones [πi/6, π(i+1)/6) ([`crate::robot::Robot::cones`]); with v_1..v_k at distances
//! d_1..d_k it goes to v_i with probability (1/d_i)/Σ_j(1/d_j), drawing from the run's seeded
//! rng. Theorem 9.3: the expected distance walked is at most 50.4|V|·d_st(S) (Lemma 9.2's
//! ℓ_st ≤ 2.1·d_st and Chandra et al.'s 2mℓ with m ≤ 12|V|).
//!
//! **Memoryless**: `ConeWalk` has no fields and `navigate` keeps nothing from one node to the
//! next; each step reads the current [`ConeView`] only. The strategy never calls
//! `Robot::known` or `Robot::trace`.
//!
//! Choices: the paper's walk stops on arriving at t; the (and this) walk goes straight
//! to t as soon as t is visible (t is then the nearest visible *target*, a shortcut the
//! lemma's graph with t as a node only shortens). A memoryless robot cannot prove that t is
//! unreachable: when it is, the walk ends when the world's budget runs out (`budget: …`),
//! never with a claim, except in one case: nothing visible from where it stands (no vertex,
//! not t). Then the free region around the robot shows no window (a window of a visibility
//! region ends at an obstacle vertex), so the robot sees the whole region, and t is not in it:
//! `unreachable`. (This happens when the start is sealed in, e.g. on an edge two obstacles
//! share under `sealed`.)

use crate::params::Params;
use crate::robot::Robot;
use crate::motion::Stop;
use crate::precondition::Precondition;
use crate::sensor::{ConeView, SensorKind};
use crate::strategies::{no_theorem, StrategyInfo};
use crate::strategy::{Outcome, Strategy};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Theorem 9.3's constant: expected walked ≤ 50.4·|V|·d_st(S).
pub const RATIO_PER_VERTEX: f64 = 50.4;

pub struct ConeWalk;

pub fn info() -> StrategyInfo {
    StrategyInfo {
        name: "cone-walk",
        summary: "memoryless random walk on the 12-cone graph G(S): nearest visible vertex per cone, chosen with probability ∝ 1/distance",
        citation: "§9, Theorem 9.3 (with Lemma 9.2); expected ratio ≤ 50.4|V|",
        sensors: &[SensorKind::Vision],
        params: vec![],
        // The bound is in |V|, not n: RATIO_PER_VERTEX, used by the §9 bench.
        theorem: no_theorem,
        build: |_: &Params| Box::new(ConeWalk),
        preconditions: &[Precondition::PointTarget],
    }
}

/// The next node: v_i with probability (1/d_i)/Σ_j(1/d_j). `None` when no cone holds a vertex.
pub fn choose(view: &ConeView, rng: &mut ChaCha8Rng) -> Option<crate::geom::P2> {
    let seen = view.seen();
    let total: f64 = seen.iter().map(|&(_, d)| 1.0 / d).sum();
    if seen.is_empty() {
        return None;
    }
    let mut r = rng.gen::<f64>() * total;
    for &(v, d) in &seen {
        r -= 1.0 / d;
        if r < 0.0 {
            return Some(v);
        }
    }
    seen.last().map(|&(v, _)| v)
}

impl Strategy for ConeWalk {
    fn navigate(&mut self, robot: &mut Robot, rng: &mut ChaCha8Rng) -> Outcome {
        let t = robot.target_point().expect("precondition: a point target");
        loop {
            if robot.reached() {
                return Outcome::Reached;
            }
            let view = robot.cones();
            let (goal, what) = if view.target_visible {
                (t, "the visible target")
            } else {
                match choose(&view, rng) {
                    Some(v) => (v, "a visible vertex"),
                    None => {
                        return Outcome::Unreachable(
                            "nothing visible from here (no vertex, not the target): the target is not in the robot's free region".into(),
                        )
                    }
                }
            };
            match robot.move_to(goal) {
                Stop::Target => return Outcome::Reached,
                Stop::Arrived => {}
                Stop::Budget => return Outcome::Budget("distance or motion budget exhausted".into()),
                Stop::Contact(c) => {
                    return Outcome::Failed(format!("blocked at {:?} on the way to {what}", c.point));
                }
                other => return Outcome::Failed(format!("unexpected stop {other:?}")),
            }
        }
    }
}
