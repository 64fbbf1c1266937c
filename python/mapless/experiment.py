"""Growth experiments: how a strategy's ratio R(S)/d(S) grows with n (the paper's figure of merit,
§1.1: ρ(R, n) = sup R(S)/d(S) over scenes with |s − t| = n).

``growth(strategy, family, ns, seeds)`` runs the strategy on ``seeds`` seeded scenes of the family
for each n, fits ``log ratio = a + b·log n`` by least squares over every run, and returns a
:class:`Fit` with the exponent b, its confidence interval, the local exponents between
consecutive n, and the theorem's curve for comparison:

- ``wall-sweep`` (Corollary 2.3) and ``point-to-point`` (Theorem 4.1): O(√n), exponent 1/2;
- ``room-find`` recursive (Theorem 3.1): O(2^√(3 log n)), whose local exponent √3/(2√log n)·…
  falls towards 0 as n grows; non-recursive: O(√n);
- ``bug2`` and ``greedy``: no theorem (the curve is omitted).

``plot(fit)`` draws the runs, the fitted line and the theorem's curve on log-log axes (matplotlib
is imported only there).

Families: the seeded generators of ``mapless_core::gen`` (``rects-wall``, ``rects-room``,
``rects-point``, ``bricks``, ``staircase``, ``lopsided``, ``long-thin``) and the online adversary
``adversary:py-wall`` (tactile only). Scenes come from the native module: the default runner calls
``_core.generate(family, n, seed, params_json)`` and ``_core.run_adversary(name, n, strategy,
sensor, params_json, seed)`` when the binding provides them (they wrap
``mapless_core::gen::generate`` and ``mapless_core::adversary::run``); any other runner can be
passed as ``runner=``.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

__all__ = ["Fit", "growth", "fit_loglog", "theorem_curve", "parse_ns", "plot", "t_quantile", "Entry", "Comparison", "compare", "plot_comparison"]

#: ``runner(strategy, family, n, seed, sensor, params, family_params) -> (walked, optimum)``
Runner = Callable[[str, str, float, int, str, Dict[str, Any], Dict[str, Any]], Tuple[float, float]]


@dataclass
class Fit:
    """The fitted growth of ratio against n."""

    strategy: str
    family: str
    sensor: str
    ns: List[float]
    #: ratios[i] are the runs at ns[i]
    ratios: List[List[float]]
    exponent: float
    intercept: float
    #: confidence interval of the exponent at ``level``
    ci: Tuple[float, float]
    level: float
    r2: float
    #: slope of log(mean ratio) between consecutive n
    local_exponents: List[float] = field(default_factory=list)
    #: the theorem's curve, e.g. "sqrt(n)" or "2^sqrt(3 log n)", or None
    theorem: Optional[str] = None
    #: the exponent the theorem predicts on this range (slope of its curve fitted the same way)
    theorem_exponent: Optional[float] = None
    #: runs that did not reach the target (left out of the fit), with the reason
    failures: List[str] = field(default_factory=list)
    #: the strategy's parameters (they pick the theorem's curve: room-find's version)
    params: Dict[str, Any] = field(default_factory=dict)
    #: the strategy's registered name (``strategy`` may be a label with parameters)
    name: str = ""

    def summary(self) -> str:
        lo, hi = self.ci
        s = (
            f"{self.strategy} on {self.family} ({self.sensor}): ratio ~ n^{self.exponent:.3f} "
            f"[{lo:.3f}, {hi:.3f}] at {self.level:.0%}, R²={self.r2:.3f}, n={self.ns[0]:g}..{self.ns[-1]:g}"
        )
        if self.theorem:
            s += f"; theorem {self.theorem}: exponent {self.theorem_exponent:.3f} on this range"
        return s

    def to_dict(self) -> Dict[str, Any]:
        return _no_nan({
            "strategy": self.strategy,
            "family": self.family,
            "sensor": self.sensor,
            "ns": self.ns,
            "ratios": self.ratios,
            "exponent": self.exponent,
            "intercept": self.intercept,
            "ci": list(self.ci),
            "level": self.level,
            "r2": self.r2,
            "local_exponents": self.local_exponents,
            "theorem": self.theorem,
            "theorem_exponent": self.theorem_exponent,
            "windows": self.windows(),
            "failures": self.failures,
            "params": self.params,
        })

    def windows(self, parts: int = 3) -> List[Dict[str, Any]]:
        """The exponent fitted separately on ``parts`` consecutive ranges of n (sharing their end
        points), with its confidence interval and the theorem's exponent on the same range: how
        the growth rate changes with n (Theorem 3.1's 2^√(3 log n) has a falling exponent)."""
        k = len(self.ns)
        if k < 3 or parts < 1:
            return []
        parts = min(parts, k - 1)
        cuts = [round(i * (k - 1) / parts) for i in range(parts + 1)]
        _, f = theorem_curve(self.name or self.strategy, self.params)
        out = []
        for a, b in zip(cuts, cuts[1:]):
            ns, rs = self.ns[a:b + 1], self.ratios[a:b + 1]
            try:
                slope, _, ci, _ = fit_loglog(ns, rs, self.level)
            except ValueError:
                continue
            th = fit_loglog(ns, [[f(n)] for n in ns], self.level)[0] if f is not None else None
            out.append({"n_lo": ns[0], "n_hi": ns[-1], "exponent": slope, "ci": list(ci), "theorem_exponent": th})
        return out

    def __repr__(self) -> str:
        return f"<Fit {self.strategy}/{self.family} exponent={self.exponent:.3f}>"


def parse_ns(spec: str, per_octave: int = 1) -> List[float]:
    """``"16..65536"`` → 16, 32, …, 65536 (``per_octave`` points per doubling); ``"16,100,1000"``
    → those values."""
    spec = spec.strip()
    if ".." in spec:
        a, b = spec.split("..", 1)
        lo, hi = float(a), float(b)
        if not (lo > 0 and hi >= lo):
            raise ValueError(f"bad n range {spec!r}")
        k = max(1, int(per_octave))
        out = []
        i = 0
        while True:
            v = lo * 2.0 ** (i / k)
            if v > hi * (1 + 1e-12):
                break
            out.append(round(v, 6))
            i += 1
        return out
    return [float(x) for x in spec.split(",") if x.strip()]


def t_quantile(p: float, df: int) -> float:
    """Quantile of Student's t (Hill's 1970 approximation, Algorithm 396; exact enough for a
    confidence interval, no scipy needed)."""
    if df <= 0:
        return float("inf")
    if not 0.0 < p < 1.0:
        raise ValueError("p must be in (0, 1)")
    if p < 0.5:
        return -t_quantile(1.0 - p, df)
    # Two-sided tail probability.
    q = 2.0 * (1.0 - p)
    n = float(df)
    if df == 1:
        return math.tan(math.pi * (0.5 - q / 2.0))
    if df == 2:
        return math.sqrt(2.0 / (q * (2.0 - q)) - 2.0)
    a = 1.0 / (n - 0.5)
    b = 48.0 / (a * a)
    c = ((20700.0 * a / b - 98.0) * a - 16.0) * a + 96.36
    d = ((94.5 / (b + c) - 3.0) / b + 1.0) * math.sqrt(a * math.pi / 2.0) * n
    x = d * q
    y = x ** (2.0 / n)
    if y > 0.05 + a:
        z = _norm_quantile(0.5 * q)
        y = z * z
        if n < 5:
            c += 0.3 * (n - 4.5) * (z + 0.6)
        c = (((0.05 * d * z - 5.0) * z - 7.0) * z - 2.0) * z + b + c
        y = (((((0.4 * y + 6.3) * y + 36.0) * y + 94.5) / c - y - 3.0) / b + 1.0) * z
        y = a * y * y
        y = math.expm1(y)
    else:
        y = ((1.0 / (((n + 6.0) / (n * y) - 0.089 * d - 0.822) * (n + 2.0) * 3.0) + 0.5 / (n + 4.0)) * y - 1.0) * (
            n + 1.0
        ) / (n + 2.0) + 1.0 / y
    return math.sqrt(n * y)


def _norm_quantile(p: float) -> float:
    """Upper-tail standard normal quantile: z with P(Z > z) = p (Acklam's rational approximation)."""
    pp = 1.0 - p
    a = [-3.969683028665376e01, 2.209460984245205e02, -2.759285104469687e02, 1.383577518672690e02,
         -3.066479806614716e01, 2.506628277459239e00]
    b = [-5.447609879822406e01, 1.615858368580409e02, -1.556989798598866e02, 6.680131188771972e01,
         -1.328068155288572e01]
    c = [-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e00, -2.549732539343734e00,
         4.374664141464968e00, 2.938163982698783e00]
    d = [7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e00, 3.754408661907416e00]
    lo, hi = 0.02425, 1 - 0.02425
    if pp < lo:
        q = math.sqrt(-2 * math.log(pp))
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / (
            (((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1)
    if pp > hi:
        q = math.sqrt(-2 * math.log(1 - pp))
        return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / (
            (((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1)
    q = pp - 0.5
    r = q * q
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q / (
        ((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1)


def fit_loglog(ns: Sequence[float], ratios: Sequence[Sequence[float]], level: float = 0.95):
    """Least squares of log ratio on log n over every run. Returns (slope, intercept, (lo, hi), r²)
    with a Student-t confidence interval for the slope."""
    xs: List[float] = []
    ys: List[float] = []
    for n, rs in zip(ns, ratios):
        for r in rs:
            if r > 0 and math.isfinite(r):
                xs.append(math.log(n))
                ys.append(math.log(r))
    m = len(xs)
    if m < 2 or len(set(xs)) < 2:
        raise ValueError("need runs at two or more values of n to fit an exponent")
    mx = sum(xs) / m
    my = sum(ys) / m
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    slope = sxy / sxx
    icpt = my - slope * mx
    res = [y - (icpt + slope * x) for x, y in zip(xs, ys)]
    sse = sum(e * e for e in res)
    syy = sum((y - my) ** 2 for y in ys)
    r2 = 1.0 - sse / syy if syy > 0 else 1.0
    if m > 2:
        se = math.sqrt(sse / (m - 2) / sxx)
        t = t_quantile(0.5 + level / 2.0, m - 2)
        ci = (slope - t * se, slope + t * se)
    else:
        ci = (float("-inf"), float("inf"))
    return slope, icpt, ci, r2


def theorem_curve(strategy: str, params: Optional[Dict[str, Any]] = None):
    """(name, f) of the theorem's bound on the ratio for the strategy, or (None, None)."""
    params = params or {}
    if strategy in ("wall-sweep", "point-to-point"):
        return "sqrt(n)", lambda n: math.sqrt(n)
    if strategy == "room-find":
        if params.get("version", "recursive") == "nonrecursive":
            return "sqrt(n)", lambda n: math.sqrt(n)
        return "2^sqrt(3 log n)", lambda n: 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0)))
    return None, None


def _core_runner(strategy, family, n, seed, sensor, params, family_params, budget=None):
    from . import _core, pystrategy

    budget = budget or {}
    md, mm = budget.get("max_distance"), budget.get("max_motions")

    if family.startswith("adversary:"):
        fn = getattr(_core, "run_adversary", None)
        if fn is None:
            raise NotImplementedError(
                "the native module has no run_adversary(name, n, strategy, sensor, params_json, seed); "
                "it should wrap mapless_core::adversary::run and attach d(S) of the final scene"
            )
        res = pystrategy.run_adversary(family, float(n), strategy, sensor, json.dumps(params), int(seed), True, md, mm)
    else:
        gen = getattr(_core, "generate", None)
        if gen is None:
            raise NotImplementedError(
                "the native module has no generate(family, n, seed, params_json); it should wrap "
                "mapless_core::gen::generate (or pass runner= to growth)"
            )
        scene = gen(family, float(n), int(seed), json.dumps(family_params))
        res = pystrategy.run(json.dumps(scene), strategy, sensor, json.dumps(params), int(seed), md, mm, True)
    if not res.get("reached"):
        raise RuntimeError(f"{strategy} did not reach the target on {family} n={n} seed={seed}: {res.get('reason')}")
    return float(res["walked"]), float(res["optimum"])


def growth(
    strategy: str,
    family: str,
    ns: Sequence[float],
    seeds: int = 5,
    sensor: str = "tactile",
    params: Optional[Dict[str, Any]] = None,
    family_params: Optional[Dict[str, Any]] = None,
    level: float = 0.95,
    runner: Optional[Runner] = None,
    budget: Optional[Dict[str, Any]] = None,
) -> Fit:
    """Fit the exponent of ratio = R(S)/d(S) against n on log-log axes.

    ``ns`` may be a list or a spec like ``"16..65536"``. For an adversary family (deterministic
    for a deterministic strategy) one run per n is made whatever ``seeds`` says.
    """
    if isinstance(ns, str):
        ns = parse_ns(ns)
    ns = [float(n) for n in ns]
    params = dict(params or {})
    family_params = dict(family_params or {})
    if runner is None:
        import functools

        runner = functools.partial(_core_runner, budget=budget)
    k = 1 if family.startswith("adversary:") else max(1, int(seeds))
    ratios: List[List[float]] = []
    failures: List[str] = []
    for n in ns:
        rs = []
        for seed in range(k):
            try:
                walked, d = runner(strategy, family, n, seed, sensor, params, family_params)
            except NotImplementedError:
                raise  # the native module lacks a runner: nothing to fit
            except RuntimeError as e:  # did not reach: left out of the fit, reported
                failures.append(str(e))
                continue
            if d > 0:
                rs.append(walked / d)
        ratios.append(rs)
    fit = _fit_of(strategy, family, sensor, ns, ratios, params, level)
    fit.failures = failures
    return fit


def plot(fit: Fit, path: Optional[str] = None, ax: Any = None):
    """Log-log plot of the runs, the fitted line and the theorem's curve (scaled to the fit's
    geometric mean, so the shapes compare). Saves to ``path`` when given; returns the axes."""
    import matplotlib

    if ax is None and path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(6, 4))
    xs = [n for n, rs in zip(fit.ns, fit.ratios) for _ in rs]
    ys = [r for rs in fit.ratios for r in rs]
    ax.scatter(xs, ys, s=10, alpha=0.5, label="runs")
    lo, hi = fit.ci
    line = [math.exp(fit.intercept) * n ** fit.exponent for n in fit.ns]
    ax.plot(fit.ns, line, "-", label=f"fit n^{fit.exponent:.2f} [{lo:.2f}, {hi:.2f}]")
    curves = {
        "sqrt(n)": lambda n: math.sqrt(n),
        "2^sqrt(3 log n)": lambda n: 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0))),
    }
    f = curves.get(fit.theorem or "")
    if f is not None:
        vals = [f(n) for n in fit.ns]
        g_fit = sum(math.log(v) for v in line) / len(line)
        g_thm = sum(math.log(v) for v in vals) / len(vals)
        scale = math.exp(g_fit - g_thm)
        ax.plot(fit.ns, [scale * v for v in vals], "--", label=f"theorem: {fit.theorem} (scaled)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("n = |s − t|")
    ax.set_ylabel("ratio R(S)/d(S)")
    ax.set_title(f"{fit.strategy} on {fit.family} ({fit.sensor})")
    ax.legend(fontsize=8)
    if own and path is not None:
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
    return ax


# ---------------------------------------------------------------------------------------------
# Head-to-head growth: several strategies on the same scenes, d(S) computed once per scene.


@dataclass
class Entry:
    """One strategy with its parameters, as compared by :func:`compare`."""

    strategy: str
    params: Dict[str, Any] = field(default_factory=dict)

    @property
    def label(self) -> str:
        if not self.params:
            return self.strategy
        return self.strategy + " (" + ", ".join(f"{k}={v}" for k, v in sorted(self.params.items())) + ")"

    @staticmethod
    def parse(spec: str) -> "Entry":
        """``NAME`` or ``NAME:K=V,K=V`` (values parsed as JSON when they are JSON)."""
        from .pystrategy import split_spec

        name, rest = split_spec(spec.strip())
        name = name.strip()
        if not name:
            raise ValueError(f"expected NAME or NAME:K=V,K=V, got {spec!r}")
        params: Dict[str, Any] = {}
        for item in filter(None, (s.strip() for s in rest.split(","))):
            k, sep, v = item.partition("=")
            if not sep or not k.strip():
                raise ValueError(f"expected K=V in {spec!r}, got {item!r}")
            try:
                params[k.strip()] = json.loads(v)
            except ValueError:
                params[k.strip()] = v
        return Entry(name, params)


@dataclass
class Comparison:
    """The growth of several strategies on the same scenes, and their head-to-head."""

    family: str
    sensor: str
    ns: List[float]
    seeds: int
    family_params: Dict[str, Any]
    entries: List[Entry]
    fits: List[Fit]
    #: walked[e][i][k]: distance walked by entry e on scene (ns[i], seed k)
    walked: List[List[List[float]]]
    #: optimum[i][k]: d(S) of that scene (for an adversary family, of entry 0's final scene)
    optimum: List[List[float]]
    #: seconds of wall-clock time for the whole comparison
    seconds: float = 0.0
    #: runs that did not reach the target (their walked entry is None), with the reason
    failures: List[str] = field(default_factory=list)

    def head_to_head(self, e: int = 1) -> List[Tuple[float, float, float, float]]:
        """Per n: (n, mean, min, max) of walked[0] / walked[e] over the seeds (below 1: entry 0
        walked less on the same scenes)."""
        out = []
        for i, n in enumerate(self.ns):
            q = [a / b for a, b in zip(self.walked[0][i], self.walked[e][i]) if a is not None and b]
            if q:
                out.append((n, sum(q) / len(q), min(q), max(q)))
        return out

    def _where(self) -> str:
        # An adversary builds a scene per run, in reaction to the strategy: same adversary and n,
        # not the same scene.
        return "against the same adversary (each run commits its own scene)" if self.family.startswith("adversary:") \
            else "on the same scenes"

    def summary(self) -> str:
        lines = []
        for f in self.fits:
            lines.append(f.summary())
            w = f.windows()
            if w:
                lines.append("  exponent by range of n: " + ", ".join(
                    f"{x['n_lo']:g}..{x['n_hi']:g}: {x['exponent']:.3f} [{x['ci'][0]:.3f}, {x['ci'][1]:.3f}]"
                    + (f" (theorem {x['theorem_exponent']:.3f})" if x["theorem_exponent"] is not None else "") for x in w))
        for e in range(1, len(self.entries)):
            hh = self.head_to_head(e)
            wins = [n for n, mean, lo, hi in hh if hi < 1.0]
            lines.append(
                f"{self.entries[0].label} / {self.entries[e].label}, walked {self._where()}: "
                + ", ".join(f"n={n:g}: {mean:.3f} [{lo:.3f}, {hi:.3f}]" for n, mean, lo, hi in hh)
            )
            if wins:
                lines.append(f"  {self.entries[0].label} walks less on every seed for n in {{{', '.join(f'{n:g}' for n in wins)}}}")
        return "\n".join(lines)

    def to_dict(self) -> Dict[str, Any]:
        from . import __version__

        return _no_nan({
            "format": "mapless/comparison@1",
            "mapless_version": __version__,
            "family": self.family,
            "family_params": self.family_params,
            "sensor": self.sensor,
            "ns": self.ns,
            "seeds": list(range(self.seeds)),
            "entries": [{"strategy": e.strategy, "params": e.params, "label": e.label} for e in self.entries],
            "walked": self.walked,
            "optimum": self.optimum,
            "fits": [f.to_dict() for f in self.fits],
            "head_to_head": {self.entries[e].label: self.head_to_head(e) for e in range(1, len(self.entries))},
            "seconds": self.seconds,
            "failures": self.failures,
        })


def _no_nan(v: Any) -> Any:
    """NaN (a fit without enough runs) as null, so the JSON is standard."""
    if isinstance(v, float) and v != v:
        return None
    if isinstance(v, dict):
        return {k: _no_nan(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_no_nan(x) for x in v]
    return v


def _compare_task(entries: List[Tuple[str, Dict[str, Any]]], family: str, n: float, seed: int, sensor: str,
                  family_params: Dict[str, Any], budget: Optional[Dict[str, Any]] = None,
                  ) -> Tuple[List[Optional[float]], List[Optional[float]], List[str]]:
    """One scene (family, n, seed): (walked per entry, d(S) per entry, what failed). Static
    families: the scene is generated once and d(S) computed once; adversaries build one scene
    per entry. A run that does not reach the target (or an unreachable target) is recorded as
    None with its reason, and the other runs go on; a bad family or parameter raises."""
    from . import _core

    from . import pystrategy

    where = f"{family} n={n:g} seed={seed}"
    ws: List[Optional[float]] = []
    ds: List[Optional[float]] = []
    fails: List[str] = []
    if family.startswith("adversary:"):
        for strategy, params in entries:
            try:
                w, d = _core_runner(strategy, family, n, seed, sensor, params, family_params, budget)
            except RuntimeError as e:
                w, d = None, None
                fails.append(str(e))
            ws.append(w)
            ds.append(d)
        return ws, ds, fails
    scene = json.dumps(_core.generate(family, float(n), int(seed), json.dumps(family_params)))
    opt = _core.optimum(scene)
    if opt.get("optimum") is None:
        return [None] * len(entries), [None] * len(entries), [f"{where}: the target is unreachable"]
    d = float(opt["optimum"])
    from .errors import MaplessError

    for strategy, params in entries:
        try:
            b = budget or {}
            res = pystrategy.run(scene, strategy, sensor, json.dumps(params), int(seed), b.get("max_distance"),
                            b.get("max_motions"), False)
        except MaplessError as e:  # checked up front by the CLI; here it costs this run only
            ws.append(None)
            fails.append(f"{strategy} {json.dumps(params)} on {where}: {e}")
            continue
        if res.get("reached"):
            ws.append(float(res["walked"]))
        else:
            ws.append(None)
            fails.append(f"{strategy} {json.dumps(params)} did not reach the target on {where}: {res.get('reason')}")
    return ws, [d] * len(entries), fails


def compare(
    entries: Sequence[Entry],
    family: str,
    ns: Sequence[float],
    seeds: int = 5,
    sensor: str = "tactile",
    family_params: Optional[Dict[str, Any]] = None,
    level: float = 0.95,
    jobs: int = 1,
    progress: Optional[Callable[[int, int], None]] = None,
    budget: Optional[Dict[str, Any]] = None,
) -> Comparison:
    """Run every entry on the same seeded scenes of ``family`` for each n (d(S) computed once per
    scene), fit each one's growth, and keep the walked distances for the head-to-head.

    ``jobs`` > 1 runs scenes in that many local processes (results do not depend on it).
    ``budget`` (``max_distance``, ``max_motions``) overrides the core's default per run; a run
    that exhausts it is a failure, listed in ``failures``."""
    import time

    if isinstance(ns, str):
        ns = parse_ns(ns)
    ns = [float(n) for n in ns]
    entries = list(entries)
    if not entries:
        raise ValueError("compare needs at least one strategy")
    family_params = dict(family_params or {})
    k = 1 if family.startswith("adversary:") else max(1, int(seeds))
    tasks = [(i, s) for i in range(len(ns)) for s in range(k)]
    plain = [(e.strategy, dict(e.params)) for e in entries]
    results: Dict[Tuple[int, int], Tuple[List[Optional[float]], List[Optional[float]], List[str]]] = {}
    t0 = time.time()
    if jobs <= 1:
        for done, (i, s) in enumerate(tasks):
            results[(i, s)] = _compare_task(plain, family, ns[i], s, sensor, family_params, budget)
            if progress:
                progress(done + 1, len(tasks))
    else:
        import concurrent.futures as cf
        import multiprocessing as mp

        # Largest scenes first, so the pool is not left waiting on one long task at the end.
        order = sorted(tasks, key=lambda t: -ns[t[0]])
        with cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn")) as pool:
            futs = {pool.submit(_compare_task, plain, family, ns[i], s, sensor, family_params, budget): (i, s)
                    for i, s in order}
            for done, fut in enumerate(cf.as_completed(futs)):
                results[futs[fut]] = fut.result()
                if progress:
                    progress(done + 1, len(tasks))
    walked = [[[results[(i, s)][0][e] for s in range(k)] for i in range(len(ns))] for e in range(len(entries))]
    optimum = [[results[(i, s)][1][0] for s in range(k)] for i in range(len(ns))]
    failures = [f for t in tasks for f in results[t][2]]
    fits = []
    for e, entry in enumerate(entries):
        ratios = [[w / d for w, d in ((results[(i, s)][0][e], results[(i, s)][1][e]) for s in range(k))
                   if w is not None and d is not None and d > 0]
                  for i in range(len(ns))]
        fit = _fit_of(entry.strategy, family, sensor, ns, ratios, entry.params, level)
        fit.strategy = entry.label  # the name with its parameters: entries may share a strategy
        fits.append(fit)
    return Comparison(family, sensor, ns, k, family_params, entries, fits, walked, optimum, time.time() - t0, failures)


def _fit_of(strategy: str, family: str, sensor: str, ns: List[float], ratios: List[List[float]],
            params: Dict[str, Any], level: float) -> Fit:
    try:
        slope, icpt, ci, r2 = fit_loglog(ns, ratios, level)
    except ValueError:  # too few runs reached to fit (compare keeps the runs and says why)
        nan = float("nan")
        slope, icpt, ci, r2 = nan, nan, (nan, nan), nan
    means = [sum(r) / len(r) if r else float("nan") for r in ratios]
    local = []
    for i in range(1, len(ns)):
        a, b = means[i - 1], means[i]
        local.append(math.log(b / a) / math.log(ns[i] / ns[i - 1]) if a > 0 and b > 0 else float("nan"))
    thm, f = theorem_curve(strategy, params)
    texp = None
    if f is not None and len(set(ns)) >= 2:
        texp, _, _, _ = fit_loglog(ns, [[f(n)] for n in ns], level)
    return Fit(strategy, family, sensor, ns, ratios, slope, icpt, ci, level, r2, local, thm, texp,
               params=dict(params or {}), name=strategy)


def plot_comparison(cmp: Comparison, path: Optional[str] = None):
    """Two panels: every entry's ratio against n (runs, fitted line, theorem's curve) on log-log
    axes; and walked[0]/walked[e] on the same scenes against n (below 1: entry 0 walks less)."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    curves = {
        "sqrt(n)": lambda n: math.sqrt(n),
        "2^sqrt(3 log n)": lambda n: 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0))),
    }
    for e, (entry, fit) in enumerate(zip(cmp.entries, cmp.fits)):
        col = f"C{e}"
        xs = [n for n, rs in zip(fit.ns, fit.ratios) for _ in rs]
        ys = [r for rs in fit.ratios for r in rs]
        ax.scatter(xs, ys, s=10, alpha=0.5, color=col)
        if not math.isfinite(fit.exponent):  # too few runs reached to fit a line
            ax.plot([], [], "-", color=col, label=f"{entry.label}: no fit (runs failed)")
            continue
        lo, hi = fit.ci
        line = [math.exp(fit.intercept) * n ** fit.exponent for n in fit.ns]
        ax.plot(fit.ns, line, "-", color=col, label=f"{entry.label}: n^{fit.exponent:.2f} [{lo:.2f}, {hi:.2f}]")
        f = curves.get(fit.theorem or "")
        if f is not None:
            # The theorem's curve through the entry's mean ratio at the largest n.
            last = [r for r in fit.ratios[-1]]
            if last:
                scale = (sum(last) / len(last)) / f(fit.ns[-1])
                ax.plot(fit.ns, [scale * f(n) for n in fit.ns], ":", color=col, label=f"  theorem {fit.theorem} (through the last mean)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("n")
    ax.set_ylabel("ratio R(S)/d(S)")
    ax.set_title(f"{cmp.family} ({cmp.sensor}), {cmp.seeds} seeds per n")
    ax.legend(fontsize=7)
    drawn = 0
    for e in range(1, len(cmp.entries)):
        hh = cmp.head_to_head(e)
        if not hh:
            continue
        drawn += 1
        ns_ = [h[0] for h in hh]
        bx.plot(ns_, [h[1] for h in hh], "o-", color=f"C{e}", label=f"{cmp.entries[0].label} / {cmp.entries[e].label}")
        bx.fill_between(ns_, [h[2] for h in hh], [h[3] for h in hh], color=f"C{e}", alpha=0.2)
    bx.axhline(1.0, color="k", lw=0.8)
    if drawn:
        bx.set_xscale("log")
    bx.set_xlabel("n")
    bx.set_ylabel("walked, same adversary (mean, min-max)" if cmp.family.startswith("adversary:")
                  else "walked, same scenes (mean, min-max)")
    bx.set_title("head to head (below 1: the first walks less)")
    if drawn:
        bx.legend(fontsize=7)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
        plt.close(fig)
    return fig
