"""The one fitter: least squares of log ratio on log n, with a Student-t confidence interval for
the slope (scipy's ``linregress`` and ``t.ppf``). ``mapless experiment growth``, ``compare`` and
``mapless report`` all fit through :func:`fit_points`."""

from __future__ import annotations

import math
from typing import Dict, List, Optional, Sequence, Tuple

__all__ = ["fit_points", "fit_loglog", "t_quantile", "local_exponents"]


def t_quantile(p: float, df: float) -> float:
    """The p-quantile of Student's t with ``df`` degrees of freedom (scipy.stats.t.ppf)."""
    if df <= 0:
        return float("inf")
    if not 0.0 < p < 1.0:
        raise ValueError("p must be in (0, 1)")
    from scipy.stats import t

    return float(t.ppf(p, df))


def fit_points(xs: Sequence[float], ys: Sequence[float], level: float = 0.95) -> Optional[Dict[str, float]]:
    """Least squares of ``log y`` on ``log x`` over the points with x > 0 and finite y > 0:
    ``{slope, intercept, lo, hi, r2, points}`` (``lo``/``hi``: the slope's confidence interval at
    ``level``; infinite with two points), or None with fewer than two distinct x."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys)
           if x > 0 and y is not None and y > 0 and math.isfinite(y)]
    m = len(pts)
    if m < 2 or len({x for x, _ in pts}) < 2:
        return None
    from scipy.stats import linregress

    lx = [x for x, _ in pts]
    ly = [y for _, y in pts]
    if len(set(ly)) < 2:  # a flat line: linregress leaves r undefined
        slope, icpt, r2, se = 0.0, ly[0], 1.0, 0.0
    else:
        res = linregress(lx, ly)
        slope, icpt, r2, se = float(res.slope), float(res.intercept), float(res.rvalue) ** 2, float(res.stderr)
    half = t_quantile(0.5 + level / 2.0, m - 2) * se if m > 2 else float("inf")
    return {"slope": slope, "intercept": icpt, "lo": slope - half, "hi": slope + half, "r2": r2, "points": m}


def fit_loglog(ns: Sequence[float], ratios: Sequence[Sequence[float]], level: float = 0.95
               ) -> Tuple[float, float, Tuple[float, float], float]:
    """:func:`fit_points` over every run: ``ratios[i]`` are the runs at ``ns[i]``. Returns
    (slope, intercept, (lo, hi), r²); ValueError with runs at fewer than two values of n."""
    xs = [n for n, rs in zip(ns, ratios) for _ in rs]
    ys = [r for rs in ratios for r in rs]
    f = fit_points(xs, ys, level)
    if f is None:
        raise ValueError("need runs at two or more values of n to fit an exponent")
    return f["slope"], f["intercept"], (f["lo"], f["hi"]), f["r2"]


def local_exponents(ns: Sequence[float], ratios: Sequence[Sequence[float]]) -> List[float]:
    """Slope of log(mean ratio) between consecutive n (NaN where a mean is missing)."""
    means = [sum(r) / len(r) if r else float("nan") for r in ratios]
    out = []
    for i in range(1, len(ns)):
        a, b = means[i - 1], means[i]
        out.append(math.log(b / a) / math.log(ns[i] / ns[i - 1]) if a > 0 and b > 0 else float("nan"))
    return out
