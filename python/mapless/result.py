"""Run results in the mapless/run@1 format (shared/scene-format.md)."""

from __future__ import annotations

import copy
import json
import math
import os
from typing import Any, Dict, List, Optional

import numpy as np

from ._json import dumps
from .errors import MaplessError
from .scene import PathLike, Scene

__all__ = ["RunResult", "RUN_FORMAT"]

RUN_FORMAT = "mapless/run@1"


class RunResult:
    """The outcome of one run: the robot's whole path and what stopped it.

    ``trace`` is an (N, 2) float64 array starting at the scene's start; ``walked`` is its
    Euclidean length. ``reveals`` lists when each obstacle became known to the strategy
    (``{"trace_index": i, "obstacle": k}``). ``optimum`` and ``ratio`` are ``None`` until an
    optimum is attached.
    """

    __slots__ = ("_d", "trace", "scene")

    def __init__(self, data: Dict[str, Any], scene: Optional[Scene] = None) -> None:
        d = dict(data)
        trace = np.asarray(d.pop("trace", []), dtype=np.float64)
        if trace.size == 0:
            trace = trace.reshape(0, 2)
        if trace.ndim != 2 or trace.shape[1] != 2:
            raise MaplessError(f"trace must be a list of [x, y] points, got shape {trace.shape}", kind="parse")
        self._d = d
        self.trace: np.ndarray = trace
        #: The Scene the run was made on, when known (a run file records only its name).
        self.scene = scene

    # -- fields -------------------------------------------------------------------------------
    @property
    def strategy(self) -> str:
        return str(self._d.get("strategy", ""))

    @property
    def sensor(self) -> str:
        return str(self._d.get("sensor", ""))

    @property
    def seed(self) -> int:
        return int(self._d.get("seed", 0))

    @property
    def scene_name(self) -> str:
        return str(self._d.get("scene", ""))

    @property
    def params(self) -> Dict[str, Any]:
        return copy.deepcopy(self._d.get("params", {}))

    @property
    def reached(self) -> bool:
        return bool(self._d.get("reached", False))

    @property
    def reason(self) -> str:
        return str(self._d.get("reason", ""))

    @property
    def walked(self) -> float:
        return float(self._d.get("walked", 0.0))

    @property
    def contacts(self) -> int:
        return int(self._d.get("contacts", 0))

    @property
    def motions(self) -> int:
        return int(self._d.get("motions", 0))

    @property
    def reveals(self) -> List[Dict[str, int]]:
        return copy.deepcopy(self._d.get("reveals", []))

    @property
    def optimum(self) -> Optional[float]:
        x = self._d.get("optimum")
        return None if x is None else float(x)

    @property
    def optimum_kind(self) -> Optional[str]:
        return self._d.get("optimum_kind")

    @property
    def ratio(self) -> Optional[float]:
        x = self._d.get("ratio")
        return None if x is None else float(x)

    def get(self, key: str, default: Any = None) -> Any:
        """Any other field of the run file (``budget``, ``assumptions_met``, ``spl``, ...)."""
        if key == "trace":
            return self.trace.tolist()
        return copy.deepcopy(self._d.get(key, default))

    def trace_length(self) -> float:
        """The Euclidean length of ``trace`` (equals ``walked`` up to rounding)."""
        if len(self.trace) < 2:
            return 0.0
        return float(np.sum(np.hypot(*np.diff(self.trace, axis=0).T)))

    # -- files --------------------------------------------------------------------------------
    def to_dict(self) -> Dict[str, Any]:
        """The mapless/run@1 dict, ``trace`` as a list of [x, y] (JSON-ready)."""
        d = copy.deepcopy(self._d)
        d["trace"] = self.trace.tolist()
        return d

    def to_json(self, indent: Optional[int] = None) -> str:
        return dumps(self.to_dict(), indent=indent)

    def save(self, path: PathLike) -> None:
        with open(os.fspath(path), "w", encoding="utf-8") as f:
            f.write(self.to_json())
            f.write("\n")

    @classmethod
    def from_dict(cls, data: Dict[str, Any], scene: Optional[Scene] = None) -> "RunResult":
        if not isinstance(data, dict):
            raise MaplessError(f"expected a JSON object, got {type(data).__name__}", kind="parse")
        fmt = data.get("format")
        if fmt != RUN_FORMAT:
            raise MaplessError(f'format: expected "{RUN_FORMAT}", got {json.dumps(fmt)}', kind="invalid", at="format")
        for key in ("reached", "walked", "trace"):
            if key not in data:
                raise MaplessError(f"{key}: missing", kind="invalid", at=key)
        if not (isinstance(data["walked"], (int, float)) and math.isfinite(data["walked"])):
            raise MaplessError("walked: expected a finite number", kind="invalid", at="walked")
        return cls(data, scene)

    @classmethod
    def load(cls, path: PathLike, scene: Optional[Scene] = None) -> "RunResult":
        """Read a mapless/run@1 file. OSError if unreadable, MaplessError if malformed."""
        p = os.fspath(path)
        with open(p, encoding="utf-8") as f:
            text = f.read()
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            err = MaplessError(f"not valid JSON ({e})", kind="parse")
            err.path = p  # type: ignore[attr-defined]
            raise err from None
        try:
            return cls.from_dict(data, scene)
        except MaplessError as e:
            e.path = p  # type: ignore[attr-defined]
            raise

    def outcome(self) -> str:
        """Outcome, walked, motions, contacts and (if known) the optimum and ratio, in one line."""
        out = "reached" if self.reached else self.reason
        m, c = self.motions, self.contacts
        s = f"{out}, walked {self.walked:.4g} in {m} motion{'s' if m != 1 else ''}, {c} contact{'s' if c != 1 else ''}"
        if self.optimum is not None:
            s += f", optimum {self.optimum:.4g}"
        elif self.optimum_kind == "unreachable":
            s += ", optimum: unreachable"
        if self.ratio is not None:
            s += f", ratio {self.ratio:.4g}"
        return s

    def summary(self, label: Optional[str] = None) -> str:
        """``LABEL STRATEGY/SENSOR seed K: OUTCOME`` (LABEL defaults to the scene's name)."""
        label = label if label is not None else (self.scene_name or "scene")
        return f"{label} {self.strategy}/{self.sensor} seed {self.seed}: {self.outcome()}"

    def _repr_html_(self) -> Optional[str]:
        """In a notebook: the run viewer (step slider, play, zoom; :mod:`mapless.viewer`), or
        None (the plain repr) when the run's scene is not known."""
        from .replay import scene_of
        from .viewer import notebook_html

        try:
            scene_of(self)
        except MaplessError:
            return None
        return notebook_html(self)

    def __repr__(self) -> str:
        try:
            return f"<RunResult {self.summary()}>"
        except Exception:
            return "<RunResult>"
