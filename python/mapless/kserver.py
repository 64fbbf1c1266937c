"""The k-server problem of §8 and the appendix, usable without any robot.

k = n − 1 servers on the n points 0..n−1 of a line (unit spacing), seen as the position of the
*hole*. The core (``mapless_core::kserver``) holds the algorithms; this module is a thin front.

>>> from mapless import kserver
>>> req = kserver.requests("uniform", 64, 1000, seed=1)
>>> kserver.offline_cost(64, 32, req) == min(kserver.work_function(64, req, start=32))
True
>>> r = kserver.run("randomized", 64, 32, req, seed=0)   # {"online", "offline", "ratio", ...}
"""

from __future__ import annotations

import math
from typing import Any, Dict, List, Optional, Sequence

from . import _core

ALGORITHMS = ("randomized", "deterministic")
REQUEST_KINDS = ("uniform", "against-dc", "corridor")


def offline_cost(n: int, start: int, requests: Sequence[int]) -> int:
    """The exact offline optimum (the appendix's C(i) recurrence from a fixed start)."""
    return _core.kserver_offline(int(n), int(start), [int(r) for r in requests])


def work_function(n: int, requests: Sequence[int], start: Optional[int] = None) -> List[int]:
    """C(i) for every point after ``requests`` (Step 2's free start when ``start`` is None)."""
    return _core.kserver_work_function(int(n), [int(r) for r in requests], None if start is None else int(start))


def requests(kind: str, n: int, length: int, seed: int = 0, start: Optional[int] = None,
             width: Optional[int] = None) -> List[int]:
    """A request sequence: ``uniform``, ``against-dc`` (the hole of double coverage, every time)
    or ``corridor`` (``length`` columns of a free corridor of ``width`` points drifting by one
    point per column; the others requested in ascending order)."""
    return _core.kserver_requests(kind, int(n), int(length), int(seed), start, width)


def run(algorithm: str, n: int, start: int, requests: Sequence[int], seed: int = 0) -> Dict[str, Any]:
    """Run ``randomized`` (Randomized-Line, Theorem 10.1) or ``deterministic`` (lazy double
    coverage) from ``start``: ``{"algorithm", "online", "offline", "ratio"}``."""
    return _core.kserver_run(algorithm, int(n), int(start), [int(r) for r in requests], int(seed))


def interval_size(n: int) -> int:
    """Step 1's m = ⌈n / 2^√(log n log log n)⌉."""
    return _core.kserver_interval_size(int(n))


def theorem_growth(n: float) -> float:
    """2^√(log₂ n · log₂ log₂ n): Theorem 10.1's (and 8.1's) growth, up to the constant in the exponent."""
    lg = math.log2(max(n, 2.0))
    return 2.0 ** math.sqrt(lg * max(math.log2(lg), 0.0))


def randomized_wall_fast(scene: Any, seeds: Sequence[int], server: str = "randomized") -> List[Dict[str, Any]]:
    """``randomized-wall`` (§8) on the column-scene fast path, once per seed: the same strategy and
    path as ``mapless.run(scene, "randomized-wall", sensor="vision", seed=s)`` (held equal bit for
    bit in the core's tests), without the general world's look, for large n. No d(S)."""
    from .scene import Scene
    sc = scene if isinstance(scene, Scene) else Scene.from_dict(scene)
    return _core.randomized_wall_fast(sc.to_json(), [int(s) for s in seeds], server)
