"""Markdown tables for README from docs/figures/kserver-ratios.json and separation.json (the
numbers the bench scripts measured; nothing typed by hand).

    .venv/bin/python bench/kserver/tables.py
"""

import json
from pathlib import Path

FIG = Path(__file__).resolve().parents[2] / "docs" / "figures"


def kserver_table():
    rows = json.loads((FIG / "kserver-ratios.json").read_text())["rows"]
    ns = sorted({r["n"] for r in rows})
    show = [n for n in ns if n in (16, 64, 256, 1024, 4096, 16384)]
    print("| sequence | algorithm | " + " | ".join(f"n = {n}" for n in show) + " |")
    print("|---|---|" + "---:|" * len(show))
    for kind in ["uniform", "against-dc", "corridor"]:
        for alg in ["randomized", "deterministic"]:
            cells = []
            for n in show:
                r = next(x for x in rows if x["n"] == n and x["kind"] == kind and x["algorithm"] == alg)
                cells.append(f"{r['mean']:.2f} ± {r['se']:.2f}")
            print(f"| {kind} | {alg} | " + " | ".join(cells) + " |")


def separation_table():
    d = json.loads((FIG / "separation.json").read_text())
    rows, summ = d["rows"], d["summary"]
    ns = sorted({r["n"] for r in rows})
    print("| scenes | strategy | fitted exponent | " + " | ".join(f"n = {n}" for n in ns) + " |")
    print("|---|---|---:|" + "---:|" * len(ns))
    names = {"wall_sweep": "wall-sweep (vision)", "randomized": "randomized-wall (30 seeds)",
             "deterministic_mapping": "same mapping, double coverage"}
    for fam, s in summ.items():
        for key, label in names.items():
            e = s[key]["exponent"]
            vals = dict(zip(s[key]["ns"], s[key]["mean"]))
            print(f"| {fam} | {label} | {'' if e is None else f'{e:.3f}'} | "
                  + " | ".join(f"{vals[n]:.2f}" if n in vals else "" for n in ns) + " |")
        if fam == "py-wall":
            tr = {r["n"]: r["wall_sweep_tactile"] for r in rows if r["family"] == fam}
            print(f"| {fam} | wall-sweep (tactile, the adversary's own run) | | "
                  + " | ".join(f"{tr[n]:.2f}" if n in tr else "" for n in ns) + " |")
        print(f"<!-- {fam}: randomized-wall's mean below wall-sweep's at n = {s['randomized_wins_at']} -->")


if __name__ == "__main__":
    kserver_table()
    print()
    separation_table()
