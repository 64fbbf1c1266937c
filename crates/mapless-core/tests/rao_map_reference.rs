//! rao-map's incremental map search (issue 14: a step costs a Dijkstra that stops once the
//! next vertex is settled, a frontier ordered by Prim's key) walks exactly what the version
//! before it walked (a Dijkstra over the whole map and a scan of every map vertex at each step):
//! the fixture `tests/data/rao_map_reference.json` holds, for each scene below, the walked
//! distance (its bits), the motions, the reason and a digest of the trace's bits, written by the
//! old version (`MAPLESS_WRITE_RAO_REFERENCE=1 cargo test --release --test rao_map_reference`
//! at the commit before the change; rerunning it now rewrites the same file).
use mapless_core::gen::generate;
use mapless_core::*;
use serde_json::{json, Map, Value};

fn scenes() -> Vec<Scene> {
    let mut v = vec![];
    for (fam, ns) in [
        ("perfect-maze", &[12.0, 24.0, 48.0][..]),
        ("spiral", &[12.0, 24.0][..]),
        ("cup-comb", &[12.0, 24.0][..]),
        ("maze7", &[20.0, 40.0][..]),
        ("random-polygons", &[10.0, 20.0, 40.0][..]),
    ] {
        for &n in ns {
            for seed in 0..3 {
                v.push(generate(fam, n, seed, &Map::new()).unwrap());
            }
        }
    }
    v
}

fn digest(trace: &[P2]) -> String {
    // FNV-1a over the coordinates' bits.
    let mut h: u64 = 0xcbf29ce484222325;
    for p in trace {
        for b in [p.x.to_bits(), p.y.to_bits()] {
            for byte in b.to_le_bytes() {
                h ^= byte as u64;
                h = h.wrapping_mul(0x100000001b3);
            }
        }
    }
    format!("{h:016x}")
}

#[test]
fn rao_map_walks_what_the_full_search_walked() {
    let mut rows = Map::new();
    for s in scenes() {
        let r = run(&s, &RunConfig::new("rao-map", SensorKind::Vision)).unwrap();
        let key = format!("{}", s.name);
        rows.insert(
            key,
            json!({"walked_bits": format!("{:016x}", r.walked.to_bits()), "walked": r.walked, "motions": r.motions,
                   "reason": r.reason, "trace": digest(&r.trace), "points": r.trace.len()}),
        );
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/rao_map_reference.json");
    if std::env::var("MAPLESS_WRITE_RAO_REFERENCE").is_ok() {
        std::fs::write(path, serde_json::to_string_pretty(&Value::Object(rows)).unwrap() + "\n").unwrap();
        return;
    }
    let want: Map<String, Value> = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert_eq!(want.len(), rows.len(), "scene list changed");
    let mut diff = vec![];
    for (k, w) in &want {
        let got = rows.get(k).unwrap_or_else(|| panic!("scene {k} missing"));
        if got != w {
            diff.push(format!("{k}: want {w}, got {got}"));
        }
    }
    assert!(diff.is_empty(), "{} of {} runs differ:\n{}", diff.len(), want.len(), diff.join("\n"));
}
