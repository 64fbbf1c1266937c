"""Scene families for the runner: the core's seeded generators (``_core.families()``, each with
its declared parameters; ``_core.generate(family, n, seed, params_json)``) and the core's online
adversaries as ``adversary:NAME`` (``_core.adversary_infos()``, ``_core.run_adversary``).

Each family's name is the core's. The runner's own generators of earlier versions are gone; their
names give an error naming the core family that replaces them (:data:`RENAMED`). Each scene says
which of the paper's problems it poses (:func:`problem_of`: ``wall``, ``room`` or ``point``),
which picks the theorem's curve in the report.
"""

from __future__ import annotations

import json
from typing import Any, Dict, List, Optional

from .. import _core
from .params import ParamError, check_params

__all__ = ["Family", "FamilyError", "RENAMED", "families", "get", "problem_of"]

#: Old family names (the runner's built-in generators) -> the core family that replaces each.
RENAMED = {"wall-rects": "rects-wall", "room-rects": "rects-room", "random-rects": "rects-point"}


class FamilyError(ValueError):
    """A bad family name or parameter: ``key`` is the parameter (None: the name), ``message``
    what a spec key says about it, ``line`` the whole sentence (it names the family)."""

    def __init__(self, key: Optional[str], message: str, line: Optional[str] = None) -> None:
        super().__init__(message)
        self.key = key
        self.message = message
        self.line = line or message


def renamed(name: str) -> Optional[str]:
    """The message for an old family name (it names the new one), or None."""
    new = RENAMED.get(name)
    return None if new is None else f"family {json.dumps(name)} is now called {json.dumps(new)} (the core's generator)"


class Family:
    """``params``: the declared parameters (``_core.families()``'s dicts)."""

    def __init__(self, name: str, summary: str, params: List[Dict[str, Any]], source: str = "core",
                 sensors: Optional[List[str]] = None, problem: Optional[str] = None, dim: Optional[int] = None) -> None:
        self.name = name
        self._dim = dim
        self.summary = summary
        self.params = params
        self.source = source
        #: the sensors its scenes can be run with (None: any)
        self.sensors = sensors
        self._problem = problem

    @property
    def adversary(self) -> bool:
        """An online adversary: the scene is built during the run (``_core.run_adversary``), so
        there is nothing to generate beforehand; the stored scene is the committed one."""
        return self.source == "adversary"

    @property
    def problem(self) -> str:
        """The paper's problem its scenes pose (from its smallest scene)."""
        if self._problem is None:
            self._problem = problem_of(self.generate(16, 0, {}))
        return self._problem

    @property
    def dim(self) -> int:
        """2 or 3: the dimension of its scenes (a generator's from its smallest scene)."""
        if self._dim is None:
            try:
                self._dim = 2 if self.adversary else int(self.generate(16, 0, {}).get("dim", 2))
            except Exception:  # a family that needs parameters to generate: the 2-D default
                self._dim = 2
        return self._dim

    def check_params(self, given: Dict[str, Any]) -> Dict[str, Any]:
        """``given`` checked against the declarations, defaults filled in (FamilyError if bad)."""
        try:
            return check_params(f"family {self.name}", self.params, given)
        except ParamError as e:
            raise FamilyError(e.key, e.message, e.line()) from None

    def generate(self, n: float, seed: int, params: Dict[str, Any]) -> Dict[str, Any]:
        """A mapless/scene@1 dict (the core's normalised form)."""
        if self.adversary:
            raise FamilyError(None, f"{self.name} builds its scene while the robot moves: there is no scene before the run")
        self.check_params(params)
        return _core.generate(self.name, n, seed, json.dumps(params))


#: The paper's problem each adversary poses (for the report's theorem curve).
_ADVERSARY_PROBLEM = {"py-wall": "wall", "rings6": "room", "cuboid3": "wall"}

_CACHE: Optional[Dict[str, Family]] = None


def families() -> Dict[str, Family]:
    """Every family by name: the core's generators, then ``adversary:NAME`` for each of the
    core's online adversaries (``_core.adversary_infos()``), with the sensors and parameters it
    declares (py-wall: tactile only, no parameters)."""
    global _CACHE
    if _CACHE is None:
        out = {f["name"]: Family(f["name"], f.get("summary", ""), list(f.get("params") or []))
               for f in _core.families()}
        for a in _core.adversary_infos():
            key = f"adversary:{a['name']}"
            out[key] = Family(key, a.get("summary", ""), list(a.get("params") or []), source="adversary",
                              sensors=list(a["sensors"]), problem=_ADVERSARY_PROBLEM.get(a["name"], ""))
        for name in _core.adversaries3():  # §7's 3-D adversaries (the binding lists names only)
            key = f"adversary:{name}"
            out.setdefault(key, Family(key, "3-D online adversary (§7)", [], source="adversary",
                                       sensors=_sensors3(name), problem=_ADVERSARY_PROBLEM.get(name, ""), dim=3))
        _CACHE = out
    return _CACHE


def _sensors3(name: str) -> List[str]:
    """The sensors a 3-D adversary serves: the core refuses the others at once (cuboid3 refuses
    vision, see adversary3/cuboid3.rs), so each is tried on a tiny run (n = 2, spiral)."""
    out = []
    for sensor in ("vision", "tactile"):
        try:
            _core.run_adversary(name, 2.0, "spiral", sensor, "{}", 0, False, None, None)
            out.append(sensor)
        except Exception:
            pass
    return out


def get(name: str) -> Family:
    """The family called ``name``; FamilyError naming the known ones (or the new name) if none."""
    fams = families()
    if name in fams:
        return fams[name]
    raise FamilyError(None, renamed(name) or f"unknown scene family {json.dumps(name)} (known: {', '.join(fams)})")


def problem_of(scene: Dict[str, Any]) -> str:
    """``wall`` (a wall target), ``room`` (a point target inside bounds) or ``point``."""
    t = scene.get("target", {})
    if t.get("kind") == "wall":
        return "wall"
    return "room" if scene.get("bounds") else "point"
