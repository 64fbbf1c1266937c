//! The edge index of large polygons (`space/edge_grid.rs`, issue 14's percept speed) against the
//! scan over every edge it replaces: on the wall polygons of the maze families, on random
//! star polygons and on lattice combs (hundreds of edges, axis-parallel and oblique, collinear
//! runs), the indexed `first_entry`, `rays_at` and `feature_at` give exactly (bit for bit) the
//! answers of the linear scan, for motions between vertices, along edges, through edge
//! points, from edge points and between random points, and for query points at vertices, on
//! edges and off them. (The world-level check: `tests/rao_map_reference.rs` walks the traces
//! written before the index, bit for bit.)
mod common;
use common::Rng;
use mapless_core::gen::generate;
use mapless_core::scene::{Obstacle, Shape};
use mapless_core::space::Solid;
use mapless_core::*;
use serde_json::Map;

/// Large polygons: the maze families' walls, random star polygons, lattice combs.
fn polygons() -> Vec<Vec<P2>> {
    let mut out = vec![];
    for (fam, ns) in [("perfect-maze", &[24.0, 48.0, 96.0][..]), ("spiral", &[24.0, 48.0][..]), ("random-polygons", &[40.0][..])] {
        for &n in ns {
            for seed in 0..2 {
                let s = generate(fam, n, seed, &Map::new()).unwrap();
                out.extend(s.obstacles.iter().map(|o| o.outline()).filter(|v| v.len() >= 48));
            }
        }
    }
    let mut rng = Rng(7);
    // Star polygons on the 1/8 lattice: k angles, radii 2..10, about a centre.
    for k in [48usize, 100, 300] {
        for _ in 0..3 {
            let mut v = vec![];
            for i in 0..k {
                let a = std::f64::consts::TAU * (i as f64 + 0.5 * rng.f()) / k as f64;
                let r = rng.range(2.0, 10.0);
                v.push(p2((r * a.cos() * 8.0).round() / 8.0 + 3.0, (r * a.sin() * 8.0).round() / 8.0 - 1.0));
            }
            v.dedup();
            out.push(v);
        }
    }
    // A comb on the integer lattice: teeth of random heights, collinear runs along the base.
    for teeth in [30usize, 80] {
        let mut v = vec![p2(0.0, 0.0), p2(2.0 * teeth as f64, 0.0)];
        for i in (0..teeth).rev() {
            let h = rng.int(1, 12) as f64;
            let x = 2.0 * i as f64;
            v.push(p2(x + 2.0, h));
            v.push(p2(x + 1.0, h));
            v.push(p2(x + 1.0, 1.0));
            v.push(p2(x, 1.0));
        }
        v.pop();
        out.push(v);
    }
    out
}

fn solid(v: &[P2]) -> Option<Solid> {
    // The scene's own orientation rule (counter-clockwise), as the world builds its solids.
    let ob = Obstacle::new(Shape::Polygon { vertices: ccw(v), reversed: false });
    let s = Solid::from_obstacle(&ob, 0);
    s.has_edge_index().then_some(s)
}

fn ccw(v: &[P2]) -> Vec<P2> {
    let a: f64 = (0..v.len()).map(|i| v[i].x * v[(i + 1) % v.len()].y - v[(i + 1) % v.len()].x * v[i].y).sum();
    if a < 0.0 {
        v.iter().rev().copied().collect()
    } else {
        v.to_vec()
    }
}

/// Query points: vertices, edge midpoints and quarter points (exact on these lattices), points
/// beyond a vertex along its edge, random points in and around the box.
fn points(v: &[P2], rng: &mut Rng, k: usize) -> Vec<P2> {
    let n = v.len();
    let (lo, hi) = v.iter().fold((v[0], v[0]), |(a, b), p| (p2(a.x.min(p.x), a.y.min(p.y)), p2(b.x.max(p.x), b.y.max(p.y))));
    let mut out = vec![];
    for _ in 0..k {
        let i = rng.int(0, n as i64 - 1) as usize;
        let (a, b) = (v[i], v[(i + 1) % n]);
        out.push(match rng.int(0, 5) {
            0 | 1 => a,
            2 => p2(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)),
            3 => p2(0.75 * a.x + 0.25 * b.x, 0.75 * a.y + 0.25 * b.y),
            4 => p2(2.0 * b.x - a.x, 2.0 * b.y - a.y),
            _ => p2(rng.range(lo.x - 2.0, hi.x + 2.0), rng.range(lo.y - 2.0, hi.y + 2.0)),
        });
    }
    out
}

#[test]
fn indexed_queries_equal_the_scan_over_every_edge() {
    let polys = polygons();
    let mut rng = Rng(2026);
    let (mut solids, mut motions, mut hits, mut points_n) = (0, 0, 0, 0);
    for v in &polys {
        let Some(s) = solid(v) else { continue };
        solids += 1;
        let pts = points(&s.verts, &mut rng, 300);
        for (i, &p) in pts.iter().enumerate() {
            // rays_at and feature_at at p.
            let (mut r1, mut w1, mut r2, mut w2) = (vec![], vec![], vec![], vec![]);
            s.rays_at(0, p, None, &mut r1, &mut w1);
            s.rays_at_reference(0, p, None, &mut r2, &mut w2);
            assert_eq!(format!("{r1:?}{w1:?}"), format!("{r2:?}{w2:?}"), "rays_at {p:?}");
            assert_eq!(s.feature_at(p), s.feature_at_reference(p), "feature_at {p:?}");
            points_n += 1;
            // Motions from p to several others (short and long).
            for j in 1..12 {
                let q = pts[(i * 7 + j * 31) % pts.len()];
                if q == p {
                    continue;
                }
                let a = s.first_entry(p, q, None);
                let b = s.first_entry_reference(p, q);
                assert_eq!(format!("{a:?}"), format!("{b:?}"), "first_entry {p:?} -> {q:?} ({} edges)", s.verts.len());
                motions += 1;
                hits += a.is_some() as usize;
            }
        }
    }
    assert!(solids >= 20, "only {solids} indexed polygons");
    // The motions meet the polygons often and miss them often: both paths are exercised.
    assert!(hits > motions / 10 && motions - hits > motions / 20, "{hits} of {motions} motions enter");
    eprintln!("{solids} indexed polygons, {motions} motions ({hits} entering), {points_n} points: equal");
}

#[test]
fn small_polygons_keep_the_scan() {
    let s = generate("cup-comb", 12.0, 0, &Map::new()).unwrap();
    for o in &s.obstacles {
        assert!(!Solid::from_obstacle(o, 0).has_edge_index());
    }
}
