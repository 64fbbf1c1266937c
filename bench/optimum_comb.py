"""Write the "comb" scenes used to time the exact optimum on concentrated vertices.

    python3 bench/optimum_comb.py OUTDIR [N ...]     (default N: 1024 2048 4096 8192 16384)

A room [0, 2n]^2 with vertical bars 1 wide at x = 1, 3, 5, ... (while x + 1 <= 2n - 0.5),
each [x, x+1] x [lo, min(lo + 1.2n, 2n - 0.5)] with lo uniform in [0.5, 1.5] from
random.Random(seed), skipping bars with x - 1 <= n <= x + 2 (a clearing around the target);
start (0, 0), target (n, n). All vertices lie near two horizontal lines, which defeats a
uniform grid sized by the bounding box. Files: OUTDIR/flat{n}.json (seed 1).
"""
import json
import os
import random
import sys


def scene(n, seed=1, spread=1.0):
    rng = random.Random(seed)
    obs = []
    x = 1.0
    while x + 1 <= 2 * n - 0.5:
        lo = 0.5 + rng.random() * spread
        hi = min(lo + 1.2 * n, 2 * n - 0.5)
        if not (x - 1 <= n <= x + 2):
            obs.append({"kind": "rect", "min": [x, lo], "max": [x + 1, hi]})
        x += 2.0
    return {"format": "mapless/scene@1", "name": f"flat-comb-{n}-{seed}", "start": [0, 0],
            "target": {"kind": "point", "at": [n, n]}, "bounds": {"min": [0, 0], "max": [2 * n, 2 * n]},
            "obstacles": obs}


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    ns = [int(a) for a in sys.argv[2:]] or [1024, 2048, 4096, 8192, 16384]
    os.makedirs(out, exist_ok=True)
    for n in ns:
        with open(os.path.join(out, f"flat{n}.json"), "w") as f:
            json.dump(scene(n), f)
