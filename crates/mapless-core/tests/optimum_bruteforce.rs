//! d(S) against an independent brute force: every pair of vertices (all of them, convex or
//! not) plus start and target, a visibility test written here with exact i128 integer
//! arithmetic on integer-grid scenes (no code shared with mapless's geometry), then
//! Dijkstra. 1000 seeded random scenes mixing rects, convex and non-convex polygons and
//! segments, with and without bounds, with touching obstacles (squeeze).

mod optimum_common;

use mapless_core::optimum::OptimumKind;
// Both exact searches (graph and lazy), checked equal to each other, on every call.
use optimum_common::optimum;
use mapless_core::Scene;
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};

type I = i128;

#[derive(Clone, Debug)]
enum Sh {
    Poly(Vec<(I, I)>), // counter-clockwise or not: the brute force does not care
    Seg((I, I), (I, I)),
}

fn orient(a: (I, I), b: (I, I), c: (I, I)) -> I {
    ((b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)).signum()
}

fn on_closed(a: (I, I), b: (I, I), c: (I, I)) -> bool {
    orient(a, b, c) == 0 && c.0 >= a.0.min(b.0) && c.0 <= a.0.max(b.0) && c.1 >= a.1.min(b.1) && c.1 <= a.1.max(b.1)
}

fn cross_properly(a: (I, I), b: (I, I), c: (I, I), d: (I, I)) -> bool {
    orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0
}

/// Strictly inside a simple polygon (crossing number, exact; boundary points are not inside).
fn strictly_inside(poly: &[(I, I)], m: (I, I)) -> bool {
    let n = poly.len();
    for i in 0..n {
        if on_closed(poly[i], poly[(i + 1) % n], m) {
            return false;
        }
    }
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.1 > m.1) != (b.1 > m.1) {
            // x of the crossing compared with m.x, exactly: sign of orient relative to edge direction.
            let o = orient(a, b, m);
            if (b.1 > a.1 && o > 0) || (b.1 < a.1 && o < 0) {
                inside = !inside;
            }
        }
    }
    inside
}

/// Is the leg p→q free (squeeze rules, no turn constraints needed on these scenes)?
/// All inputs already doubled, so that midpoints of inputs are integers after one more doubling.
fn leg_free(shapes: &[Sh], p: (I, I), q: (I, I)) -> bool {
    let mut splits: Vec<(I, I)> = vec![p, q];
    for s in shapes {
        match s {
            Sh::Seg(c, d) => {
                if cross_properly(p, q, *c, *d) {
                    return false;
                }
            }
            Sh::Poly(v) => {
                for i in 0..v.len() {
                    let (c, d) = (v[i], v[(i + 1) % v.len()]);
                    if cross_properly(p, q, c, d) {
                        return false;
                    }
                    if on_closed(p, q, c) {
                        splits.push(c);
                    }
                }
            }
        }
    }
    let dir = (q.0 - p.0, q.1 - p.1);
    splits.sort_by_key(|c| (c.0 - p.0) * dir.0 + (c.1 - p.1) * dir.1);
    splits.dedup();
    for w in splits.windows(2) {
        let m2 = (w[0].0 + w[1].0, w[0].1 + w[1].1); // twice the midpoint
        for s in shapes {
            if let Sh::Poly(v) = s {
                let v2: Vec<(I, I)> = v.iter().map(|c| (2 * c.0, 2 * c.1)).collect();
                if strictly_inside(&v2, m2) {
                    return false;
                }
            }
        }
    }
    true
}

fn brute(shapes: &[Sh], s: (I, I), t: (I, I)) -> Option<f64> {
    let mut pts = vec![s, t];
    for sh in shapes {
        match sh {
            Sh::Poly(v) => pts.extend(v.iter().copied()),
            Sh::Seg(a, b) => {
                pts.push(*a);
                pts.push(*b);
            }
        }
    }
    let n = pts.len();
    let d = |i: usize, j: usize| (((pts[i].0 - pts[j].0) as f64).powi(2) + ((pts[i].1 - pts[j].1) as f64).powi(2)).sqrt();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    for _ in 0..n {
        let mut u = usize::MAX;
        for i in 0..n {
            if !done[i] && dist[i].is_finite() && (u == usize::MAX || dist[i] < dist[u]) {
                u = i;
            }
        }
        if u == usize::MAX {
            break;
        }
        done[u] = true;
        if u == 1 {
            return Some(dist[1]);
        }
        for v in 0..n {
            if !done[v] && dist[u] + d(u, v) < dist[v] && leg_free(shapes, pts[u], pts[v]) {
                dist[v] = dist[u] + d(u, v);
            }
        }
    }
    None
}

const C: i64 = 6; // cell size

fn random_shape(rng: &mut impl Rng, cx: i64, cy: i64) -> Option<Sh> {
    let p = |x: i64, y: i64| ((cx + x) as I, (cy + y) as I);
    match rng.gen_range(0..9) {
        0 | 1 | 2 => {
            // rect; touches the cell border (and so maybe a neighbour) with some probability
            let x0 = rng.gen_range(0..3);
            let y0 = rng.gen_range(0..3);
            let x1 = rng.gen_range(x0 + 1..=C);
            let y1 = rng.gen_range(y0 + 1..=C);
            Some(Sh::Poly(vec![p(x0, y0), p(x1, y0), p(x1, y1), p(x0, y1)]))
        }
        3 => {
            // triangle, random orientation (the scene stores it as given)
            loop {
                let v: Vec<(I, I)> = (0..3).map(|_| p(rng.gen_range(0..=C), rng.gen_range(0..=C))).collect();
                if orient(v[0], v[1], v[2]) != 0 {
                    return Some(Sh::Poly(v));
                }
            }
        }
        4 => {
            // convex quad: a diamond with integer corners
            let (mx, my) = (rng.gen_range(2..=4), rng.gen_range(2..=4));
            let (a, b) = (rng.gen_range(1..=2), rng.gen_range(1..=2));
            Some(Sh::Poly(vec![p(mx, my - b), p(mx + a, my), p(mx, my + b), p(mx - a, my)]))
        }
        5 => {
            // L shape (non-convex), in one of four rotations, with a collinear extra vertex
            let mut v = vec![p(1, 1), p(3, 1), p(5, 1), p(5, 2), p(2, 2), p(2, 5), p(1, 5)];
            let k = rng.gen_range(0..4);
            for c in v.iter_mut() {
                let (x, y) = (c.0 - cx as I - 3, c.1 - cy as I - 3);
                let (x, y) = match k {
                    0 => (x, y),
                    1 => (-y, x),
                    2 => (-x, -y),
                    _ => (y, -x),
                };
                *c = (x + cx as I + 3, y + cy as I + 3);
            }
            Some(Sh::Poly(v))
        }
        6 => {
            // U shape (non-convex)
            Some(Sh::Poly(vec![p(0, 0), p(5, 0), p(5, 5), p(4, 5), p(4, 1), p(1, 1), p(1, 5), p(0, 5)]))
        }
        7 => {
            // segment strictly inside the cell (touches nothing)
            loop {
                let a = p(rng.gen_range(1..=5), rng.gen_range(1..=5));
                let b = p(rng.gen_range(1..=5), rng.gen_range(1..=5));
                if a != b {
                    return Some(Sh::Seg(a, b));
                }
            }
        }
        _ => None,
    }
}

fn to_scene(shapes: &[Sh], s: (I, I), t: (I, I), bounds: Option<i64>, off: f64) -> Option<Scene> {
    let f = |c: (I, I)| json!([c.0 as f64 + off, c.1 as f64 + off]);
    let obs: Vec<Value> = shapes
        .iter()
        .map(|sh| match sh {
            Sh::Poly(v) => json!({"kind": "polygon", "vertices": v.iter().map(|c| f(*c)).collect::<Vec<_>>()}),
            Sh::Seg(a, b) => json!({"kind": "segment", "from": f(*a), "to": f(*b)}),
        })
        .collect();
    let mut v = json!({
        "format": "mapless/scene@1", "start": f(s), "target": {"kind": "point", "at": f(t)}, "obstacles": obs
    });
    if let Some(b) = bounds {
        v["bounds"] = json!({"min": [off, off], "max": [b as f64 + off, b as f64 + off]});
    }
    Scene::from_value(&v).ok()
}

/// The random case of a seed: shapes on a k x k grid of cells, start, target, optional bounds,
/// and the generator to draw more from.
fn random_case(seed: u64) -> (Vec<Sh>, (I, I), (I, I), Option<i64>, rand_chacha::ChaCha8Rng) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let k = rng.gen_range(2..=4) as i64;
    let mut shapes = vec![];
    for i in 0..k {
        for j in 0..k {
            if let Some(s) = random_shape(&mut rng, i * C, j * C) {
                shapes.push(s);
            }
        }
    }
    let side = k * C;
    let bounds = if rng.gen_bool(0.4) { Some(side) } else { None };
    let pick = |rng: &mut rand_chacha::ChaCha8Rng| ((rng.gen_range(0..=side)) as I, (rng.gen_range(0..=side)) as I);
    let (s, t) = (pick(&mut rng), pick(&mut rng));
    (shapes, s, t, bounds, rng)
}

#[test]
fn agrees_with_brute_force_on_1000_random_scenes() {
    let mut checked = 0;
    let mut unreachable = 0;
    let mut detours = 0;
    let mut seed = 0u64;
    let mut failures = vec![];
    while checked < 1000 {
        seed += 1;
        #[allow(unused_mut, unused_variables)]
        let (shapes, s, t, bounds, mut rng) = random_case(seed);
        let off = if seed % 5 == 0 { 1e6 } else { 0.0 };
        let Some(scene) = to_scene(&shapes, s, t, bounds, off) else { continue };
        // brute force on doubled coordinates (translation-free lengths, halved back)
        let dbl: Vec<Sh> = shapes
            .iter()
            .map(|sh| match sh {
                Sh::Poly(v) => Sh::Poly(v.iter().map(|c| (2 * c.0, 2 * c.1)).collect()),
                Sh::Seg(a, b) => Sh::Seg((2 * a.0, 2 * a.1), (2 * b.0, 2 * b.1)),
            })
            .collect();
        let want = brute(&dbl, (2 * s.0, 2 * s.1), (2 * t.0, 2 * t.1)).map(|d| d / 2.0);
        let got = optimum(&scene).unwrap();
        checked += 1;
        match want {
            None => {
                unreachable += 1;
                if got.kind != OptimumKind::Unreachable {
                    failures.push(format!("seed {seed}: brute says unreachable, got {:?} {}", got.kind, got.length));
                }
            }
            Some(w) => {
                if w > scene.n() + 1e-6 {
                    detours += 1;
                }
                if got.kind != OptimumKind::Exact || (got.length - w).abs() > 1e-9 * w.max(1.0) {
                    failures.push(format!("seed {seed}: brute {w}, got {:?} {} path {:?}", got.kind, got.length, got.path));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    eprintln!("{checked} scenes, {unreachable} unreachable, {detours} with a detour");
    assert!(detours >= 100, "too few scenes where the obstacles matter: {detours}");
}

fn doubled(shapes: &[Sh]) -> Vec<Sh> {
    shapes
        .iter()
        .map(|sh| match sh {
            Sh::Poly(v) => Sh::Poly(v.iter().map(|c| (2 * c.0, 2 * c.1)).collect()),
            Sh::Seg(a, b) => Sh::Seg((2 * a.0, 2 * a.1), (2 * b.0, 2 * b.1)),
        })
        .collect()
}

/// One index per scene, many queries in a row (so the graph search reuses neighbour lists that
/// earlier queries computed): each query by both searches, both equal to the brute force.
#[test]
fn one_index_many_queries_agree_with_brute_force() {
    let (mut checked, mut detours, mut unreachable) = (0, 0, 0);
    let mut failures = vec![];
    // MAPLESS_OPT_DIFF_SEEDS: the long run (bench/optimum/differential.sh); CI runs 150.
    let seeds: u64 = std::env::var("MAPLESS_OPT_DIFF_SEEDS").ok().and_then(|v| v.parse().ok()).unwrap_or(150);
    for seed in 1..=seeds {
        let (shapes, s, t, bounds, mut rng) = random_case(seed);
        let off = if seed % 5 == 0 { 1e6 } else { 0.0 };
        let Some(scene) = to_scene(&shapes, s, t, bounds, off) else { continue };
        let ix = optimum_common::Indexes::new(&scene);
        let dbl = doubled(&shapes);
        let side = shapes.iter().flat_map(|sh| match sh {
            Sh::Poly(v) => v.clone(),
            Sh::Seg(a, b) => vec![*a, *b],
        }).map(|c| c.0.max(c.1)).max().unwrap_or(1).max(bounds.unwrap_or(0) as I) as i64;
        for k in 0..8 {
            let pick = |rng: &mut rand_chacha::ChaCha8Rng| (rng.gen_range(0..=side) as I, rng.gen_range(0..=side) as I);
            let (a, b) = if k == 0 { (s, t) } else { (pick(&mut rng), pick(&mut rng)) };
            let f = |c: (I, I)| mapless_core::p2(c.0 as f64 + off, c.1 as f64 + off);
            let what = format!("seed {seed} query {k} {a:?}->{b:?}");
            let Some(got) = ix.query(f(a), &mapless_core::Target::Point(vec![f(b).x, f(b).y]), &what) else { continue };
            checked += 1;
            match brute(&dbl, (2 * a.0, 2 * a.1), (2 * b.0, 2 * b.1)).map(|d| d / 2.0) {
                None => {
                    unreachable += 1;
                    if got.kind != OptimumKind::Unreachable {
                        failures.push(format!("{what}: brute unreachable, got {:?} {}", got.kind, got.length));
                    }
                }
                Some(w) => {
                    let straight = (((a.0 - b.0) * (a.0 - b.0) + (a.1 - b.1) * (a.1 - b.1)) as f64).sqrt();
                    detours += (w > straight + 1e-6) as usize;
                    if got.kind != OptimumKind::Exact || (got.length - w).abs() > 1e-9 * w.max(1.0) {
                        failures.push(format!("{what}: brute {w}, got {:?} {}", got.kind, got.length));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    eprintln!("{checked} queries on {seeds} indexes, {unreachable} unreachable, {detours} with a detour");
    assert!(checked >= 600 && detours >= 150, "{checked} {detours}");
}

/// Metamorphic checks on the same random scenes, for what the brute force above does not
/// model (sealed touching, wall targets): sealed is never shorter than squeeze (and
/// unreachable under squeeze stays unreachable sealed); a wall through the target point is
/// never farther than the point; paths start at the start and end on the target.
#[test]
fn sealed_and_wall_targets_are_consistent_on_random_scenes() {
    let mut n = 0;
    for seed in 1..2000u64 {
        #[allow(unused_mut, unused_variables)]
        let (shapes, s, t, bounds, mut rng) = random_case(seed);
        let Some(squeeze) = to_scene(&shapes, s, t, bounds, 0.0) else { continue };
        let mut sealed = squeeze.clone();
        sealed.touching = mapless_core::Touching::Sealed;
        let a = optimum(&squeeze).unwrap();
        let b = optimum(&sealed).unwrap();
        n += 1;
        match (a.kind, b.kind) {
            (OptimumKind::Exact, OptimumKind::Exact) => {
                assert!(b.length >= a.length - 1e-9 * a.length.max(1.0), "seed {seed}: sealed {} < squeeze {}", b.length, a.length)
            }
            (OptimumKind::Exact, OptimumKind::Unreachable) => {}
            (OptimumKind::Unreachable, OptimumKind::Unreachable) => {}
            other => panic!("seed {seed}: squeeze/sealed kinds {other:?}"),
        }
        for o in [&a, &b] {
            if o.kind == OptimumKind::Exact {
                assert_eq!(o.path[0].to_array().to_vec(), squeeze.start);
                assert_eq!(o.path.last().unwrap().to_array(), [t.0 as f64, t.1 as f64]);
                assert!(o.length >= squeeze.n() - 1e-9);
            }
        }
        // A wall through t with a random normal.
        let normal = [rng.gen_range(-3..=3) as f64, rng.gen_range(-3..=3) as f64];
        if normal == [0.0, 0.0] {
            continue;
        }
        for (sc, pt) in [(&squeeze, &a), (&sealed, &b)] {
            let mut w = sc.clone();
            w.target = mapless_core::Target::Wall { point: vec![t.0 as f64, t.1 as f64], normal: normal.to_vec() };
            let ow = optimum(&w).unwrap();
            if pt.kind == OptimumKind::Exact {
                assert_eq!(ow.kind, OptimumKind::Exact, "seed {seed}: point reachable, wall not");
                assert!(ow.length <= pt.length + 1e-9 * pt.length.max(1.0), "seed {seed}: wall {} > point {}\n{}\nwall path {:?}\npoint path {:?}", ow.length, pt.length, w.to_json(), ow.path, pt.path);
            }
            if ow.kind == OptimumKind::Exact {
                let e = ow.path.last().unwrap();
                let side = (e.x - t.0 as f64) * normal[0] + (e.y - t.1 as f64) * normal[1];
                assert!(side.abs() <= 1e-9 * 100.0, "seed {seed}: path ends off the wall ({side})");
                assert!(ow.length >= w.n() - 1e-9);
            }
        }
    }
    assert!(n >= 300, "{n}");
}

/// §9's non-convex polygons (many reflex vertices, which a shortest path never bends at): the
/// optimum against the brute force on `random-polygons` scenes (coordinates on the 1/64 grid,
/// scaled by 64 to integers for the brute force).
#[test]
fn agrees_with_brute_force_on_random_polygon_scenes() {
    use mapless_core::scene::Shape;
    let mut detours = 0;
    for seed in 0..40u64 {
        let n = [8.0, 12.0, 16.0][seed as usize % 3];
        let scene = mapless_core::gen::generate("random-polygons", n, seed, &serde_json::Map::new()).unwrap();
        let k = |x: f64| {
            let v = x * 64.0;
            assert_eq!(v, v.round(), "off the 1/64 grid");
            v as I
        };
        let shapes: Vec<Sh> = scene
            .obstacles
            .iter()
            .map(|o| match &o.shape {
                Shape::Polygon { vertices, .. } => Sh::Poly(vertices.iter().map(|p| (k(p.x), k(p.y))).collect()),
                other => panic!("{other:?}"),
            })
            .collect();
        let s = (k(scene.start[0]), k(scene.start[1]));
        let t = (k(n), 0);
        let want = brute(&shapes, s, t).map(|d| d / 64.0).expect("squeeze: reachable");
        let got = optimum(&scene).unwrap();
        assert_eq!(got.kind, OptimumKind::Exact, "{}", scene.name);
        assert!((got.length - want).abs() <= 1e-9 * want, "{}: brute {want}, optimum {}", scene.name, got.length);
        detours += (want > n + 1e-9) as usize;
    }
    assert!(detours >= 20, "too few scenes where the polygons matter: {detours}");
}

/// Dense grids (issue 19): k×k unit squares with unit gaps (corridors) or edge to edge (every
/// inner vertex shared by four squares, the grid lines zero-width passages under squeeze), the
/// corners collinear along every line, so the search's nearest-on-a-ray rule and its ray
/// shadows decide nearly every expansion. Start and target at random lattice points (and
/// half-integer points) not inside a square; both searches against the brute force.
#[test]
fn dense_square_grids_agree_with_brute_force() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
    let (mut checked, mut detours) = (0, 0);
    let mut failures = vec![];
    for k in 2..=5i64 {
        for gap in [0i64, 1] {
            let p = 1 + gap;
            let w = k * p - gap;
            let squares: Vec<Sh> = (0..k)
                .flat_map(|i| (0..k).map(move |j| (i as I, j as I, p as I)))
                .map(|(i, j, p)| Sh::Poly(vec![(i * p, j * p), (i * p + 1, j * p), (i * p + 1, j * p + 1), (i * p, j * p + 1)]))
                .collect();
            // Doubled coordinates: half-integer points are integers there.
            let dbl = doubled(&squares);
            let inside = |c: (I, I)| {
                (0..k).any(|i| (0..k).any(|j| c.0 > 2 * (i * p) as I && c.0 < 2 * (i * p + 1) as I && c.1 > 2 * (j * p) as I && c.1 < 2 * (j * p + 1) as I))
            };
            let mut n_ok = 0;
            while n_ok < 6 {
                let pick = |rng: &mut rand_chacha::ChaCha8Rng| (rng.gen_range(-2..=2 * w + 2) as I, rng.gen_range(-2..=2 * w + 2) as I);
                let (s2, t2) = (pick(&mut rng), pick(&mut rng));
                if inside(s2) || inside(t2) {
                    continue;
                }
                n_ok += 1;
                let half = |c: (I, I)| (c.0 as f64 / 2.0, c.1 as f64 / 2.0);
                let obs = rects_json(&squares);
                let (s, t) = (half(s2), half(t2));
                let v = json!({"format": "mapless/scene@1", "name": format!("grid k={k} gap={gap} {s:?}->{t:?}"),
                    "start": [s.0, s.1], "target": {"kind": "point", "at": [t.0, t.1]}, "obstacles": obs});
                let scene = Scene::from_value(&v).unwrap();
                let want = brute(&dbl, s2, t2).map(|d| d / 2.0).expect("squeeze grids are connected");
                let got = optimum(&scene).unwrap();
                checked += 1;
                detours += (want > s2_dist(s2, t2) / 2.0 + 1e-9) as usize;
                if got.kind != OptimumKind::Exact || (got.length - want).abs() > 1e-9 * want.max(1.0) {
                    failures.push(format!("{}: brute {want}, got {:?} {} {:?}", scene.name, got.kind, got.length, got.path));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    assert!(detours >= 20, "too few queries where the grid matters: {detours} of {checked}");
}

/// Axis-parallel squares (counter-clockwise from the lower-left corner) as scene rects.
fn rects_json(shapes: &[Sh]) -> Vec<Value> {
    shapes
        .iter()
        .map(|sh| match sh {
            Sh::Poly(v) => json!({"kind": "rect", "min": [v[0].0 as f64, v[0].1 as f64], "max": [v[2].0 as f64, v[2].1 as f64]}),
            Sh::Seg(..) => unreachable!(),
        })
        .collect()
}

fn s2_dist(a: (I, I), b: (I, I)) -> f64 {
    (((a.0 - b.0) as f64).powi(2) + ((a.1 - b.1) as f64).powi(2)).sqrt()
}

/// Star polygons (issue 19: non-convex polygons hide through their edges, and two edges at a
/// vertex seal the gap between them): integer stars with tips at radius 40 and inner vertices at
/// radius 4..12, queries from random outside points, against the brute force.
#[test]
fn star_polygons_agree_with_brute_force() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1919);
    let (mut checked, mut detours) = (0, 0);
    let mut failures = vec![];
    while checked < 60 {
        let m = rng.gen_range(3..=12usize);
        let inner = rng.gen_range(4.0..12.0);
        let v: Vec<(I, I)> = (0..2 * m)
            .map(|i| {
                let a = std::f64::consts::PI * i as f64 / m as f64 + 0.1;
                let r = if i % 2 == 0 { 40.0 } else { inner };
                ((r * a.cos()).round() as I, (r * a.sin()).round() as I)
            })
            .collect();
        let pick = |rng: &mut rand_chacha::ChaCha8Rng| (rng.gen_range(-50..=50) as I, rng.gen_range(-50..=50) as I);
        let (s, t) = (pick(&mut rng), pick(&mut rng));
        let shapes = vec![Sh::Poly(v)];
        let v2: Vec<(I, I)> = match &shapes[0] {
            Sh::Poly(v) => v.iter().map(|c| (2 * c.0, 2 * c.1)).collect(),
            Sh::Seg(..) => unreachable!(),
        };
        if strictly_inside(&v2, (2 * s.0, 2 * s.1)) || strictly_inside(&v2, (2 * t.0, 2 * t.1)) {
            continue;
        }
        let Some(scene) = to_scene(&shapes, s, t, None, 0.0) else { continue };
        if scene.validate().is_err() {
            continue;
        }
        let Ok(got) = optimum(&scene) else { continue }; // a point on the boundary may be refused
        let want = brute(&doubled(&shapes), (2 * s.0, 2 * s.1), (2 * t.0, 2 * t.1)).map(|d| d / 2.0);
        let Some(want) = want else { continue };
        checked += 1;
        detours += (want > s2_dist(s, t) + 1e-9) as usize;
        if got.kind != OptimumKind::Exact || (got.length - want).abs() > 1e-9 * want.max(1.0) {
            failures.push(format!("star m={m} {s:?}->{t:?}: brute {want}, got {:?} {} {:?}", got.kind, got.length, got.path));
        }
    }
    assert!(failures.is_empty(), "{} of {checked} disagree:\n{}", failures.len(), failures.join("\n"));
    assert!(detours >= 20, "too few queries where the star matters: {detours} of {checked}");
}

/// Straight through a zero-width grid line from outside the grid (gap 0, squeeze): the first
/// lattice point on the line wraps no square for that arrival (the ray leaves along the
/// squares' edges there), so it cannot stand for the farther ones; the search must still see
/// the target along the line (a ray shadow needs a candidate nearer than the walk's front).
#[test]
fn straight_along_a_grid_line_from_outside() {
    for k in [2i64, 3, 5, 8] {
        for j in 1..k {
            let obs: Vec<Value> = (0..k)
                .flat_map(|i| (0..k).map(move |jj| json!({"kind": "rect", "min": [i as f64, jj as f64], "max": [i as f64 + 1.0, jj as f64 + 1.0]})))
                .collect();
            let (a, b, c) = (-1.0, j as f64, k as f64 + 1.0);
            // Along x, along y, and both backwards (the rays at every angle of the hidden set's frame).
            for (s, t) in [([a, b], [c, b]), ([b, a], [b, c]), ([c, b], [a, b]), ([b, c], [b, a])] {
                let v = json!({"format": "mapless/scene@1", "name": format!("line k={k} {s:?}->{t:?}"), "start": s,
                    "target": {"kind": "point", "at": t}, "obstacles": obs.clone()});
                let scene = Scene::from_value(&v).unwrap();
                let got = optimum(&scene).unwrap();
                assert_eq!(got.kind, OptimumKind::Exact);
                assert!((got.length - (k + 2) as f64).abs() <= 1e-9, "{}: {} {:?}", scene.name, got.length, got.path);
            }
        }
    }
}

/// The same line entered from a bend outside the grid (a post whose corner lies on the line's
/// extension): from that corner the first lattice point on the line wraps nothing, the first
/// candidate is one farther, beyond where the squares' hidden intervals meet; the ray may be
/// shadowed only once a candidate nearer than the walk's front is known. Against the brute force.
#[test]
fn along_a_grid_line_from_a_post_outside() {
    for k in [3i64, 5, 8] {
        for j in 1..k {
            let mut shapes: Vec<Sh> = (0..k)
                .flat_map(|i| (0..k).map(move |jj| (i as I, jj as I)))
                .map(|(i, jj)| Sh::Poly(vec![(i, jj), (i + 1, jj), (i + 1, jj + 1), (i, jj + 1)]))
                .collect();
            let j = j as I;
            shapes.push(Sh::Poly(vec![(-3, j - 1), (-2, j - 1), (-2, j), (-3, j)]));
            // Doubled: the start at (-4, j - 1/2).
            let (s2, t2) = ((-8, 2 * j - 1), (2 * (k as I + 1), 2 * j));
            let want = brute(&doubled(&shapes), s2, t2).map(|d| d / 2.0).unwrap();
            let obs = rects_json(&shapes);
            let v = json!({"format": "mapless/scene@1", "name": format!("post k={k} j={j}"), "start": [-4.0, j as f64 - 0.5],
                "target": {"kind": "point", "at": [k as f64 + 1.0, j as f64]}, "obstacles": obs});
            let scene = Scene::from_value(&v).unwrap();
            let got = optimum(&scene).unwrap();
            assert!((want - (1.25f64.sqrt() + k as f64 + 4.0)).abs() <= 1e-9, "{}: brute {want}", scene.name);
            assert!(got.kind == OptimumKind::Exact && (got.length - want).abs() <= 1e-9 * want, "{}: brute {want}, got {} {:?}", scene.name, got.length, got.path);
        }
    }
}
