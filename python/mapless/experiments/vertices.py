"""Growth against |V|, the number of obstacle vertices: §9's figure of merit for non-convex scenes
and mazes, where no function of n bounds the ratio (``mapless experiment growth --by vertices``).

``by_vertices(entries, family, ns, seeds)`` runs each strategy on the same seeded scenes of the
family (for an adversary, one run per n, on the scene it commits), records each run's |V| (of
the scene d(S) is measured on: the committed one for an adversary) and its ratio R(S)/d(S), and
fits ``ratio = a + b·|V|`` by least squares per strategy. ``plot`` draws the runs, the fitted
lines and the paper's lines in |V| (:data:`VERTEX_BOUNDS`):

- ``9.1``: (|V| − 10)/6, Theorem 9.1's lower bound (every strategy, in expectation over maze7's
  random open passage; every deterministic one against ``adversary:maze7``);
- ``2V``: 2|V|, Rao et al.'s map builder (``rao-map``, §9);
- ``50.4V``: 50.4|V|, the 12-cone random walk in expectation (``cone-walk``, Theorem 9.3).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from .growth import Entry, Setup, _no_nan, parse_ns
from .runner import make_task, run_tasks

__all__ = ["VERTEX_BOUNDS", "STRATEGY_BOUNDS", "VertexGrowth", "by_vertices", "plot_vertices", "vertex_count"]

#: name -> (label, the line as a function of |V|, "lower" or "upper")
VERTEX_BOUNDS: Dict[str, Tuple[str, Callable[[float], float], str]] = {
    "9.1": ("(|V| − 10)/6 (Theorem 9.1, lower bound)", lambda v: (v - 10.0) / 6.0, "lower"),
    "2V": ("2|V| (Rao et al.'s map builder, §9)", lambda v: 2.0 * v, "upper"),
    "50.4V": ("50.4|V| (Theorem 9.3, cone-walk in expectation)", lambda v: 50.4 * v, "upper"),
}

#: The upper bound each §9 strategy states (drawn by default when it is run).
STRATEGY_BOUNDS = {"rao-map": "2V", "cone-walk": "50.4V"}


def vertex_count(scene: Dict[str, Any]) -> int:
    """|V| of a scene dict: 4 per rect, a polygon's vertices, 2 per segment (2-D scenes)."""
    total = 0
    for o in scene.get("obstacles", []):
        kind = o.get("kind")
        if kind == "rect":
            total += 4
        elif kind == "polygon":
            total += len(o.get("vertices", []))
        elif kind == "segment":
            total += 2
        elif kind == "box":
            total += 8
    return total


def _fit_line(xs: List[float], ys: List[float]) -> Tuple[float, float]:
    """Least squares ys ≈ a + b·xs: (a, b); NaN when the xs do not vary."""
    k = len(xs)
    if k < 2:
        return float("nan"), float("nan")
    mx, my = sum(xs) / k, sum(ys) / k
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return float("nan"), float("nan")
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return my - b * mx, b


@dataclass
class VertexGrowth(Setup):
    """Ratio against |V| of several strategies on the same scenes."""

    #: points[e]: (n, seed, |V|, ratio) of entry e's runs that reached
    points: List[List[Tuple[float, int, int, float]]]
    #: fits[e]: (a, b) of ratio ≈ a + b·|V|
    fits: List[Tuple[float, float]]
    failures: List[str] = field(default_factory=list)
    seconds: float = 0.0

    def by_v(self, e: int) -> List[Tuple[int, float, float, float, int]]:
        """Entry e per |V|: (|V|, mean, min, max ratio, runs)."""
        groups: Dict[int, List[float]] = {}
        for _, _, v, r in self.points[e]:
            groups.setdefault(v, []).append(r)
        return [(v, sum(rs) / len(rs), min(rs), max(rs), len(rs)) for v, rs in sorted(groups.items())]

    def summary(self) -> str:
        lines = []
        for e, entry in enumerate(self.entries):
            a, b = self.fits[e]
            lines.append(f"{entry.label} on {self.family} ({self.sensor}): ratio ≈ {a:.3f} + {b:.4f}·|V| "
                         f"over {len(self.points[e])} runs")
            lo = VERTEX_BOUNDS["9.1"][1]
            below = [(v, r) for _, _, v, r in self.points[e] if r < lo(v)]
            lines.append(f"  runs below (|V| − 10)/6: {len(below)}" + (f" (e.g. |V|={below[0][0]}: {below[0][1]:.3f})" if below else ""))
            for name in (STRATEGY_BOUNDS.get(entry.strategy),):
                if name:
                    up = VERTEX_BOUNDS[name][1]
                    over = [(v, r) for v, r, *_ in self.by_v(e) if r > up(v)]
                    lines.append(f"  mean ratios above {name}: {len(over)}")
        return "\n".join(lines)

    def to_dict(self) -> Dict[str, Any]:
        return _no_nan({
            **self.header("mapless/growth-vertices@1"),
            "points": [[{"n": n, "seed": s, "vertices": v, "ratio": r} for n, s, v, r in pts] for pts in self.points],
            "fits": [{"intercept": a, "slope": b} for a, b in self.fits],
            "by_vertices": [[{"vertices": v, "mean": m, "min": lo, "max": hi, "runs": k} for v, m, lo, hi, k in self.by_v(e)]
                            for e in range(len(self.entries))],
            "failures": self.failures,
            "seconds": self.seconds,
        })


def by_vertices(entries: Sequence[Entry], family: str, ns: Sequence[float], seeds: int = 5, sensor: str = "vision",
                family_params: Optional[Dict[str, Any]] = None, jobs: int = 1,
                budget: Optional[Dict[str, Any]] = None,
                progress: Optional[Callable[[int, int], None]] = None) -> VertexGrowth:
    """Run every entry on the same seeded scenes (adversary: one run per n) and collect (|V|,
    ratio) per run; runs that do not reach are listed in ``failures``."""
    if isinstance(ns, str):
        ns = parse_ns(ns)
    ns = [float(n) for n in ns]
    entries = list(entries)
    family_params = dict(family_params or {})
    k = 1 if family.startswith("adversary:") else int(seeds)
    t0 = time.time()
    tasks = [dict(make_task(e.strategy, dict(e.params), sensor, family=family, family_params=family_params, n=n,
                            seed=s, budget=budget or None, blobs=False), tag=(i, s, ei))
             for i, n in enumerate(ns) for s in range(k) for ei, e in enumerate(entries)]
    points: List[List[Tuple[float, int, int, float]]] = [[] for _ in entries]
    failures: List[str] = []
    done = 0
    for row in run_tasks(tasks, jobs=jobs, chunk=len(entries)):
        i, s, ei = row["tag"]
        done += 1
        if progress:
            progress(done, len(tasks))
        where = f"{entries[ei].label} on {family} n={ns[i]:g} seed={s}"
        if row["reason"].startswith("error:"):
            failures.append(f"{where}: {row.get('error', row['reason'])}")
        elif not row["reached"] or row["ratio"] is None:
            failures.append(f"{where} did not reach the target: {row['reason']}")
        else:
            points[ei].append((ns[i], s, int(row["vertices"]), float(row["ratio"])))
    for pts in points:
        pts.sort()
    fits = [_fit_line([float(v) for _, _, v, _ in pts], [r for *_, r in pts]) for pts in points]
    return VertexGrowth(family, sensor, ns, k, family_params, entries, points, fits, failures, time.time() - t0)


def default_bounds(entries: Sequence[Entry]) -> List[str]:
    """Theorem 9.1's line, and each §9 strategy's own upper bound."""
    out = ["9.1"]
    for e in entries:
        b = STRATEGY_BOUNDS.get(e.strategy)
        if b and b not in out:
            out.append(b)
    return out


def plot_vertices(g: VertexGrowth, path: Optional[str] = None, bounds: Optional[Sequence[str]] = None):
    """Ratio against |V|: each entry's runs, its mean per |V| and fitted line, and the paper's
    lines (``bounds``, names of :data:`VERTEX_BOUNDS`; default :func:`default_bounds`)."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    vs_all = [v for pts in g.points for _, _, v, _ in pts]
    if not vs_all:
        vs_all = [10, 20]
    lo, hi = min(vs_all), max(vs_all)
    xs = [lo + (hi - lo) * t / 50 for t in range(51)]
    ymax = max([r for pts in g.points for *_, r in pts] + [1.0])
    for e, entry in enumerate(g.entries):
        col = f"C{e}"
        pts = g.points[e]
        ax.scatter([v for _, _, v, _ in pts], [r for *_, r in pts], s=10, alpha=0.4, color=col)
        bv = g.by_v(e)
        ax.plot([b[0] for b in bv], [b[1] for b in bv], "o", ms=4, color=col)
        a, b = g.fits[e]
        if math.isfinite(b):
            ax.plot(xs, [a + b * x for x in xs], "-", color=col, label=f"{entry.label}: {a:.2f} + {b:.3f}·|V|")
        else:
            ax.plot([], [], "o", color=col, label=entry.label)
    for k, name in enumerate(bounds if bounds is not None else default_bounds(g.entries)):
        label, f, _ = VERTEX_BOUNDS[name]
        ys = [f(x) for x in xs]
        # An upper bound far above the data is drawn only where it fits the axes' range.
        keep = [(x, y) for x, y in zip(xs, ys) if y <= 1.5 * ymax] or list(zip(xs, ys))
        ax.plot([p[0] for p in keep], [p[1] for p in keep], "--", color="k", alpha=0.4 + 0.2 * (k % 3), label=label)
    ax.set_xlabel("|V| (obstacle vertices)")
    ax.set_ylabel("ratio R(S)/d(S)")
    ax.set_title(f"{g.family} ({g.sensor}), " + ("one run per n" if g.family.startswith("adversary:") else f"{g.seeds} seeds per n"))
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=7)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
        plt.close(fig)
    return fig
