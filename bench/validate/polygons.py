"""Polygon validation time, old build against new, in one run on the same files.

    python bench/validate/polygons.py OLD_validate_time NEW_validate_time [--sizes 1e4,1e5,1e6]

Each binary is `cargo build --release --example validate_time` of one checkout (it times
`Scene::from_json`: parse + validate). Scenes: a regular n-gon (edges' boxes barely meet) and a
star n-gon (vertices alternately at radius n and 1: every edge's box covers the centre, the worst
case for a box index). Each cell: the median of 3 alternated runs. BENCHMARKS.md, "Polygon validation".
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import statistics
import subprocess
import tempfile


def polygon(n: int, star: bool):
    pts = []
    for k in range(n):
        a = 2 * math.pi * k / n
        r = (n if k % 2 == 0 else 1.0) if star else n
        pts.append([r * math.cos(a), r * math.sin(a)])
    far = 3.0 * n
    return {"format": "mapless/scene@1", "name": f"{'star' if star else 'regular'}-{n}", "start": [-far, -far],
            "target": {"kind": "point", "at": [far, far]}, "obstacles": [{"kind": "polygon", "vertices": pts}]}


def time_one(binary: str, path: str) -> float:
    out = subprocess.run([binary, path], capture_output=True, text=True, check=True).stdout
    m = re.search(r"(Ok|Err)\((.*)\) in ([0-9.]+) s", out)
    assert m and m.group(1) == "Ok", out
    return float(m.group(3))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print("| polygon | vertices | old s | new s | new / old |")
    print("|---|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as d:
        for n in [int(float(x)) for x in a.sizes.split(",")]:
            for star in (False, True):
                path = os.path.join(d, f"p-{n}-{star}.json")
                with open(path, "w") as f:
                    json.dump(polygon(n, star), f)
                old, new = [], []
                for _ in range(a.repeat):  # alternated, so load drifts hit both
                    old.append(time_one(a.old, path))
                    new.append(time_one(a.new, path))
                mo, mn = statistics.median(old), statistics.median(new)
                print(f"| {'star' if star else 'regular'} | {n:,} | {mo:.3f} | {mn:.3f} | {mn / mo:.3f} |", flush=True)


if __name__ == "__main__":
    main()
