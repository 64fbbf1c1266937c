"""One index per map against a fresh optimum per query, in one run on the same queries.

    MAPLESS_MAPS=../shared/maps python bench/optimum/index.py [--maps arena,AR0500SR] [--limit 200]

Per map: (a) `mapless.optimum(scene)` for each query's scene (what the bench runner did: each call
sends the scene to the core, which validates it and builds the index again); (b) `mapless.Optimum(map)`
built once, then `.query` per query; (c) `.lengths` over all queries on 1 and 2 threads. Every
length of (b) and (c) equals (a) bit for bit (checked). BENCHMARKS.md, "Optimum index".
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

import mapless
from mapless.movingai import load_movingai_map
from mapless.queries import query_scene


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--maps", default="arena,AR0500SR")
    ap.add_argument("--limit", type=int, default=200)
    a = ap.parse_args()
    root = os.environ.get("MAPLESS_MAPS", "../shared/maps")
    print("| map | obstacles | queries | fresh optimum ms/query (median) | index build ms | index ms/query (median) "
          "| fresh / index | batch 1 thread s | batch 2 threads s |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in a.maps.split(","):
        mp = os.path.join(root, name + ".map")
        scen = mp + ".scen" if os.path.exists(mp + ".scen") else os.path.join(root, name + ".scen")
        scene, qs = load_movingai_map(mp, scen)
        qs = qs[: a.limit]
        fresh, fresh_len = [], []
        for q in qs:
            sc = query_scene(scene, q)
            t = time.perf_counter()
            fresh_len.append(mapless.optimum(sc)["optimum"])
            fresh.append(time.perf_counter() - t)
        t = time.perf_counter()
        ix = mapless.Optimum(scene)
        build = time.perf_counter() - t
        single, single_len = [], []
        for q in qs:
            t = time.perf_counter()
            single_len.append(ix.query((q["sx"], q["sy"]), (q["tx"], q["ty"]))["optimum"])
            single.append(time.perf_counter() - t)
        starts = np.array([[q["sx"], q["sy"]] for q in qs])
        targets = np.array([[q["tx"], q["ty"]] for q in qs])
        batch = {}
        for th in (1, 2):
            t = time.perf_counter()
            got = ix.lengths(starts, targets, threads=th)
            batch[th] = time.perf_counter() - t
            assert [float(x) for x in got] == [float(x) for x in fresh_len], "batch lengths differ"
        assert single_len == fresh_len, "index lengths differ"
        mf, ms = statistics.median(fresh) * 1e3, statistics.median(single) * 1e3
        print(f"| {name} | {len(scene)} | {len(qs)} | {mf:.2f} | {build * 1e3:.1f} | {ms:.2f} | {mf / ms:.2f} | "
              f"{batch[1]:.2f} | {batch[2]:.2f} |", flush=True)


if __name__ == "__main__":
    main()
