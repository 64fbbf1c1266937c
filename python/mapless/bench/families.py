"""Scene families for the runner: a name, declared parameters, and a seeded generator.

The core's families (``mapless_core::gen``, bound as ``_core.families()`` and
``_core.generate(family, n, seed, params_json)``) are used when the binding has them. Until
then, and for any name the core does not define, the runner has its own built-in families:

- ``random-rects``: the core's ``random_rects`` (n rectangles on a jittered grid, point target
  beyond the far corner; ``coverage``).
- ``wall-rects``: the wall problem: start (0, 0), the wall x = n, columns of unit-wide
  axis-parallel rectangles (heights up to ``height``·√n) in 0 < x < n (``gap``, ``density``).
- ``room-rects``: the room problem: an n x n room, start at the corner (0, 0), target at the
  centre, random axis-parallel rectangles on a jittered grid (``cell``, ``coverage``).

Built-in scenes are a function of (n, seed, params) only (Python's ``random.Random(seed)``,
coordinates rounded to 1/64), so every worker regenerates the same scene. Each family also
says which of the paper's problems it poses (``wall``, ``room`` or ``point``), which picks the
theorem's curve in the report.
"""

from __future__ import annotations

import json
import math
import random
from typing import Any, Callable, Dict, List, Optional

from .. import _core

__all__ = ["Family", "FamilyError", "families", "get", "problem_of"]


class FamilyError(ValueError):
    def __init__(self, key: Optional[str], message: str) -> None:
        super().__init__(message)
        self.key = key
        self.message = message


class Family:
    """``params``: name -> (type, default, min, max, help)."""

    def __init__(self, name: str, summary: str, params: Dict[str, tuple], gen: Optional[Callable[[int, int, Dict[str, Any]], Dict[str, Any]]],
                 problem: str, source: str = "builtin", check: bool = True, sensors: Optional[List[str]] = None) -> None:
        self.name = name
        self.summary = summary
        self.params = params
        self._gen = gen
        self.problem = problem
        self.source = source
        self._check = check
        #: the sensors its scenes can be run with (None: any)
        self.sensors = sensors

    @property
    def adversary(self) -> bool:
        """An online adversary: the scene is built during the run (``_core.run_adversary``), so
        there is nothing to generate beforehand; the stored scene is the committed one."""
        return self.source == "adversary"

    def check_params(self, given: Dict[str, Any]) -> Dict[str, Any]:
        if not self._check:
            return dict(given)
        out = {}
        for k, v in given.items():
            if k not in self.params:
                raise FamilyError(k, f"family {self.name} has no parameter {json.dumps(k)} "
                                     f"(known: {', '.join(self.params) or 'none'})")
            typ, _default, lo, hi, _help = self.params[k]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or (typ == "int" and not isinstance(v, int)):
                raise FamilyError(k, f"expected {'an integer' if typ == 'int' else 'a number'}, got {json.dumps(v)}")
            if (lo is not None and v < lo) or (hi is not None and v > hi):
                raise FamilyError(k, f"{json.dumps(v)} is out of range [{lo:g}, {hi:g}]")
        for k, (typ, default, *_rest) in self.params.items():
            out[k] = given.get(k, default)
        return out

    def generate(self, n: int, seed: int, params: Dict[str, Any]) -> Dict[str, Any]:
        """A mapless/scene@1 dict (the core's normalised form)."""
        if self._gen is None:
            raise FamilyError(None, f"{self.name} builds its scene while the robot moves: there is no scene before the run")
        return self._gen(n, seed, self.check_params(params))

    def info(self) -> Dict[str, Any]:
        return {"name": self.name, "summary": self.summary, "problem": self.problem, "source": self.source,
                "params": {k: {"type": t, "default": d, "min": lo, "max": hi, "help": h}
                           for k, (t, d, lo, hi, h) in self.params.items()}}


def _r(v: float) -> float:
    return round(v * 64.0) / 64.0


def _finish(d: Dict[str, Any]) -> Dict[str, Any]:
    d.setdefault("format", "mapless/scene@1")
    return _core.load_scene(json.dumps(d))


def _random_rects(n: int, seed: int, p: Dict[str, Any]) -> Dict[str, Any]:
    return _core.random_rects(n, float(p["coverage"]), seed)


def _wall_rects(n: int, seed: int, p: Dict[str, Any]) -> Dict[str, Any]:
    rng = random.Random(seed * 1_000_003 + n)
    gap, hmax, density = float(p["gap"]), float(p["height"]) * math.sqrt(n), float(p["density"])
    half = max(2.0, n / 4.0)
    obstacles: List[Dict[str, Any]] = []
    x = gap
    while x + 1.0 < n - 0.5:
        y = -half + rng.uniform(0.0, 2.0)
        while y < half:
            h = rng.uniform(1.0, max(1.0, hmax))
            if rng.random() < density:
                x0 = _r(x + rng.uniform(0.0, 0.25))
                y0, y1 = _r(y), _r(min(y + h, half + hmax))
                if y1 > y0 and not (y0 <= 0.0 <= y1 and x0 < 1.0):
                    obstacles.append({"kind": "rect", "min": [x0, y0], "max": [_r(x0 + 1.0), y1]})
            y += h + rng.uniform(0.5, 2.0)
        x += gap
    return _finish({"name": f"wall-rects-{n}-{seed}", "start": [0, 0],
                    "target": {"kind": "wall", "point": [n, 0], "normal": [1, 0]}, "obstacles": obstacles})


def _room_rects(n: int, seed: int, p: Dict[str, Any]) -> Dict[str, Any]:
    rng = random.Random(seed * 1_000_003 + n + 7)
    cell, coverage = float(p["cell"]), float(p["coverage"])
    m = max(1, int(n // cell))
    c = n / m
    s = math.sqrt(min(max(coverage, 0.01), 0.6)) * c
    t = (n / 2.0, n / 2.0)
    obstacles: List[Dict[str, Any]] = []
    for i in range(m):
        for j in range(m):
            w = min(max(0.2 * c, s + rng.uniform(-0.6 * s, 0.6 * s)), 0.9 * c)
            h = min(max(0.2 * c, s * s / w * rng.uniform(0.5, 1.5)), 0.9 * c)
            x0 = _r(i * c + rng.uniform(0.05 * c, c - w - 0.05 * c))
            y0 = _r(j * c + rng.uniform(0.05 * c, c - h - 0.05 * c))
            x1, y1 = _r(x0 + w), _r(y0 + h)
            if x1 <= x0 or y1 <= y0:
                continue
            if x0 - 0.5 <= t[0] <= x1 + 0.5 and y0 - 0.5 <= t[1] <= y1 + 0.5:
                continue  # keep the target free
            if x0 < 1.0 and y0 < 1.0:
                continue  # and the start corner
            obstacles.append({"kind": "rect", "min": [x0, y0], "max": [x1, y1]})
    return _finish({"name": f"room-rects-{n}-{seed}", "start": [0, 0], "target": {"kind": "point", "at": list(t)},
                    "bounds": {"min": [0, 0], "max": [n, n]}, "obstacles": obstacles})


BUILTIN: Dict[str, Family] = {
    f.name: f
    for f in [
        Family("random-rects", "n random axis-parallel rectangles on a jittered grid, point target beyond the far corner",
               {"coverage": ("float", 0.25, 0.01, 0.6, "fraction of the square covered")}, _random_rects, "point"),
        Family("wall-rects", "the wall problem: wall x = n, columns of unit-wide rectangles between",
               {"gap": ("float", 3.0, 1.5, 1e6, "distance between columns"),
                "height": ("float", 1.0, 0.05, 1e3, "tallest obstacle, in units of sqrt(n)"),
                "density": ("float", 0.6, 0.0, 1.0, "chance that a slot of a column holds an obstacle")},
               _wall_rects, "wall"),
        Family("room-rects", "the room problem: n x n room, start at a corner, target at the centre",
               {"cell": ("float", 4.0, 1.0, 1e6, "grid cell side (one rectangle per cell)"),
                "coverage": ("float", 0.3, 0.01, 0.6, "fraction of the room covered")},
               _room_rects, "room"),
    ]
}


def _core_families() -> Dict[str, Family]:
    if not (hasattr(_core, "families") and hasattr(_core, "generate")):
        return {}
    out: Dict[str, Family] = {}
    for info in _core.families():  # type: ignore[attr-defined]
        name = info["name"] if isinstance(info, dict) else str(info)

        def gen(n: int, seed: int, params: Dict[str, Any], _name: str = name) -> Dict[str, Any]:
            return _core.generate(_name, n, seed, json.dumps(params))  # type: ignore[attr-defined]

        summary = info.get("summary", "") if isinstance(info, dict) else ""
        problem = info.get("problem") if isinstance(info, dict) else None
        out[name] = Family(name, summary, {}, gen, problem or "", source="core", check=False)
    return out


#: The paper's problem each adversary poses (for the report's theorem curve).
_ADVERSARY_PROBLEM = {"py-wall": "wall"}


def _adversary_families() -> Dict[str, Family]:
    """``adversary:NAME`` for each of the core's online adversaries, with the sensors the core
    says each accepts (py-wall: tactile only)."""
    if not all(hasattr(_core, f) for f in ("adversaries", "run_adversary", "adversary_sensors")):
        return {}
    out: Dict[str, Family] = {}
    for name in _core.adversaries():  # type: ignore[attr-defined]
        sensors = list(_core.adversary_sensors(name))  # type: ignore[attr-defined]
        key = f"adversary:{name}"
        out[key] = Family(key, f"online adversary {name}: places obstacles as the robot moves", {}, None,
                          _ADVERSARY_PROBLEM.get(name, ""), source="adversary", sensors=sensors)
    return out


_CACHE: Optional[Dict[str, Family]] = None


def families() -> Dict[str, Family]:
    """Every available family by name: the core's, then the built-in ones it does not define."""
    global _CACHE
    if _CACHE is None:
        out = _core_families()
        for k, f in BUILTIN.items():
            out.setdefault(k, f)
        for k, f in _adversary_families().items():
            out.setdefault(k, f)
        _CACHE = out
    return _CACHE


def get(name: str) -> Family:
    return families()[name]


def problem_of(scene: Dict[str, Any]) -> str:
    """``wall`` (a wall target), ``room`` (a point target inside bounds) or ``point``."""
    t = scene.get("target", {})
    if t.get("kind") == "wall":
        return "wall"
    return "room" if scene.get("bounds") else "point"
