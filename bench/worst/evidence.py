"""Issue 17's evidence for `mapless worst`: the best ratio the search finds, against n.

For each cell (strategy, family, sensor) and each n, one search (`mapless.worst.search`, seed 0,
``--evals E``, one process) into one store; the best ratio found and the best among the
family's own scenes (the hand-built family, phase 1 of the search) are fitted against n with the
project's fitter (least squares on log-log, `mapless.experiments.fit.fit_points`). For the
strategies with a theorem, the best ratio / theorem bound at n is listed too.

    nice .venv/bin/python bench/worst/evidence.py            # -> bench/worst/results.json, .md
    nice .venv/bin/python bench/worst/evidence.py --evals 40 --cells greedy:staircase

Resumable: each search is stored in bench/worst/worst.sqlite (not committed) and resumed.
The best scene of each cell at its largest n is written to bench/worst/scenes/ and drawn to
docs/figures/worst-*.png (mapless plot).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

#: strategy, family, sensor, ns
#: (random families: n up to 128 and a motion budget of 20,000 per run: greedy circles some of
#: their scenes until the budget, and at n = 256 those runs alone took minutes on a shared core)
CELLS = [
    ("greedy", "staircase", "tactile", [32, 64, 128, 256]),
    ("bug2", "staircase", "tactile", [32, 64, 128, 256]),
    ("wall-sweep", "staircase", "tactile", [32, 64, 128, 256]),
    ("greedy", "room-comb", "tactile", [32, 64, 128, 256]),
    ("bug2", "room-comb", "tactile", [32, 64, 128, 256]),
    ("room-find", "room-comb", "tactile", [32, 64, 128, 256, 512, 1024, 2048, 4096, 8192]),
    ("point-to-point", "rects-point", "tactile", [32, 64, 128]),
    ("wall-sweep", "rects-wall", "tactile", [32, 64, 128]),
    ("greedy", "rects-wall", "tactile", [32, 64, 128]),
    ("bug2", "rects-wall", "tactile", [32, 64, 128]),
    ("room-find", "rects-room", "tactile", [32, 64, 128]),
    # session 6: from the random family with the structural moves (copy, row, extend, align,
    # close) and a larger budget (--structural-evals), seeded from the family's own scenes
    ("greedy", "rects-wall", "tactile", [32, 64, 128], {"moves": "structural"}),
    ("bug2", "rects-wall", "tactile", [32, 64, 128], {"moves": "structural"}),
    # the same from sparse random scenes (room for rows to be built) and no CMA-ES phase
    ("greedy", "rects-wall", "tactile", [32, 64, 128, 256, 512],
     {"moves": "structural", "tag": "structural-sparse", "family_params": {"density": 0.05}, "cma_share": 0.0}),
    ("bug2", "rects-wall", "tactile", [32, 64, 128, 256, 512],
     {"moves": "structural", "tag": "structural-sparse", "family_params": {"density": 0.05}, "cma_share": 0.0}),
]
RANDOM = {"rects-wall", "rects-point", "rects-room"}


def main() -> int:
    sys.path.insert(0, os.path.join(ROOT, "python"))
    from mapless.experiments.fit import fit_points
    from mapless.experiments.theorem import room_find_depth, room_find_ratio_bound
    from mapless.worst import WorstConfig, search, theorem_bound

    ap = argparse.ArgumentParser()
    ap.add_argument("--evals", type=int, default=40)
    ap.add_argument("--cells", default="", help="comma-separated strategy:family[:moves] (default: all)")
    ap.add_argument("--structural-evals", type=int, default=120, help="evals per n of the structural-move cells")
    ap.add_argument("--db", default=os.path.join(HERE, "worst.sqlite"))
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    a = ap.parse_args()
    want = {c for c in a.cells.split(",") if c}
    res_path = a.out + ".json"
    results = json.load(open(res_path)) if os.path.exists(res_path) else {}
    for strat, fam, sensor, ns, *opt in CELLS:
        opts = opt[0] if opt else {}
        moves = opts.get("moves", "lattice")
        evals = a.structural_evals if moves == "structural" else a.evals
        cell = f"{strat}:{fam}" + ("" if moves == "lattice" else f":{opts.get('tag', moves)}")
        if want and cell not in want:
            continue
        pts = []
        for n in ns:
            budget = {"max_motions": 20000} if fam in RANDOM else None
            cfg = WorstConfig(strategy=strat, family=fam, n=float(n), evals=evals, sensor=sensor, seed=0,
                              budget=budget, moves=moves, family_params=opts.get("family_params", {}),
                              cma_share=opts.get("cma_share", 0.4))
            t0 = time.time()
            sub = os.path.join(HERE, "scenes", *([] if moves == "lattice" else [opts.get("tag", moves)]))
            r = search(cfg, a.db, jobs=1, resume=True, out_dir=sub, keep=1)
            from mapless.bench.store import Store

            with Store(a.db) as st:
                rows = st.worst_evals(r.search_id)
            fam_best = max((x["ratio"] for x in rows if x["phase"] == "family" and x["ratio"] is not None), default=None)
            b = r.best[0] if r.best else None
            bound = theorem_bound(strat, {}, float(n))
            rec = room_find_ratio_bound(n) if strat == "room-find" else None
            pts.append({"n": n, "best": b.ratio if b else None, "family_best": fam_best,
                        "bound": bound, "best_over_bound": (b.ratio / bound) if (b and bound) else None,
                        "recurrence_bound": rec, "best_over_recurrence": (b.ratio / rec) if (b and rec) else None,
                        "depth": room_find_depth(n) if rec else None,
                        "best_phase": b.phase if b else None, "best_move": b.move if b else None,
                        "evaluated": r.evaluated, "invalid": r.invalid, "unreachable": r.unreachable,
                        "unreached": r.unreached, "seconds": round(time.time() - t0, 1),
                        "file": os.path.relpath(r.files[0], ROOT) if r.files else None})
            print(f"{cell} n={n}: best {pts[-1]['best']}, family {fam_best}, {r.unreached} unreached, "
                  f"{r.invalid} invalid, {pts[-1]['seconds']} s", flush=True)
        f_best = fit_points([p["n"] for p in pts], [p["best"] for p in pts])
        f_fam = fit_points([p["n"] for p in pts], [p["family_best"] for p in pts])
        f_rb = fit_points([p["n"] for p in pts], [p["best_over_bound"] for p in pts])
        results[cell] = {"strategy": strat, "family": fam, "sensor": sensor, "evals": evals, "moves": opts.get("tag", moves),
                         "family_params": opts.get("family_params", {}), "points": pts,
                         "fit_best": f_best, "fit_family": f_fam, "fit_over_bound": f_rb}
        with open(res_path + ".tmp", "w") as f:
            json.dump(results, f, indent=1)
        os.replace(res_path + ".tmp", res_path)
    write_md(results, a.out + ".md")
    return 0


def _e(f):
    return "-" if not f else f"{f['slope']:.2f} [{f['lo']:.2f}, {f['hi']:.2f}]"


def write_md(results, path):
    lines = ["| strategy | family | moves | n | evals/n | best ratio found (per n) | exponent of best found [95% CI] | "
             "exponent of the family's own scenes | best / theorem curve (per n) | not reached |",
             "|---|---|---|---|---:|---|---|---|---|---:|"]
    for cell, r in results.items():
        pts = r["points"]
        ns = ", ".join(str(p["n"]) for p in pts)
        best = ", ".join("-" if p["best"] is None else f"{p['best']:.3g}" for p in pts)
        ob = ", ".join("-" if p["best_over_bound"] is None else f"{p['best_over_bound']:.3g}" for p in pts)
        un = sum(p["unreached"] for p in pts)
        lines.append(f"| {r['strategy']} | {r['family']} | {r.get('moves', 'lattice')} | {ns} | {r['evals']} | {best} | {_e(r['fit_best'])} | "
                     f"{_e(r['fit_family'])} | {ob if any(p['bound'] for p in pts) else '-'} | {un} |")
    rec = [(c, r) for c, r in results.items() if any(p.get("recurrence_bound") for p in r["points"])]
    if rec:
        lines += ["", "Recursive room-find against the proof's own bound: T(n)/(√2·n) with T the recurrence of "
                  "Theorem 3.1 evaluated exactly (`mapless.experiments.theorem.room_find_recurrence`), "
                  "its depth, and the best ratio found over it.", "",
                  "| cell | n | depth | T(n)/(√2·n) | best ratio | best / T(n)/(√2·n) | best / curve |", "|---|---:|---:|---:|---:|---:|---:|"]
        for c, r in rec:
            for p in r["points"]:
                if p.get("recurrence_bound") and p["best"] is not None:
                    lines.append(f"| {c} | {p['n']} | {p['depth']} | {p['recurrence_bound']:.1f} | {p['best']:.3g} | "
                                 f"{p['best_over_recurrence']:.3f} | {p['best_over_bound']:.3g} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
