"""The README's results: growth experiments of the paper's strategies and the baselines.

    .venv/bin/python bench/experiments/figures.py [--quick]

Runs every experiment below with `mapless.experiment.growth`, writes a plot and the fit as JSON
per experiment into docs/figures/, and the table docs/figures/results.md (which the README
embeds between its RESULTS markers). Every number in that table comes from this script's run.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIG = os.path.join(ROOT, "docs", "figures")

# (strategy, strategy params, family, sensor, n range, seeds)
EXPERIMENTS = [
    # §2, the wall problem, against Papadimitriou-Yannakakis' adversary: Omega(sqrt n) for all.
    ("wall-sweep", {}, "adversary:py-wall", "tactile", "16..65536", 1),
    # (bug2 and greedy cost far more time per run here: n^3-like in d(S) of the final scene and
    # in their following, so their range stops at 2048.)
    ("bug2", {}, "adversary:py-wall", "tactile", "16..2048", 1),
    ("greedy", {}, "adversary:py-wall", "tactile", "16..2048", 1),
    # §2 on random oriented rectangles.
    ("wall-sweep", {}, "rects-wall", "tactile", "16..1024", 5),
    ("wall-sweep", {}, "rects-wall", "vision", "16..1024", 5),
    ("bug2", {}, "rects-wall", "tactile", "16..1024", 5),
    ("greedy", {}, "rects-wall", "tactile", "16..1024", 5),
    # §2's hard static families.
    ("wall-sweep", {}, "staircase", "tactile", "16..1024", 3),
    ("bug2", {}, "staircase", "tactile", "16..1024", 3),
    ("wall-sweep", {}, "lopsided", "tactile", "16..1024", 3),
    ("bug2", {}, "lopsided", "tactile", "16..1024", 3),
    # §3, the room problem.
    ("room-find", {"version": "recursive"}, "room-comb", "tactile", "16..2048", 3),
    ("room-find", {"version": "nonrecursive"}, "room-comb", "tactile", "16..2048", 3),
    ("bug2", {}, "room-comb", "tactile", "16..2048", 3),
    ("room-find", {"version": "recursive"}, "rects-room", "tactile", "16..1024", 5),
    ("room-find", {"version": "nonrecursive"}, "rects-room", "tactile", "16..1024", 5),
    ("bug2", {}, "rects-room", "tactile", "16..1024", 5),
    # §4, point to point.
    ("point-to-point", {}, "rects-point", "tactile", "16..1024", 5),
    ("point-to-point", {}, "rects-point", "vision", "16..1024", 5),
    ("bug2", {}, "rects-point", "tactile", "16..1024", 5),
    ("greedy", {}, "rects-point", "tactile", "16..1024", 5),
]


def slug(strategy, params, family, sensor):
    p = "-".join(f"{v}" for _, v in sorted(params.items()))
    return "-".join(x for x in ["growth", strategy, p, family.replace("adversary:", ""), sensor] if x)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="n up to 256 and 2 seeds (a smoke run)")
    ap.add_argument("--only", help="run only experiments whose slug contains this")
    ap.add_argument("--reuse", action="store_true", help="reuse docs/figures/SLUG.json from an earlier run of this script")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(ROOT, "python"))
    from mapless import experiment

    os.makedirs(FIG, exist_ok=True)
    rows = []
    for strategy, params, family, sensor, ns, seeds in EXPERIMENTS:
        name = slug(strategy, params, family, sensor)
        if args.only and args.only not in name:
            continue
        if args.quick:
            ns = ns.split("..")[0] + "..256"
            seeds = min(seeds, 2)
        t0 = time.time()
        cached = os.path.join(FIG, name + ".json")
        if args.reuse and os.path.exists(cached):
            with open(cached) as f:
                d = json.load(f)
            if d.get("ns") and str(d["ns"][-1]).rstrip("0").rstrip(".") == ns.split("..")[-1]:
                keys = experiment.Fit.__dataclass_fields__.keys()
                fit = experiment.Fit(**{k: (tuple(v) if k == "ci" else v) for k, v in d.items() if k in keys})
                rows.append((strategy, params, family, sensor, ns, seeds, fit, None, d.get("seconds", 0.0)))
                print(f"{fit.summary()}  (reused)", flush=True)
                continue
        try:
            fit = experiment.growth(strategy, family, ns, seeds=seeds, sensor=sensor, params=params)
        except Exception as e:  # a failed run is a result too: record it
            rows.append((strategy, params, family, sensor, ns, seeds, None, str(e), time.time() - t0))
            print(f"{name}: FAILED: {e}", flush=True)
            continue
        dt = time.time() - t0
        experiment.plot(fit, os.path.join(FIG, name + ".png"))
        with open(os.path.join(FIG, name + ".json"), "w") as f:
            json.dump({**fit.to_dict(), "params": params, "seconds": dt}, f, indent=1)
        rows.append((strategy, params, family, sensor, ns, seeds, fit, None, dt))
        print(f"{fit.summary()}  ({dt:.0f} s)", flush=True)
    lines = [
        "| strategy | family | sensor | n | seeds | fitted exponent [95% CI] | theorem (exponent on this range) | local exponent, last doubling | mean ratio at largest n | plot |",
        "|---|---|---|---|---:|---|---|---:|---:|---|",
    ]
    for strategy, params, family, sensor, ns, seeds, fit, err, dt in rows:
        label = strategy + (f" ({', '.join(f'{k}={v}' for k, v in params.items())})" if params else "")
        name = slug(strategy, params, family, sensor)
        if fit is None:
            lines.append(f"| {label} | {family} | {sensor} | {ns} | {seeds} | failed: {err[:80]} | | | | |")
            continue
        lo, hi = fit.ci
        th = f"{fit.theorem} ({fit.theorem_exponent:.2f})" if fit.theorem else "none"
        last = fit.local_exponents[-1] if fit.local_exponents else float("nan")
        top = fit.ratios[-1]
        mean = sum(top) / len(top) if top else float("nan")
        lines.append(
            f"| {label} | {family} | {sensor} | {ns} | {seeds} | {fit.exponent:.3f} [{lo:.3f}, {hi:.3f}] | {th} | "
            f"{last:.3f} | {mean:.2f} | [png](docs/figures/{name}.png) |"
        )
    out = os.path.join(FIG, "results.md")
    if not args.only:
        with open(out, "w") as f:
            f.write("\n".join(lines) + "\n")
        print(f"wrote {out}")
    else:
        print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
