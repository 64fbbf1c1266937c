"""The README's results: growth experiments of the paper's strategies and the baselines.

    .venv/bin/python bench/experiments/figures.py [--quick]

Runs every experiment below with `mapless.experiment.growth` (and the head-to-head comparisons
with `mapless.experiment.compare`), writes a plot and the fit as JSON per experiment into
docs/figures/, and the tables docs/figures/results.md and docs/figures/head-to-head.md (which the
README embeds between its RESULTS and HEAD-TO-HEAD markers). Every number in that table comes from this script's run.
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
    # §3, the room problem (room-comb: see COMPARISONS).
    ("room-find", {"version": "recursive"}, "rects-room", "tactile", "16..1024", 5),
    ("room-find", {"version": "nonrecursive"}, "rects-room", "tactile", "16..1024", 5),
    ("bug2", {}, "rects-room", "tactile", "16..1024", 5),
    # §4, point to point.
    ("point-to-point", {}, "rects-point", "tactile", "16..1024", 5),
    ("point-to-point", {}, "rects-point", "vision", "16..1024", 5),
    ("bug2", {}, "rects-point", "tactile", "16..1024", 5),
    ("greedy", {}, "rects-point", "tactile", "16..1024", 5),
    # The baselines of issue 17: Bug1 (Lumelsky-Stepanov) and TangentBug (Kamon-Rivlin-Rimon,
    # vision, R = inf), on the random and the hard families.
    ("bug1", {}, "rects-wall", "tactile", "16..1024", 5),
    ("bug1", {}, "staircase", "tactile", "16..1024", 3),
    ("bug1", {}, "rects-point", "tactile", "16..1024", 5),
    # (tangent-bug on staircase ran for minutes at n = 1024: its local tangent graph scans every
    # known vertex at each node; left out until it is indexed.)
    ("tangent-bug", {}, "rects-wall", "vision", "16..1024", 5),
    # D* Lite (Koenig-Likhachev) under the freespace assumption: any-angle (vision) and the
    # 8-connected grid (tactile; cell 1, n up to 256: the grid's runs grow with its area).
    ("dstar-lite", {"version": "any-angle"}, "rects-point", "vision", "16..1024", 5),
    ("dstar-lite", {"version": "grid"}, "rects-point", "tactile", "16..256", 3),
    # the rest of the default experiment's baseline cells (session 6)
    ("dstar-lite", {"version": "any-angle"}, "rects-wall", "vision", "16..1024", 5),
    ("tangent-bug", {}, "rects-point", "vision", "16..1024", 5),
    ("bug1", {}, "lopsided", "tactile", "16..1024", 3),
    ("bug1", {}, "rects-room", "tactile", "16..1024", 5),
    # hybrid-wall (issue 17): greedy while walked <= 2n, then the start's sweep resumed
    # (handover=resume, session 6); against greedy's and wall-sweep's rows on the same families.
    ("hybrid-wall", {}, "rects-wall", "tactile", "16..1024", 5),
    ("hybrid-wall", {}, "staircase", "tactile", "16..1024", 3),
    ("hybrid-wall", {}, "lopsided", "tactile", "16..1024", 3),
    ("hybrid-wall", {}, "adversary:py-wall", "tactile", "16..65536", 1),
    # greedy on the hard static families, beside the hybrid's rows (session 6)
    ("greedy", {}, "staircase", "tactile", "16..1024", 3),
    ("greedy", {}, "lopsided", "tactile", "16..1024", 3),
    # §6.1, Theorem 6.2: the rings adversary (rotated rectangles in the room, every untouched
    # rectangle removed): Omega(sqrt n) for every deterministic strategy that runs among rotated
    # rectangles (room-find and point-to-point stop at the first oblique edge: §2-§5 assume
    # oriented rectangles). The ratio is 1 + c sqrt(n) with a small c, hence the long range.
    ("bug2", {}, "adversary:rings6", "tactile", "64..65536", 1),
    ("bug2", {"turn": "right"}, "adversary:rings6", "tactile", "64..65536", 1),
    ("greedy", {}, "adversary:rings6", "tactile", "64..65536", 1),
    # §6.1, Theorems 6.3 and 6.4 (issue 11, session 5): room-randomized with the run's fixed seed
    # is deterministic, so Theorem 6.2's adversary applies to it; room-angled refuses the rings
    # (every angle). bench/experiments/sec6_growth.py runs these §6 rows on their own.
    ("room-randomized", {}, "adversary:rings6", "tactile", "64..1024", 1),
    ("room-angled", {}, "angled-room", "vision", "8..64", 3),
]


# Head to head on the same scenes (mapless.experiment.compare; d(S) once per scene):
# (entries as "NAME[:K=V,...]", family, sensor, n range, seeds). The first entry is compared
# with each of the others.
COMPARISONS = [
    # §3: Theorem 3.1's recursive version against the m = √n version and Bug2, on the room comb
    # (every iteration gains only m + O(1) and costs Θ(n)).
    (["room-find:version=recursive", "room-find:version=nonrecursive", "bug2"], "room-comb", "tactile", "16..65536", 3),
    # §6.1: Theorem 6.4's randomized algorithm (20 seeds per n) against Theorem 6.3's with the
    # range known, on the paper's example range (π/5, π/4) (bench/experiments/sec6_growth.py).
    (["room-randomized", "room-angled:excluded=0.6283185307179586..0.7853981633974483"], "angled-excluded", "vision", "8..32", 20),
]


def cmp_slug(entries, family, sensor):
    return "compare-" + "-vs-".join(e.replace(":version=", "-").replace(":", "-").replace("=", "-").replace(",", "-")
                                    for e in entries) + f"-{family}-{sensor}"


def run_comparisons(args, experiment):
    """The COMPARISONS: plots and JSON in docs/figures/, rows for the main table, and the
    head-to-head table (docs/figures/head-to-head.md)."""
    wins = []
    rows, lines = [], [
        "| first | versus | family | sensor | seeds | " + "walked first / versus, same scenes, at n = … (mean [min, max]) |",
        "|---|---|---|---|---:|---|",
    ]
    for entries, family, sensor, ns, seeds in COMPARISONS:
        name = cmp_slug(entries, family, sensor)
        if args.only and args.only not in name:
            continue
        if args.quick:
            ns = ns.split("..")[0] + "..256"
            seeds = min(seeds, 2)
        ents = [experiment.Entry.parse(e) for e in entries]
        cached = os.path.join(FIG, name + ".json")
        cmp = None
        if args.reuse and (not args.reuse_only or args.reuse_only in name) and os.path.exists(cached):
            with open(cached) as f:
                d = json.load(f)
            if str(d["ns"][-1]).rstrip("0").rstrip(".") == ns.split("..")[-1] and len(d["seeds"]) == seeds:
                keys = experiment.Fit.__dataclass_fields__.keys()
                fits = [experiment.Fit(**{k: (tuple(v) if k == "ci" else v) for k, v in fd.items() if k in keys}) for fd in d["fits"]]
                for fit, ent in zip(fits, ents):  # the registered name and parameters pick the theorem
                    fit.name, fit.params = ent.strategy, dict(ent.params)
                cmp = experiment.Comparison(d["family"], d["sensor"], d["ns"], len(d["seeds"]), d["family_params"], ents,
                                            fits, d["walked"], d["optimum"], d.get("seconds", 0.0))
                print(f"{name}: reused", flush=True)
        if cmp is None:
            cmp = experiment.compare(ents, family, ns, seeds=seeds, sensor=sensor, jobs=args.jobs)
            with open(cached, "w") as f:
                json.dump(cmp.to_dict(), f, indent=1)
        experiment.plot_comparison(cmp, os.path.join(FIG, name + ".png"))
        print(cmp.summary(), flush=True)
        for e, fit in enumerate(cmp.fits):
            rows.append((fit.strategy, {}, family, sensor, ns, cmp.seeds, fit, None, cmp.seconds, name))
        for e in range(1, len(ents)):
            cells = ", ".join(f"{n:g}: {m:.3f} [{lo:.3f}, {hi:.3f}]" for n, m, lo, hi in cmp.head_to_head(e))
            lines.append(f"| {ents[0].label} | {ents[e].label} | {family} | {sensor} | {cmp.seeds} | {cells} |")
        wins.append((family, sensor, cmp))
    # How each one's exponent changes with n: fitted on three consecutive ranges.
    lines += ["", "| strategy | family | " + " | ".join(["exponent on range [95% CI] (theorem's)"] * 3) + " |",
              "|---|---|---|---|---|"]
    for family, sensor, cmp in wins:
        for fit in cmp.fits:
            cells = [f"n = {w['n_lo']:g}..{w['n_hi']:g}: {w['exponent']:.3f} [{w['ci'][0]:.3f}, {w['ci'][1]:.3f}]"
                     + (f" ({w['theorem_exponent']:.3f})" if w["theorem_exponent"] is not None else "") for w in fit.windows()]
            lines.append(f"| {fit.strategy} | {family} | " + " | ".join(cells + [""] * (3 - len(cells))) + " |")
    return rows, lines


def splice(text, marker, table):
    """Replace what is between <!-- MARKER --> and <!-- /MARKER --> by the table."""
    a, b = f"<!-- {marker} -->", f"<!-- /{marker} -->"
    i, j = text.index(a) + len(a), text.index(b)
    return text[:i] + "\n" + table.strip() + "\n" + text[j:]


def slug(strategy, params, family, sensor):
    p = "-".join(f"{v}" for _, v in sorted(params.items()))
    return "-".join(x for x in ["growth", strategy, p, family.replace("adversary:", ""), sensor] if x)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="n up to 256 and 2 seeds (a smoke run)")
    ap.add_argument("--only", help="run only experiments whose slug contains this")
    ap.add_argument("--reuse", action="store_true", help="reuse docs/figures/SLUG.json from an earlier run of this script")
    ap.add_argument("--jobs", type=int, default=2, help="local processes for the comparisons")
    ap.add_argument("--reuse-only", metavar="SUBSTR", help="with --reuse: reuse only experiments whose slug contains this")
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
        if args.reuse and (not args.reuse_only or args.reuse_only in name) and os.path.exists(cached):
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
    crow, hlines = run_comparisons(args, experiment)
    rows = [r + (None,) for r in rows] + crow
    lines = [
        "| strategy | family | sensor | n | seeds | fitted exponent [95% CI] | theorem (exponent on this range) | local exponent, last doubling | mean ratio at largest n | plot |",
        "|---|---|---|---|---:|---|---|---:|---:|---|",
    ]
    for strategy, params, family, sensor, ns, seeds, fit, err, dt, png in rows:
        label = strategy + (f" ({', '.join(f'{k}={v}' for k, v in params.items())})" if params else "")
        name = png or slug(strategy, params, family, sensor)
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
    hout = os.path.join(FIG, "head-to-head.md")
    if not args.only:
        with open(out, "w") as f:
            f.write("\n".join(lines) + "\n")
        with open(hout, "w") as f:
            f.write("\n".join(hlines) + "\n")
        readme = os.path.join(ROOT, "README.md")
        with open(readme) as f:
            text = f.read()
        text = splice(text, "RESULTS", "\n".join(lines))
        text = splice(text, "HEAD-TO-HEAD", "\n".join(hlines))
        with open(readme, "w") as f:
            f.write(text)
        print(f"wrote {out} and {hout}, and both into README.md")
    else:
        print("\n".join(lines))
        print("\n".join(hlines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
