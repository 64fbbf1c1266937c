//! The scene family `spiral` (§9): a square spiral corridor, 2 wide, from s in the room's
//! corner to t at its centre; the walls are non-convex polygons (`perfect-maze`'s grid with the
//! spiral path carved). d(S) is the whole spiral, about 3c² for |s − t| ≈ 2.1c: greedy walks
//! into the first wall facing t, Bug2 follows the spiral's walls.

use super::perfect_maze::{grid_maze_scene, grid_side, passage, Cell, MAX_CELLS};
use super::FamilyInfo;
use crate::error::Result;
use crate::params::{ParamSpec, Params};
use crate::scene::Scene;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeSet;

pub fn info() -> FamilyInfo {
    let params = vec![ParamSpec::int("cells", 0, Some(0.0), Some(MAX_CELLS as f64), "c, the spiral fills c × c cells; 0: c = max(2, round(n/(1.5√2)) + 1), so |s − t| ≈ n")];
    FamilyInfo {
        name: "spiral",
        summary: "a square spiral corridor from the room's corner to t at its centre, its walls non-convex polygons (§9): \
                  d(S) ≈ 3c² for |s − t| ≈ 2.1c",
        params,
        generate,
    }
}

fn generate(n: f64, p: &Params, _rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let c = grid_side(p, ((n / (1.5 * 2f64.sqrt())).round() as i64 + 1).max(2))?;
    // The cells in spiral order: along the bottom row, up the right column, … inwards.
    let (mut lo_a, mut lo_b, mut hi_a, mut hi_b) = (0i64, 0i64, c - 1, c - 1);
    let mut order: Vec<Cell> = vec![];
    while lo_a <= hi_a && lo_b <= hi_b {
        order.extend((lo_a..=hi_a).map(|a| (a, lo_b)));
        order.extend((lo_b + 1..=hi_b).map(|b| (hi_a, b)));
        if lo_b < hi_b {
            order.extend((lo_a..hi_a).rev().map(|a| (a, hi_b)));
        }
        if lo_a < hi_a {
            order.extend((lo_b + 1..hi_b).rev().map(|b| (lo_a, b)));
        }
        lo_a += 1;
        lo_b += 1;
        hi_a -= 1;
        hi_b -= 1;
    }
    let open: BTreeSet<(Cell, Cell)> = order.windows(2).map(|w| passage(w[0], w[1])).collect();
    Ok(grid_maze_scene(name, c, &open, order[0], *order.last().unwrap()))
}
