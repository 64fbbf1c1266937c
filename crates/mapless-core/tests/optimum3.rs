//! The 3-D optimum's bracket (`optimum3`): scenes whose d(S) is known in closed form (the
//! bracket must hold it and be tight), degenerate placements by name, the exact cases, and the
//! bracket against an independent brute force on small random scenes.

mod common;

use mapless_core::optimum::OptimumKind;
use mapless_core::optimum3::{optimum3, optimum3_with, Optimum3, Options3};
use mapless_core::Scene;
use serde_json::json;

fn scene(start: [f64; 3], target: serde_json::Value, boxes: &[([f64; 3], [f64; 3])], bounds: Option<([f64; 3], [f64; 3])>, sealed: bool) -> Scene {
    let mut v = json!({
        "format": "mapless/scene@1", "dim": 3, "start": start, "target": target,
        "obstacles": boxes.iter().map(|(a, b)| json!({"kind": "box", "min": a, "max": b})).collect::<Vec<_>>(),
    });
    if let Some((a, b)) = bounds {
        v["bounds"] = json!({"min": a, "max": b});
    }
    if sealed {
        v["touching"] = json!("sealed");
    }
    Scene::from_value(&v).unwrap()
}

fn point(t: [f64; 3]) -> serde_json::Value {
    json!({"kind": "point", "at": t})
}

fn plane_x(x: f64) -> serde_json::Value {
    json!({"kind": "wall", "point": [x, 0.0, 0.0], "normal": [1.0, 0.0, 0.0]})
}

/// lower ≤ d ≤ upper (d known), the gap under `gap`, and the path a real one of length upper.
fn holds(o: &Optimum3, d: f64, gap: f64, what: &str) {
    let eps = 1e-9 * d.max(1.0);
    assert!(o.lower <= d + eps, "{what}: lower {} > d {d}", o.lower);
    assert!(o.upper >= d - eps, "{what}: upper {} < d {d}", o.upper);
    assert!((o.upper - o.lower) <= gap * o.upper + eps, "{what}: gap {} (lower {}, upper {}, d {d})", o.gap(), o.lower, o.upper);
    let len: f64 = o.path.windows(2).map(|w| ((w[0][0] - w[1][0]).powi(2) + (w[0][1] - w[1][1]).powi(2) + (w[0][2] - w[1][2]).powi(2)).sqrt()).sum();
    assert!((len - o.upper).abs() <= 1e-9 * d.max(1.0), "{what}: path length {len} != upper {}", o.upper);
}

#[test]
fn over_one_edge_of_a_box() {
    // s in front of the unit cube at mid height, t just above its top: the path bends once, on
    // the edge x = 0, z = 1 at y = 0.5.
    let s = scene([-1.0, 0.5, 0.5], point([0.5, 0.5, 1.2]), &[([0.0; 3], [1.0; 3])], None, false);
    let o = optimum3(&s).unwrap();
    let d = 1.25f64.sqrt() + 0.29f64.sqrt();
    assert_eq!(o.kind, OptimumKind::Bounds);
    holds(&o, d, 0.01, "over one edge");
}

#[test]
fn round_a_box_between_s_and_t() {
    // the box [0,1]×[−1,1]×[−1,1] on the segment s–t: over the face y = 1 (or any of the four
    // symmetric faces), bending on its two edges: 1 + 2√2.
    let s = scene([-1.0, 0.0, 0.0], point([2.0, 0.0, 0.0]), &[([0.0, -1.0, -1.0], [1.0, 1.0, 1.0])], None, false);
    let o = optimum3(&s).unwrap();
    holds(&o, 1.0 + 2.0 * 2f64.sqrt(), 0.01, "round a box");
}

#[test]
fn a_plane_behind_a_slab() {
    // the slab [0,1]×[−2,2]² between s and the plane x = 3: to the edge (0, 2, 0), along the
    // face, perpendicular to the plane: √5 + 3.
    let s = scene([-1.0, 0.0, 0.0], plane_x(3.0), &[([0.0, -2.0, -2.0], [1.0, 2.0, 2.0])], None, false);
    let o = optimum3(&s).unwrap();
    holds(&o, 5f64.sqrt() + 3.0, 0.01, "plane behind a slab");
    assert_eq!(o.path.last().unwrap()[0], 3.0);
}

#[test]
fn touching_cuboids_squeeze_and_sealed() {
    // two boxes touching face to face (y = 0) make a slab [0,1]×[−2,2]²: squeeze passes through
    // the contact (d = |st| = 3, exact), sealed goes round: 1 + 2√5.
    let boxes = [([0.0, -2.0, -2.0], [1.0, 0.0, 2.0]), ([0.0, 0.0, -2.0], [1.0, 2.0, 2.0])];
    let sq = optimum3(&scene([-1.0, 0.0, 0.0], point([2.0, 0.0, 0.0]), &boxes, None, false)).unwrap();
    assert_eq!(sq.kind, OptimumKind::Exact);
    assert_eq!(sq.length, 3.0);
    // (a small budget for CI: a 4% gap is asked for and checked)
    let opts = Options3 { target_gap: 0.04, max_rounds: 6, ..Options3::default() };
    let se = optimum3_with(&scene([-1.0, 0.0, 0.0], point([2.0, 0.0, 0.0]), &boxes, None, true), &opts).unwrap();
    holds(&se, 1.0 + 2.0 * 5f64.sqrt(), 0.04, "sealed touching cuboids");
}

#[test]
fn start_on_a_face() {
    // s on the front face of the unit cube, t behind it: 0.5 up the face, over the top, down to
    // t: 0.5 + 1 + √1.25.
    let s = scene([0.0, 0.5, 0.5], point([2.0, 0.5, 0.5]), &[([0.0; 3], [1.0; 3])], None, false);
    let o = optimum3(&s).unwrap();
    holds(&o, 1.5 + 1.25f64.sqrt(), 0.01, "start on a face");
}

#[test]
fn target_on_an_edge_path_along_a_face() {
    // t on the edge x = 1, y = 1: to the edge x = 0, y = 1, then along the face y = 1.
    let s = scene([-1.0, 0.5, 0.5], point([1.0, 1.0, 0.5]), &[([0.0; 3], [1.0; 3])], None, false);
    let o = optimum3(&s).unwrap();
    holds(&o, 1.0 + 1.25f64.sqrt(), 0.01, "target on an edge");
}

#[test]
fn visible_targets_are_exact() {
    let s = scene([-1.0, 2.0, 0.0], point([3.0, 2.0, 0.0]), &[([0.0, -1.0, -1.0], [1.0, 1.0, 1.0])], None, false);
    let o = optimum3(&s).unwrap();
    assert_eq!((o.kind, o.lower, o.upper), (OptimumKind::Exact, 4.0, 4.0));
    // a path along the top face y = 1 is visible too (touching is allowed)
    let s = scene([-1.0, 1.0, 0.0], point([3.0, 1.0, 0.0]), &[([0.0, -1.0, -1.0], [1.0, 1.0, 1.0])], None, false);
    assert_eq!(optimum3(&s).unwrap().kind, OptimumKind::Exact);
    let w = scene([-1.0, 2.0, 0.0], plane_x(5.0), &[([0.0, -1.0, -1.0], [1.0, 1.0, 1.0])], None, false);
    let o = optimum3(&w).unwrap();
    assert_eq!((o.kind, o.length), (OptimumKind::Exact, 6.0));
}

#[test]
fn full_height_boxes_reduce_to_2d() {
    // every box spans the bounds in z: d = √(d₂² + Δz²) with d₂ = 1 + 2√2 (round the square).
    let b = Some(([-5.0, -5.0, 0.0], [5.0, 5.0, 4.0]));
    let s = scene([-1.0, 0.0, 1.0], point([2.0, 0.0, 3.0]), &[([0.0, -1.0, 0.0], [1.0, 1.0, 4.0])], b, false);
    let o = optimum3(&s).unwrap();
    let d2 = 1.0 + 2.0 * 2f64.sqrt();
    assert_eq!(o.kind, OptimumKind::Exact);
    assert!((o.length - (d2 * d2 + 4.0).sqrt()).abs() < 1e-12, "{}", o.length);
    assert_eq!(o.stats.method, "2-D");
}

#[test]
fn enclosed_target_has_no_upper_path() {
    // t inside a closed shell of six boxes (sealed, so no squeezing through their seams): no
    // path exists, so no upper bound is claimed (+∞). The relaxation passes the seams (each box
    // is shrunk on its own), so it cannot prove the scene unreachable: the kind stays bounds.
    let shell = [
        ([0.0, 0.0, 0.0], [3.0, 3.0, 1.0]),
        ([0.0, 0.0, 2.0], [3.0, 3.0, 3.0]),
        ([0.0, 0.0, 1.0], [1.0, 3.0, 2.0]),
        ([2.0, 0.0, 1.0], [3.0, 3.0, 2.0]),
        ([1.0, 0.0, 1.0], [2.0, 1.0, 2.0]),
        ([1.0, 2.0, 1.0], [2.0, 3.0, 2.0]),
    ];
    let s = scene([-1.0, 1.5, 1.5], point([1.5, 1.5, 1.5]), &shell, None, true);
    let o = optimum3_with(&s, &Options3 { max_rounds: 3, ..Options3::default() }).unwrap();
    assert!(o.upper.is_infinite() && o.path.is_empty(), "{o:?}");
    assert!(o.lower >= 2.5 && o.lower.is_finite(), "{o:?}");
}

// ---- prisms (general cylinders along x) ----

fn prism_scene(start: [f64; 3], target: serde_json::Value, prisms: &[([f64; 2], Vec<[f64; 2]>)], boxes: &[([f64; 3], [f64; 3])]) -> Scene {
    let mut obs: Vec<serde_json::Value> = prisms.iter().map(|(x, s)| json!({"kind": "prism", "x": x, "section": s})).collect();
    obs.extend(boxes.iter().map(|(a, b)| json!({"kind": "box", "min": a, "max": b})));
    let v = json!({"format": "mapless/scene@1", "dim": 3, "start": start, "target": target, "obstacles": obs});
    Scene::from_value(&v).unwrap()
}

/// The upper path is clean under the independent validator (tests/common/validator3.rs).
fn clean(s: &Scene, o: &Optimum3, what: &str) {
    let trace: Vec<[f64; 3]> = o.path.clone();
    let len = common::validator3::validate(s, &trace, 0.0).unwrap_or_else(|e| panic!("{what}: upper path not clean: {e}"));
    assert!((len - o.upper).abs() <= 1e-9 * o.upper.max(1.0), "{what}: {len} vs {}", o.upper);
}

#[test]
fn round_a_long_square_prism_in_its_section() {
    // the section [−1,1]² over x ∈ [−5, 7]; s, t at x = 1 on either side in y: round the
    // section by two corners, 2 + 2√5 (going round an end costs ≥ 12).
    let sec = vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let s = prism_scene([1.0, -3.0, 0.0], point([1.0, 3.0, 0.0]), &[([-5.0, 7.0], sec)], &[]);
    let o = optimum3(&s).unwrap();
    holds(&o, 2.0 + 2.0 * 5f64.sqrt(), 0.01, "square prism");
    clean(&s, &o, "square prism");
}

#[test]
fn round_a_triangular_prism_by_an_oblique_edge() {
    // the section triangle (0,0) (4,0) (2,2) over x ∈ [−10, 10]; s below the base, t above the
    // apex: by the corner (0, 0): √5 + √13 (the left edge z = y stays below the last leg).
    let sec = vec![[0.0, 0.0], [4.0, 0.0], [2.0, 2.0]];
    let s = prism_scene([0.0, 2.0, -1.0], point([0.0, 2.0, 3.0]), &[([-10.0, 10.0], sec)], &[]);
    let o = optimum3(&s).unwrap();
    holds(&o, 5f64.sqrt() + 13f64.sqrt(), 0.01, "triangular prism");
    clean(&s, &o, "triangular prism");
}

#[test]
fn over_the_end_outline_of_a_thin_diamond_prism() {
    // a diamond section (0,−10) (10,0) (0,10) (−10,0) over x ∈ [0, 1]: s at x = −1, t at x = 2
    // on the axis. Every path crosses the slab outside the diamond, at yz-distance ≥ 5√2 from
    // the axis (the edges' midpoints): √51 + 1 + √54, bending on the end outlines' edge
    // midpoints (0, 5, 5) and (1, 5, 5) (or their symmetric ones).
    let sec = vec![[0.0, -10.0], [10.0, 0.0], [0.0, 10.0], [-10.0, 0.0]];
    let s = prism_scene([-1.0, 0.0, 0.0], point([2.0, 0.0, 0.0]), &[([0.0, 1.0], sec)], &[]);
    let o = optimum3(&s).unwrap();
    holds(&o, 2.0 * 51f64.sqrt() + 1.0, 0.01, "diamond prism");
    clean(&s, &o, "diamond prism");
}

#[test]
fn an_l_prism_and_a_plane_target() {
    // the L (0,0) (4,0) (4,2) (2,2) (2,4) (0,4) over x ∈ [0, 1], s = (−1, 1, 1) in front of
    // its corner part, the plane x = 3. Every path crosses the slab outside the L, at a yz point
    // at distance ≥ 1 from (1, 1) (the nearest outline points are (1, 0) and (0, 1)): it costs
    // ≥ √(1 + 1) to reach the slab there, 1 across it, 2 to the plane: d = 3 + √2, by
    // s → (0, 1, 0) → (1, 1, 0) → (3, 1, 0).
    let sec = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [2.0, 2.0], [2.0, 4.0], [0.0, 4.0]];
    let s = prism_scene([-1.0, 1.0, 1.0], plane_x(3.0), &[([0.0, 1.0], sec)], &[]);
    let o = optimum3(&s).unwrap();
    holds(&o, 3.0 + 2f64.sqrt(), 0.01, "L prism");
    clean(&s, &o, "L prism");
}

#[test]
fn a_prism_spanning_the_bounds_reduces_to_2d() {
    // the square section spans the bounds in x: the 2-D optimum of the section, lifted.
    let sec = vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let mut v = json!({"format": "mapless/scene@1", "dim": 3, "start": [0.0, -3.0, 0.0], "target": point([4.0, 3.0, 0.0]),
        "obstacles": [{"kind": "prism", "x": [0.0, 4.0], "section": sec}]});
    v["bounds"] = json!({"min": [0.0, -5.0, -5.0], "max": [4.0, 5.0, 5.0]});
    let s = Scene::from_value(&v).unwrap();
    let o = optimum3(&s).unwrap();
    assert_eq!((o.kind, o.stats.method), (OptimumKind::Exact, "2-D"));
    let d2 = 2.0 + 2.0 * 5f64.sqrt();
    assert!((o.length - (d2 * d2 + 16.0).sqrt()).abs() < 1e-12, "{}", o.length);
}

#[test]
fn sealed_scenes_with_prisms_are_refused_in_one_line() {
    let sec = vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    let mut v = json!({"format": "mapless/scene@1", "dim": 3, "start": [1.0, -3.0, 0.0], "target": point([1.0, 3.0, 0.0]),
        "obstacles": [{"kind": "prism", "x": [0.0, 2.0], "section": sec}]});
    v["touching"] = json!("sealed");
    let e = optimum3(&Scene::from_value(&v).unwrap()).unwrap_err().to_string();
    assert!(e.contains("sealed") && !e.contains('\n'), "{e}");
}

// ---- the bracket against brute force ----

/// Brute force: Dijkstra over a fine Steiner grid (every obstacle edge cut every `step`, the
/// corners, s and t), legs tested by the independent validator's segment test (no code shared
/// with optimum3). Its value is the length of a real path (≥ d(S)) within the grid's
/// discretisation error of d(S). Returns (length, path).
fn brute(s: &Scene, step: f64) -> Option<(f64, Vec<[f64; 3]>)> {
    use common::validator3::{hits, solids};
    let sol = solids(s);
    let mut pts: Vec<[f64; 3]> = vec![[s.start[0], s.start[1], s.start[2]]];
    let t = match &s.target {
        mapless_core::Target::Point(t) => [t[0], t[1], t[2]],
        _ => unreachable!(),
    };
    pts.push(t);
    let edge = |a: [f64; 3], b: [f64; 3], pts: &mut Vec<[f64; 3]>| {
        let len = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        let k = (len / step).ceil().max(1.0) as usize;
        for i in 0..=k {
            let f = i as f64 / k as f64;
            pts.push([a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])]);
        }
    };
    for o in &sol {
        match o {
            common::validator3::Solid::Box { min, max } => {
                for i in 0..8usize {
                    for bit in [1usize, 2, 4] {
                        if i & bit == 0 {
                            let c = |j: usize| [if j & 1 == 0 { min[0] } else { max[0] }, if j & 2 == 0 { min[1] } else { max[1] }, if j & 4 == 0 { min[2] } else { max[2] }];
                            edge(c(i), c(i | bit), &mut pts);
                        }
                    }
                }
            }
            common::validator3::Solid::Prism { x, section } => {
                let k = section.len();
                for i in 0..k {
                    let (u, v) = (section[i], section[(i + 1) % k]);
                    edge([x[0], u.0, u.1], [x[1], u.0, u.1], &mut pts);
                    edge([x[0], u.0, u.1], [x[0], v.0, v.1], &mut pts);
                    edge([x[1], u.0, u.1], [x[1], v.0, v.1], &mut pts);
                }
            }
        }
    }
    let n = pts.len();
    let d = |a: &[f64; 3], b: &[f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    let free = |a: &[f64; 3], b: &[f64; 3]| !sol.iter().any(|o| hits(o, a, b, 0.0));
    let mut g = vec![f64::INFINITY; n];
    let mut par = vec![usize::MAX; n];
    let mut done = vec![false; n];
    g[0] = 0.0;
    loop {
        let v = (0..n).filter(|&i| !done[i] && g[i].is_finite()).min_by(|&a, &b| g[a].partial_cmp(&g[b]).unwrap())?;
        if v == 1 {
            break;
        }
        done[v] = true;
        for u in 0..n {
            if !done[u] {
                let c = g[v] + d(&pts[v], &pts[u]);
                if c < g[u] && free(&pts[v], &pts[u]) {
                    g[u] = c;
                    par[u] = v;
                }
            }
        }
    }
    let mut path = vec![pts[1]];
    let mut x = 1;
    while par[x] != usize::MAX {
        x = par[x];
        path.push(pts[x]);
    }
    path.reverse();
    Some((g[1], path))
}

#[test]
fn the_bracket_against_brute_force_on_random_small_scenes() {
    // 24 seeded scenes of 2–4 integer boxes (every third with an L or triangular prism) in
    // [0, 6]³, s and t outside them. brute = a real path over a Steiner grid of step 1/8:
    // lower ≤ brute (lower is a lower bound of d ≤ brute) and upper ≤ brute + the grid's
    // discretisation error (each bend of the brute path is within step/2 of the true bend on its
    // edge, and moving it there changes two legs by ≤ step/2 each: ≤ step per bend).
    use rand::{Rng, SeedableRng};
    let step = 0.125;
    let mut checked = 0;
    let mut worst_gap = 0.0f64;
    for seed in 0..24u64 {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut boxes: Vec<([f64; 3], [f64; 3])> = vec![];
        let nb = rng.gen_range(2..=4);
        let overlap = |a: &([f64; 3], [f64; 3]), b: &([f64; 3], [f64; 3])| (0..3).all(|k| a.0[k] < b.1[k] && b.0[k] < a.1[k]);
        let mut prisms: Vec<([f64; 2], Vec<[f64; 2]>)> = vec![];
        if seed % 3 == 0 {
            let (x0, y0, z0) = (rng.gen_range(0..4) as f64, rng.gen_range(0..3) as f64, rng.gen_range(0..3) as f64);
            let sec = if seed % 2 == 0 {
                vec![[y0, z0], [y0 + 3.0, z0], [y0 + 3.0, z0 + 1.0], [y0 + 1.0, z0 + 1.0], [y0 + 1.0, z0 + 3.0], [y0, z0 + 3.0]]
            } else {
                vec![[y0, z0], [y0 + 3.0, z0], [y0 + 1.0, z0 + 2.0]]
            };
            prisms.push(([x0, x0 + 2.0], sec));
        }
        let prism_box = prisms.first().map(|(x, s)| {
            let (ys, zs): (Vec<f64>, Vec<f64>) = s.iter().map(|v| (v[0], v[1])).unzip();
            ([x[0], ys.iter().cloned().fold(f64::INFINITY, f64::min), zs.iter().cloned().fold(f64::INFINITY, f64::min)],
             [x[1], ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max), zs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)])
        });
        for _ in 0..50 {
            if boxes.len() == nb {
                break;
            }
            let lo = [rng.gen_range(0..5) as f64, rng.gen_range(0..5) as f64, rng.gen_range(0..5) as f64];
            let hi = [lo[0] + rng.gen_range(1..=2) as f64, lo[1] + rng.gen_range(1..=3) as f64, lo[2] + rng.gen_range(1..=3) as f64];
            let b = (lo, hi);
            if boxes.iter().any(|c| overlap(c, &b)) || prism_box.as_ref().is_some_and(|p| overlap(p, &b)) {
                continue;
            }
            boxes.push(b);
        }
        let inside = |p: &[f64; 3]| boxes.iter().any(|(a, b)| (0..3).all(|k| p[k] >= a[k] && p[k] <= b[k])) || prism_box.as_ref().is_some_and(|(a, b)| (0..3).all(|k| p[k] >= a[k] && p[k] <= b[k]));
        let pick = |rng: &mut rand_chacha::ChaCha8Rng| loop {
            let p = [rng.gen_range(-2..=16) as f64 * 0.5, rng.gen_range(-2..=16) as f64 * 0.5, rng.gen_range(-2..=16) as f64 * 0.5];
            if !inside(&p) {
                return p;
            }
        };
        let (s0, t0) = (pick(&mut rng), pick(&mut rng));
        let sc = prism_scene(s0, point(t0), &prisms, &boxes);
        let o = optimum3(&sc).unwrap();
        let Some((b, bpath)) = brute(&sc, step) else { continue };
        common::validator3::validate(&sc, &bpath, 0.0).unwrap_or_else(|e| panic!("seed {seed}: brute path not clean: {e}"));
        let bends = bpath.len().saturating_sub(2) as f64;
        let tol = 1e-9 * b.max(1.0);
        assert!(o.lower <= b + tol, "seed {seed}: lower {} > brute {b}", o.lower);
        assert!(o.upper <= b + bends * step + tol, "seed {seed}: upper {} > brute {b} + {bends}·{step}", o.upper);
        assert!(o.gap() <= 0.05, "seed {seed}: gap {}", o.gap());
        if o.kind != OptimumKind::Exact {
            clean(&sc, &o, &format!("seed {seed}"));
        }
        worst_gap = worst_gap.max(o.gap());
        checked += 1;
    }
    assert!(checked >= 20, "{checked}");
    eprintln!("brute force: {checked} scenes, worst bracket gap {worst_gap:.5}");
}
