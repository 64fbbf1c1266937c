//! §9, Theorem 9.1: the `maze7` family (Figure 7's maze) and the `adversary:maze7` lower bound.
mod common;
use mapless_core::gen::maze7::Maze7;
use mapless_core::*;
use serde_json::{json, Map};

#[test]
fn explore() {
    for k in [2usize, 3, 5] {
        let mut p = Map::new();
        p.insert("passages".into(), json!(k));
        let s = gen::generate("maze7", 40.0, 1, &p).unwrap();
        s.validate().unwrap();
        let o = optimum::optimum(&s).unwrap();
        eprintln!("k={k} |V|={} d={} {:?} path={:?}", gen::vertex_count(&s), o.length, o.kind, o.path);
        for (st, sensor) in [("bug2", SensorKind::Tactile), ("bug2", SensorKind::Vision), ("greedy", SensorKind::Vision), ("greedy", SensorKind::Tactile)] {
            let r = run(&s, &RunConfig::new(st, sensor)).unwrap();
            let pen = common::penetration(&s, &common::tuples(&r), 1e-9);
            eprintln!("  {st} {sensor:?} reached={} {} walked={} ratio={} pen={pen:?}", r.reached, r.reason, r.walked, r.walked / o.length);
        }
    }
}
