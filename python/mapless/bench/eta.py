"""An honest time-left estimate for ``mapless bench``: it learns what each cell costs as it runs.

A spec's runs are ordered by scene, small n first, and a run's cost grows fast with n, so "runs
left / runs per second so far" is far too low for most of an experiment (it said 3 s left at 19 s
into a 42 s run). Instead:

- a *cell* is (family or scene file, strategy, sensor, parameters, n); its cost per run is the
  mean worker wall time of its finished runs;
- a cell not seen yet is predicted from the same (family, strategy, sensor, parameters) at the n
  already seen: a power law cost ~ n^b fitted on log-log axes (b clipped to [0, 3]; with one n
  seen, b = 1), else from every finished run scaled linearly in n;
- the work left (the sum of the predicted costs of the runs left) is divided by the measured
  parallelism, the workers' wall time finished per second elapsed.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from typing import Any, Dict, Iterable, List, Optional, Tuple

__all__ = ["EtaModel", "format_seconds"]

Cell = Tuple[Any, ...]


def _group(task: Dict[str, Any]) -> Cell:
    return (task.get("family") or task.get("scene"), json.dumps(task.get("family_params") or {}, sort_keys=True),
            task.get("strategy"), task.get("sensor"), json.dumps(task.get("params") or {}, sort_keys=True))


def _n(task: Dict[str, Any]) -> float:
    try:
        return max(float(task.get("n") or 1), 1.0)
    except (TypeError, ValueError):
        return 1.0


class EtaModel:
    """Feed it every finished run (:meth:`done`); ask :meth:`seconds_left`."""

    def __init__(self, tasks: Iterable[Dict[str, Any]]) -> None:
        self.left: Counter = Counter()
        for t in tasks:
            self.left[(_group(t), _n(t))] += 1
        self.cost: Dict[Cell, List[float]] = {}  # (group, n) -> [sum of seconds, runs]
        self.work_done = 0.0

    def done(self, task: Dict[str, Any], seconds: Optional[float]) -> None:
        key = (_group(task), _n(task))
        if self.left[key] > 0:
            self.left[key] -= 1
        s = float(seconds) if seconds is not None and math.isfinite(seconds) and seconds >= 0 else 0.0
        c = self.cost.setdefault(key, [0.0, 0])
        c[0] += s
        c[1] += 1
        self.work_done += s

    def predict(self, group: Cell, n: float) -> Optional[float]:
        """Predicted seconds for one run of ``group`` at ``n``, or None with nothing finished."""
        c = self.cost.get((group, n))
        if c and c[1]:
            return c[0] / c[1]
        seen = [(k[1], v[0] / v[1]) for k, v in self.cost.items() if k[0] == group and v[1]]
        if seen:
            return _power_law(seen, n)
        every = [(k[1], v[0] / v[1]) for k, v in self.cost.items() if v[1]]
        if not every:
            return None
        total_runs = sum(v[1] for v in self.cost.values())
        mean_cost = self.work_done / total_runs
        mean_n = sum(k[1] * v[1] for k, v in self.cost.items()) / total_runs
        return mean_cost * n / mean_n

    def work_left(self) -> Optional[float]:
        total = 0.0
        for (group, n), k in self.left.items():
            if k <= 0:
                continue
            p = self.predict(group, n)
            if p is None:
                return None
            total += k * p
        return total

    def seconds_left(self, elapsed: float) -> Optional[float]:
        """Wall seconds left, or None before anything finished."""
        w = self.work_left()
        if w is None or elapsed <= 0:
            return None
        if w == 0:
            return 0.0
        parallel = self.work_done / elapsed if self.work_done > 0 else 1.0
        return w / max(parallel, 1e-9)


def _power_law(seen: List[Tuple[float, float]], n: float) -> float:
    pts = [(math.log(x), math.log(max(c, 1e-9))) for x, c in seen]
    xs = {x for x, _ in pts}
    if len(xs) < 2:
        b = 1.0
        x0, y0 = pts[0]
    else:
        mx = sum(x for x, _ in pts) / len(pts)
        my = sum(y for _, y in pts) / len(pts)
        sxx = sum((x - mx) ** 2 for x, _ in pts)
        b = sum((x - mx) * (y - my) for x, y in pts) / sxx
        b = min(max(b, 0.0), 3.0)
        # anchor at the largest n seen: the nearest to what is left
        x0, y0 = max(pts)
    return math.exp(y0 + b * (math.log(n) - x0))


def format_seconds(s: Optional[float]) -> str:
    if s is None:
        return "-:--:--"
    s = int(round(s))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"
