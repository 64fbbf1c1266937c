"""Parameters checked against their declarations (``_core.strategies()`` and
``_core.families()``: name, type, default, range, choices), before anything runs: the bench's
specs, ``mapless experiment growth`` and the families all check through :func:`check_params`,
which asks the core (``_core.check_params``, the rule every run applies) and only words the
answer."""

from __future__ import annotations

import json
from typing import Any, Dict, List, Optional, Sequence

__all__ = ["ParamError", "check_params"]


def _j(v: Any) -> str:
    try:
        return json.dumps(v)
    except (TypeError, ValueError):
        return repr(v)


class ParamError(ValueError):
    """A parameter that its declarations refuse. ``owner`` is who declares it ("strategy bug2",
    "family rects-wall"), ``key`` the parameter, ``why`` what is wrong with its value;
    ``known`` is set (the declared names) when the name itself is unknown."""

    def __init__(self, owner: str, key: str, why: str, known: Optional[List[str]] = None) -> None:
        self.owner, self.key, self.why, self.known = owner, key, why, known
        super().__init__(self.line())

    def line(self) -> str:
        """``strategy bug2: parameter turn: expected one of left, right, got "up"`` (the core's form)."""
        if self.known is not None:
            return f"{self.owner}: unknown parameter {_j(self.key)} (known: {', '.join(self.known) or 'none'})"
        return f"{self.owner}: parameter {self.key}: {self.why}"

    @property
    def message(self) -> str:
        """What a spec key says about it (the key is named by the caller)."""
        return self.why


def _range(lo: Optional[float], hi: Optional[float]) -> str:
    return f"[{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]"


def _finite_or_text(v: Any) -> Any:
    """JSON has no NaN or infinity: send those as text, which the core's number rule refuses."""
    if isinstance(v, float) and v != v or v in (float("inf"), float("-inf")):
        return repr(v)
    return v


def check_params(owner: str, declared: Sequence[Dict[str, Any]], given: Dict[str, Any]) -> Dict[str, Any]:
    """Check ``given`` against ``declared`` (dicts with name, type, default, min, max, choices)
    by the core's rule (``_core.check_params``: JSON numbers, an integer for an int, booleans,
    one of the choices, within the range; no numeric text) and return it with the defaults
    filled in. Raises :class:`ParamError`, worded for spec keys."""
    from .. import _core

    try:
        payload = json.dumps({k: _finite_or_text(v) for k, v in given.items()})
    except (TypeError, ValueError):
        payload = None
    if payload is None:
        # Not JSON at all (a Python object): the first such value is the problem.
        for k, v in given.items():
            try:
                json.dumps(v)
            except (TypeError, ValueError):
                raise ParamError(owner, k, f"expected a number, string or boolean, got {_j(v)}") from None
    r = _core.check_params(owner, json.dumps(list(declared), default=str), payload)
    if "params" in r:
        return {p["name"]: r["params"][p["name"]] for p in declared}
    pr = r["problem"]
    k = pr["key"]
    if pr["kind"] == "unknown":
        known = list(pr["known"])
        raise ParamError(owner, k, f"{owner} has no parameter {_j(k)} (known: {', '.join(known) or 'none'})", known)
    v = given[k]
    if pr["kind"] == "type":
        raise ParamError(owner, k, f"expected {pr['expected']}, got {_j(v)}")
    raise ParamError(owner, k, f"{_j(v)} is out of range {_range(pr['min'], pr['max'])}")
