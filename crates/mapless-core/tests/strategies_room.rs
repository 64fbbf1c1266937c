//! Evidence for `room-find` (§3, Algorithm Oriented-Room-Find, Theorems 3.1 and 3.2; tactile
//! §5): on ≥ 200 seeded rooms per start placement, version and sensor it reaches t, never
//! penetrates an obstacle, and walks within the bound of the section's proof.
mod common;
use mapless_core::robot::Robot;
use mapless_core::strategies::room_find::{m_of, navigate_stats, RoomStats, Version};
use mapless_core::motion::Budget;
use mapless_core::world::World;
use mapless_core::*;
use serde_json::{json, Map};

const SEEDS: u64 = 200;

/// §3's proof, per top-level iteration, in the frame of the call (t = (N, n), r = N/n):
/// - Step 1 (non-recursive): the walk along the monotone path (its L1 length, ≤ N + n), the
///   brute-force path of m·r east plus, for each of at most m·r + 1 obstacles (each ≥ 1 wide)
///   whose lower end is above the path (so within m below the line), a detour of 2m (vision) or
///   (9m + 2) + (4m + 1) (tactile: the doubling walk and the way back from the corner it found;
///   the paper's §5 only says "a constant factor", so 13m + 3 is this implementation's
///   constant, from the walk's 9d + 2 bound), and the final obstacle's boundary into the
///   region, 3n (the paper's allowance for the square room; in a rectangular room the paper
///   allows 5nr for the path and the final obstacle together, and the 3n used here is stricter);
/// - Steps 2 and 3: n + 2N (two greedy paths, one coordinate non-decreasing over both).
fn detour(m: f64, tactile: bool) -> f64 {
    if tactile {
        13.0 * m + 3.0
    } else {
        2.0 * m
    }
}
fn step1_bound(big_n: f64, n: f64, m: f64, tactile: bool) -> f64 {
    let r = big_n / n;
    (big_n + n) + m * r + (m * r + 1.0) * detour(m, tactile) + 3.0 * n
}
fn steps23_bound(big_n: f64, n: f64) -> f64 {
    n + 2.0 * big_n
}
/// At most 2⌈n/m⌉ iterations advance the path (§3); the implementation's loop counts one more
/// pass, the last, which finds t on the path (or reached) and only walks there.
fn iterations_bound(n: f64, m: f64) -> u64 {
    2 * (n / m).ceil() as u64 + 1
}
/// The non-recursive version: iterations × (Step 1 + Steps 2 and 3).
fn nonrecursive_bound(big_n: f64, n: f64, tactile: bool) -> f64 {
    let m = m_of(Version::NonRecursive, n);
    iterations_bound(n, m) as f64 * (step1_bound(big_n, n, m, tactile) + steps23_bound(big_n, n))
}
/// The recursive version: the paper's recurrence T(n, r) ≤ 2⌈n/m⌉ [T(m, r) + 8nr] (§3, with
/// Step 1's walk, final obstacle and Steps 2-3 as above instead of the rounded 8nr), evaluated
/// numerically rather than through the closed form c·n·2^√(3 log n) (c = 16(2 + √2)), which is
/// far looser at these sizes; base case n ≤ 8: the brute-force path, costed like Step 1 with
/// m = n.
fn recursive_bound(big_n: f64, n: f64, tactile: bool) -> f64 {
    let r = big_n / n;
    if n <= 8.0 {
        return step1_bound(big_n, n, n, tactile) + steps23_bound(big_n, n);
    }
    let m = m_of(Version::Recursive, n);
    let per = recursive_bound(m * r, m, tactile) + (big_n + n) + 3.0 * n + steps23_bound(big_n, n);
    iterations_bound(n, m) as f64 * per
}

/// The per-iteration and iteration-count claims of the proof, on the statistics of one run.
/// Returns the fractions used: iterations, Steps 2+3, Step 1 of their bounds.
fn check_iterations(name: &str, st: &RoomStats, version: Version, tactile: bool) -> [f64; 3] {
    let (big_n, n, m) = (st.n_long, st.n_short, st.m);
    assert!(st.top_iterations <= iterations_bound(n, m), "{name}: {} iterations > 2⌈n/m⌉ + 1 ({st:?})", st.top_iterations);
    assert!(st.max_steps23 <= steps23_bound(big_n, n) * (1.0 + 1e-9), "{name}: Steps 2+3 walked {} > n + 2N ({st:?})", st.max_steps23);
    // Step 1: non-recursive as above; recursive: the walk along the path, the recursive call
    // T(m, r) (the recurrence below), and the final obstacle (§3: "2n ... T(m) ... 3n").
    let b = match version {
        Version::NonRecursive => step1_bound(big_n, n, m, tactile),
        Version::Recursive => (big_n + n) + recursive_bound(m * big_n / n, m, tactile) + 3.0 * n,
    };
    assert!(st.max_step1 <= b * (1.0 + 1e-9), "{name}: Step 1 walked {} > {b} ({st:?})", st.max_step1);
    [
        st.top_iterations as f64 / iterations_bound(n, m) as f64,
        st.max_steps23 / steps23_bound(big_n, n),
        st.max_step1 / b,
    ]
}

fn run_room(scene: &Scene, sensor: SensorKind, v: Version) -> (bool, String, f64, Vec<(f64, f64)>, RoomStats) {
    let n = scene.n();
    let mut w = World::new(scene, sensor, Budget { max_distance: 1e4 + 1e3 * n.powf(1.5), max_motions: 5_000_000 }).unwrap();
    let (out, st) = {
        let mut r = Robot::new(&mut w);
        navigate_stats(&mut r, v, 0.0)
    };
    (w.reached(), out.reason(), w.walked(), w.trace().iter().map(|p| (p.x, p.y)).collect(), st)
}

fn evidence(start: &str, version: Version) {
    let mut params = Map::new();
    params.insert("start".into(), json!(start));
    evidence_on("rects-room", params, start, version);
}

fn evidence_on(family: &str, params: Map<String, serde_json::Value>, start: &str, version: Version) {
    let mut worst = 0.0f64;
    let mut worst_ratio = 0.0f64;
    let mut worst_parts = [0.0f64; 3];
    for seed in 0..SEEDS {
        let half = 12.0 + (seed % 6) as f64 * 7.0; // room half-side n: 12, 19, 26, ...
        let scene = gen::generate(family, half, seed, &params).unwrap();
        let d = mapless_core::optimum::optimum(&scene).unwrap().length;
        for sensor in [SensorKind::Vision, SensorKind::Tactile] {
            let name = format!("{family} {start} {version:?} n={half} seed={seed} {sensor:?}");
            let (reached, reason, walked, trace, st) = run_room(&scene, sensor, version);
            assert!(reached, "{name}: {reason}");
            if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                panic!("{name}: {p}");
            }
            // Walking to the corner first (Theorem 3.1's remark) costs at most 6n in [0,2n]².
            let to_corner = if start == "corner" { 0.0 } else { 6.0 * half };
            let tactile = sensor == SensorKind::Tactile;
            let f = check_iterations(&name, &st, version, tactile);
            for k in 0..3 {
                worst_parts[k] = worst_parts[k].max(f[k]);
            }
            let (big_n, n) = (st.n_long, st.n_short);
            let bound = match version {
                Version::NonRecursive => nonrecursive_bound(big_n, n, tactile),
                Version::Recursive => recursive_bound(big_n, n, tactile),
            } + to_corner;
            assert!(walked <= bound, "{name}: walked {walked} > bound {bound} ({st:?})");
            assert!(d >= half * 2f64.sqrt() * (1.0 - 1e-9) || start != "corner", "{name}: d(S) = {d} < n√2");
            worst = worst.max(walked / bound);
            worst_ratio = worst_ratio.max(walked / d);
        }
    }
    eprintln!(
        "{family} {start} {version:?}: {} runs; worst walked/bound = {worst:.4}; worst ratio R/d = {worst_ratio:.2}; \
         worst iterations/(2⌈n/m⌉+1) = {:.3}, Steps 2+3/(n+2N) = {:.3}, Step 1/bound = {:.3}",
        2 * SEEDS,
        worst_parts[0],
        worst_parts[1],
        worst_parts[2]
    );
}

#[test]
fn room_find_nonrecursive_corner() {
    evidence("corner", Version::NonRecursive);
}

#[test]
fn room_find_recursive_corner() {
    evidence("corner", Version::Recursive);
}

/// The comb of tall bars (many iterations, long greedy paths), both versions.
#[test]
fn room_find_comb() {
    evidence_on("room-comb", Map::new(), "corner", Version::Recursive);
    evidence_on("room-comb", Map::new(), "corner", Version::NonRecursive);
}

/// The comb at the sizes of the README's head-to-head, where the exactness bugs of session 2
/// showed (a greedy path meeting the old monotone path a rounding error off its line): both
/// versions reach t, never penetrate, and keep the proof's per-iteration bounds.
#[test]
fn room_find_comb_large_n() {
    for n in [4096.0, 16384.0] {
        for seed in 0..2 {
            let scene = gen::generate("room-comb", n, seed, &Map::new()).unwrap();
            for version in [Version::Recursive, Version::NonRecursive] {
                let name = format!("room-comb n={n} seed={seed} {version:?}");
                let (reached, reason, walked, trace, st) = run_room(&scene, SensorKind::Tactile, version);
                assert!(reached, "{name}: {reason}");
                if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                    panic!("{name}: {p}");
                }
                let _ = check_iterations(&name, &st, version, true);
                let b = match version {
                    Version::NonRecursive => nonrecursive_bound(st.n_long, st.n_short, true),
                    Version::Recursive => recursive_bound(st.n_long, st.n_short, true),
                };
                assert!(walked <= b, "{name}: walked {walked} > {b}");
            }
        }
    }
}

#[test]
fn room_find_start_on_boundary() {
    evidence("boundary", Version::Recursive);
    evidence("boundary", Version::NonRecursive);
}

#[test]
fn room_find_start_inside() {
    evidence("inside", Version::Recursive);
}

/// The recursion is exercised: at n large enough the recursive version makes recursive calls
/// and reaches base cases.
#[test]
fn room_find_recursion_happens() {
    let scene = gen::generate("rects-room", 300.0, 1, &Map::new()).unwrap();
    for sensor in [SensorKind::Vision, SensorKind::Tactile] {
        let (reached, reason, walked, trace, st) = run_room(&scene, sensor, Version::Recursive);
        assert!(reached, "{reason}");
        assert!(common::penetration(&scene, &trace, 1e-9).is_none());
        assert!(st.max_depth >= 1 && st.base_cases > 0, "{st:?}");
        eprintln!("n=300 {sensor:?}: walked {walked:.0}, {st:?}");
    }
}

#[test]
fn room_find_refuses_scenes_outside_its_model() {
    // No bounds: not a room.
    let s = gen::generate("rects-point", 20.0, 0, &Map::new()).unwrap();
    let r = run(&s, &RunConfig::new("room-find", SensorKind::Vision)).unwrap();
    assert!(!r.reached && r.reason.contains("room"), "{}", r.reason);
    // A non-rectangular obstacle in the room: vision sees it and says which precondition fails;
    // tactile fails when it touches a slanted edge (or reaches t without touching one).
    let s = Scene::from_json(
        r#"{"format":"mapless/scene@1","name":"tri","dim":2,"start":[0,0],"target":{"kind":"point","at":[10,10]},
        "bounds":{"min":[0,0],"max":[20,20]},
        "obstacles":[{"kind":"polygon","vertices":[[3,2],[17,2],[10,9]]}]}"#,
    )
    .unwrap();
    let r = run(&s, &RunConfig::new("room-find", SensorKind::Vision)).unwrap();
    assert!(!r.reached && r.reason.contains("precondition"), "{}", r.reason);
    let r = run(&s, &RunConfig::new("room-find", SensorKind::Tactile)).unwrap();
    assert!(r.reached || r.reason.contains("precondition"), "{}", r.reason);
}

/// Rectangular rooms (§3 end, Theorem 3.2): [0, 2rn] × [0, 2n], t = (rn, n), r = N/n in [1, 4];
/// the paper's T(n, r) = O(r·n·2^√(3 log n)), here against c·r·n·2^√(3 log n) with c = 16(2 + √2)
/// (tactile 13c) for the recursive version.
#[test]
fn room_find_rectangular_rooms() {
    let mut worst = 0.0f64;
    for seed in 0..SEEDS {
        let half = 10.0 + (seed % 5) as f64 * 6.0;
        let ratio = 1.0 + (seed % 7) as f64 * 0.5;
        let mut params = Map::new();
        params.insert("ratio".into(), json!(ratio));
        // Half the rooms turned on their side (taller than wide): the frame is swapped.
        let scene = gen::generate("rects-room", half, seed, &params).unwrap();
        let scene = if seed % 2 == 1 { transpose(&scene) } else { scene };
        for version in [Version::Recursive, Version::NonRecursive] {
            for sensor in [SensorKind::Vision, SensorKind::Tactile] {
                let name = format!("rect room r={ratio} n={half} seed={seed} {version:?} {sensor:?}");
                let (reached, reason, walked, trace, _st) = run_room(&scene, sensor, version);
                assert!(reached, "{name}: {reason}");
                if let Some(p) = common::penetration(&scene, &trace, 1e-9) {
                    panic!("{name}: {p}");
                }
                let tactile = sensor == SensorKind::Tactile;
                let _ = check_iterations(&name, &_st, version, tactile);
                let (big_n, n) = (_st.n_long, _st.n_short);
                let b = match version {
                    Version::NonRecursive => nonrecursive_bound(big_n, n, tactile),
                    Version::Recursive => recursive_bound(big_n, n, tactile),
                };
                assert!(walked <= b, "{name}: walked {walked} > {b}");
                worst = worst.max(walked / b);
            }
        }
    }
    eprintln!("rectangular rooms: worst walked/bound {worst:.4}");
}

/// The scene mirrored in the diagonal (x ↔ y).
fn transpose(s: &Scene) -> Scene {
    let mut t = s.clone();
    t.start = vec![s.start[1], s.start[0]];
    if let Target::Point(p) = &s.target {
        t.target = Target::Point(vec![p[1], p[0]]);
    }
    if let Some((a, b)) = &s.bounds {
        t.bounds = Some((vec![a[1], a[0]], vec![b[1], b[0]]));
    }
    t.obstacles = s
        .obstacles
        .iter()
        .map(|o| match &o.shape {
            Shape::Rect { min, max } => Obstacle::new(Shape::Rect { min: mapless_core::p2(min.y, min.x), max: mapless_core::p2(max.y, max.x) }),
            _ => o.clone(),
        })
        .collect();
    t.validate().unwrap();
    t
}
