"""Theorem 6.2's growth, read as the proof states it: against `adversary:rings6` a robot walks
d(S) plus Ω(√n)·d(S) (d(S) ≥ n√2 is mostly the straight walk from the corner to the rings, which
every strategy pays once), so the ratio is 1 + c·√n with a small c and its own fitted exponent
approaches 1/2 only at large n. This fits the excess ratio R/d − 1 against n with the same fitter
as `mapless experiment growth` (mapless.experiments.fit.fit_points), from the growth runs that
bench/experiments/figures.py stored:

    .venv/bin/python bench/experiments/figures.py --reuse     # the growth runs (docs/figures/*rings6*.json)
    .venv/bin/python bench/rings6/excess.py                   # -> docs/figures/rings6-excess.md
"""

from __future__ import annotations

import glob
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIG = os.path.join(ROOT, "docs", "figures")


def main() -> int:
    sys.path.insert(0, os.path.join(ROOT, "python"))
    from mapless.experiments.fit import fit_points

    lines = [
        "| strategy | n | ratio exponent [95% CI] | excess (ratio − 1) exponent [95% CI] | R² (excess) | ratio at the two largest n |",
        "|---|---|---|---|---:|---|",
    ]
    files = sorted(glob.glob(os.path.join(FIG, "growth-*-rings6-tactile.json")))
    if not files:
        print("no growth runs against adversary:rings6 in docs/figures; run bench/experiments/figures.py first")
        return 1
    for path in files:
        with open(path) as f:
            d = json.load(f)
        xs = [n for n, rs in zip(d["ns"], d["ratios"]) for _ in rs]
        ys = [r - 1.0 for rs in d["ratios"] for r in rs]
        ex = fit_points(xs, ys)
        params = d.get("params") or {}
        label = d["strategy"] + (f" ({', '.join(f'{k}={v}' for k, v in params.items())})" if params else "")
        lo, hi = d["ci"]
        top = ", ".join(f"{n:g}: {sum(rs) / len(rs):.2f}" for n, rs in list(zip(d["ns"], d["ratios"]))[-2:])
        lines.append(f"| {label} | {d['ns'][0]:g}..{d['ns'][-1]:g} | {d['exponent']:.3f} [{lo:.3f}, {hi:.3f}] | "
                     f"{ex['slope']:.3f} [{ex['lo']:.3f}, {ex['hi']:.3f}] | {ex['r2']:.3f} | {top} |")
    out = os.path.join(FIG, "rings6-excess.md")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
