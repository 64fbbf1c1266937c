//! Sealed touching on grid maps against an independent brute force: random small MovingAI-
//! style grids (outside blocked), converted by `movingai::grid_to_scene` (merged rects,
//! sealed, bounds = the map), versus Dijkstra over all lattice points with the grid rules
//! written out directly in integers (no shared code): a leg may not enter a blocked cell's
//! interior, run along a cell edge with blocked cells (or the outside) on both sides, or pass
//! through a lattice point where two blocked cells touch only diagonally; a path that visits
//! such a pinch point must leave it into the free quadrant it came from.

use mapless_core::movingai::{grid_to_scene, Grid, Query};
mod optimum_common;

use mapless_core::optimum::OptimumKind;
// Both exact searches (graph and lazy), checked equal to each other, on every call.
use optimum_common::optimum;
use rand::{Rng, SeedableRng};

struct G {
    w: i64,
    h: i64,
    b: Vec<bool>,
}

impl G {
    fn blocked(&self, x: i64, y: i64) -> bool {
        x < 0 || y < 0 || x >= self.w || y >= self.h || self.b[(y * self.w + x) as usize]
    }
    /// At lattice point (x, y): 1 if cells NW and SE are blocked and NE, SW free; 2 if NE
    /// and SW blocked and NW, SE free; else 0. (NW = (x-1, y-1), NE = (x, y-1), SW = (x-1, y), SE = (x, y).)
    fn pinch(&self, x: i64, y: i64) -> u8 {
        let (nw, ne, sw, se) = (self.blocked(x - 1, y - 1), self.blocked(x, y - 1), self.blocked(x - 1, y), self.blocked(x, y));
        if nw && se && !ne && !sw {
            1
        } else if ne && sw && !nw && !se {
            2
        } else {
            0
        }
    }
}

/// Does the segment p→q meet the open unit square of cell (cx, cy)? Exact, in integers:
/// the t-interval inside both open slabs, t in [0, 1], has positive length.
fn enters_cell(p: (i64, i64), q: (i64, i64), cx: i64, cy: i64) -> bool {
    // Represent t as fractions n/d with d > 0; keep the max of lower ends and min of upper ends.
    let (mut lo_n, mut lo_d, mut hi_n, mut hi_d) = (0i128, 1i128, 1i128, 1i128);
    for (pp, dd, a, b) in [(p.0, q.0 - p.0, cx, cx + 1), (p.1, q.1 - p.1, cy, cy + 1)] {
        if dd == 0 {
            if !(pp > a && pp < b) {
                return false;
            }
            continue;
        }
        let (mut u_n, mut v_n, mut den) = ((a - pp) as i128, (b - pp) as i128, dd as i128);
        if den < 0 {
            u_n = -u_n;
            v_n = -v_n;
            den = -den;
        }
        let (u_n, v_n) = (u_n.min(v_n), u_n.max(v_n));
        if u_n * lo_d > lo_n * den {
            lo_n = u_n;
            lo_d = den;
        }
        if v_n * hi_d < hi_n * den {
            hi_n = v_n;
            hi_d = den;
        }
    }
    lo_n * hi_d < hi_n * lo_d
}

/// Which free quadrant's closure holds the direction d at a pinch point of type k (see
/// `G::pinch`); y points south. Type 1 (NW, SE blocked): free NE = dx >= 0, dy <= 0 and
/// free SW = dx <= 0, dy >= 0. Type 2 (NE, SW blocked): free NW = dx <= 0, dy <= 0 and SE.
fn component(k: u8, d: (i64, i64)) -> u8 {
    match k {
        1 => {
            if d.0 >= 0 && d.1 <= 0 {
                1
            } else if d.0 <= 0 && d.1 >= 0 {
                2
            } else {
                0
            }
        }
        _ => {
            if d.0 <= 0 && d.1 <= 0 {
                1
            } else if d.0 >= 0 && d.1 >= 0 {
                2
            } else {
                0
            }
        }
    }
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a.abs()
    } else {
        gcd(b, a % b)
    }
}

fn leg_ok(g: &G, p: (i64, i64), q: (i64, i64)) -> bool {
    if p == q {
        return true;
    }
    for cy in (p.1.min(q.1) - 1)..=(p.1.max(q.1)) {
        for cx in (p.0.min(q.0) - 1)..=(p.0.max(q.0)) {
            if g.blocked(cx, cy) && enters_cell(p, q, cx, cy) {
                return false;
            }
        }
    }
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let k = gcd(dx, dy);
    let (sx, sy) = (dx / k, dy / k);
    // Unit edges along the leg (axis-parallel legs only) with blocked cells on both sides.
    if dy == 0 {
        for i in 0..k {
            let x = p.0.min(q.0) + i;
            if g.blocked(x, p.1 - 1) && g.blocked(x, p.1) {
                return false;
            }
        }
    }
    if dx == 0 {
        for i in 0..k {
            let y = p.1.min(q.1) + i;
            if g.blocked(p.0 - 1, y) && g.blocked(p.0, y) {
                return false;
            }
        }
    }
    // Lattice points strictly inside the leg: no pinch point may be passed through.
    for i in 1..k {
        if g.pinch(p.0 + i * sx, p.1 + i * sy) != 0 {
            return false;
        }
    }
    true
}

fn brute(g: &G, s: (i64, i64), t: (i64, i64)) -> Option<f64> {
    let pts: Vec<(i64, i64)> = (0..=g.h).flat_map(|y| (0..=g.w).map(move |x| (x, y))).collect();
    let n = pts.len();
    let idx = |p: (i64, i64)| (p.1 * (g.w + 1) + p.0) as usize;
    // State: (point, component it was entered from, 0 = unconstrained).
    let mut dist = vec![f64::INFINITY; n * 3];
    let mut done = vec![false; n * 3];
    dist[idx(s) * 3] = 0.0;
    loop {
        let mut u = usize::MAX;
        for i in 0..n * 3 {
            if !done[i] && dist[i].is_finite() && (u == usize::MAX || dist[i] < dist[u]) {
                u = i;
            }
        }
        if u == usize::MAX {
            return None;
        }
        done[u] = true;
        let (pu, cu) = (pts[u / 3], (u % 3) as u8);
        if pu == t {
            return Some(dist[u]);
        }
        let ku = if pu == s { 0 } else { g.pinch(pu.0, pu.1) };
        for v in 0..n {
            let pv = pts[v];
            if pv == pu {
                continue;
            }
            if ku != 0 && component(ku, (pv.0 - pu.0, pv.1 - pu.1)) != cu {
                continue;
            }
            let kv = g.pinch(pv.0, pv.1);
            let cv = if kv != 0 && pv != t { component(kv, (pu.0 - pv.0, pu.1 - pv.1)) } else { 0 };
            let sv = v * 3 + cv as usize;
            let d = dist[u] + (((pv.0 - pu.0).pow(2) + (pv.1 - pu.1).pow(2)) as f64).sqrt();
            if !done[sv] && d < dist[sv] && leg_ok(g, pu, pv) {
                dist[sv] = d;
            }
        }
    }
}

#[test]
fn sealed_grids_agree_with_lattice_brute_force() {
    let mut failures = vec![];
    let (mut checked, mut unreachable, mut pinches) = (0, 0, 0);
    for seed in 0..500u64 {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1000 + seed);
        let (w, h) = (rng.gen_range(3..=8) as i64, rng.gen_range(3..=8) as i64);
        let p = rng.gen_range(0.2..0.5);
        let b: Vec<bool> = (0..w * h).map(|_| rng.gen_bool(p)).collect();
        let g = G { w, h, b: b.clone() };
        let free: Vec<(i64, i64)> = (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).filter(|&(x, y)| !g.blocked(x, y)).collect();
        if free.len() < 2 {
            continue;
        }
        let s = free[rng.gen_range(0..free.len())];
        let t = free[rng.gen_range(0..free.len())];
        if (0..=h).any(|y| (0..=w).any(|x| g.pinch(x, y) != 0)) {
            pinches += 1;
        }
        let grid = Grid { width: w as usize, height: h as usize, blocked: b };
        let q = Query { bucket: 0, map: "random".into(), width: w as usize, height: h as usize, sx: s.0 as usize, sy: s.1 as usize, gx: t.0 as usize, gy: t.1 as usize, optimal: 0.0 };
        let scene = grid_to_scene(&grid, &q);
        scene.validate().unwrap();
        let got = optimum(&scene).unwrap();
        let want = brute(&g, s, t);
        checked += 1;
        match want {
            None => {
                unreachable += 1;
                if got.kind != OptimumKind::Unreachable {
                    failures.push(format!("seed {seed}: brute unreachable, got {} {:?}", got.length, got.path));
                }
            }
            Some(d) => {
                if got.kind != OptimumKind::Exact || (got.length - d).abs() > 1e-9 * d.max(1.0) {
                    failures.push(format!("seed {seed} {w}x{h} {s:?}->{t:?}: brute {d}, got {:?} {} {:?}", got.kind, got.length, got.path));
                }
            }
        }
    }
    eprintln!("{checked} grids, {unreachable} unreachable, {pinches} with a diagonal pinch");
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    assert!(checked >= 400 && unreachable >= 50 && pinches >= 200);
}

/// One index per grid, every query between 10 random free lattice points in a row (the graph
/// search reusing the neighbour lists of earlier queries): both searches, equal to the brute force.
#[test]
fn one_index_many_queries_on_sealed_grids() {
    let mut failures = vec![];
    let (mut checked, mut unreachable) = (0, 0);
    // MAPLESS_OPT_DIFF_SEEDS: the long run (bench/optimum/differential.sh); CI runs 120.
    let seeds: u64 = std::env::var("MAPLESS_OPT_DIFF_SEEDS").ok().and_then(|v| v.parse().ok()).unwrap_or(120);
    for seed in 0..seeds {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5000 + seed);
        let (w, h) = (rng.gen_range(4..=9) as i64, rng.gen_range(4..=9) as i64);
        let p = rng.gen_range(0.2..0.45);
        let b: Vec<bool> = (0..w * h).map(|_| rng.gen_bool(p)).collect();
        let g = G { w, h, b: b.clone() };
        // lattice points not inside a blocked block (corners of free cells)
        let free: Vec<(i64, i64)> = (0..=h)
            .flat_map(|y| (0..=w).map(move |x| (x, y)))
            .filter(|&(x, y)| [(x - 1, y - 1), (x, y - 1), (x - 1, y), (x, y)].iter().any(|&(cx, cy)| !g.blocked(cx, cy)))
            .collect();
        if free.len() < 2 {
            continue;
        }
        let grid = Grid { width: w as usize, height: h as usize, blocked: b };
        let q = Query { bucket: 0, map: "random".into(), width: w as usize, height: h as usize, sx: 0, sy: 0, gx: 0, gy: 0, optimal: 0.0 };
        let ix = optimum_common::Indexes::new(&grid_to_scene(&grid, &q));
        for k in 0..10 {
            let s = free[rng.gen_range(0..free.len())];
            let t = free[rng.gen_range(0..free.len())];
            let pt = |c: (i64, i64)| mapless_core::p2(c.0 as f64, (h - c.1) as f64);
            let what = format!("seed {seed} {w}x{h} query {k} {s:?}->{t:?}");
            let Some(got) = ix.query(pt(s), &mapless_core::Target::Point(vec![pt(t).x, pt(t).y]), &what) else {
                failures.push(format!("{what}: refused"));
                continue;
            };
            checked += 1;
            match brute(&g, s, t) {
                None => {
                    unreachable += 1;
                    if got.kind != OptimumKind::Unreachable {
                        failures.push(format!("{what}: brute unreachable, got {}", got.length));
                    }
                }
                Some(d) => {
                    if got.kind != OptimumKind::Exact || (got.length - d).abs() > 1e-9 * d.max(1.0) {
                        failures.push(format!("{what}: brute {d}, got {:?} {}", got.kind, got.length));
                    }
                }
            }
        }
    }
    eprintln!("{checked} queries on {seeds} grids, {unreachable} unreachable");
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    assert!(checked >= 1000 && unreachable >= 50, "{checked} {unreachable}");
}

/// Dense grids, sealed (issue 19): k×k blocked unit cells with unit gaps (corridors, each
/// square its own obstacle), and k×k cells edge to edge given as k² separate touching squares
/// (one solid under sealed: every inner vertex shared by four of them), inside a free margin;
/// random queries between free lattice points, both searches against the lattice brute force.
#[test]
fn dense_square_grids_sealed_agree_with_lattice_brute_force() {
    use mapless_core::geom::p2;
    use mapless_core::scene::{Obstacle, Shape};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1919);
    let mut failures = vec![];
    let (mut checked, mut detours) = (0, 0);
    for k in 2..=5i64 {
        for gap in [0i64, 1] {
            let p = 1 + gap;
            let side = k * p - gap + 2; // one free cell of margin on each side
            let cells: Vec<(i64, i64)> = (0..k).flat_map(|i| (0..k).map(move |j| (1 + i * p, 1 + j * p))).collect();
            let mut b = vec![false; (side * side) as usize];
            for &(x, y) in &cells {
                b[(y * side + x) as usize] = true;
            }
            let g = G { w: side, h: side, b: b.clone() };
            let free: Vec<(i64, i64)> = (0..side).flat_map(|y| (0..side).map(move |x| (x, y))).filter(|&(x, y)| !g.blocked(x, y)).collect();
            for _ in 0..8 {
                let s = free[rng.gen_range(0..free.len())];
                let t = free[rng.gen_range(0..free.len())];
                let grid = Grid { width: side as usize, height: side as usize, blocked: b.clone() };
                let q = Query { bucket: 0, map: "grid".into(), width: side as usize, height: side as usize, sx: s.0 as usize, sy: s.1 as usize, gx: t.0 as usize, gy: t.1 as usize, optimal: 0.0 };
                let mut scene = grid_to_scene(&grid, &q);
                // One obstacle per square (the import merges touching cells into one rectangle).
                scene.obstacles = cells
                    .iter()
                    .map(|&(x, y)| Obstacle::new(Shape::Rect { min: p2(x as f64, y as f64), max: p2(x as f64 + 1.0, y as f64 + 1.0) }))
                    .collect();
                scene.name = format!("grid k={k} gap={gap} {s:?}->{t:?}");
                scene.validate().unwrap();
                let got = optimum(&scene).unwrap();
                let want = brute(&g, s, t).expect("the margin connects every free cell");
                checked += 1;
                detours += (want > (((s.0 - t.0).pow(2) + (s.1 - t.1).pow(2)) as f64).sqrt() + 1e-9) as usize;
                if got.kind != OptimumKind::Exact || (got.length - want).abs() > 1e-9 * want.max(1.0) {
                    failures.push(format!("{}: brute {want}, got {:?} {} {:?}", scene.name, got.kind, got.length, got.path));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    assert!(detours >= 20, "too few queries where the grid matters: {detours} of {checked}");
}
