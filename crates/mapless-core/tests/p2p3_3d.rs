//! 3-D point-to-point (§7.2, Theorem 7.4), 3-D bug2 and greedy to a point: named degenerate
//! cases (a start on a face, a target on a face, ties on the lattice) and Theorem 7.4's
//! accounting with its constants written out.
mod common;
use common::validator3::validate;
use mapless_core::gen::generate;
use mapless_core::run::RunConfig;
use mapless_core::run3::{run3, RunResult3};
use mapless_core::scene::Scene;
use mapless_core::sensor::SensorKind;
use serde_json::{json, Map, Value};
use std::f64::consts::PI;

fn scene(obstacles: &str, start: [f64; 3], t: [f64; 3]) -> Scene {
    let s = format!(
        r#"{{"format":"mapless/scene@1","name":"t","dim":3,"start":{start:?},"target":{{"kind":"point","at":{t:?}}},"obstacles":[{obstacles}]}}"#
    );
    Scene::from_json(&s).unwrap()
}
fn eps_of(r: &RunResult3) -> f64 {
    common::validator3::slice_eps(&r.strategy_record)
}
/// Run, require reaching and a clean trace of the reported length.
fn run_ok(s: &Scene, strategy: &str, sensor: SensorKind) -> RunResult3 {
    let r = run3(s, &RunConfig::new(strategy, sensor)).unwrap();
    assert!(r.reached, "{strategy} {sensor:?} on {}: {}", s.name, r.reason);
    let tr: Vec<[f64; 3]> = r.trace.iter().map(|p| [p.x, p.y, p.z]).collect();
    let len = validate(s, &tr, eps_of(&r)).unwrap_or_else(|e| panic!("{strategy} {sensor:?}: {e}"));
    assert!((len - r.walked).abs() <= 1e-9 * len.max(1.0));
    r
}
const BOTH: [SensorKind; 2] = [SensorKind::Tactile, SensorKind::Vision];

#[test]
fn free_scene_walks_the_l1_distance() {
    // No obstacles: greedy +x to t.x, then +y in that plane, then the spiral straight along z.
    let s = scene("", [0.0, 0.0, 0.0], [3.0, 4.0, 12.0]);
    for sensor in BOTH {
        let r = run_ok(&s, "point-to-point", sensor);
        assert_eq!(r.walked, 19.0);
    }
}

#[test]
fn start_on_a_face() {
    // s on the −x face of a cuboid: the first +x motion is blocked at once.
    let obs = r#"{"kind":"box","min":[0,-1,-1],"max":[2,3,3]},{"kind":"box","min":[4,0,0],"max":[5,6,6]}"#;
    let s = scene(obs, [0.0, 1.0, 1.0], [7.0, 2.0, 4.0]);
    for sensor in BOTH {
        for st in ["point-to-point", "bug2"] {
            run_ok(&s, st, sensor);
        }
    }
}

#[test]
fn target_on_a_face() {
    // t on the +x face of one cuboid and the −z face of another (touching along an edge).
    let obs = r#"{"kind":"box","min":[3,-2,-2],"max":[6,2,2]},{"kind":"box","min":[6,-2,2],"max":[8,2,5]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], [6.0, 1.0, 2.0]);
    for sensor in BOTH {
        for st in ["point-to-point", "bug2"] {
            let r = run_ok(&s, st, sensor);
            assert_eq!(*r.trace.last().unwrap(), mapless_core::geom3::p3(6.0, 1.0, 2.0));
        }
    }
}

#[test]
fn target_behind_a_slab_in_every_octant() {
    // The same slab mirrored into each octant: the frames (Frame3) are exact, so the walked
    // distance is the same in all eight.
    let mut walked = vec![];
    for sx in [1.0, -1.0] {
        for sy in [1.0, -1.0] {
            for sz in [1.0, -1.0] {
                let b = |a: f64, c: f64, s: f64| if s > 0.0 { (a, c) } else { (-c, -a) };
                let (x0, x1) = b(3.0, 4.0, sx);
                let (y0, y1) = b(-2.0, 5.0, sy);
                let (z0, z1) = b(-3.0, 6.0, sz);
                let obs = format!(r#"{{"kind":"box","min":[{x0},{y0},{z0}],"max":[{x1},{y1},{z1}]}}"#);
                let s = scene(&obs, [0.0, 0.0, 0.0], [8.0 * sx, 1.0 * sy, 2.0 * sz]);
                walked.push(run_ok(&s, "point-to-point", SensorKind::Tactile).walked);
            }
        }
    }
    assert!(walked.iter().all(|&w| w == walked[0]), "{walked:?}");
}

#[test]
fn ties_on_the_lattice() {
    // Integer cells touching on faces, edges and corners, s and t at lattice points (often on
    // faces), the x-axis on cell boundaries: every run reaches, its trace clean.
    for target in ["point", "corner"] {
        let params: Map<String, Value> = json!({"target": target}).as_object().unwrap().clone();
        for seed in 0..24u64 {
            let n = [6.0, 10.0, 16.0][(seed % 3) as usize];
            let s = generate("cuboid-lattice", n, seed, &params).unwrap();
            for sensor in BOTH {
                run_ok(&s, "point-to-point", sensor);
                let r = run3(&s, &RunConfig::new("bug2", sensor)).unwrap();
                let tr: Vec<[f64; 3]> = r.trace.iter().map(|p| [p.x, p.y, p.z]).collect();
                common::validator3::validate_partial(&s, &tr, eps_of(&r)).unwrap();
            }
        }
    }
}

#[test]
fn greedy_to_a_point_is_monotone_and_bug2_reports_its_plane() {
    let obs = r#"{"kind":"box","min":[2,-1,-1],"max":[3,0.5,2]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], [5.0, 1.0, 1.0]);
    let g = run_ok(&s, "greedy", SensorKind::Tactile);
    // +x to the face, +y to its edge (0.5), +x to t.x, then +y and +z to t: monotone in every
    // coordinate, so the L1 distance exactly.
    assert!(g.trace.windows(2).all(|w| w[1].x >= w[0].x && w[1].y >= w[0].y && w[1].z >= w[0].z));
    assert_eq!(g.walked, 7.0);
    // With the cuboid reaching past t's y the capped greedy is stuck behind it (a baseline).
    let s2 = scene(r#"{"kind":"box","min":[2,-1,-1],"max":[3,2,2]}"#, [0.0, 0.0, 0.0], [5.0, 1.0, 1.0]);
    let r2 = run3(&s2, &RunConfig::new("greedy", SensorKind::Tactile)).unwrap();
    assert!(!r2.reached && r2.reason.contains("blocked along every axis"), "{}", r2.reason);
    let b = run_ok(&s, "bug2", SensorKind::Tactile);
    let plane = b.strategy_record.get("plane").unwrap();
    assert_eq!(plane["axis"], json!(0), "the contact normal is −x");
}

/// Theorem 7.4's accounting, stage by stage, with its constants (n = |s − t|, m = max(n_x, 1)^{1/3}):
/// 1. the greedy paths to s'' move along one axis at a time towards t, capped at t's
///    coordinates: stage 1 = ‖s'' − s‖₁ ≤ ‖t − s‖₁ ≤ √3·n (exact);
/// 2. the spiral (Theorem 7.2's counting): per window W at most ⌈m⌉ spirals of at most 3m orbits
///    of length ≤ 2πW, windows doubling: ≤ 12π·m⌈m⌉·W_f; plus the x-progress n_x; plus per
///    contact the doubling walk (≤ 8·4·τ, `dirs=4`) and the way round and back (2τ): 34·τ_f,
///    τ_f = W_f/m. W_f is bounded through d₂, the wall problem's optimum from s'' (≤ stage 1 +
///    d(S)): W_f ≤ 4·d₂ (Theorem 2.2's constant read in 3-D; §7.1 states Ω(W_f) only). With
///    d(S) ≥ n: stage 2 ≤ n_x + (12π·m⌈m⌉ + 34·contacts/m)·4·(stage 1 + n);
/// 3. the retrace, at most stage 2 + the greedy path (≤ n_x + n_w), the greedy paths (≤ 2(n_x +
///    n_w)), and the room of Theorem 3.2 on a room of sides ≤ max(n_x, n_w): c·N·2^√(3 log n) with
///    c = 16(2 + √2), ×13 tactile (tests/common/bounds.rs, Theorem 4.1's check).
/// The whole: R ≤ √3 n + stage-2 bound + stage-3 bound; as a ratio over n ≤ d(S) this is
/// O(n^{2/3}) (Theorem 7.4). Every run of the sample must be within each bound.
#[test]
fn walks_within_theorem_7_4_bound() {
    let mut worst = [0.0f64; 4];
    let params: Map<String, Value> = json!({"density": 0.3}).as_object().unwrap().clone();
    for seed in 0..16u64 {
        let n = [8.0, 16.0, 32.0, 64.0][(seed % 4) as usize];
        let s = generate("cuboids-point", n, seed, &params).unwrap();
        let t = match &s.target {
            mapless_core::scene::Target::Point(t) => t.clone(),
            _ => unreachable!(),
        };
        let l1: f64 = (0..3).map(|k| (t[k] - s.start[k]).abs()).sum();
        let dist: f64 = (0..3).map(|k| (t[k] - s.start[k]).powi(2)).sum::<f64>().sqrt();
        for sensor in BOTH {
            let r = run_ok(&s, "point-to-point", sensor);
            let tactile = sensor == SensorKind::Tactile;
            let eps = 1e-9 * r.walked.max(1.0);
            let Some(rec) = r.strategy_record.get("p2p3") else {
                assert!(r.walked <= l1 + eps, "reached in stage 1: walked {} > L1 {l1}", r.walked);
                continue;
            };
            let f = |k: &str| rec.get(k).and_then(|v| v.as_f64()).unwrap_or(0.0);
            let (st1, st2, st3) = (f("stage1"), f("stage2"), f("stage3"));
            assert!((st1 + st2 + st3 - r.walked).abs() <= 1e-6 * r.walked, "stages {st1}+{st2}+{st3} ≠ {}", r.walked);
            assert!(st1 <= l1 + eps && l1 <= 3f64.sqrt() * dist * (1.0 + 1e-12), "stage 1 {st1} > L1 {l1}");
            let nx = f("n_x");
            let m = nx.max(1.0).cbrt();
            let contacts = f("contacts2");
            let b2 = nx + (12.0 * PI * m * m.ceil() + 34.0 * contacts / m) * 4.0 * (st1 + dist);
            assert!(st2 <= b2 + eps, "stage 2 {st2} > {b2}");
            let nw = f("n_w");
            let big = nx.max(nw).max(1.0);
            let c = 16.0 * (2.0 + 2f64.sqrt()) * if tactile { 13.0 } else { 1.0 };
            let room_b = c * big * 2f64.powf((3.0 * big.max(2.0).log2()).sqrt());
            let b3 = st2 + 3.0 * (nx + nw) + room_b;
            assert!(st3 <= b3 + eps, "stage 3 {st3} > {b3}");
            let total = 3f64.sqrt() * dist + b2 + b3;
            assert!(r.walked <= total + eps);
            for (i, (x, b)) in [(st1, l1), (st2, b2), (st3, b3), (r.walked, total)].iter().enumerate() {
                if *b > 0.0 {
                    worst[i] = worst[i].max(x / b);
                }
            }
        }
    }
    println!("largest fraction of each bound used: stage 1 {:.3}, stage 2 {:.4}, stage 3 {:.4}, total {:.4}", worst[0], worst[1], worst[2], worst[3]);
}

/// A square annulus of four cuboids round the x-axis over x ∈ [20, 30] (t in its hole) and a
/// large cuboid across the axis at x = 5 (larger than τ: the spiral leaves the axis): the spiral
/// meets t's plane at t' outside the annulus, off the axis, so stage 3 runs in an oblique plane;
/// the greedy ⟨+w,−x⟩ path from t' is blocked by the annulus, slides −x to its end and reaches
/// t's w there; the room algorithm then walks into the hole to t.
fn annulus(extra: &str) -> String {
    let ring = r#"{"kind":"box","min":[20,2,-8],"max":[30,8,8]},{"kind":"box","min":[20,-8,-8],"max":[30,-2,8]},{"kind":"box","min":[20,-2,2],"max":[30,2,8]},{"kind":"box","min":[20,-2,-8],"max":[30,2,-2]}"#;
    format!("{ring},{extra}")
}

#[test]
fn stage3_room_through_an_oblique_slice() {
    let obs = annulus(r#"{"kind":"box","min":[5,-12,-11],"max":[6,13,14]}"#);
    let s = scene(&obs, [0.0, 0.0, 0.0], [27.0, 0.0, 0.0]);
    for sensor in BOTH {
        let r = run_ok(&s, "point-to-point", sensor);
        let rec = r.strategy_record.get("p2p3").unwrap_or_else(|| panic!("{:?}", r.strategy_record));
        println!("{sensor:?}: walked {:.3}, {rec}", r.walked);
        assert!(rec["stage3"].as_f64().unwrap() > 0.0, "stage 3 ran: {rec}");
        assert!(rec["room"].as_f64().unwrap() > 0.0, "the room algorithm ran: {rec}");
        assert_eq!(rec["plane_exact"], json!(false), "{rec}");
    }
}
