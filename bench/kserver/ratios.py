"""Measured competitive ratios of Randomized-Line (Theorem 10.1) and lazy double coverage
against the exact offline optimum (the appendix's C(i) recurrence), k = n − 1 servers on n points.

For each n = 2^4 .. 2^MAX and each sequence kind, SEEDS seeds; each seed draws its own sequence
(uniform: its own requests; against-dc: one fixed sequence, the hole of double coverage every time,
so the seeds vary only Randomized-Line's coins; corridor: its own start) and runs both algorithms
from the centre. Writes docs/figures/kserver-ratios.{json,png}.

    nice .venv/bin/python bench/kserver/ratios.py [--max-log 14] [--seeds 50]
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from pathlib import Path

from mapless import kserver

OUT = Path(__file__).resolve().parents[2] / "docs" / "figures"


def sequence(kind: str, n: int, seed: int) -> list:
    if kind == "uniform":
        return kserver.requests("uniform", n, 32 * n, seed=seed)
    if kind == "against-dc":
        return kserver.requests("against-dc", n, 32 * n, start=n // 2)
    if kind == "corridor":
        w = max(2, kserver.interval_size(n))
        import random
        start = random.Random(seed).randrange(0, n - w)
        return kserver.requests("corridor", n, 32, start=start, width=w)
    raise ValueError(kind)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--max-log", type=int, default=14)
    ap.add_argument("--seeds", type=int, default=50)
    a = ap.parse_args()
    kinds = ["uniform", "against-dc", "corridor"]
    rows = []
    t0 = time.time()
    for lg in range(4, a.max_log + 1):
        n = 2 ** lg
        for kind in kinds:
            fixed = sequence(kind, n, 0) if kind == "against-dc" else None
            for alg in ["randomized", "deterministic"]:
                ratios = []
                for seed in range(a.seeds):
                    req = fixed if fixed is not None else sequence(kind, n, seed)
                    r = kserver.run(alg, n, n // 2, req, seed=seed)
                    ratios.append(r["ratio"])
                    if alg == "deterministic" and fixed is not None:
                        ratios = ratios * a.seeds  # deterministic on a fixed sequence: one run
                        break
                mean = statistics.fmean(ratios)
                se = statistics.stdev(ratios) / math.sqrt(len(ratios)) if len(ratios) > 1 else 0.0
                rows.append({"n": n, "kind": kind, "algorithm": alg, "mean": mean, "se": se,
                             "max": max(ratios), "seeds": a.seeds, "requests": len(req)})
                print(f"n={n:6d} {kind:11s} {alg:13s} mean {mean:8.3f} ± {se:6.3f}  max {max(ratios):8.3f}  "
                      f"({len(req)} requests; {time.time() - t0:.0f}s)", flush=True)
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "kserver-ratios.json").write_text(json.dumps({"rows": rows, "seconds": time.time() - t0}, indent=1))
    plot(rows)


def plot(rows) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    kinds = sorted({r["kind"] for r in rows}, key=["uniform", "against-dc", "corridor"].index)
    fig, axes = plt.subplots(1, len(kinds), figsize=(5 * len(kinds), 4), sharey=False)
    for ax, kind in zip(axes, kinds):
        for alg, style in [("randomized", "o-"), ("deterministic", "s--")]:
            rs = [r for r in rows if r["kind"] == kind and r["algorithm"] == alg]
            ax.errorbar([r["n"] for r in rs], [r["mean"] for r in rs], yerr=[r["se"] for r in rs], fmt=style,
                        label=f"{alg} (mean of {rs[0]['seeds']} seeds)", capsize=2)
        ns = sorted({r["n"] for r in rows})
        ax.plot(ns, [kserver.theorem_growth(n) for n in ns], "k:", label="2^√(log n log log n)")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("n (points; k = n − 1 servers)")
        ax.set_ylabel("online / offline (exact)")
        ax.set_title(kind)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / "kserver-ratios.png", dpi=110)


if __name__ == "__main__":
    main()
