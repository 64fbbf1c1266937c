"""Parameters checked against their declarations (``_core.strategies()`` and
``_core.families()``: name, type, default, range, choices), before anything runs: the bench's
specs, ``mapless experiment growth`` and the families all check through :func:`check_params`."""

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


def check_params(owner: str, declared: Sequence[Dict[str, Any]], given: Dict[str, Any]) -> Dict[str, Any]:
    """Check ``given`` against ``declared`` (dicts with name, type, default, min, max, choices)
    and return it with the defaults filled in. Raises :class:`ParamError`."""
    decl = {p["name"]: p for p in declared}
    for k, v in given.items():
        if k not in decl:
            known = list(decl)
            raise ParamError(owner, k, f"{owner} has no parameter {_j(k)} (known: {', '.join(known) or 'none'})", known)
        p = decl[k]
        t = p["type"]
        bad = None
        if t == "int" and (isinstance(v, bool) or not isinstance(v, int)):
            bad = "an integer"
        elif t == "float" and (isinstance(v, bool) or not isinstance(v, (int, float)) or v != v or v in (float("inf"), float("-inf"))):
            bad = "a number"
        elif t == "bool" and not isinstance(v, bool):
            bad = "true or false"
        elif t == "choice" and v not in (p.get("choices") or []):
            bad = f"one of {', '.join(p.get('choices') or [])}"
        if bad:
            raise ParamError(owner, k, f"expected {bad}, got {_j(v)}")
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            lo, hi = p.get("min"), p.get("max")
            if (lo is not None and v < lo) or (hi is not None and v > hi):
                raise ParamError(owner, k, f"{_j(v)} is out of range {_range(lo, hi)}")
    return {name: given.get(name, p["default"]) for name, p in decl.items()}
