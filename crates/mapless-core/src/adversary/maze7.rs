//! The maze7 adversary: the online version of Theorem 9.1's lower bound (§9, Figure 7). The
//! scene is `maze7` with k passages; which one is open is decided while the robot moves, and
//! it is the last one the robot tries.

use super::AdversaryInfo;
use crate::error::Error;
use crate::gen::maze7::{check_passages, passages_for_n, Maze7, MAX_PASSAGES};
use crate::geom::P2;
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene};
use crate::sensor::SensorKind;
use crate::space::SolidSet;
use crate::world::Adversary;

pub fn info() -> AdversaryInfo {
    AdversaryInfo {
        name: "maze7",
        summary: "Figure 7's maze (Theorem 9.1): each passage is sealed when the robot first gets near its hidden end, \
                  except the last one it tries, so every deterministic strategy pays ≥ (|V| − 10)/6; vision and tactile",
        params: vec![
            ParamSpec::int("passages", 0, Some(0.0), Some(MAX_PASSAGES as f64), "k (|V| = 6k + 10); 0: k = max(2, round(n/10))"),
            ParamSpec::int("depth", 20, Some(4.0), Some(1000.0), "the passages rise depth·k above the hallway (as family maze7)"),
        ],
        sensors: &[SensorKind::Vision, SensorKind::Tactile],
        build: |n: f64, p: &Params, _sensor: SensorKind| {
            let k = match p.i64("passages") {
                0 => passages_for_n(n),
                k => k as usize,
            };
            check_passages(k).map_err(|e| Error::Config(format!("adversary {e}")))?;
            let a = Maze7Adversary::new(Maze7::new(k, p.i64("depth") as usize));
            Ok((a.scene(), Box::new(a) as Box<dyn Adversary>))
        },
    }
}

/// The maze7 adversary. It starts from the maze with every passage open. The first time a
/// straight motion or a piece of boundary following would enter passage i's decision boxes
/// ([`Maze7::decision_boxes`]: the top of its rising run and its horizontal run, the only
/// places from which the robot could see or touch how the passage ends), the adversary decides
/// passage i: closed, unless it is the last undecided passage, which stays open. It decides from
/// the robot's motion only (the segment it is about to walk, up to its first block in the scene
/// as it stands: [`Adversary::sees_walked_part`]), never from what the strategy knows or plans.
///
/// **Closing** passage i raises Γ_{i+1}'s arm: the world gets the wedge
/// [`Maze7::wedge`] (sharing Γ_{i+1}'s arm top edge; under `sealed` touching the two are one
/// solid, the raised Γ_{i+1}), and the committed scene gets the raised Γ_{i+1} in place of
/// the flat one. So the scene the run ends in is plain `maze7` (every passage closed but the
/// one the robot found open) with |V| = 6k + 10, and d(S) is computed on it offline.
///
/// **Soundness (vision and tactile).** Before the decision the robot has been only outside
/// passage i's decision boxes, and from there no point of the wedge is visible (every sight
/// line into the horizontal run passes the bend's corner more steeply than the raised floor
/// climbs) or reachable, so committing it contradicts nothing sensed. The chamber of t is
/// reached only through an open passage, that is after every other passage was decided.
///
/// **The bound.** The robot reaches t only through the open passage, which is the last one it
/// entered the decision boxes of. Each of the k − 1 other passages cost it a walk up to the
/// top of the rising run and back down to the hallway (≈ 2·depth·k); d(S) ≈ depth·k + O(k). So
/// R(S) ≥ (2(k − 1)·(depth·k − O(1)) + d(S)), and with the default depth this is ≥ k·d(S) =
/// (|V| − 10)/6 · d(S), the theorem's bound (Theorem 9.1 for deterministic strategies, where the
/// adversary can wait).
pub struct Maze7Adversary {
    maze: Maze7,
    decided: Vec<bool>,
    /// The passages in the order they were decided (the last one is the open one).
    pub order: Vec<usize>,
}

impl Maze7Adversary {
    pub fn new(maze: Maze7) -> Maze7Adversary {
        let k = maze.k;
        Maze7Adversary { maze, decided: vec![false; k], order: vec![] }
    }

    /// The scene the robot starts in: every passage open.
    pub fn scene(&self) -> Scene {
        self.maze.scene(format!("adversary:maze7-k{}", self.maze.k), &vec![false; self.maze.k])
    }

    fn decide(&mut self, i: usize, set: &mut SolidSet, committed: &mut [Obstacle]) {
        self.decided[i] = true;
        self.order.push(i);
        if self.decided.iter().all(|&d| d) {
            return; // the last one tried: open
        }
        let g = self.maze.gate_index(i);
        set.push(&self.maze.wedge(i), g);
        committed[g] = self.maze.gamma(g, true);
    }
}

/// The parameter in [0, 1] where segment p→q first meets the closed box [lo, hi], if it does
/// (slab method; a motion that grazes the box counts, which only decides a passage earlier,
/// and an earlier decision is always sound).
fn enters_box(p: P2, q: P2, lo: P2, hi: P2) -> Option<f64> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (a, d, l, h) in [(p.x, q.x - p.x, lo.x, hi.x), (p.y, q.y - p.y, lo.y, hi.y)] {
        if d == 0.0 {
            if a < l || a > h {
                return None;
            }
        } else {
            let (mut u, mut v) = ((l - a) / d, (h - a) / d);
            if u > v {
                std::mem::swap(&mut u, &mut v);
            }
            t0 = t0.max(u);
            t1 = t1.min(v);
            if t0 > t1 {
                return None;
            }
        }
    }
    Some(t0)
}

impl Adversary for Maze7Adversary {
    /// Shown each piece of boundary following too: bug2 follows walls into passages.
    fn sees_follow_pieces(&self) -> bool {
        true
    }
    /// Decide only passages the robot actually gets near: a motion sent through walls (to t,
    /// say) is shown up to where it would stop.
    fn sees_walked_part(&self) -> bool {
        true
    }
    fn before_motion(&mut self, from: P2, to: P2, set: &mut SolidSet, committed: &mut Vec<Obstacle>) {
        // Passages this motion would enter, in the order it would enter them.
        let mut hit: Vec<(f64, usize)> = (0..self.maze.k)
            .filter(|&i| !self.decided[i])
            .filter_map(|i| {
                let t = self.maze.decision_boxes(i).iter().filter_map(|&(lo, hi)| enters_box(from, to, lo, hi)).fold(f64::INFINITY, f64::min);
                t.is_finite().then_some((t, i))
            })
            .collect();
        hit.sort_by(|a, b| a.partial_cmp(b).unwrap());
        for (_, i) in hit {
            self.decide(i, set, committed);
        }
    }
}
