"""The mapless exception hierarchy.

Every error the library raises on purpose derives from :class:`MaplessError`. The native core's
errors are mapped onto these classes in one place (``crates/mapless-py/src/errors.rs``); each
carries ``kind`` (the core's machine-readable kind: ``"parse"``, ``"invalid"``, ``"config"`` or
``"unsupported"``) and ``at`` (the JSON path of the offending field, such as
``"obstacles[3].vertices[1]"``, or ``None``). An overlap error also has ``obstacles``, the two
indices.
"""

from __future__ import annotations

from typing import Optional, Tuple

__all__ = ["MaplessError", "SceneError", "ConfigError", "UnsupportedError", "BudgetExhausted"]


class MaplessError(Exception):
    """Base class of every mapless error."""

    kind: str = "mapless"
    at: Optional[str] = None
    obstacles: Optional[Tuple[int, int]] = None

    def __init__(self, message: str = "", *, kind: Optional[str] = None, at: Optional[str] = None) -> None:
        super().__init__(message)
        if kind is not None:
            self.kind = kind
        if at is not None:
            self.at = at


class SceneError(MaplessError, ValueError):
    """A scene that is not JSON, is truncated, or breaks mapless/scene@1 (``kind`` is
    ``"parse"`` or ``"invalid"``); also a run file that is not mapless/run@1."""

    kind = "invalid"


class ConfigError(MaplessError, ValueError):
    """An unknown strategy, sensor or parameter, or a parameter value out of its range."""

    kind = "config"


class UnsupportedError(MaplessError):
    """A strategy or sensor that cannot run on this scene (e.g. a 3-D scene, a 2-D strategy)."""

    kind = "unsupported"


class BudgetExhausted(MaplessError):
    """Raised inside a Python strategy that keeps driving the robot after a motion answered
    ``budget`` (or that calls the robot more than ``10 * max_motions + 10**6`` times): it ends
    the strategy, and the run is recorded with ``reason = "budget: ..."``."""

    kind = "budget"
