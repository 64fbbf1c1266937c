//! Seeded random scenes shared by the property tests (world_property, world_look_diff): rects
//! (some on an integer grid, many touching), convex and non-convex polygons, segments, some with
//! bounds.
#![allow(dead_code)]
use super::Rng;
use mapless_core::scene::interiors_overlap;
use mapless_core::*;
use serde_json::Map;

pub fn random_obstacle(rng: &mut Rng, grid: bool) -> Obstacle {
    let cx = rng.range(-20.0, 20.0);
    let cy = rng.range(-20.0, 20.0);
    let kind = rng.int(0, 9);
    let shape = match kind {
        0..=4 => {
            let (w, h) = (rng.range(0.5, 8.0), rng.range(0.5, 8.0));
            if grid {
                let (x, y) = (cx.round(), cy.round());
                let (w, h) = (w.round().max(1.0), h.round().max(1.0));
                Shape::Rect { min: p2(x, y), max: p2(x + w, y + h) }
            } else {
                Shape::Rect { min: p2(cx, cy), max: p2(cx + w, cy + h) }
            }
        }
        5 | 6 => {
            // Convex: points on an ellipse at sorted random angles.
            let k = rng.int(3, 8) as usize;
            let (rx, ry) = (rng.range(1.0, 5.0), rng.range(1.0, 5.0));
            let mut ang: Vec<f64> = (0..k).map(|_| rng.range(0.0, std::f64::consts::TAU)).collect();
            ang.sort_by(|a, b| a.partial_cmp(b).unwrap());
            ang.dedup_by(|a, b| (*a - *b).abs() < 0.2);
            if ang.len() < 3 {
                ang = vec![0.0, 2.1, 4.2];
            }
            Shape::Polygon { vertices: ang.iter().map(|a| p2(cx + rx * a.cos(), cy + ry * a.sin())).collect(), reversed: false }
        }
        7 => {
            // Non-convex: an L or a U, in one of four orientations.
            let s = rng.range(1.0, 3.0);
            let u = rng.int(0, 1) == 1;
            let base: Vec<(f64, f64)> = if u {
                vec![(0., 0.), (3., 0.), (3., 3.), (0., 3.), (0., 2.), (2., 2.), (2., 1.), (0., 1.)]
            } else {
                vec![(0., 0.), (3., 0.), (3., 1.), (1., 1.), (1., 3.), (0., 3.)]
            };
            let r = rng.int(0, 3);
            let vs = base
                .iter()
                .map(|&(x, y)| {
                    let (x, y) = match r {
                        0 => (x, y),
                        1 => (-y, x),
                        2 => (-x, -y),
                        _ => (y, -x),
                    };
                    p2(cx + s * x, cy + s * y)
                })
                .collect();
            Shape::Polygon { vertices: vs, reversed: false }
        }
        _ => {
            let a = rng.range(0.0, std::f64::consts::TAU);
            let l = rng.range(1.0, 10.0);
            Shape::Segment { from: p2(cx, cy), to: p2(cx + l * a.cos(), cy + l * a.sin()) }
        }
    };
    Obstacle::new(shape)
}

pub fn free_point(rng: &mut Rng, obs: &[Obstacle], lo: f64, hi: f64) -> P2 {
    loop {
        let p = p2(rng.range(lo, hi), rng.range(lo, hi));
        if !obs.iter().any(|o| o.contains_strictly(p)) {
            return p;
        }
    }
}

pub fn random_scene(seed: u64) -> Scene {
    random_scene_with(seed, seed % 3 == 0)
}

pub fn random_scene_with(seed: u64, grid: bool) -> Scene {
    let mut rng = Rng(seed.wrapping_mul(7919) + 17);
    // grid: integer-grid rects, many touching pairs
    let n = rng.int(1, 25);
    let mut obs: Vec<Obstacle> = vec![];
    let mut tries = 0;
    while (obs.len() as i64) < n && tries < 400 {
        tries += 1;
        let o = random_obstacle(&mut rng, grid);
        if obs.iter().all(|p| interiors_overlap(p, &o).is_none()) {
            obs.push(o);
        }
    }
    let bounded = seed % 4 == 1;
    if bounded {
        obs.retain(|o| {
            let b = o.aabb();
            b.min.x >= -30.0 && b.min.y >= -30.0 && b.max.x <= 30.0 && b.max.y <= 30.0
        });
    }
    let s = free_point(&mut rng, &obs, -28.0, 28.0);
    let mut t = free_point(&mut rng, &obs, -28.0, 28.0);
    if t == s {
        t = p2(s.x + 1.0, s.y);
    }
    let scene = Scene {
        name: format!("random-{seed}"),
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: if bounded { Some((vec![-30.0, -30.0], vec![30.0, 30.0])) } else { None },
        obstacles: obs,
        touching: Touching::Squeeze,
        extra: Map::new(),
    };
    scene.validate().unwrap_or_else(|e| panic!("seed {seed}: generator made an invalid scene: {e}"));
    scene
}

