//! Theorem 6.1's rings (`gen/rings6.rs`): the scene is what the proof builds, the exact optimum
//! d(S) is at least πn^{3/2}/81 on a range of n, and the world and the optimum handle the
//! rectangles that touch at the polygons' corners (squeeze through; sealed: closed rings).
//!
//! The lower bound is checked through an independent one: every s–t path passes through a
//! vertex of every ring, outer to inner (each ring is closed except at its vertices), so d(S) is
//! at least |s − v_m| + Σ |v_{i+1} − v_i| + |v_0 − t| minimised over the vertices, computed here
//! from the proof's formulas (unrounded), and that in turn is at least πn^{3/2}/81. The optimum's
//! own path is checked clean by the independent validator, so d(S) is sandwiched between a proven
//! lower bound and a walkable path. The longer sweep (n up to 7500): bench/rings6/theorem61.py.

mod common;
use mapless_core::optimum::{optimum, OptimumKind};
use mapless_core::*;
use serde_json::{json, Map, Value};
use std::f64::consts::PI;

fn scene(n: f64, params: Value) -> Scene {
    gen::generate("rings6", n, 0, params.as_object().unwrap()).unwrap()
}

/// The proof's vertices, unrounded: ring i's vertex j.
fn vertex(n: f64, i: usize, j: usize) -> (f64, f64) {
    let k = n.sqrt().floor();
    let r = (n / 3.0).floor() + 1.0 + 9.0 * i as f64;
    let a = if i % 2 == 0 { PI / n.sqrt() } else { 0.0 } + 2.0 * PI * j as f64 / k;
    (n + r * a.cos(), n + r * a.sin())
}

fn d(a: (f64, f64), b: (f64, f64)) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

/// The ring-crossing lower bound on d(S) (module doc). Consecutive rings are symmetric under a
/// rotation by 2π/⌊√n⌋, so the nearest pair has vertex 0 of the inner ring as one end.
fn ring_bound(n: f64) -> f64 {
    let k = n.sqrt().floor() as usize;
    let m = (n / 27.0).floor() as usize; // rings 0..=m
    let t = (n, n);
    let mut lb = (0..k).map(|j| d((0.0, 0.0), vertex(n, m, j))).fold(f64::MAX, f64::min);
    for i in 0..m {
        lb += (0..k).map(|j| d(vertex(n, i, 0), vertex(n, i + 1, j))).fold(f64::MAX, f64::min);
    }
    lb + d(vertex(n, 0, 0), t)
}

#[test]
fn rings6_scene_is_the_proofs_construction() {
    for n in [9.0, 27.0, 30.0, 100.0, 200.0, 500.0] {
        let s = scene(n, json!({}));
        let k = n.sqrt().floor() as usize;
        let m = (n / 27.0).floor() as usize + 1;
        assert_eq!(s.obstacles.len(), k * m, "n = {n}: ⌊n/27⌋+1 rings of ⌊√n⌋ rectangles");
        assert!(s.assumptions_met(), "n = {n}: every rectangle holds a unit disc");
        assert_eq!(s.start, vec![0.0, 0.0]);
        assert_eq!(s.target, Target::Point(vec![n, n]));
        assert_eq!(s.bounds, Some((vec![0.0, 0.0], vec![2.0 * n, 2.0 * n])));
        for (o, ob) in s.obstacles.iter().enumerate() {
            let (i, j) = (o / k, o % k);
            let v = match &ob.shape {
                Shape::Polygon { vertices, .. } => vertices.clone(),
                _ => panic!("n = {n}: obstacle {o} is not a polygon"),
            };
            assert_eq!(v.len(), 4);
            // Inner side: the polygon's edge j, from vertex j to j + 1 (stored b, a, ...).
            let (a, b) = (vertex(n, i, j), vertex(n, i, (j + 1) % k));
            assert!(d((v[1].x, v[1].y), a) < 1e-5 && d((v[0].x, v[0].y), b) < 1e-5, "n = {n}: obstacle {o} is not on edge {j} of ring {i}");
            // Unit width, right angles, long side the edge.
            let w1 = v[1].dist(v[2]);
            let w2 = v[0].dist(v[3]);
            assert!((w1 - 1.0).abs() < 1e-5 && (w2 - 1.0).abs() < 1e-5, "n = {n}: obstacle {o} width {w1}, {w2}");
            let e = v[1].sub(v[0]);
            let f = v[2].sub(v[1]);
            assert!((e.x * f.x + e.y * f.y).abs() < 1e-5 * e.norm(), "n = {n}: obstacle {o} has no right angle");
            // Outward: the outer side is further from t than the inner one.
            let c = p2(n, n);
            assert!(v[2].dist(c) > v[1].dist(c) && v[3].dist(c) > v[0].dist(c));
            // Consecutive rectangles of a ring share exactly the vertex (the same float point).
            let next = &s.obstacles[i * k + (j + 1) % k];
            if let Shape::Polygon { vertices: w, .. } = &next.shape {
                assert_eq!(w[1], v[0], "n = {n}: rectangles {o} and its successor do not touch at the vertex");
            }
        }
    }
}

#[test]
fn rings6_refuses_n_below_9() {
    let e = gen::generate("rings6", 8.0, 0, &Map::new()).unwrap_err().to_string();
    assert!(e.contains("n ≥ 9"), "{e}");
}

/// Theorem 6.1 on the exact optimum, n = 9 … 2000 (for n > 1330 the bound exceeds |s − t| = n√2,
/// so there it is not implied by the straight line; perfect squares and not).
#[test]
fn rings6_theorem_6_1() {
    for n in [9.0, 27.0, 50.0, 100.0, 300.0, 729.0, 1400.0, 2000.0] {
        let s = scene(n, json!({}));
        let o = optimum(&s).unwrap();
        assert_eq!(o.kind, OptimumKind::Exact, "n = {n}");
        let path: Vec<(f64, f64)> = o.path.iter().map(|p| (p.x, p.y)).collect();
        assert_eq!(path.first(), Some(&(0.0, 0.0)));
        assert_eq!(path.last(), Some(&(n, n)));
        assert!(common::penetration(&s, &path, 1e-9).is_none(), "n = {n}: the optimum's path enters an obstacle");
        let walked: f64 = path.windows(2).map(|w| d(w[0], w[1])).sum();
        assert!((walked - o.length).abs() <= 1e-9 * walked, "n = {n}: path length {walked} vs d(S) {}", o.length);
        let lb = ring_bound(n);
        let theorem = PI * n.powf(1.5) / 81.0;
        eprintln!("n = {n}: d(S) = {:.3}, ring bound {lb:.3}, πn^1.5/81 = {theorem:.3}, n√2 = {:.3}", o.length, n * 2f64.sqrt());
        assert!(lb >= theorem, "n = {n}: the ring bound {lb} is below πn^1.5/81 = {theorem}");
        assert!(o.length >= lb * (1.0 - 1e-9), "n = {n}: d(S) = {} is below the ring bound {lb}", o.length);
    }
}

/// With an opening at each vertex the scene stays valid and reachable, and shorter.
#[test]
fn rings6_gap_opens_the_vertices() {
    let n = 100.0;
    let closed = optimum(&scene(n, json!({}))).unwrap().length;
    let s = scene(n, json!({"gap": 0.5}));
    let o = optimum(&s).unwrap();
    assert_eq!(o.kind, OptimumKind::Exact);
    assert!(o.length < closed && o.length >= n * 2f64.sqrt());
}

/// Under `sealed` the touching rectangles close every ring: unreachable, and Bug2 says so.
#[test]
fn rings6_sealed_rings_are_closed() {
    let mut s = scene(100.0, json!({}));
    s.touching = Touching::Sealed;
    assert_eq!(optimum(&s).unwrap().kind, OptimumKind::Unreachable);
    let r = run(&s, &RunConfig::new("bug2", SensorKind::Tactile)).unwrap();
    assert!(!r.reached, "{}", r.reason);
    assert!(common::penetration(&s, &common::tuples(&r), 1e-9).is_none());
}

/// The baselines squeeze through the touching corners and reach, with clean traces, under both
/// sensors (the world's pinch handling on rotated rectangles).
#[test]
fn rings6_baselines_reach_through_the_corners() {
    for n in [27.0, 100.0, 300.0] {
        let s = scene(n, json!({}));
        let opt = optimum(&s).unwrap().length;
        for strategy in ["bug2", "greedy"] {
            for sensor in [SensorKind::Tactile, SensorKind::Vision] {
                let r = run(&s, &RunConfig::new(strategy, sensor)).unwrap();
                assert!(r.reached, "{strategy} {sensor:?} n = {n}: {}", r.reason);
                let pen = common::penetration(&s, &common::tuples(&r), 1e-9);
                assert!(pen.is_none(), "{strategy} {sensor:?} n = {n}: {pen:?}");
                assert!(r.walked >= opt * (1.0 - 1e-9), "{strategy} {sensor:?} n = {n}: walked {} < d(S) {opt}", r.walked);
            }
        }
    }
}

/// A scene written and read back is the same scene, every coordinate bit (the rings' 2^-20 grid
/// coordinates need all 17 digits; serde_json's default float parser may land an ulp off, so
/// the core parses with `float_roundtrip`).
#[test]
fn scene_json_round_trips_every_coordinate_bit() {
    let s = scene(200.0, json!({}));
    let back = Scene::from_json(&s.to_json()).unwrap();
    assert_eq!(back, s, "rings6 n = 200 changed on the way through JSON");
    let x: f64 = 130379345.0 / 1048576.0;
    let text = format!(
        r#"{{"format": "mapless/scene@1", "name": "x", "dim": 2, "start": [{x:?}, 0], "target": {{"kind": "point", "at": [1, 1]}}, "obstacles": []}}"#
    );
    assert_eq!(Scene::from_json(&text).unwrap().start[0], x, "{x:?} parsed off by an ulp");
}
