"""The theorem's bound on a strategy's ratio, for drawing and fitting beside the data: every
theorem curve in mapless (growth fits, their plots, the report) comes from :func:`theorem_curve`,
which reads it from the core's strategy registry (``StrategyInfo::theorem``,
crates/mapless-core/src/strategies/mod.rs): √n for ``wall-sweep`` (Theorem 2.4) and
``point-to-point`` (Theorem 4.1), 2^√(3 log n) for recursive ``room-find`` (Theorem 3.1, √n
non-recursive), none for the baselines.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

__all__ = ["theorem_curve"]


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
