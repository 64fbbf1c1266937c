//! The plane-slice view (world3/slice.rs, §7.2's third stage), by name: a slice through touching
//! cuboids, a slice on a face, the budget carried over, reveals mapped back, an oblique slice.
mod common;
use common::validator3::validate_partial;
use mapless_core::geom::p2;
use mapless_core::geom3::{p3, P3};
use mapless_core::motion::{Budget, Stop};
use mapless_core::robot::Robot;
use mapless_core::robot3::Robot3;
use mapless_core::scene::Scene;
use mapless_core::sensor::SensorKind;
use mapless_core::strategy::Outcome;
use mapless_core::world3::slice::SlicePlane;
use mapless_core::world3::World3;
use rand::SeedableRng;

fn scene(obstacles: &str, start: [f64; 3], t: [f64; 3]) -> Scene {
    let s = format!(
        r#"{{"format":"mapless/scene@1","name":"t","dim":3,"start":{start:?},"target":{{"kind":"point","at":{t:?}}},"obstacles":[{obstacles}]}}"#
    );
    Scene::from_json(&s).unwrap()
}
fn world(s: &Scene, sensor: SensorKind, dist: f64) -> World3 {
    World3::new(s, sensor, Budget { max_distance: dist, max_motions: 100_000 }).unwrap()
}
fn bug2_2d(r: &mut Robot) -> Outcome {
    let info = mapless_core::strategies::find("bug2").unwrap();
    let p = info.resolve(&Default::default()).unwrap();
    let mut b = (info.build)(&p);
    b.navigate(r, &mut rand_chacha::ChaCha8Rng::seed_from_u64(0))
}
fn arr(t: &[P3]) -> Vec<[f64; 3]> {
    t.iter().map(|p| [p.x, p.y, p.z]).collect()
}
fn len(t: &[P3]) -> f64 {
    t.windows(2).map(|w| w[0].dist(w[1])).sum()
}

#[test]
fn slice_through_touching_cuboids_goes_round_both_exactly() {
    // Two unit-thick cuboids sharing the face x = 2; the plane z = 1 cuts both: two rectangles
    // touching along x = 2 in the slice.
    let obs = r#"{"kind":"box","min":[1,-1,0],"max":[2,2,2]},{"kind":"box","min":[2,-2,0],"max":[3,1,2]}"#;
    let s = scene(obs, [0.0, 0.0, 1.0], [5.0, 0.0, 1.0]);
    let mut w = world(&s, SensorKind::Tactile, 1e6);
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 1.0));
    assert!(pl.exact());
    let (out, rep) = {
        let mut r = Robot3::new(&mut w);
        r.in_slice(&pl, bug2_2d).unwrap()
    };
    assert_eq!(out, Outcome::Reached);
    assert_eq!(rep.rects, 2);
    assert!(w.reached() && w.position() == p3(5.0, 0.0, 1.0));
    assert!(w.trace().iter().all(|p| p.z == 1.0), "the robot stays in the plane exactly");
    validate_partial(&s, &arr(w.trace()), 0.0).unwrap();
    assert_eq!(w.contacts(), rep.contacts);
    assert!((w.walked() - rep.walked).abs() <= 1e-12 * rep.walked, "3-D {} vs 2-D {}", w.walked(), rep.walked);
    assert!((w.walked() - len(w.trace())).abs() <= 1e-12 * w.walked());
    // Round both: up to y = 2 or down to y = −2 and back, so more than the 5 of the m-line.
    assert!(w.walked() > 5.0 + 2.0);
}

#[test]
fn slice_on_a_face_adds_no_rectangle() {
    // The plane z = 2 holds the top face of the cuboid: no rectangle, the robot runs on the face.
    let obs = r#"{"kind":"box","min":[1,-1,0],"max":[3,1,2]}"#;
    let s = scene(obs, [0.0, 0.0, 2.0], [4.0, 0.0, 2.0]);
    let mut w = world(&s, SensorKind::Tactile, 1e6);
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 2.0));
    let (st, rep) = {
        let mut r = Robot3::new(&mut w);
        r.in_slice(&pl, |r2| r2.move_to(p2(4.0, 0.0))).unwrap()
    };
    assert_eq!(st, Stop::Target);
    assert_eq!(rep.rects, 0);
    assert_eq!(w.walked(), 4.0);
    validate_partial(&s, &arr(w.trace()), 0.0).unwrap();
    // One ulp lower the plane cuts the cuboid: a rectangle, and the straight motion is blocked.
    let z = f64::from_bits(2f64.to_bits() - 1);
    let s2 = scene(obs, [0.0, 0.0, z], [4.0, 0.0, z]);
    let mut w2 = world(&s2, SensorKind::Tactile, 1e6);
    let pl2 = SlicePlane::axis(0, 2, p3(0.0, 0.0, z));
    let (st2, rep2) = Robot3::new(&mut w2).in_slice(&pl2, |r2| r2.move_to(p2(4.0, 0.0))).unwrap();
    assert!(matches!(st2, Stop::Contact(_)), "{st2:?}");
    assert_eq!(rep2.rects, 1);
    assert_eq!(w2.position(), p3(1.0, 0.0, z));
}

#[test]
fn slice_budget_carried_over_and_charged() {
    let s = scene("", [0.0, 0.0, 0.0], [100.0, 0.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile, 10.0);
    let mut r = Robot3::new(&mut w);
    r.move_to(p3(0.0, 4.0, 0.0));
    assert_eq!(r.walked(), 4.0);
    // The plane z = 0 through the robot and the target; 6 of the 10 are left for the 2-D robot.
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 0.0));
    let (st, rep) = r.in_slice(&pl, |r2| r2.move_to(p2(100.0, 4.0))).unwrap();
    assert_eq!(st, Stop::Budget);
    assert!(rep.budget_hit);
    assert!((rep.walked - 6.0).abs() < 1e-12, "{}", rep.walked);
    assert!(r.budget_exhausted());
    assert!((r.walked() - 10.0).abs() < 1e-12);
    assert_eq!(r.position(), p3(6.0, 4.0, 0.0));
    assert!(r.motions() >= 2, "the 2-D motion is charged too");
    // Exhausted: the next 3-D motion stops at once.
    assert_eq!(r.move_to(p3(0.0, 0.0, 0.0)), mapless_core::world3::Stop3::Budget);
}

#[test]
fn slice_reveals_are_mapped_back_to_3d_ids_and_trace_points() {
    // A wide cuboid A hides B from the start; going round A in the plane z = 0 the 2-D robot sees
    // B's rectangle: B becomes known in 3-D, with its 3-D id, at a 3-D trace point of the slice.
    let obs = r#"{"kind":"box","min":[1,-5,-5],"max":[2,5,5]},{"kind":"box","min":[6,-9,7],"max":[7,-8,8]},{"kind":"box","min":[4,-1,-1],"max":[5,1,1]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], [8.0, 0.0, 0.0]);
    let mut w = world(&s, SensorKind::Vision, 1e6);
    let before: Vec<usize> = w.known().iter().map(|k| k.id).collect();
    assert!(before.contains(&0) && !before.contains(&2), "B hidden at the start: {before:?}");
    let k0 = w.trace().len();
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 0.0));
    let (out, rep) = Robot3::new(&mut w).in_slice(&pl, bug2_2d).unwrap();
    assert_eq!(out, Outcome::Reached);
    assert_eq!(rep.rects, 2, "the plane z = 0 misses the cuboid at z ∈ [7, 8]");
    let rv = w.reveals().iter().find(|r| r.obstacle == 2).expect("B revealed");
    assert!(rv.trace_index >= k0 - 1 && rv.trace_index < w.trace().len());
    let at = w.trace()[rv.trace_index];
    assert_eq!(at.z, 0.0);
    assert!(at.x >= 1.0, "seen from beside A, not from the start: {at:?}");
    assert!(w.known().iter().any(|k| k.id == 2));
    validate_partial(&s, &arr(w.trace()), 0.0).unwrap();
}

#[test]
fn oblique_slice_stays_in_its_plane_within_rounding() {
    // The plane through the x-axis and (0, 1, 2)/√5: cuboids meet it in rectangles (x × w).
    let obs = r#"{"kind":"box","min":[2,-3,-3],"max":[3,3,3]},{"kind":"box","min":[5,0,0],"max":[6,1,5]}"#;
    let d = p3(0.0, 1.0, 2.0);
    let t = p3(8.0, 0.0, 0.0);
    let s = scene(obs, [0.0, 0.0, 0.0], [t.x, t.y, t.z]);
    let mut w = world(&s, SensorKind::Tactile, 1e6);
    let pl = SlicePlane::new(0, t, d).unwrap();
    assert!(!pl.exact());
    let (out, rep) = Robot3::new(&mut w).in_slice(&pl, bug2_2d).unwrap();
    assert_eq!(out, Outcome::Reached);
    assert_eq!(rep.rects, 2);
    assert_eq!(w.position(), t, "the target is put back exactly");
    for p in w.trace() {
        // In the plane: perpendicular to the normal (0, 2, −1)/√5.
        let off = (2.0 * p.y - p.z).abs() / 5f64.sqrt();
        assert!(off <= 1e-12 * (1.0 + p.mag()), "{p:?} off the plane by {off}");
    }
    validate_partial(&s, &arr(w.trace()), 1e-9).unwrap();
}

#[test]
fn slice_refuses_a_plane_without_the_robot_or_a_prism() {
    let s = scene("", [0.0, 0.0, 0.0], [4.0, 0.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile, 1e6);
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 1.0));
    assert!(Robot3::new(&mut w).in_slice(&pl, |_| ()).is_err());
    assert_eq!(w.walked(), 0.0);
    let obs = r#"{"kind":"prism","x":[1,2],"section":[[-1,-1],[1,-1],[0,1]]}"#;
    let s = scene(obs, [0.0, 0.0, 0.0], [4.0, 0.0, 0.0]);
    let mut w = world(&s, SensorKind::Tactile, 1e6);
    let pl = SlicePlane::axis(0, 2, p3(0.0, 0.0, 0.0));
    let e = Robot3::new(&mut w).in_slice(&pl, |_| ()).unwrap_err();
    assert!(e.to_string().contains("cuboids"), "{e}");
}
