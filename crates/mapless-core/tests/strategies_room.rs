//! Evidence for `room-find` (§3, Algorithm Oriented-Room-Find, Theorems 3.1 and 3.2; tactile
//! §5): on ≥ 200 seeded rooms per start placement, version and sensor it reaches t, never
//! penetrates an obstacle, and walks within the bound of the section's proof.
mod common;
use mapless_core::robot::Robot;
use mapless_core::strategies::room_find::{m_of, navigate_stats, RoomStats, Version};
use mapless_core::world::{Budget, World};
use mapless_core::*;
use serde_json::{json, Map};

const SEEDS: u64 = 200;

/// The paper's closed form for the recursive version (§3): T(n) ≤ c·n·2^√(3 log n) with
/// c = 16(2 + √2).
fn paper_recursive(n: f64) -> f64 {
    16.0 * (2.0 + 2f64.sqrt()) * n * 2f64.powf((3.0 * n.log2()).sqrt())
}

/// The non-recursive version, term by term from §3's analysis (room [0,2n]², t = (n, n)):
/// at most 2⌈n/m⌉ + 1 iterations, each
/// - Step 1: the monotone path (L1 length ≤ 2n), a brute-force path of m east plus, for each of
///   at most m + 1 obstacles (each ≥ 1 wide) whose lower end is above the path (so its nearer
///   corner is within m), a detour of 2m (vision) or (9m + 2) + (4m + 1) (tactile: the doubling
///   walk and the way back from the corner it found, which lies within 4d + 1), and the final
///   obstacle's boundary into the region (at most twice its perimeter, ≤ 16n in this room);
/// - Steps 2 and 3: ≤ 3n ("in the two paths together at least one coordinate is
///   non-decreasing").
fn nonrecursive_bound(n: f64, tactile: bool) -> f64 {
    let m = m_of(Version::NonRecursive, n);
    let detour = if tactile { 13.0 * m + 3.0 } else { 2.0 * m };
    let per = 2.0 * n + m + (m + 1.0) * detour + 16.0 * n + 3.0 * n;
    (2.0 * (n / m).ceil() + 1.0) * per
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
            let bound = match version {
                Version::NonRecursive => nonrecursive_bound(half, tactile),
                // §5: the tactile robot pays a constant factor more (the doubling walk, 13 as above).
                Version::Recursive => paper_recursive(half) * if tactile { 13.0 } else { 1.0 },
            } + to_corner;
            assert!(walked <= bound, "{name}: walked {walked} > bound {bound} ({st:?})");
            assert!(d >= half * 2f64.sqrt() * (1.0 - 1e-9) || start != "corner", "{name}: d(S) = {d} < n√2");
            worst = worst.max(walked / bound);
            worst_ratio = worst_ratio.max(walked / d);
        }
    }
    eprintln!("{family} {start} {version:?}: {} runs; worst walked/bound = {worst:.4}; worst ratio R/d = {worst_ratio:.2}", 2 * SEEDS);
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
                if version == Version::Recursive {
                    let c = 16.0 * (2.0 + 2f64.sqrt()) * if sensor == SensorKind::Tactile { 13.0 } else { 1.0 };
                    let b = c * ratio * half * 2f64.powf((3.0 * half.log2()).sqrt());
                    assert!(walked <= b, "{name}: walked {walked} > {b}");
                    worst = worst.max(walked / b);
                }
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
