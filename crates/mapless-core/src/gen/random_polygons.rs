//! The scene family `random-polygons`: random simple non-convex polygons scattered between s =
//! (0, 0) and t = (n, 0), for §9 (non-convex obstacles; Lemma 9.2, Theorems 9.3 and Rao et
//! al.'s 2|V|), where the ratio is measured against |V|, the number of obstacle vertices.
//!
//! Each polygon is star-shaped about a random centre: k vertices at jittered, sorted angles and
//! random radii in [spikiness·R, R], so most have reflex vertices. Coordinates are snapped to the
//! 1/64 grid (exact in binary); a polygon is kept only if it is simple after snapping, holds
//! §1.1's unit disc (the scene's rule), keeps s and t out of its box, and its interior misses
//! every polygon placed before it (touching allowed).

use super::place::{q, uniform};
use super::FamilyInfo;
use crate::error::{Error, Result};
use crate::geom::{p2, Aabb, IndexedBox, P2};
use crate::params::{ParamSpec, Params};
use crate::scene::{interiors_overlap, Obstacle, Scene, Shape, Target, Touching};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::Map;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "random-polygons",
        summary: "random simple non-convex (star-shaped) polygons between s = (0,0) and t = (n,0): §9's |V| experiments",
        params: vec![
            ParamSpec::float("density", 0.25, Some(0.0), Some(0.8), "fraction of the area the polygons' discs try to cover"),
            ParamSpec::int("vertices_max", 12, Some(3.0), Some(64.0), "most vertices per polygon (at least 3 each)"),
            ParamSpec::float("size_max", 0.0, Some(0.0), None, "largest polygon radius (0: max(3, n/8))"),
            ParamSpec::float("spikiness", 0.4, Some(0.05), Some(1.0), "smallest radius as a fraction of the polygon's radius (1: convex)"),
        ],
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let density = p.f64("density");
    let kmax = p.i64("vertices_max").max(3) as usize;
    let rmax = {
        let v = p.f64("size_max");
        if v > 0.0 { v } else { (n / 8.0).max(3.0) }
    }
    .max(2.0);
    let spiky = p.f64("spikiness");
    let area = Aabb::new(p2(-0.25 * n, -0.5 * n), p2(1.25 * n, 0.5 * n));
    let (s, t) = (p2(0.0, 0.0), p2(n, 0.0));
    let target_area = density * area.width() * area.height();
    let mut obstacles: Vec<Obstacle> = vec![];
    let mut tree: rstar::RTree<IndexedBox> = rstar::RTree::new();
    let (mut covered, mut tries) = (0.0, 0);
    while covered < target_area && tries < 20_000 {
        tries += 1;
        if obstacles.len() >= crate::limits::MAX_GENERATED_OBSTACLES {
            return Err(Error::Config(format!(
                "more than {} obstacles (MAX_GENERATED_OBSTACLES); use a smaller n or density",
                crate::limits::MAX_GENERATED_OBSTACLES
            )));
        }
        let r = uniform(rng, 2.0, rmax);
        let c = p2(uniform(rng, area.min.x + r, area.max.x - r), uniform(rng, area.min.y + r, area.max.y - r));
        let k = rng.gen_range(3..=kmax);
        let step = std::f64::consts::TAU / k as f64;
        let phase = uniform(rng, 0.0, step);
        let verts: Vec<P2> = (0..k)
            .map(|i| {
                let a = phase + step * (i as f64 + uniform(rng, -0.3, 0.3));
                let rr = r * uniform(rng, spiky, 1.0);
                p2(q(c.x + rr * a.cos()), q(c.y + rr * a.sin()))
            })
            .collect();
        let ob = Obstacle::new(Shape::Polygon { vertices: verts, reversed: false });
        let bb = ob.aabb();
        if bb.contains(s) || bb.contains(t) || !ob.holds_unit_disc() {
            continue;
        }
        let one = Scene {
            name: String::new(),
            dim: 2,
            start: vec![s.x, s.y],
            target: Target::Point(vec![t.x, t.y]),
            bounds: None,
            obstacles: vec![ob.clone()],
            touching: Touching::Squeeze,
            extra: Map::new(),
        };
        if one.validate().is_err() {
            continue; // not simple after snapping
        }
        if tree.locate_in_envelope_intersecting(&bb.to_rstar()).any(|e| interiors_overlap(&obstacles[e.idx], &ob).is_some()) {
            continue;
        }
        tree.insert(IndexedBox::new(obstacles.len(), &bb));
        obstacles.push(ob);
        covered += std::f64::consts::PI * r * r;
    }
    let scene = Scene {
        name,
        dim: 2,
        start: vec![s.x, s.y],
        target: Target::Point(vec![t.x, t.y]),
        bounds: None,
        obstacles,
        touching: Touching::Squeeze,
        extra: Map::new(),
    };
    scene.validate()?;
    Ok(scene)
}
