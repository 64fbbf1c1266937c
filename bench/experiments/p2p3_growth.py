"""3-D point-to-point (§7.2, Theorem 7.4) against its O(n^{2/3}) bound on `cuboids-point`.

For n = 16 … 1024 and seeds 0 … S−1: one scene per (n, seed), its certified 3-D optimum bracket
lower ≤ d(S) ≤ upper (optimum3), and a run of `point-to-point` under each sensor. The ratio is
bracketed: R/upper ≤ R/d(S) ≤ R/lower. The fitted exponent is the least-squares slope of
log(R/lower) (the larger, conservative ratio) against log n, with a Student-t 95% interval;
Theorem 7.4's curve n^{2/3} is drawn through the first mean. Writes
docs/figures/growth3-point-to-point-cuboids-point.{json,png}.

    .venv/bin/python bench/experiments/p2p3_growth.py [--seeds 3] [--ns 16,32,...]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np
from scipy import stats

from mapless import _core

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "figures")


def fit(ns, rs):
    x, y = np.log(np.asarray(ns, float)), np.log(np.asarray(rs, float))
    res = stats.linregress(x, y)
    t = stats.t.ppf(0.975, len(x) - 2) if len(x) > 2 else float("nan")
    return res.slope, res.slope - t * res.stderr, res.slope + t * res.stderr


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--ns", default="16,32,64,128,256,512,1024")
    ap.add_argument("--family", default="cuboids-point")
    a = ap.parse_args()
    ns = [float(v) for v in a.ns.split(",")]
    rows = []
    t0 = time.time()
    for n in ns:
        for seed in range(a.seeds):
            sc = json.dumps(_core.generate(a.family, n, seed))
            opt = _core.optimum(sc)
            lo, hi = opt.get("optimum_lower", opt["optimum"]), opt.get("optimum_upper", opt["optimum"])
            for sensor in ("tactile", "vision"):
                r = _core.run(sc, "point-to-point", sensor, seed=seed, optimum=False)
                rec = (r.get("strategy_record") or {}).get("p2p3", {})
                rows.append({"n": n, "seed": seed, "sensor": sensor, "reached": r["reached"], "walked": r["walked"],
                             "lower": lo, "upper": hi, "ratio_lower": r["walked"] / hi, "ratio_upper": r["walked"] / lo,
                             "stage3": rec.get("stage3", 0.0), "obstacles": len(json.loads(sc)["obstacles"])})
            print(f"n={n:g} seed={seed}: d in [{lo:.3f}, {hi:.3f}], R/d <= "
                  f"{max(x['ratio_upper'] for x in rows[-2:]):.3f} ({time.time() - t0:.0f} s)", flush=True)
    summary = {}
    for sensor in ("tactile", "vision"):
        rr = [x for x in rows if x["sensor"] == sensor]
        assert all(x["reached"] for x in rr), "every run reaches"
        e, e_lo, e_hi = fit([x["n"] for x in rr], [x["ratio_upper"] for x in rr])
        means = [float(np.mean([x["ratio_upper"] for x in rr if x["n"] == n])) for n in ns]
        summary[sensor] = {"exponent": e, "ci95": [e_lo, e_hi], "mean_ratio_upper": means,
                           "max_ratio_upper": max(x["ratio_upper"] for x in rr)}
        print(f"{sensor}: fitted exponent of R/lower {e:.3f} [{e_lo:.3f}, {e_hi:.3f}] (theorem 2/3), "
              f"mean ratio at n={ns[-1]:g}: {means[-1]:.3f}")
    os.makedirs(OUT, exist_ok=True)
    base = os.path.join(OUT, f"growth3-point-to-point-{a.family}")
    with open(base + ".json", "w") as f:
        json.dump({"strategy": "point-to-point", "family": a.family, "dim": 3, "ns": ns, "seeds": a.seeds,
                   "command": "bench/experiments/p2p3_growth.py " + f"--seeds {a.seeds} --ns {a.ns}",
                   "summary": summary, "runs": rows, "seconds": time.time() - t0}, f, indent=1)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for sensor, mk in (("tactile", "o"), ("vision", "s")):
        rr = [x for x in rows if x["sensor"] == sensor]
        ax.errorbar([x["n"] * (1.04 if sensor == "vision" else 1.0) for x in rr], [x["ratio_upper"] for x in rr],
                    fmt=mk, ms=4, alpha=0.7, label=f"{sensor}: R/lower, exponent {summary[sensor]['exponent']:.3f}")
    m0 = summary["tactile"]["mean_ratio_upper"][0]
    xs = np.array(ns)
    ax.plot(xs, m0 * (xs / ns[0]) ** (2 / 3), "k--", lw=1, label="Theorem 7.4: n^(2/3) (through the first mean)")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("n = |s − t|"); ax.set_ylabel("R(S) / d(S) (upper end of the bracket)")
    ax.set_title(f"3-D point-to-point on {a.family}")
    ax.legend(fontsize=7); fig.tight_layout()
    fig.savefig(base + ".png", dpi=110)
    print("wrote", base + ".json", base + ".png")


if __name__ == "__main__":
    main()
