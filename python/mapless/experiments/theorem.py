"""The theorem's bound on a strategy's ratio, for drawing and fitting beside the data: every
theorem curve in mapless (growth fits, their plots, the report) comes from :func:`theorem_curve`,
which reads it from the core's strategy registry (``StrategyInfo::theorem``,
crates/mapless-core/src/strategies/mod.rs): √n for ``wall-sweep`` (Theorem 2.4) and
``point-to-point`` (Theorem 4.1), 2^√(3 log n) for recursive ``room-find`` (Theorem 3.1, √n
non-recursive), none for the baselines.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

__all__ = ["theorem_curve", "ROOM_FIND_C", "room_find_recurrence", "room_find_depth", "room_find_ratio_bound"]


def theorem_curve(strategy: str, params: Optional[Dict[str, Any]], ns: Sequence[float]
                  ) -> Optional[Tuple[str, List[float]]]:
    """(name, the curve's value at each n) of the theorem's bound for ``strategy`` with
    ``params``, or None when no theorem bounds it (ConfigError: unknown strategy, bad parameter)."""
    from .. import _core
    from ..pystrategy import is_ref

    if is_ref(strategy):  # a strategy written in Python states no theorem
        return None
    if strategy == "spiral":  # 3-D (§7.1, Theorems 7.2 and 7.3): the core's curves are the 2-D registry's
        return "n^(2/3)", [float(n) ** (2.0 / 3.0) for n in ns]
    return _core.theorem_curve(strategy, params, [float(n) for n in ns])


#: Theorem 3.1's constant: T(n) ≤ c·n·2^√(3 log n) with c = 16(2 + √2) (§3, after the recurrence)
ROOM_FIND_C = 16.0 * (2.0 + 2.0 ** 0.5)


def room_find_recurrence(n: float) -> float:
    """T(n) of Theorem 3.1's proof, evaluated exactly instead of bounded: the walk of recursive
    Oriented-Room-Find from a monotone path to t = (n, n), with the implementation's m
    (``room_find.rs`` ``m_of``: m = n / 2^√(3 log n)) and the paper's recurrence

        T(n) = 2⌈n/m⌉ · (T(m) + 8n)     for n > 8   (§3: 2n along the path, 3n round the last
                                                      obstacle, 3n for Steps 2 and 3)
        T(n) = n·(5 + 2n)               for n ≤ 8   (the base case's brute-force path: 2n along
                                                      the path, ≤ 2n per unit of progress over n
                                                      units, 3n round the last obstacle)

    The base case's cost is this module's choice (the paper says only "brute force"); the
    paper's closed form c·n·2^√(3 log n) bounds this T(n) for every n (tested). The ratio bound
    is T(n) / (√2·n): d(S) ≥ |s t| = √2·n from the room's corner to its centre.

    Why it matters (issue 17): T(n)/(n·2^√(3 log n)) is not constant on any range one can run.
    It is a step function of the recursion's depth (depth 1 for 8 < n < 232, 2 for 232 ≤ n <
    22188, 3 up to 6.8·10^6, 4 up to 6.4·10^9, ...), rising towards c. A strategy that follows the recurrence therefore
    rises faster than the curve 2^√(3 log n) on the measured range and still stays within its bound."""
    import math

    n = float(n)
    if n <= 8.0:
        return n * (5.0 + 2.0 * n)
    m = n / 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0)))
    return 2.0 * math.ceil(n / m) * (room_find_recurrence(m) + 8.0 * n)


def room_find_depth(n: float) -> int:
    """The depth of :func:`room_find_recurrence`'s recursion at n (0: the base case)."""
    import math

    d = 0
    n = float(n)
    while n > 8.0:
        n = n / 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0)))
        d += 1
    return d


def room_find_ratio_bound(n: float) -> float:
    """The ratio bound of recursive room-find at n from the exact recurrence: T(n) / (√2·n)."""
    return room_find_recurrence(n) / (2.0 ** 0.5 * float(n))
