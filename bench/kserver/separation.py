"""§8's separation, measured: randomized-wall (Theorem 8.1) head to head with wall-sweep (vision,
§2) on fixed column scenes, for n = 2^4 .. 2^MAX.

Scenes (all fixed before any randomized run: an oblivious choice, §8):
- py-wall: the scene adversary:py-wall committed against the deterministic sweep (wall-sweep,
  tactile) at n;
- column-walls: random column scenes, seeds 0..SCENES-1;
- column-sweep: the family built to be hard for randomized-wall, seeds 0..SCENES-1.
On each scene: d(S) exact (mapless.optimum); wall-sweep (vision) once (it is deterministic) in the
general world; randomized-wall over SEEDS seeds on the column-scene fast path (the same path as
the world's, bit for bit: crates/mapless-core/tests/randomized_wall.rs), and the same mapping with
the deterministic server (lazy double coverage) once. Results are cached per scene in
docs/figures/separation.json (rerun to extend the range); the plot is docs/figures/separation.png.

    nice .venv/bin/python bench/kserver/separation.py [--max-log 14] [--seeds 30] [--scenes 3]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from pathlib import Path

import mapless
from mapless import kserver

OUT = Path(__file__).resolve().parents[2] / "docs" / "figures"
CACHE = OUT / "separation.json"
FAMILIES = ["py-wall", "column-walls", "column-sweep"]


def scene_for(family: str, n: int, seed: int):
    """The scene, and (py-wall) the tactile sweep's walk on it: the run the adversary built it against."""
    if family == "py-wall":
        r = mapless.run_adversary("py-wall", n, "wall-sweep", sensor="tactile", optimum=False)
        return r.scene, r.walked
    return mapless.generate(family, n, seed=seed), None


def measure(family: str, n: int, seed: int, seeds: int) -> dict:
    t0 = time.time()
    sc, tactile = scene_for(family, n, seed)
    opt = mapless.optimum(sc)
    assert opt["optimum_kind"] == "exact", opt["optimum_kind"]
    d = opt["optimum"]
    t1 = time.time()
    ws = mapless.run(sc, "wall-sweep", sensor="vision", seed=0, optimum=False)
    t2 = time.time()
    rw = kserver.randomized_wall_fast(sc, list(range(seeds)))
    dc = kserver.randomized_wall_fast(sc, [0], server="deterministic")[0]
    t3 = time.time()
    assert ws.reached and all(r["reached"] for r in rw) and dc["reached"], (family, n, seed)
    walks = [r["walked"] for r in rw]
    return {
        "family": family, "n": n, "scene_seed": seed, "obstacles": len(sc.obstacles), "d": d,
        "wall_sweep": ws.walked / d,
        "wall_sweep_tactile": None if tactile is None else tactile / d,
        "randomized": statistics.fmean(walks) / d,
        "randomized_se": statistics.stdev(walks) / math.sqrt(len(walks)) / d,
        "randomized_max": max(walks) / d,
        "deterministic_mapping": dc["walked"] / d,
        "seeds": seeds, "doublings_mean": statistics.fmean(r["doublings"] for r in rw),
        "seconds": {"optimum": t1 - t0, "wall_sweep": t2 - t1, "randomized_fast": t3 - t2},
    }


def fit(ns, ys):
    xs = [math.log(n) for n in ns]
    ls = [math.log(y) for y in ys]
    mx, my = statistics.fmean(xs), statistics.fmean(ls)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ls)) / sxx if sxx > 0 else float("nan")


def summarize(rows):
    out = {}
    for fam in FAMILIES:
        ns = sorted({r["n"] for r in rows if r["family"] == fam})
        per = {}
        for key in ["wall_sweep", "randomized", "deterministic_mapping"]:
            means = [statistics.fmean(r[key] for r in rows if r["family"] == fam and r["n"] == n) for n in ns]
            per[key] = {"ns": ns, "mean": means, "exponent": fit(ns, means) if len(ns) > 2 else None}
        wins = [n for n, a, b in zip(ns, per["randomized"]["mean"], per["wall_sweep"]["mean"]) if a < b]
        per["randomized_wins_at"] = wins
        out[fam] = per
    return out


def plot(rows, summary, name="separation"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(FAMILIES), figsize=(5 * len(FAMILIES), 4.2), squeeze=False)
    axes = axes[0]
    for ax, fam in zip(axes, FAMILIES):
        s = summary[fam]
        ns = s["wall_sweep"]["ns"]
        if not ns:
            continue
        for key, label, style in [("wall_sweep", "wall-sweep (vision)", "s-"),
                                  ("randomized", "randomized-wall (mean over seeds)", "o-"),
                                  ("deterministic_mapping", "same mapping, double coverage", "^--")]:
            e = s[key]["exponent"]
            ax.plot(ns, s[key]["mean"], style, label=f"{label}" + (f"  n^{e:.2f}" if e is not None else ""))
        if fam == "py-wall":
            tr = sorted((r["n"], r["wall_sweep_tactile"]) for r in rows if r["family"] == fam)
            e = fit([t[0] for t in tr], [t[1] for t in tr]) if len(tr) > 2 else None
            ax.plot([t[0] for t in tr], [t[1] for t in tr], "x:", label="wall-sweep (tactile: the adversary's own run)"
                    + (f"  n^{e:.2f}" if e is not None else ""))
        ax.plot(ns, [math.sqrt(n) / math.sqrt(ns[0]) * s["wall_sweep"]["mean"][0] for n in ns], "k:", lw=1,
                label="√n (through the first wall-sweep point)")
        g0 = kserver.theorem_growth(ns[0])
        ax.plot(ns, [kserver.theorem_growth(n) / g0 * s["randomized"]["mean"][0] for n in ns], "k-.", lw=1,
                label="2^√(log n log log n) (through the first randomized point)")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("n (distance to the wall)")
        ax.set_ylabel("walked / d(S)")
        ax.set_title(fam)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / f"{name}.png", dpi=110)


def main() -> None:
    global CACHE, FAMILIES
    ap = argparse.ArgumentParser()
    ap.add_argument("--min-log", type=int, default=4)
    ap.add_argument("--max-log", type=int, default=14)
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--scenes", type=int, default=3)
    ap.add_argument("--per-octave", type=int, default=1, help="n values per octave (rounded to integers)")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--name", default="separation", help="docs/figures/NAME.json and NAME.png")
    a = ap.parse_args()
    CACHE = OUT / f"{a.name}.json"
    fams = a.families.split(",")
    FAMILIES = [f for f in FAMILIES if f in fams]
    OUT.mkdir(parents=True, exist_ok=True)
    rows = json.loads(CACHE.read_text())["rows"] if CACHE.exists() else []
    have = {(r["family"], r["n"], r["scene_seed"]) for r in rows if r["seeds"] >= a.seeds}
    ns = sorted({round(2 ** (k / a.per_octave)) for k in range(a.min_log * a.per_octave, a.max_log * a.per_octave + 1)})
    for n in ns:
        for fam in fams:
            for seed in range(1 if fam == "py-wall" else a.scenes):
                if (fam, n, seed) in have:
                    continue
                r = measure(fam, n, seed, a.seeds)
                rows = [x for x in rows if (x["family"], x["n"], x["scene_seed"]) != (fam, n, seed)] + [r]
                print(f"{fam:12s} n={n:6d} scene {seed}: d={r['d']:.1f} wall-sweep {r['wall_sweep']:.3f} "
                      f"randomized {r['randomized']:.3f}±{r['randomized_se']:.3f} dc-mapping {r['deterministic_mapping']:.3f} "
                      f"{r['seconds']}", flush=True)
                summary = summarize(rows)
                CACHE.write_text(json.dumps({"rows": rows, "summary": summary}, indent=1))
    summary = summarize(rows)
    CACHE.write_text(json.dumps({"rows": rows, "summary": summary}, indent=1))
    plot(rows, summary, a.name)
    for fam in FAMILIES:
        s = summary[fam]
        print(fam, {k: (round(v["exponent"], 3) if isinstance(v, dict) and v["exponent"] is not None else v) for k, v in s.items()})


if __name__ == "__main__":
    main()
