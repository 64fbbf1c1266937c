//! The scene family `perfect-maze` (§9: a maze of non-convex obstacles): a perfect maze carved
//! on a c × c grid of cells by a randomized depth-first search from the seed (one path between
//! any two cells), its walls 1 thick on a pitch of 3 (corridors 2 wide), each wall tree (the
//! walls of a perfect maze are trees, each attached to the room's wall) one non-convex polygon
//! touching the room's wall, `touching: sealed`. s and t in opposite corner cells.

use super::polyomino::{line, obstacles, Cells};
use super::FamilyInfo;
use crate::error::{Error, Result};
use crate::geom::{p2, P2};
use crate::params::{ParamSpec, Params};
use crate::scene::{Obstacle, Scene, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;
use std::collections::BTreeSet;

/// A cell (column, row) of the maze grid.
pub type Cell = (i64, i64);

/// The largest grid side (the walls are drawn as unit cells: 9c² of them).
pub const MAX_CELLS: i64 = 200;

pub fn info() -> FamilyInfo {
    let params = vec![ParamSpec::int("cells", 0, Some(0.0), Some(MAX_CELLS as f64), "c, the grid is c × c cells; 0: c = max(2, round(n/(3√2)) + 1), so |s − t| ≈ n")];
    FamilyInfo {
        name: "perfect-maze",
        summary: "a perfect maze carved on a c × c grid by a randomized depth-first search, its wall trees non-convex polygons \
                  (§9): one path from corner to corner, the ratio grows with |V|",
        params,
        generate,
    }
}

/// The grid side for the paper's n when `cells` is 0.
pub fn cells_for_n(n: f64) -> i64 {
    ((n / (3.0 * 2f64.sqrt())).round() as i64 + 1).max(2)
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let c = grid_side(p, cells_for_n(n))?;
    // Randomized depth-first search (the recursive backtracker), iteratively.
    let mut open = BTreeSet::new();
    let mut seen = BTreeSet::from([(0i64, 0i64)]);
    let mut stack = vec![(0i64, 0i64)];
    while let Some(&(a, b)) = stack.last() {
        let nb: Vec<Cell> = [(a + 1, b), (a - 1, b), (a, b + 1), (a, b - 1)]
            .into_iter()
            .filter(|&(x, y)| x >= 0 && y >= 0 && x < c && y < c && !seen.contains(&(x, y)))
            .collect();
        if nb.is_empty() {
            stack.pop();
            continue;
        }
        let q = nb[rng.gen_range(0..nb.len())];
        open.insert(passage((a, b), q));
        seen.insert(q);
        stack.push(q);
    }
    Ok(grid_maze_scene(name, c, &open, (0, 0), (c - 1, c - 1)))
}

/// The grid side: the `cells` parameter, or `from_n` when it is 0 (at most [`MAX_CELLS`]).
pub fn grid_side(p: &Params, from_n: i64) -> Result<i64> {
    let c = match p.i64("cells") {
        0 => from_n,
        c => c,
    };
    if c > MAX_CELLS {
        return Err(Error::Config(format!("n asks for a {c} × {c} grid, more than {MAX_CELLS} (MAX_CELLS); give cells or a smaller n")));
    }
    Ok(c)
}

/// The unordered pair of adjacent cells a passage joins.
pub fn passage(a: Cell, b: Cell) -> (Cell, Cell) {
    (a.min(b), a.max(b))
}

/// The centre of a cell.
pub fn centre((a, b): Cell) -> P2 {
    p2(3.0 * a as f64 + 2.0, 3.0 * b as f64 + 2.0)
}

/// The walls of a c × c cell grid whose `open` passages are carved: posts and walls as unit
/// cells, the room [1, 3c] × [1, 3c] (the grid's outer wall is the room's wall).
pub fn grid_walls(c: i64, open: &BTreeSet<(Cell, Cell)>) -> Vec<Obstacle> {
    let mut w = Cells::new();
    let m = 3 * c;
    for a in 0..=c {
        for b in 0..=c {
            let (i, j) = (3 * a, 3 * b);
            let inside = |i: i64, j: i64| i >= 1 && j >= 1 && i < m && j < m;
            if inside(i, j) {
                w.insert((i, j));
            }
            // Wall between (a − 1, b) and (a, b): column i, rows j+1, j+2.
            if a >= 1 && a < c && b < c && !open.contains(&passage((a - 1, b), (a, b))) {
                line(&mut w, (i, j + 1), (i, j + 2));
            }
            // Wall between (a, b − 1) and (a, b): row j, columns i+1, i+2.
            if b >= 1 && b < c && a < c && !open.contains(&passage((a, b - 1), (a, b))) {
                line(&mut w, (i + 1, j), (i + 2, j));
            }
        }
    }
    obstacles(&w)
}

/// A sealed room holding the c × c grid maze with `open` passages, s and t at the centres of
/// cells `s` and `t`.
pub fn grid_maze_scene(name: String, c: i64, open: &BTreeSet<(Cell, Cell)>, s: Cell, t: Cell) -> Scene {
    let (s, t) = (centre(s), centre(t));
    let m = 3.0 * c as f64;
    Scene {
        name,
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: Some((vec![1.0, 1.0], vec![m, m])),
        obstacles: grid_walls(c, open),
        touching: Touching::Sealed,
        extra: Map::new(),
    }
}
