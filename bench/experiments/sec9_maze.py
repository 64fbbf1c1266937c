"""§9's mazes: Theorem 9.1's evidence, the maze families, and MovingAI's maze map, one command:

    .venv/bin/python bench/experiments/sec9_maze.py [--quick] [--jobs J]

Writes into docs/figures/: for each experiment a plot of ratio against |V| (with the paper's lines
in |V|: (|V| − 10)/6 of Theorem 9.1, and 2|V| / 50.4|V| when rao-map / cone-walk run) and its data
as JSON (``mapless experiment growth --by vertices`` computes the same), and the tables
docs/figures/sec9-maze.md (which the README embeds between its SEC9-MAZE markers). Every number
there comes from this script's run. The §9 strategies of the other half of issue 14 (rao-map,
cone-walk) are run where they are registered and said to be missing where they are not.
"""

from __future__ import annotations

import argparse
import csv
import gzip
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIG = os.path.join(ROOT, "docs", "figures")
MAPS = os.path.join(ROOT, "bench", "maps")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small ranges (a smoke run; not for the README)")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--queries", type=int, default=None, help="MovingAI queries to run (default 20, quick 4)")
    ap.add_argument("--fam-ns", default=None, help="n values for perfect-maze/spiral/cup-comb (default 12,24,48,96)")
    ap.add_argument("--movingai-sec9", choices=("yes", "no"), default="yes",
                    help="run rao-map/cone-walk on the MovingAI queries too (slow: cone-walk on |V| in the thousands)")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(ROOT, "python"))
    import mapless
    from mapless import _core, pystrategy
    from mapless.experiments import Entry
    from mapless.experiments.vertices import by_vertices, plot_vertices, vertex_count

    os.makedirs(FIG, exist_ok=True)
    known = {s["name"] for s in mapless.strategies()}
    sec9 = [s for s in ("rao-map", "cone-walk") if s in known]
    missing = [s for s in ("rao-map", "cone-walk") if s not in known]
    md = ["<!-- written by bench/experiments/sec9_maze.py; do not edit -->", ""]
    if missing:
        md.append(f"Not registered in this build (issue 14's other half): {', '.join(missing)}; their rows are absent.")
        md.append("")
    t_all = time.time()

    def experiment(tag, family, ns, seeds, sensor, strategies, title):
        entries = [Entry(s) for s in strategies]
        t0 = time.time()
        g = by_vertices(entries, family, ns, seeds=seeds, sensor=sensor, jobs=args.jobs)
        base = os.path.join(FIG, f"sec9-{tag}")
        plot_vertices(g, base + ".png")
        with open(base + ".json", "w") as f:
            json.dump(g.to_dict(), f, indent=1)
        md.append(f"**{title}** — `{family}`, {sensor}, n = {ns[0]:g}…{ns[-1]:g}"
                  + ("" if family.startswith("adversary:") else f", {seeds} seeds per n")
                  + f" ({time.time() - t0:.0f} s; [png](docs/figures/sec9-{tag}.png), [json](docs/figures/sec9-{tag}.json))")
        md.append("")
        md.append("| \\|V\\| | (\\|V\\| − 10)/6 | " + " | ".join(f"{e.label}: mean ratio [min, max] (runs)" for e in entries) + " |")
        md.append("|---|---|" + "---|" * len(entries))
        rows = {}
        for e in range(len(entries)):
            for v, m, lo, hi, k in g.by_v(e):
                rows.setdefault(v, {})[e] = f"{m:.3f} [{lo:.3f}, {hi:.3f}] ({k})"
        for v in sorted(rows):
            md.append(f"| {v} | {(v - 10) / 6:.2f} | " + " | ".join(rows[v].get(e, "—") for e in range(len(entries))) + " |")
        md.append("")
        for e, entry in enumerate(entries):
            a, b = g.fits[e]
            pts = g.points[e]
            below = sum(1 for _, _, v, r in pts if r < (v - 10) / 6)
            means = g.by_v(e)
            mbelow = sum(1 for v, m, *_ in means if m < (v - 10) / 6)
            fails = [f for f in g.failures if f.startswith(entry.label + " ")]
            fit = f"ratio ≈ {a:.3f} + {b:.4f}·\\|V\\|" if b == b else "no fit"
            md.append(f"- {entry.label}: {fit}; {len(pts)} runs reached, {below} of them below (\\|V\\| − 10)/6, "
                      f"mean ratio below it at {mbelow} of {len(means)} values of \\|V\\|; "
                      f"{len(fails)} did not reach" + (f" (e.g. {fails[0].split(': ', 1)[-1]})" if fails else ""))
        md.append("")
        print(f"{tag}: {time.time() - t0:.0f} s", flush=True)
        return g

    q = args.quick
    # Theorem 9.1 against the adversary (deterministic strategies: one run per n, k = n/10 passages).
    adv_ns = [20, 40, 80] if q else [20, 30, 40, 60, 80, 120, 160, 240, 320, 400]
    for sensor in ("vision", "tactile"):
        strategies = ["bug2", "greedy"] + ([s for s in sec9 if s == "rao-map"] if sensor == "vision" else [])
        experiment(f"maze7-adversary-{sensor}", "adversary:maze7", adv_ns, 1, sensor, strategies,
                   f"Theorem 9.1 against adversary:maze7 ({sensor})")
    # Theorem 9.1 in expectation: maze7 with the open passage drawn from the seed.
    rnd_ns = [20, 40] if q else [20, 40, 80, 160]
    experiment("maze7-random", "maze7", rnd_ns, 6 if q else 50, "vision", ["bug2"] + sec9,
               "Theorem 9.1 in expectation: maze7, open passage uniform from the seed")
    # The other maze families.
    fam_ns = [float(x) for x in args.fam_ns.split(",")] if args.fam_ns else ([12, 24] if q else [12, 24, 48, 96])
    for fam in ("perfect-maze", "spiral", "cup-comb"):
        experiment(fam, fam, fam_ns, 3 if q else 10, "vision", ["bug2", "greedy"] + sec9, f"{fam}")

    # MovingAI's maze map: our exact d(S) against the published optima, and the strategies' ratios.
    nq = args.queries if args.queries is not None else (4 if q else 20)
    t0 = time.time()
    tmp = tempfile.mkdtemp(prefix="sec9maze-")
    try:
        mp = os.path.join(tmp, "maze512-2-5.map")
        with gzip.open(os.path.join(MAPS, "maze512-2-5.map.gz"), "rb") as src, open(mp, "wb") as dst:
            shutil.copyfileobj(src, dst)
        shutil.copy(os.path.join(MAPS, "maze512-2-5.map.scen"), mp + ".scen")
        with open(os.path.join(MAPS, "maze512-2-5.euclid.csv")) as f:
            ref = list(csv.DictReader(f))
        strategies = [("bug2", "tactile"), ("bug2", "vision"), ("greedy", "vision")] + [(s, "vision") for s in sec9 if args.movingai_sec9 == "yes"]
        md.append(f"**MovingAI maze512-2-5** (512x512, corridors 2 wide; queries 0…{nq - 1} of its 200; "
                  "d(S) is mapless's exact optimum, against Anya's published length)")
        if sec9 and args.movingai_sec9 == "no":
            md.append(f" {', '.join(sec9)} not run here (`--movingai-sec9 no`).")
        md.append("")
        md.append("| query | \\|V\\| | d(S) | Anya | \\|d − Anya\\| | " + " | ".join(f"{s} ({sen})" for s, sen in strategies) + " |")
        md.append("|---|---|---|---|---|" + "---|" * len(strategies))
        worst = 0.0
        for i in range(nq):
            out = os.path.join(tmp, f"q{i}")
            subprocess.run([sys.executable, "-m", "mapless", "import", "movingai", mp, "--query", str(i), "-o", out],
                           check=True, capture_output=True)
            path = os.path.join(out, os.listdir(out)[0])
            with open(path) as f:
                scene_json = f.read()
            scene = json.loads(scene_json)
            opt = _core.optimum(scene_json)
            d = float(opt["optimum"])
            anya = float(ref[i]["anya_len"])
            worst = max(worst, abs(d - anya) / anya)
            cells = []
            for s, sen in strategies:
                r = pystrategy.run(scene_json, s, sen, "{}", 0, None, None, False)
                if r["reached"]:
                    cells.append(f"{r['walked'] / d:.2f}")
                else:
                    cells.append(f"— ({r['reason'].split(':')[0]})")
            md.append(f"| {i} | {vertex_count(scene)} | {d:.6f} | {anya:.6f} | {abs(d - anya):.1e} | " + " | ".join(cells) + " |")
        md.append("")
        md.append(f"Largest relative difference from Anya's optimum: {worst:.1e} ({time.time() - t0:.0f} s for {nq} queries).")
        md.append("")
        print(f"movingai: {time.time() - t0:.0f} s", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    argv = " ".join(sys.argv[1:])
    md.append(f"Whole run: {time.time() - t_all:.0f} s (`bench/experiments/sec9_maze.py{' ' + argv if argv else ''}`).")
    with open(os.path.join(FIG, "sec9-maze.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    if not q:  # the README embeds the full run's tables between its SEC9-MAZE markers
        sys.path.insert(0, HERE)
        from figures import splice

        readme = os.path.join(ROOT, "README.md")
        with open(readme) as f:
            text = f.read()
        with open(readme, "w") as f:
            f.write(splice(text, "SEC9-MAZE", "\n".join(md)))
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
