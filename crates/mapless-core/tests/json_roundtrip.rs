//! Floats round-trip exactly through the scene and run JSON (issue 9: serde_json without its
//! `float_roundtrip` feature parses some decimal literals one unit in the last place off, so a
//! scene written and read back, or a literal typed by hand, could move a vertex by an ulp and
//! break a tie the file states exactly).
mod common;
use mapless_core::*;

/// Random finite doubles over the whole exponent range the scene format accepts (|x| ≤ 2^500),
/// as bit patterns, plus the literals that need the longest decimal expansions.
fn doubles(n: usize) -> Vec<f64> {
    let mut g = common::Rng(0x5eed);
    let mut v = vec![0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 5e-324, 2.2250738585072014e-308, 1e300, 9007199254740993.0];
    while v.len() < n {
        let x = f64::from_bits(g.next());
        if x.is_finite() && x.abs() <= 2f64.powi(500) {
            v.push(x);
        }
    }
    v
}

#[test]
fn scene_coordinates_round_trip_bit_for_bit() {
    let xs = doubles(20_000);
    let mut checked = 0;
    for w in xs.chunks(4) {
        if w.len() < 4 {
            break;
        }
        let (lo, hi) = (p2(w[0].min(w[1]), w[2].min(w[3])), p2(w[0].max(w[1]), w[2].max(w[3])));
        if !(lo.x < hi.x && lo.y < hi.y) {
            continue;
        }
        // The literal written by Rust's shortest round-trip formatting, parsed by the scene reader.
        let text = format!(
            r#"{{"format":"mapless/scene@1","dim":2,"start":[{:e},{:e}],"target":{{"kind":"point","at":[{:e},{:e}]}},
               "obstacles":[{{"kind":"rect","min":[{:?},{:?}],"max":[{:?},{:?}]}}]}}"#,
            w[1], w[2], w[3], w[0], lo.x, lo.y, hi.x, hi.y
        );
        let s = match Scene::from_json(&text) {
            Ok(s) => s,
            Err(_) => continue, // e.g. the start inside the rectangle: not this test's concern
        };
        let Shape::Rect { min, max } = s.obstacles[0].shape.clone() else { panic!() };
        assert_eq!([min.x, min.y, max.x, max.y].map(f64::to_bits), [lo.x, lo.y, hi.x, hi.y].map(f64::to_bits), "{text}");
        assert_eq!(s.start.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), vec![w[1].to_bits(), w[2].to_bits()], "{text}");
        // Written and read back.
        let back = Scene::from_json(&s.to_json()).unwrap();
        assert_eq!(back.to_json(), s.to_json());
        let Shape::Rect { min: m2, max: x2 } = back.obstacles[0].shape.clone() else { panic!() };
        assert_eq!([m2.x, m2.y, x2.x, x2.y].map(f64::to_bits), [lo.x, lo.y, hi.x, hi.y].map(f64::to_bits));
        checked += 1;
    }
    assert!(checked > 1000, "{checked}");
}

use mapless_core::geom::p2;
