"""§6's growth experiments (issue 11): Theorem 6.3's deterministic algorithm and Theorem 6.4's
randomized one, head to head on the same scenes, and Theorem 6.2's rings adversary on room-angled.

    nice .venv/bin/python bench/experiments/sec6_growth.py [--quick] [--reuse]

Writes docs/figures/sec6-growth.md (the table the README links) and, per experiment, a plot and
the fit as JSON in docs/figures/. Every number in that table comes from this script's run.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIG = os.path.join(ROOT, "docs", "figures")
sys.path.insert(0, HERE)
from figures import cmp_slug, slug  # noqa: E402

D1, D2 = math.pi / 5, math.pi / 4
EXCL = f"{D1!r}..{D2!r}"

# Head to head on the same seeded scenes (d(S) once per scene): the first entry against the
# others. angled-excluded (the paper's example range (π/5, π/4), α = π/20): room-randomized over
# 20 seeds per n (its rng is the run's seed), against room-angled with the range known.
COMPARISONS = [
    (["room-randomized", f"room-angled:excluded={EXCL}"], "angled-excluded", "vision", "8..64", 20),
]
# (strategy, params, family, family params, sensor, n range, seeds). Ranges kept small: the
# session-5 machine ran at a load of ≈ 16 on 2 cores (n = 8..32/64; extend when it is quiet).
# Session 6: the head to head to n = 64, the rings to n = 1024 (room-randomized runs on them since
# the tactile fix at touching vertices).
GROWTH = [
    # room-angled on its hardest family of the ones it runs on: long bars (aspect 20), where
    # the binary search and its endgame run (tests/strategies_angled.rs).
    ("room-angled", {}, "angled-room", {"aspect_max": 20.0, "size_max": 40.0}, "vision", "8..64", 3),
    # Theorem 6.2's adversary (tactile: untouched rings removed). room-randomized with the run's
    # fixed seed is a deterministic strategy; room-angled refuses the rings (their rectangles
    # take every angle: outside [0, π/2] from the first ring on).
    ("room-randomized", {}, "adversary:rings6", {}, "tactile", "64..1024", 1),
]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="n up to 32, 3 seeds")
    ap.add_argument("--reuse", action="store_true", help="reuse docs/figures/SLUG.json from an earlier run")
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(ROOT, "python"))
    from mapless import experiment

    os.makedirs(FIG, exist_ok=True)
    lines = [
        "| strategy | family | sensor | n | seeds | fitted exponent [95% CI] | theorem (exponent on this range) | local exponent, last doubling | mean ratio at largest n | plot |",
        "|---|---|---|---|---:|---|---|---:|---:|---|",
    ]
    h2h = ["| first | versus | family | sensor | seeds | walked first / versus, same scenes, at n = … (mean [min, max]) |",
           "|---|---|---|---|---:|---|"]

    def row(label, family, sensor, ns, seeds, fit, png):
        lo, hi = fit.ci
        th = f"{fit.theorem} ({fit.theorem_exponent:.2f})" if fit.theorem else "none"
        last = fit.local_exponents[-1] if fit.local_exponents else float("nan")
        top = fit.ratios[-1]
        mean = sum(top) / len(top) if top else float("nan")
        lines.append(f"| {label} | {family} | {sensor} | {ns} | {seeds} | {fit.exponent:.3f} [{lo:.3f}, {hi:.3f}] | {th} | "
                     f"{last:.3f} | {mean:.2f} | [png](docs/figures/{png}.png) |")

    for entries, family, sensor, ns, seeds in COMPARISONS:
        if args.quick:
            ns, seeds = ns.split("..")[0] + "..32", 3
        name = cmp_slug([e.split(":")[0] + ("-excluded" if "excluded" in e else "") for e in entries], family, sensor)
        ents = [experiment.Entry.parse(e) for e in entries]
        t0 = time.time()
        cmp = experiment.compare(ents, family, ns, seeds=seeds, sensor=sensor, jobs=args.jobs)
        with open(os.path.join(FIG, name + ".json"), "w") as f:
            json.dump(cmp.to_dict(), f, indent=1)
        experiment.plot_comparison(cmp, os.path.join(FIG, name + ".png"))
        print(cmp.summary(), f"({time.time() - t0:.0f} s)", flush=True)
        for fit, ent in zip(cmp.fits, ents):
            row(ent.label.replace(EXCL, "π/5..π/4"), family, sensor, ns, cmp.seeds, fit, name)
        cells = ", ".join(f"{n:g}: {m:.3f} [{lo:.3f}, {hi:.3f}]" for n, m, lo, hi in cmp.head_to_head(1))
        h2h.append(f"| {ents[0].label} | {ents[1].label.replace(EXCL, 'π/5..π/4')} | {family} | {sensor} | {cmp.seeds} | {cells} |")
        for fl in cmp.failures[:5]:
            print("  failure:", fl[:200], flush=True)
    for strategy, params, family, fparams, sensor, ns, seeds in GROWTH:
        if args.quick:
            ns, seeds = ns.split("..")[0] + ".." + str(int(ns.split("..")[0]) * 4), min(seeds, 2)
        name = slug(strategy, params, family, sensor) + ("-bars" if fparams else "")
        t0 = time.time()
        try:
            fit = experiment.growth(strategy, family, ns, seeds=seeds, sensor=sensor, params=params, family_params=fparams)
        except Exception as e:  # a failed run is a result too
            lines.append(f"| {strategy} | {family} | {sensor} | {ns} | {seeds} | failed: {str(e)[:100]} | | | | |")
            print(f"{name}: FAILED: {e}", flush=True)
            continue
        experiment.plot(fit, os.path.join(FIG, name + ".png"))
        with open(os.path.join(FIG, name + ".json"), "w") as f:
            json.dump({**fit.to_dict(), "params": params, "family_params": fparams, "seconds": time.time() - t0}, f, indent=1)
        print(f"{fit.summary()}  ({time.time() - t0:.0f} s)", flush=True)
        row(strategy + (" (long bars)" if fparams else ""), family, sensor, ns, seeds, fit, name)
    with open(os.path.join(FIG, "sec6-growth.md"), "w") as f:
        f.write("\n".join(lines + [""] + h2h) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
