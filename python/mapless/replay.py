"""A run in time order: what the robot had walked and what it knew at each moment.

The robot walks at unit speed, so time is the distance walked. Step ``k`` of a run is the moment
the trace had ``k + 1`` points (``trace[0..k]``): the obstacles known then are those whose reveal
event has ``trace_index <= k`` (the core records a reveal when the trace had ``trace_index + 1``
points), the contacts made are those with ``contact_indices <= k``.

:class:`Timeline` is the one place that answers these questions; the animation
(:mod:`mapless.animate`), the HTML viewer (:mod:`mapless.viewer`) and ``RunResult``'s notebook
picture all read it.

>>> import mapless
>>> r = mapless.run({"format": "mapless/scene@1", "start": [0, 0],
...                  "target": {"kind": "point", "at": [10, 0]},
...                  "obstacles": [{"kind": "rect", "min": [4, -1], "max": [6, 2]}]}, "bug2")
>>> t = Timeline(r)
>>> t.known(0), t.known(t.steps - 1)
([], [0])
"""

from __future__ import annotations

import bisect
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

from .errors import MaplessError
from .result import RunResult
from .scene import Scene

__all__ = ["Timeline", "scene_of"]


def scene_of(run: RunResult, scene: Optional[Scene] = None) -> Scene:
    """The scene to draw ``run`` on: the adversary's committed scene when the run has one (its
    obstacle numbers are the ones ``reveals`` use), else ``scene``, else ``run.scene``."""
    final = run.get("final_scene")
    if final is not None:
        return Scene.from_dict(final)
    sc = scene if scene is not None else run.scene
    if sc is None:
        raise MaplessError("the run file names its scene but does not hold it: give the scene (--scene SCENE)",
                           kind="invalid")
    return sc


class Timeline:
    """Per-step state of a run: walked distance, known obstacles, contacts.

    ``steps`` is the number of trace points; step ``k`` ranges over ``0 .. steps - 1``.
    """

    def __init__(self, run: RunResult, scene: Optional[Scene] = None) -> None:
        self.run = run
        self.scene = scene_of(run, scene)
        self.trace: np.ndarray = run.trace
        n_ob = len(self.scene)
        seg = np.hypot(*np.diff(self.trace, axis=0).T) if len(self.trace) > 1 else np.zeros(0)
        #: cumulative distance walked at each trace point
        self.walked: np.ndarray = np.concatenate([[0.0], np.cumsum(seg)]) if len(self.trace) else np.zeros(0)
        #: obstacle -> the step at which it became known (first reveal)
        self.reveal_step: Dict[int, int] = {}
        for ev in run.reveals:
            ob, i = int(ev["obstacle"]), int(ev["trace_index"])
            if not 0 <= ob < n_ob:
                raise MaplessError(f"reveals: obstacle {ob} is not in the scene ({n_ob} obstacles); "
                                   "is this the run's scene?", kind="invalid", at="reveals")
            if ob not in self.reveal_step or i < self.reveal_step[ob]:
                self.reveal_step[ob] = i
        #: the step of each contact, in order (empty for run files written before contacts were located)
        self.contact_steps: List[int] = sorted(int(i) for i in (run.get("contact_indices") or []))

    @property
    def steps(self) -> int:
        return len(self.trace)

    def _clamp(self, k: int) -> int:
        if self.steps == 0:
            return 0
        return max(0, min(int(k), self.steps - 1))

    def known(self, k: int) -> List[int]:
        """The obstacles known at step ``k``, in index order."""
        k = self._clamp(k)
        return sorted(ob for ob, i in self.reveal_step.items() if i <= k)

    def contacts(self, k: int) -> List[int]:
        """The trace indices of the contacts made by step ``k``."""
        k = self._clamp(k)
        return self.contact_steps[: bisect.bisect_right(self.contact_steps, k)]

    def walked_at(self, k: int) -> float:
        return float(self.walked[self._clamp(k)]) if self.steps else 0.0

    def ratio_at(self, k: int) -> Optional[float]:
        """Distance walked by step ``k`` over d(S), or None without a positive optimum."""
        d = self.run.optimum
        return self.walked_at(k) / d if d else None

    def at_distance(self, s: float) -> Tuple[int, np.ndarray]:
        """Where the robot is after walking ``s``: the last trace index passed and the point
        (on the segment after it, interpolated)."""
        if self.steps == 0:
            return 0, np.zeros(2)
        k = int(np.searchsorted(self.walked, s, side="right")) - 1
        k = max(0, min(k, self.steps - 1))
        if k + 1 < self.steps and self.walked[k + 1] > self.walked[k]:
            f = (s - self.walked[k]) / (self.walked[k + 1] - self.walked[k])
            f = min(max(f, 0.0), 1.0)
            return k, self.trace[k] + f * (self.trace[k + 1] - self.trace[k])
        return k, self.trace[k].copy()

    def frame_steps(self, frames: int) -> List[Tuple[int, np.ndarray, float]]:
        """``frames`` moments evenly spaced in time (distance walked), the last at the end:
        (trace index passed, robot position, distance walked). At least one frame."""
        total = float(self.walked[-1]) if self.steps else 0.0
        frames = max(1, int(frames))
        out = []
        for f in range(frames):
            s = total * f / (frames - 1) if frames > 1 else total
            k, p = self.at_distance(s)
            out.append((k, p, s))
        return out

    def status(self, k: int) -> str:
        """One line: step, walked, ratio so far, obstacles known, contacts."""
        k = self._clamp(k)
        r = self.ratio_at(k)
        s = f"step {k}/{max(self.steps - 1, 0)}  walked {self.walked_at(k):.4g}"
        if r is not None:
            s += f"  ratio {r:.3g}"
        s += f"  known {len(self.known(k))}/{len(self.scene)}  contacts {len(self.contacts(k))}"
        return s

    def to_dict(self) -> Dict[str, Any]:
        """The JSON the viewer reads (trace, reveal steps, contact steps, totals)."""
        r = self.run
        return {
            "label": r.summary(),
            "strategy": r.strategy,
            "sensor": r.sensor,
            "seed": r.seed,
            "reached": r.reached,
            "reason": r.reason,
            "walked": r.walked,
            "optimum": r.optimum,
            "ratio": r.ratio,
            "trace": self.trace.tolist(),
            "reveals": sorted([i, ob] for ob, i in self.reveal_step.items()),
            "contacts": list(self.contact_steps),
        }
