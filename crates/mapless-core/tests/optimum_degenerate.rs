//! d(S) on the degenerate cases, one test per case, with hand-computed values.

use mapless_core::optimum::{optimum, optimum_with, OptimumKind, OptimumOptions};
use mapless_core::Scene;
use serde_json::{json, Value};

fn scene(v: Value) -> Scene {
    let mut v = v;
    v["format"] = json!("mapless/scene@1");
    Scene::from_value(&v).unwrap()
}

fn rect(a: [f64; 2], b: [f64; 2]) -> Value {
    json!({"kind": "rect", "min": a, "max": b})
}

fn d(v: Value) -> f64 {
    let o = optimum(&scene(v)).unwrap();
    assert_eq!(o.kind, OptimumKind::Exact, "{o:?}");
    o
        .path
        .windows(2)
        .map(|w| w[0].dist(w[1]))
        .sum::<f64>()
        .max(o.length)
}

fn close(got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-9 * want.max(1.0), "got {got}, want {want}");
}

fn sealed(mut v: Value) -> Value {
    v["touching"] = json!("sealed");
    v
}

#[test]
fn unit_square_between_start_and_target() {
    let v = json!({"start": [-1, 0.5], "target": {"kind": "point", "at": [2, 0.5]}, "obstacles": [rect([0., 0.], [1., 1.])]});
    close(d(v), 1.0 + 5f64.sqrt());
}

#[test]
fn no_obstacles_is_the_straight_line() {
    close(d(json!({"start": [0, 0], "target": {"kind": "point", "at": [3, 4]}, "obstacles": []})), 5.0);
}

#[test]
fn start_equals_target() {
    close(d(json!({"start": [1, 1], "target": {"kind": "point", "at": [1, 1]}, "obstacles": [rect([1., 1.], [2., 2.])]})), 0.0);
}

#[test]
fn collinear_vertices_along_a_row_of_rects() {
    // The straight line y = 1 runs along the tops of three rects and through their corners.
    let v = json!({"start": [-1, 1], "target": {"kind": "point", "at": [6, 1]},
        "obstacles": [rect([0., 0.], [1., 1.]), rect([2., 0.], [3., 1.]), rect([4., 0.], [5., 1.])]});
    close(d(v), 7.0);
}

#[test]
fn collinear_vertices_on_a_polygon_edge() {
    // A square with extra vertices on its top edge; the path wraps the top corners.
    let poly = json!({"kind": "polygon", "vertices": [[0, 0], [1, 0], [1, 1], [0.75, 1], [0.5, 1], [0.25, 1], [0, 1]]});
    let v = json!({"start": [-1, 0.5], "target": {"kind": "point", "at": [2, 0.5]}, "obstacles": [poly]});
    close(d(v.clone()), 1.0 + 5f64.sqrt());
    close(d(sealed(v)), 1.0 + 5f64.sqrt());
}

#[test]
fn start_on_an_edge() {
    // Start in the middle of the bottom edge; the target straight above the square.
    let v = json!({"start": [1, 0], "target": {"kind": "point", "at": [1, 3]}, "obstacles": [rect([0., 0.], [2., 2.])]});
    close(d(v.clone()), 3.0 + 2f64.sqrt());
    close(d(sealed(v)), 3.0 + 2f64.sqrt());
}

#[test]
fn target_on_an_edge() {
    let v = json!({"start": [1, 3], "target": {"kind": "point", "at": [1, 0]}, "obstacles": [rect([0., 0.], [2., 2.])]});
    close(d(v), 3.0 + 2f64.sqrt());
}

#[test]
fn start_at_a_corner() {
    let v = json!({"start": [0, 0], "target": {"kind": "point", "at": [2, 2]}, "obstacles": [rect([0., 0.], [2., 2.])]});
    close(d(v.clone()), 4.0);
    close(d(sealed(v)), 4.0);
}

#[test]
fn start_exactly_on_a_segment_leaves_on_either_side() {
    let seg = json!({"kind": "segment", "from": [0, -1], "to": [0, 1]});
    close(d(json!({"start": [0, 0], "target": {"kind": "point", "at": [1, 0]}, "obstacles": [seg.clone()]})), 1.0);
    close(d(json!({"start": [0, 0], "target": {"kind": "point", "at": [-1, 0]}, "obstacles": [seg.clone()]})), 1.0);
}

#[test]
fn segment_is_not_crossed_but_passed_at_its_endpoint() {
    let seg = json!({"kind": "segment", "from": [0, -1], "to": [0, 1]});
    close(d(json!({"start": [-1, 0], "target": {"kind": "point", "at": [1, 0]}, "obstacles": [seg.clone()]})), 2.0 * 2f64.sqrt());
    // A straight line through the endpoint is fine.
    close(d(json!({"start": [-1, 0], "target": {"kind": "point", "at": [1, 2]}, "obstacles": [seg]})), 8f64.sqrt());
}

#[test]
fn path_may_not_turn_across_a_segment_at_a_t_junction() {
    // A triangle's apex touches the segment's interior at (0,0); the path may not go from
    // below-left through the apex to above-right across the segment.
    let seg = json!({"kind": "segment", "from": [-2, 0], "to": [2, 0]});
    let tri = json!({"kind": "polygon", "vertices": [[0, 0], [1, -1], [-1, -1]]});
    let v = json!({"start": [-1.5, -1.5], "target": {"kind": "point", "at": [1.5, 0.5]}, "obstacles": [seg, tri]});
    // Below the triangle's corner (1,-1), around the segment's right end (2,0); the
    // forbidden path through the apex would be 0.5^0.5 + 2^0.5 + 2.5^0.5 ~ 3.70.
    let want = 6.5f64.sqrt() + 2f64.sqrt() + 0.5f64.sqrt();
    close(d(v), want);
}

#[test]
fn obstacles_touching_at_a_corner_squeeze_and_sealed() {
    let obs = json!([rect([0., 0.], [1., 1.]), rect([1., 1.], [2., 2.])]);
    let v = json!({"start": [0, 2], "target": {"kind": "point", "at": [2, 0]}, "obstacles": obs});
    close(d(v.clone()), 2.0 * 2f64.sqrt()); // straight through the touching corner
    close(d(sealed(v)), 4.0); // around the solid
}

#[test]
fn obstacles_sharing_an_edge_squeeze_and_sealed() {
    let obs = json!([rect([0., 0.], [1., 1.]), rect([1., 0.], [2., 1.])]);
    let v = json!({"start": [1, -1], "target": {"kind": "point", "at": [1, 2]}, "obstacles": obs});
    close(d(v.clone()), 3.0); // along the shared edge
    close(d(sealed(v)), 1.0 + 2.0 * 2f64.sqrt());
}

#[test]
fn sealed_path_may_visit_a_touching_corner_and_turn_back() {
    // Target exactly at the pinch point, reached from the free quadrant.
    let obs = json!([rect([0., 0.], [1., 1.]), rect([1., 1.], [2., 2.])]);
    let v = sealed(json!({"start": [0, 2], "target": {"kind": "point", "at": [1, 1]}, "obstacles": obs}));
    close(d(v), 2f64.sqrt());
}

fn ring() -> Value {
    // Four rects touching only at corners around the free square [1,3]², start inside.
    json!([rect([1., 0.], [3., 1.]), rect([3., 1.], [4., 3.]), rect([1., 3.], [3., 4.]), rect([0., 1.], [1., 3.])])
}

#[test]
fn closed_ring_of_touching_rects_squeeze_reaches_through_the_seams() {
    let v = json!({"start": [2, 2], "target": {"kind": "point", "at": [5, 2]}, "obstacles": ring()});
    // Through the corner (3,1) into the lower-right quadrant, around (4,1).
    close(d(v), 1.0 + 2.0 * 2f64.sqrt());
}

#[test]
fn closed_ring_of_touching_rects_sealed_is_unreachable() {
    let v = sealed(json!({"start": [2, 2], "target": {"kind": "point", "at": [5, 2]}, "obstacles": ring()}));
    let o = optimum(&scene(v)).unwrap();
    assert_eq!(o.kind, OptimumKind::Unreachable);
    assert!(o.length.is_nan());
    assert_eq!(o.to_value()["optimum"], Value::Null);
    assert_eq!(o.to_value()["optimum_kind"], json!("unreachable"));
}

#[test]
fn rect_spanning_the_bounds_squeeze_along_the_wall_sealed_unreachable() {
    let v = json!({"start": [5, 1], "target": {"kind": "point", "at": [5, 9]}, "bounds": {"min": [0, 0], "max": [10, 10]},
        "obstacles": [rect([0., 4.], [10., 5.])]});
    // Squeeze: between the rect and the wall (x = 0 or x = 10).
    close(d(v.clone()), 34f64.sqrt() + 1.0 + 41f64.sqrt());
    let o = optimum(&scene(sealed(v))).unwrap();
    assert_eq!(o.kind, OptimumKind::Unreachable);
}

#[test]
fn sealed_edge_on_the_bounds_is_shared_with_the_outside() {
    // Rect on the bottom wall: a sealed path may not run along y = 0 under it.
    let v = json!({"start": [0, 0], "target": {"kind": "point", "at": [4, 0]}, "bounds": {"min": [0, 0], "max": [4, 4]},
        "obstacles": [rect([1., 0.], [3., 1.])]});
    close(d(v.clone()), 4.0);
    close(d(sealed(v)), 2.0 * 2f64.sqrt() + 2.0);
}

#[test]
fn coordinates_near_1e6() {
    let o = 1e6;
    let v = json!({"start": [o - 1.0, o + 0.5], "target": {"kind": "point", "at": [o + 2.0, o + 0.5]},
        "obstacles": [rect([o, o], [o + 1.0, o + 1.0])]});
    close(d(v), 1.0 + 5f64.sqrt());
    let v = json!({"start": [o + 2.0, o + 2.0], "target": {"kind": "point", "at": [o + 5.0, o + 2.0]}, "obstacles": ring_at(o)});
    close(d(v), 1.0 + 2.0 * 2f64.sqrt());
}

fn ring_at(o: f64) -> Value {
    let r = |a: [f64; 2], b: [f64; 2]| rect([a[0] + o, a[1] + o], [b[0] + o, b[1] + o]);
    json!([r([1., 0.], [3., 1.]), r([3., 1.], [4., 3.]), r([1., 3.], [3., 4.]), r([0., 1.], [1., 3.])])
}

#[test]
fn nonconvex_polygon_pocket() {
    // Start inside a U's pocket; target outside below: leave through the opening at the top.
    let u = json!({"kind": "polygon", "vertices": [[0, 0], [5, 0], [5, 5], [4, 5], [4, 1], [1, 1], [1, 5], [0, 5]]});
    let v = json!({"start": [2.5, 2], "target": {"kind": "point", "at": [2.5, -1]}, "obstacles": [u]});
    // (2.5,2) -> (4,5) -> (5,5) -> (5,0) -> (2.5,-1), or mirrored.
    let want = (1.5f64.powi(2) + 9.0).sqrt() + 1.0 + 5.0 + (2.5f64.powi(2) + 1.0).sqrt();
    close(d(v), want);
}

#[test]
fn wall_target_perpendicular_when_free() {
    let v = json!({"start": [0, 0], "target": {"kind": "wall", "point": [10, 0], "normal": [1, 0]}, "obstacles": []});
    close(d(v), 10.0);
}

#[test]
fn wall_target_via_an_obstacle_vertex() {
    let v = json!({"start": [0, 0], "target": {"kind": "wall", "point": [10, 0], "normal": [-2, 0]},
        "obstacles": [rect([4., -1.], [6., 1.])]});
    close(d(v), 17f64.sqrt() + 6.0);
}

#[test]
fn wall_target_reached_where_an_edge_meets_the_wall() {
    // The perpendicular is blocked by a triangle straddling the wall; the best end point is
    // where the triangle's edge meets the wall, at (10, 2.5).
    let tri = json!({"kind": "polygon", "vertices": [[9, 0], [11, -5], [11, 5]]});
    let v = json!({"start": [8, 0], "target": {"kind": "wall", "point": [10, 0], "normal": [1, 0]}, "obstacles": [tri]});
    close(d(v), (4.0f64 + 6.25).sqrt());
}

#[test]
fn three_d_scene_is_unsupported() {
    let v = json!({"dim": 3, "start": [0, 0, 0], "target": {"kind": "point", "at": [1, 1, 1]}, "obstacles": []});
    let e = optimum_with(&scene(v), &OptimumOptions::default()).unwrap_err();
    assert_eq!(e.kind(), "unsupported");
}

#[test]
fn to_value_has_the_documented_fields() {
    let o = optimum(&scene(json!({"start": [0, 0], "target": {"kind": "point", "at": [3, 4]}, "obstacles": []}))).unwrap();
    let v = o.to_value();
    assert_eq!(v["optimum"], json!(5.0));
    assert_eq!(v["optimum_kind"], json!("exact"));
    assert_eq!(v["optimum_lower"], json!(5.0));
    assert_eq!(v["optimum_upper"], json!(5.0));
    assert_eq!(v["path"], json!([[0.0, 0.0], [3.0, 4.0]]));
}

/// Found by the differential test of the tree scan (old grid scan vs new, 41 533 random
/// scenes): a grid at scale 1e-6 with a diagonal wall target, where the path ends at a wall
/// crossing computed in floating point. The exact answer is (3 + 4√2 + √5)·1e-6; the old scan
/// returned 7e-14 less (its end point, a nudged crossing, stopped a hair short of the wall).
/// Computed crossings are never pruned by the float-angle tests.
#[test]
fn wall_crossing_at_tiny_scale() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/wall-crossing-tiny-scale.json")).unwrap();
    let s = Scene::from_json(&text).unwrap();
    let o = mapless_core::optimum::optimum(&s).unwrap();
    let exact = (3.0 + 4.0 * 2f64.sqrt() + 5f64.sqrt()) * 1e-6;
    assert!((o.length - exact).abs() <= 1e-12 * exact, "{} vs {exact}", o.length);
}
