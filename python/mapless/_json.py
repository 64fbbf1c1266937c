"""JSON at the boundary, numpy included: numpy arrays and scalars are accepted wherever
coordinates or numbers are (scenes, parameters, run files) and written as JSON lists and numbers."""

from __future__ import annotations

import json
from typing import Any

__all__ = ["dumps", "plain"]


def plain(x: Any) -> Any:
    """``json.dumps``'s ``default``: numpy arrays as lists, numpy scalars as Python numbers."""
    try:
        import numpy as np
    except ImportError:  # pragma: no cover - numpy is a dependency
        np = None
    if np is not None:
        if isinstance(x, np.ndarray):
            return x.tolist()
        if isinstance(x, np.generic):
            return x.item()
    if isinstance(x, tuple):
        return list(x)
    raise TypeError(f"Object of type {type(x).__name__} is not JSON serializable")


def dumps(obj: Any, **kw: Any) -> str:
    """``json.dumps`` that takes numpy arrays and scalars."""
    return json.dumps(obj, default=plain, **kw)
