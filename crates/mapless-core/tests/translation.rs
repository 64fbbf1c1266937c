//! Translation and scale invariance (issue 9): the same lattice scenes shifted by 2^k and 10^k
//! (k ≤ 9) and scaled by 2^k walk the same path: exactly where the transformed coordinates are
//! exact in binary (every lattice coordinate, shifted or scaled, is), and within 1e-9 relative
//! where a rounded point of the path (a crossing of an oblique line) shifts inexactly.
//!
//! Scaling is checked on bug2 only: the paper's strategies are not scale-free by design (the
//! sweep's τ = W/√n and room-find's m = √n grow as √(scale), and §1.1's obstacles are at least
//! one unit wide), so their path in a scaled scene is not the scaled path.
mod common;
use common::lattice::{point_scene, room_scene, wall_scene};
use mapless_core::geom::{p2, P2};
use mapless_core::*;

fn transform(s: &Scene, f: &dyn Fn(f64, usize) -> f64) -> Scene {
    let mut t = s.clone();
    let pt = |v: &mut Vec<f64>| {
        for (i, x) in v.iter_mut().enumerate() {
            *x = f(*x, i);
        }
    };
    pt(&mut t.start);
    match &mut t.target {
        Target::Point(p) => pt(p),
        Target::Wall { point, .. } => pt(point),
    }
    if let Some((a, b)) = &mut t.bounds {
        pt(a);
        pt(b);
    }
    for o in &mut t.obstacles {
        if let Shape::Rect { min, max } = &mut o.shape {
            *min = p2(f(min.x, 0), f(min.y, 1));
            *max = p2(f(max.x, 0), f(max.y, 1));
        }
    }
    t
}

/// Compare a transformed run's path with the base run's, mapped by `map`. Returns how many
/// points had to be compared approximately.
/// `exact`: every point whose image is exact in binary must be walked exactly (the paper's
/// strategies move only along the axes: their points are input or derived coordinates);
/// otherwise (bug2's oblique m-lines, the rounded sums origin + τ) within 1e-9 relative.
fn same_path(name: &str, base: &RunResult, moved: &RunResult, map: &dyn Fn(P2) -> P2, unmap: &dyn Fn(P2) -> P2, exact: bool) -> usize {
    assert_eq!(base.reached, moved.reached, "{name}: reached {} vs {} ({})", base.reached, moved.reached, moved.reason);
    assert_eq!(base.trace.len(), moved.trace.len(), "{name}: {} vs {} path points ({})", base.trace.len(), moved.trace.len(), moved.reason);
    let mut approx = 0;
    for (i, (&a, &b)) in base.trace.iter().zip(&moved.trace).enumerate() {
        let m = map(a);
        if m == b {
            continue;
        }
        approx += 1;
        // Exact in binary: a lattice point (integers) and its image (integer shifts, power-of-
        // two scales). A τ-derived coordinate (origin + τ) is a rounded sum: it shifts within
        // its rounding only.
        let exact_image = [a.x, a.y].iter().all(|c| c.fract() == 0.0) && unmap(m) == a;
        assert!(!(exact && exact_image), "{name}: point {i}: {a:?} maps exactly to {m:?}, walked {b:?}");
        let tol = 1e-9 * m.x.abs().max(m.y.abs()).max(1.0);
        assert!(m.dist(b) <= tol, "{name}: point {i}: {b:?} is {} from {m:?}", m.dist(b));
    }
    approx
}

#[test]
fn shifted_and_scaled_scenes_walk_the_same_path() {
    let mut shifts: Vec<f64> = (0..=9).map(|k| 2f64.powi(k)).collect();
    shifts.extend((1..=9).map(|k| 10f64.powi(k)));
    let scales: Vec<f64> = (1..=9).map(|k| 2f64.powi(k)).collect();
    let mut runs = 0;
    let mut approx = 0;
    for seed in 0..60u64 {
        let cases = [
            (wall_scene(seed).0, vec!["wall-sweep", "bug2"]),
            (room_scene(seed).0, vec!["room-find", "bug2"]),
            (point_scene(seed).0, vec!["point-to-point", "bug2"]),
        ];
        for (scene, strategies) in &cases {
            for strategy in strategies {
                for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                    let mut cfg = RunConfig::new(strategy, sensor);
                    cfg.budget = Some(mapless_core::motion::Budget { max_distance: 1e15, max_motions: 20_000 });
                    let base = run(scene, &cfg).unwrap();
                    for &d in &shifts {
                        for (dx, dy) in [(d, 0.0), (0.0, -d), (d, d)] {
                            let s = transform(scene, &|x, i| x + if i == 0 { dx } else { dy });
                            let r = run(&s, &cfg).unwrap();
                            let name = format!("{} {strategy} {sensor:?} shift ({dx}, {dy})", scene.name);
                            approx += same_path(&name, &base, &r, &|p| p2(p.x + dx, p.y + dy), &|p| p2(p.x - dx, p.y - dy), *strategy != "bug2");
                            runs += 1;
                        }
                    }
                    for &k in scales.iter().filter(|_| *strategy == "bug2") {
                        let s = transform(scene, &|x, _| x * k);
                        let r = run(&s, &cfg).unwrap();
                        let name = format!("{} {strategy} {sensor:?} scale {k}", scene.name);
                        approx += same_path(&name, &base, &r, &|p| p.scale(k), &|p| p.scale(1.0 / k), false);
                        runs += 1;
                    }
                }
            }
        }
    }
    eprintln!("{runs} transformed runs; {approx} path points compared within 1e-9 relative, the rest exactly");
}
