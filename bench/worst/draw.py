"""Draw the worst scenes `mapless worst` found (bench/worst/evidence.py wrote them to
bench/worst/scenes/): for each, `mapless run` with the scene's own strategy, sensor and seed
(its "worst" field), then `mapless plot` of the scene and the run to docs/figures/NAME.png.

    nice .venv/bin/python bench/worst/draw.py worst-greedy-room-comb-n256-1 ...
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def main() -> int:
    exe = [sys.executable, "-m", "mapless"]
    for name in sys.argv[1:]:
        scene = os.path.join(HERE, "scenes", name + ".json")
        w = json.load(open(scene))["worst"]
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "run.json")
            cmd = exe + ["run", scene, "--strategy", w["strategy"], "--sensor", w["sensor"], "--seed", str(w["seed"]),
                         "--out", run]
            for k, v in (w.get("params") or {}).items():
                cmd += ["-p", f"{k}={v}"]
            subprocess.run(cmd, check=False, capture_output=True)
            png = os.path.join(ROOT, "docs", "figures", name.replace("/", "-") + ".png")
            subprocess.run(exe + ["plot", scene, run, "-o", png], check=True)
            r = json.load(open(run))
        print(f"{name}: ratio {r.get('ratio')}, {len(json.load(open(scene))['obstacles'])} obstacles -> "
              f"{os.path.relpath(png, ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
