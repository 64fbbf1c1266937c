//! The scene family `maze7`: Figure 7's maze (§9, Theorem 9.1) and its generalisation, k
//! passages from s to t of which exactly one is open, chosen by the family's seed.
//!
//! **The layout (the paper's figure is not in the text we have; this is our construction, with
//! the theorem's vertex count).** A room [0, W] × [0, H], `touching: sealed` (the passages are
//! closed where two obstacles touch). k + 1 nested Γ-shaped hexagons Γ_0 … Γ_k: Γ_j has a bar
//! x ∈ [3j, 3j+1] standing on the hallway's ceiling y = 4 and an arm y ∈ [Y_j − 1, Y_j] running
//! right to x = R = 3k + 5, with Y_j = Y_k + 3(k − j). Γ_0 lies against the room's left and top
//! walls. Passage i (0 ≤ i < k) is the Γ-shaped corridor, 2 wide, between Γ_i and Γ_{i+1}: up
//! from the hallway (y ∈ [0, 4], where s is) for about `depth`·k, then right along Γ_{i+1}'s
//! arm to the chamber x ∈ [R, W] where t is. A block [3k + 1, W] × [4, Y_k − 1] fills Γ_k's
//! inside. Passage i is **closed** when Γ_{i+1}'s arm top rises from its bar to touch Γ_i's arm
//! at x = R (its top-right vertex at (R, Y_{i+1} + 2) instead of (R, Y_{i+1})): the corridor
//! narrows to the touching point, which seals it. So |V| = 6(k + 1) + 4 = 6k + 10 whatever is
//! open: k = (|V| − 10)/6 passages, as in the theorem.
//!
//! **Why the bend.** Under vision a straight dead end is seen from its entrance. Here the
//! rising floor starts at the corner of the bend and climbs with slope 2/(R − 3(i+1)) ≤ 2/5, so
//! from more than 2 below the corner (where every sight line through the corner is steeper) no
//! point of it is visible: a robot learns whether passage i is open only after walking about
//! its depth, and pays about twice that on every failure (the proof's 2d(S)). [`decision_boxes`]
//! are the places from which the difference can be seen or touched; `adversary:maze7` decides a
//! passage when the robot first moves into them.

use super::FamilyInfo;
use crate::error::{Error, Result};
use crate::geom::{p2, P2};
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;

/// The most passages a maze7 scene has (|V| = 6k + 10 ≤ 12 010).
pub const MAX_PASSAGES: i64 = 2000;

pub fn info() -> FamilyInfo {
    let params = vec![
        ParamSpec::int("passages", 0, Some(0.0), Some(MAX_PASSAGES as f64), "k, the number of passages (|V| = 6k + 10); 0: k = max(2, round(n/10))"),
        ParamSpec::int("open", -1, Some(-1.0), Some((MAX_PASSAGES - 1) as f64), "the open passage, 0 (outermost) … k−1; −1: uniform from the seed"),
        ParamSpec::int("depth", 20, Some(4.0), Some(1000.0), "the passages rise depth·k above the hallway (deep passages: each failure costs ≈ 2 d(S))"),
    ];
    FamilyInfo {
        name: "maze7",
        summary: "Figure 7's maze (Theorem 9.1): (|V| − 10)/6 Γ-shaped passages from s to t, one open (uniform from the seed), \
                  the others sealed just past a bend, so each wrong try costs ≈ 2 d(S); ratio ≥ (|V| − 10)/6 for any strategy in expectation",
        params,
        generate,
    }
}

/// At least 1 passage and at most [`MAX_PASSAGES`] (n asks for round(n/10)).
pub fn check_passages(k: usize) -> Result<()> {
    if k < 1 || k as i64 > MAX_PASSAGES {
        return Err(Error::Config(format!("maze7: {k} passages, expected 1 … {MAX_PASSAGES} (MAX_PASSAGES; n gives round(n/10))")));
    }
    Ok(())
}

/// The passages of a maze7 scene at the paper's n when `passages` is 0.
pub fn passages_for_n(n: f64) -> usize {
    ((n / 10.0).round() as usize).max(2)
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let k = match p.i64("passages") {
        0 => passages_for_n(n),
        k => k as usize,
    };
    check_passages(k)?;
    let m = Maze7::new(k, p.i64("depth") as usize);
    let open = match p.i64("open") {
        -1 => rng.gen_range(0..k),
        o if (o as usize) < k => o as usize,
        o => return Err(Error::Config(format!("family maze7: open = {o} is not a passage (0 … {})", k - 1))),
    };
    let closed: Vec<bool> = (0..k).map(|i| i != open).collect();
    Ok(m.scene(name, &closed))
}

/// The geometry of a maze7 scene with k passages (shared with `adversary:maze7`).
#[derive(Clone, Debug)]
pub struct Maze7 {
    pub k: usize,
    /// y of the top of Γ_k's arm (the innermost).
    yk: f64,
}

/// The hallway's ceiling: the bars stand on y = 4.
const Y0: f64 = 4.0;

impl Maze7 {
    pub fn new(k: usize, depth: usize) -> Maze7 {
        Maze7 { k, yk: Y0 + (depth * k.max(1)) as f64 }
    }
    /// Right end of every arm.
    pub fn r(&self) -> f64 {
        3.0 * self.k as f64 + 5.0
    }
    pub fn width(&self) -> f64 {
        self.r() + 4.0
    }
    /// y of the top of Γ_j's arm.
    pub fn y(&self, j: usize) -> f64 {
        self.yk + 3.0 * (self.k - j) as f64
    }
    pub fn height(&self) -> f64 {
        self.y(0)
    }
    pub fn start(&self) -> P2 {
        p2((self.width() / 2.0).floor(), 2.0)
    }
    pub fn target(&self) -> P2 {
        p2(self.r() + 2.0, ((self.yk + self.height()) / 2.0).floor())
    }
    /// Γ_j (0 ≤ j ≤ k); `raised`: its arm's top rises to seal passage j − 1.
    pub fn gamma(&self, j: usize, raised: bool) -> Obstacle {
        let x = 3.0 * j as f64;
        let y = self.y(j);
        let r = self.r();
        let ytr = if raised { y + 2.0 } else { y };
        Obstacle::new(Shape::Polygon {
            vertices: vec![p2(x, Y0), p2(x + 1.0, Y0), p2(x + 1.0, y - 1.0), p2(r, y - 1.0), p2(r, ytr), p2(x, y)],
            reversed: false,
        })
    }
    /// The wedge that turns Γ_{i+1}'s flat arm into the raised one (closing passage i): what
    /// `adversary:maze7` adds to the world's truth when it closes passage i.
    pub fn wedge(&self, i: usize) -> Obstacle {
        let x = 3.0 * (i + 1) as f64;
        let y = self.y(i + 1);
        let r = self.r();
        Obstacle::new(Shape::Polygon { vertices: vec![p2(x, y), p2(r, y), p2(r, y + 2.0)], reversed: false })
    }
    /// The block inside Γ_k.
    pub fn block(&self) -> Obstacle {
        Obstacle::new(Shape::Rect { min: p2(3.0 * self.k as f64 + 1.0, Y0), max: p2(self.width(), self.yk - 1.0) })
    }
    /// Index of Γ_{i+1} (whose arm seals passage i) in the scene's obstacles.
    pub fn gate_index(&self, i: usize) -> usize {
        i + 1
    }
    /// Places from which the robot could see or touch whether passage i is closed: the top 2 of
    /// its rising run and its whole horizontal run (closed boxes (min, max)). From anywhere else
    /// (the hallway, the run lower down, other passages) every sight line into the run passes
    /// the corner (3(i+1), Y_{i+1}) steeper than the raised floor, so the floor and the
    /// touching point are hidden; the chamber is reached only through an open passage.
    pub fn decision_boxes(&self, i: usize) -> [(P2, P2); 2] {
        let x0 = 3.0 * i as f64 + 1.0;
        let y = self.y(i + 1);
        [(p2(x0, y - 2.0), p2(x0 + 2.0, y)), (p2(x0, y), p2(self.r(), y + 2.0))]
    }
    /// The scene with passage i closed where `closed[i]`.
    pub fn scene(&self, name: String, closed: &[bool]) -> Scene {
        let mut obstacles: Vec<Obstacle> = (0..=self.k).map(|j| self.gamma(j, j > 0 && closed[j - 1])).collect();
        obstacles.push(self.block());
        let (s, t) = (self.start(), self.target());
        Scene {
            name,
            dim: 2,
            start: vec![s.x, s.y],
            target: Target::Point(vec![t.x, t.y]),
            bounds: Some((vec![0.0, 0.0], vec![self.width(), self.height()])),
            obstacles,
            touching: Touching::Sealed,
            extra: Map::new(),
        }
    }
}

/// |V|: the number of obstacle vertices of a 2-D scene (a rect has 4, a segment 2).
pub fn vertex_count(scene: &Scene) -> usize {
    scene.obstacles.iter().map(|o| o.outline().len()).sum()
}
