"""Theorem 6.1 on the exact optimum, the long sweep (CI checks n = 9..2000 in
crates/mapless-core/tests/rings6.rs):

    .venv/bin/python bench/rings6/theorem61.py [--n 9,27,...] [--out docs/figures/rings6-theorem61.md]

For each n: the scene `mapless gen rings6 --n N` (deterministic, no seed), its exact d(S), the
bound πn^{3/2}/81, the straight distance n√2 that d(S) is at least anyway, and the time the
optimum took. Exits 1 if any d(S) is below the bound or not exact.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# n = 10^4 (37k rectangles) is left out: the optimum took 73 s at n = 5000 and 416 s at 7500 on the
# loaded 2 cores (many mutually visible vertices inside each narrow annulus).
DEFAULT_NS = "9,27,100,300,1000,1400,2000,3000,5000,7500"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", default=DEFAULT_NS, help="comma-separated values of n")
    ap.add_argument("--out", help="write the table (Markdown) here")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(ROOT, "python"))
    import mapless

    lines = [
        "| n | rectangles | d(S) | πn^1.5/81 | d(S) / bound | n√2 | optimum (s) |",
        "|---:|---:|---:|---:|---:|---:|---:|",
    ]
    ok = True
    for n in [float(x) for x in args.n.split(",")]:
        scene = mapless.generate("rings6", n)
        t0 = time.perf_counter()
        o = mapless.optimum(scene)
        dt = time.perf_counter() - t0
        bound = math.pi * n ** 1.5 / 81
        d = o["optimum"]
        good = o["optimum_kind"] == "exact" and d >= bound
        ok &= good
        lines.append(f"| {n:g} | {len(scene)} | {d:.1f} | {bound:.1f} | {d / bound:.3f} | {n * math.sqrt(2):.1f} | {dt:.2f} |"
                     + ("" if good else " **below the bound**"))
        print(lines[-1], flush=True)
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")
        print(f"wrote {args.out}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
