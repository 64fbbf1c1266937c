//! MovingAI grid maps (`.map`) and scenarios (`.scen`), and their conversion to scenes.
//!
//! Conventions (shared/maps/README.md): in the file, blocked cell (x, y) — column x, row y, row 0
//! the first row of the file — is the closed square [x, x+1] × [y, y+1] of grid coordinates with
//! x east and y *south*; outside the map is blocked; a query's start and goal are the lattice
//! points (sx, sy), (gx, gy) of those grid coordinates. In mapless terms: bounds = [0, W] × [0, H]
//! and `"touching": "sealed"`.
//!
//! Orientation: mapless scenes have y *north* (up in every picture), so the scene keeps the map
//! as MovingAI's viewers draw it, row 0 at the top: grid point (x, y) is scene point (x, H − y),
//! and blocked cell (x, y) is the scene square [x, x+1] × [H − y − 1, H − y]. This is a reflection,
//! so every length (d(S), the published optima) is unchanged; only pictures and the scene's
//! coordinates differ from the file's. [`grid_point`] is the one place that maps a point.

use crate::error::{Error, Result};
use crate::geom::p2;
use crate::scene::{Obstacle, Scene, Shape, Target, Touching};
use serde_json::{json, Map};

#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    pub width: usize,
    pub height: usize,
    /// Row-major, `blocked[y * width + x]`.
    pub blocked: Vec<bool>,
}

impl Grid {
    pub fn is_blocked(&self, x: usize, y: usize) -> bool {
        self.blocked[y * self.width + x]
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Query {
    pub bucket: i64,
    pub map: String,
    pub width: usize,
    pub height: usize,
    pub sx: usize,
    pub sy: usize,
    pub gx: usize,
    pub gy: usize,
    /// The scenario's `optimal` column (octile length in the standard files, not Euclidean).
    pub optimal: f64,
}

fn header_value(line: Option<&str>, key: &str, lineno: usize) -> Result<usize> {
    let line = line.ok_or_else(|| Error::Parse(format!("map line {lineno}: missing `{key}` header")))?;
    let mut it = line.split_whitespace();
    if it.next() != Some(key) {
        return Err(Error::Parse(format!("map line {lineno}: expected `{key} N`, got {line:?}")));
    }
    it.next()
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| Error::Parse(format!("map line {lineno}: `{key}` needs a non-negative integer, got {line:?}")))
}

/// Parse a `.map` file: `type octile`, `height H`, `width W`, `map`, then H rows of W cells.
/// `.`, `G`, `S` are free; `@`, `O`, `T`, `W` are blocked.
pub fn load_map(text: &str) -> Result<Grid> {
    let mut lines = text.lines().map(|l| l.trim_end_matches('\r'));
    let t = lines.next().ok_or_else(|| Error::Parse("map: empty file".into()))?;
    if !t.starts_with("type") {
        return Err(Error::Parse(format!("map line 1: expected `type octile`, got {t:?}")));
    }
    let height = header_value(lines.next(), "height", 2)?;
    let width = header_value(lines.next(), "width", 3)?;
    match lines.next() {
        Some(l) if l.trim() == "map" => {}
        other => return Err(Error::Parse(format!("map line 4: expected `map`, got {other:?}"))),
    }
    if width == 0 || height == 0 {
        return Err(Error::Parse("map: width and height must be positive".into()));
    }
    let cells = width.checked_mul(height).filter(|&c| c <= crate::limits::MAX_GRID_CELLS).ok_or_else(|| {
        Error::Parse(format!(
            "map: {width}x{height} is more than {} cells (MAX_GRID_CELLS)",
            crate::limits::MAX_GRID_CELLS
        ))
    })?;
    // Never reserve more than the text can hold (a header may lie about the size).
    let mut blocked = Vec::with_capacity(cells.min(text.len()));
    for y in 0..height {
        let row = lines
            .next()
            .ok_or_else(|| Error::Parse(format!("map: expected {height} rows, got {y}")))?;
        let cells: Vec<char> = row.chars().collect();
        if cells.len() < width {
            return Err(Error::Parse(format!("map row {y}: expected {width} cells, got {}", cells.len())));
        }
        for (x, c) in cells[..width].iter().enumerate() {
            blocked.push(match c {
                '.' | 'G' | 'S' => false,
                '@' | 'O' | 'T' | 'W' => true,
                other => return Err(Error::Parse(format!("map row {y} column {x}: unknown cell {other:?}"))),
            });
        }
    }
    Ok(Grid { width, height, blocked })
}

/// Parse a `.scen` file: `version 1`, then tab- or space-separated lines
/// `bucket map width height sx sy gx gy optimal`.
pub fn load_scen(text: &str) -> Result<Vec<Query>> {
    let mut out = vec![];
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || (i == 0 && line.starts_with("version")) {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 9 {
            return Err(Error::Parse(format!("scen line {}: expected 9 columns, got {}", i + 1, f.len())));
        }
        let int = |k: usize| -> Result<usize> {
            f[k].parse().map_err(|_| Error::Parse(format!("scen line {}: column {} is not an integer: {:?}", i + 1, k + 1, f[k])))
        };
        out.push(Query {
            bucket: f[0].parse().map_err(|_| Error::Parse(format!("scen line {}: bad bucket {:?}", i + 1, f[0])))?,
            map: f[1].to_string(),
            width: int(2)?,
            height: int(3)?,
            sx: int(4)?,
            sy: int(5)?,
            gx: int(6)?,
            gy: int(7)?,
            optimal: f[8].parse().map_err(|_| Error::Parse(format!("scen line {}: bad optimal {:?}", i + 1, f[8])))?,
        });
    }
    Ok(out)
}

/// The blocked cells merged into rectangles: runs of blocked cells in each row, and runs of
/// the same extent in consecutive rows merged into one rectangle. (x0, y0, x1, y1), cells
/// [x0, x1) × [y0, y1).
pub fn merge_rects(grid: &Grid) -> Vec<(usize, usize, usize, usize)> {
    let mut done = vec![];
    // Active rectangles keyed by their run (x0, x1), with their first row.
    let mut active: std::collections::HashMap<(usize, usize), usize> = std::collections::HashMap::new();
    for y in 0..=grid.height {
        let mut runs = vec![];
        if y < grid.height {
            let mut x = 0;
            while x < grid.width {
                if grid.is_blocked(x, y) {
                    let x0 = x;
                    while x < grid.width && grid.is_blocked(x, y) {
                        x += 1;
                    }
                    runs.push((x0, x));
                } else {
                    x += 1;
                }
            }
        }
        let mut next = std::collections::HashMap::new();
        for r in runs {
            let y0 = active.remove(&r).unwrap_or(y);
            next.insert(r, y0);
        }
        for ((x0, x1), y0) in active.drain() {
            done.push((x0, y0, x1, y));
        }
        active = next;
    }
    done.sort();
    done
}

/// The scene point of the grid's lattice point (x, y) (y south, row 0 first): (x, H − y), so that
/// row 0 is at the top as MovingAI draws it (module docs).
pub fn grid_point(grid: &Grid, x: usize, y: usize) -> (f64, f64) {
    (x as f64, (grid.height - y.min(grid.height)) as f64)
}

/// A scene for one query: merged blocked rectangles, bounds = the map, sealed touching,
/// start and goal the query's lattice points, row 0 at the top (module docs).
pub fn grid_to_scene(grid: &Grid, query: &Query) -> Scene {
    let obstacles = merge_rects(grid)
        .into_iter()
        .map(|(x0, y0, x1, y1)| {
            // grid rows y0..y1 (south-going) span scene y from H − y1 up to H − y0
            let (ax, ay) = grid_point(grid, x0, y1);
            let (bx, by) = grid_point(grid, x1, y0);
            Obstacle::new(Shape::Rect { min: p2(ax, ay), max: p2(bx, by) })
        })
        .collect();
    let (sx, sy) = grid_point(grid, query.sx, query.sy);
    let (gx, gy) = grid_point(grid, query.gx, query.gy);
    let mut extra = Map::new();
    extra.insert("source".into(), json!({"map": query.map, "scen_optimal": query.optimal, "bucket": query.bucket}));
    Scene {
        name: format!("{}-{}-{}-{}-{}", query.map.rsplit('/').next().unwrap_or(&query.map), query.sx, query.sy, query.gx, query.gy),
        dim: 2,
        start: vec![sx, sy],
        target: Target::Point(vec![gx, gy]),
        bounds: Some((vec![0.0, 0.0], vec![grid.width as f64, grid.height as f64])),
        obstacles,
        touching: Touching::Sealed,
        extra,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_covers_exactly_the_blocked_cells() {
        let g = load_map("type octile\nheight 3\nwidth 4\nmap\n@@.@\n@@.@\n.@@@\n").unwrap();
        let rects = merge_rects(&g);
        let mut cover = vec![0; 12];
        for (x0, y0, x1, y1) in &rects {
            for y in *y0..*y1 {
                for x in *x0..*x1 {
                    cover[y * 4 + x] += 1;
                }
            }
        }
        for i in 0..12 {
            assert_eq!(cover[i], g.blocked[i] as i32, "cell {i}");
        }
        assert!(rects.len() <= 4, "{rects:?}");
    }

    #[test]
    fn row_zero_is_at_the_top_of_the_scene() {
        // Row 0 has one blocked cell at column 0; the last row is free. Drawn with y up, the
        // blocked square must be the top-left one, [0, 1] x [2, 3], as MovingAI's viewers show it.
        let g = load_map("type octile\nheight 3\nwidth 2\nmap\n@.\n..\n..\n").unwrap();
        let q = Query { bucket: 0, map: "t.map".into(), width: 2, height: 3, sx: 1, sy: 0, gx: 0, gy: 3, optimal: 0.0 };
        let s = grid_to_scene(&g, &q);
        assert_eq!(s.obstacles.len(), 1);
        match &s.obstacles[0].shape {
            Shape::Rect { min, max } => assert_eq!((min.x, min.y, max.x, max.y), (0.0, 2.0, 1.0, 3.0)),
            other => panic!("expected a rect, got {other:?}"),
        }
        // the query's (1, 0) is the top edge; (0, 3) the bottom-left corner
        assert_eq!(s.start, vec![1.0, 3.0]);
        assert_eq!(s.target, Target::Point(vec![0.0, 0.0]));
    }
}
