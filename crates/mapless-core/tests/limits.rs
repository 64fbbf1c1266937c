//! Hostile inputs to the core: each returns an error naming the limit (never a panic, an
//! allocation failure or a hang). Issue 19's reproducers, one test each.

use mapless_core::gen::generate;
use mapless_core::movingai::load_map;
use serde_json::{json, Map, Value};

fn params(v: Value) -> Map<String, Value> {
    v.as_object().unwrap().clone()
}

fn gen_err(family: &str, n: f64, p: Value) -> String {
    generate(family, n, 0, &params(p)).expect_err("must be refused").to_string()
}

#[test]
fn family_n_above_the_limit_is_refused() {
    assert_eq!(gen_err("rects-point", 1e308, json!({})), "family rects-point: n = 1e308 is above the limit 1000000 (MAX_FAMILY_N)");
}

#[test]
fn staircase_step_that_overflows_is_refused() {
    assert!(gen_err("staircase", 64.0, json!({"step": 1e308})).contains("coordinates overflow"));
}

#[test]
fn bricks_with_a_tiny_height_are_refused_before_looping() {
    let e = gen_err("bricks", 64.0, json!({"brick_h": 1e-300}));
    assert!(e.starts_with("family bricks: about 5.376e303 bricks"), "{e}");
}

#[test]
fn long_thin_count_above_the_limit_is_refused() {
    assert_eq!(
        gen_err("long-thin", 64.0, json!({"count": 1e9})),
        "family long-thin: parameter count: 1000000000 walls is more than 1000000 (MAX_GENERATED_OBSTACLES)"
    );
}

#[test]
fn lopsided_ratio_that_overflows_is_refused() {
    assert!(gen_err("lopsided", 64.0, json!({"ratio": 1e308})).contains("coordinates overflow"));
}

#[test]
fn every_family_at_huge_parameters_returns_ok_or_an_error() {
    // Every float parameter at its extremes: no panic (a panic fails the test).
    for f in mapless_core::gen::families() {
        for p in &f.params {
            if p.kind != mapless_core::params::ParamKind::Float {
                continue;
            }
            for v in [1e308, 1e-300, p.min.unwrap_or(0.0), p.max.unwrap_or(1e12)] {
                let _ = generate(f.name, 64.0, 1, &params(json!({ p.name: v })));
            }
        }
        let _ = generate(f.name, 1e4, 1, &Map::new()).map(|s| s.obstacles.len());
    }
}

#[test]
fn movingai_header_too_large_is_refused_before_allocating() {
    let e = load_map("type octile\nheight 1000000\nwidth 1000000\nmap\n...\n").unwrap_err().to_string();
    assert_eq!(e, "map: 1000000x1000000 is more than 67108864 cells (MAX_GRID_CELLS)");
    let e = load_map("type octile\nheight 18446744073709551615\nwidth 3\nmap\n...\n").unwrap_err().to_string();
    assert!(e.contains("MAX_GRID_CELLS"), "{e}");
}

#[test]
fn movingai_header_that_lies_about_its_rows_is_an_error() {
    let e = load_map("type octile\nheight 8000\nwidth 8000\nmap\n...\n").unwrap_err().to_string();
    assert!(e.starts_with("map row 0: expected 8000 cells"), "{e}");
}

/// `scatter` stopped after 20,000 attempts whatever the size: a scene of small rectangles was
/// capped near 20,000 obstacles. The attempts now grow with the rectangles placed.
#[test]
fn small_rectangles_fill_a_large_area_past_twenty_thousand() {
    let s = generate("rects-point", 400.0, 1, &params(json!({"size_max": 2.0}))).unwrap();
    assert!(s.obstacles.len() > 40_000, "{} obstacles", s.obstacles.len());
}
