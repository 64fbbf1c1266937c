"""§9's plot (issue 14): measured mean ratio against |V| for cone-walk (Theorem 9.3: ≤ 50.4|V|),
rao-map (≤ 2|V|) and bug2, each with its fitted slope, from `sec9_evidence walk`'s JSON.

    .venv/bin/python bench/sec9/plot.py WALK.json OUT.png

Two fits per strategy, printed and in the legend: the linear slope a of ratio ≈ a·|V| (least
squares through the origin, the form of the paper's bounds) and the log-log exponent b of
ratio ∝ |V|^b (mapless.experiments.fit.fit_points, the project's one fitter).
"""
from __future__ import annotations

import json
import sys

from mapless.experiments.fit import fit_points


def linear_slope(xs, ys):
    return sum(x * y for x, y in zip(xs, ys)) / sum(x * x for x in xs)


def main(src: str, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = json.load(open(src))["rows"]
    v = [r["vertices"] for r in rows]
    series = [("cone-walk (mean over %d seeds)" % rows[0]["cone_walk"]["seeds"], "cone_walk_ratio", "C0", 50.4),
              ("rao-map", "rao_map_ratio", "C1", 2.0), ("bug2 (vision)", "bug2_ratio", "C2", None)]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    xs = sorted(set(v))
    for label, key, col, bound in series:
        ys = [r[key] for r in rows]
        a = linear_slope(v, ys)
        f = fit_points(v, ys)
        print(f"{label}: ratio ≈ {a:.4f}·|V| (least squares through 0); log-log exponent {f['slope']:.3f} "
              f"[{f['lo']:.3f}, {f['hi']:.3f}], max ratio {max(ys):.3f}, max ratio/|V| {max(y / x for x, y in zip(v, ys)):.4f}")
        ax.scatter(v, ys, s=14, color=col, label=f"{label}: fit {a:.3f}·|V|, exponent {f['slope']:.2f}")
        ax.plot(xs, [a * x for x in xs], color=col, lw=1)
        if bound is not None:
            ax.plot(xs, [bound * x for x in xs], color=col, ls="--", lw=1, label=f"bound {bound:g}·|V|")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("|V| (obstacle vertices)")
    ax.set_ylabel("walked / d(S)")
    ax.set_title("§9 on %s: measured ratio vs |V|" % rows[0]["scene"].rsplit("-n", 1)[0])
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"-> {out}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
