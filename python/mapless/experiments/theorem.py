"""The theorem's bound on a strategy's ratio, for drawing and fitting beside the data: every
theorem curve in mapless (growth fits, their plots, the report) comes from :func:`theorem_curve`.

- ``wall-sweep`` (Theorem 2.4, via Corollary 2.3) and ``point-to-point`` (Theorem 4.1): √n;
- ``room-find`` recursive (Theorem 3.1): 2^√(3 log n); non-recursive: √n;
- any other strategy (``bug2``, ``greedy``): no theorem, None.
"""

from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Sequence, Tuple

__all__ = ["theorem_curve"]


def theorem_curve(strategy: str, params: Optional[Dict[str, Any]], ns: Sequence[float]
                  ) -> Optional[Tuple[str, List[float]]]:
    """(name, the curve's value at each n) of the theorem's bound for ``strategy`` with
    ``params``, or None when no theorem bounds it."""
    params = params or {}
    sqrt = ("sqrt(n)", [math.sqrt(n) for n in ns])
    if strategy in ("wall-sweep", "point-to-point"):
        return sqrt
    if strategy == "room-find":
        if params.get("version", "recursive") == "nonrecursive":
            return sqrt
        return "2^sqrt(3 log n)", [2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0))) for n in ns]
    return None
