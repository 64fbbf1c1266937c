"""The column-scene fast path against the general world: the same randomized-wall run (same
trace, tested in crates/mapless-core/tests/randomized_wall.rs), timed both ways.

    nice .venv/bin/python bench/kserver/fast_path.py [--n 1024 4096]
"""

import argparse
import time

import mapless
from mapless import kserver

ap = argparse.ArgumentParser()
ap.add_argument("--n", type=int, nargs="+", default=[1024, 4096])
a = ap.parse_args()
for n in a.n:
    for fam in ["column-walls", "column-sweep"]:
        sc = mapless.generate(fam, n, seed=0)
        t = time.perf_counter()
        r = mapless.run(sc, "randomized-wall", sensor="vision", seed=1, optimum=False)
        tw = time.perf_counter() - t
        t = time.perf_counter()
        f = kserver.randomized_wall_fast(sc, [1])[0]
        tf = time.perf_counter() - t
        assert f["walked"] == r.walked
        print(f"| {fam} | {n} | {len(sc.obstacles)} | {tw:.2f} | {tf:.3f} | {r.walked:.0f} |")
