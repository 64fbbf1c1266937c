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

Families: the seeded generators of ``mapless_core::gen`` (``mapless families``) and the online
adversary ``adversary:py-wall`` (tactile only). ``growth`` and ``compare`` build runner tasks
(:func:`mapless.experiments.runner.make_task`) and run them on the bench's runner
(:mod:`mapless.experiments.worker`: the core's generator, ``_core.run`` or
``_core.run_adversary``, d(S) once per scene), so a growth run and a bench run of the same
strategy, scene and seed walk the same path; ``growth`` also takes any other ``runner=``. Fits
come from :mod:`.fit` (scipy), theorem curves from :func:`.theorem.theorem_curve`.
"""

from __future__ import annotations

import json
import math
import numbers
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from .fit import fit_loglog, local_exponents, t_quantile
from .runner import make_task, run_tasks
from .theorem import theorem_curve
from .worker import ratio_spl
from ..atomic import atomic_savefig
from ..errors import MaplessError

__all__ = ["Fit", "growth", "fit_loglog", "theorem_curve", "parse_ns", "plot", "t_quantile", "Entry", "Comparison", "compare",
           "plot_comparison"]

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
    #: what was fitted (:data:`MEASURES`): ``ratio`` = walked/d(S) (walked/upper for a certified
    #: bracket), ``ratio-upper`` = walked/lower, ``per-n`` = walked/n (the straight-line bound)
    measure: str = "ratio"

    def summary(self) -> str:
        lo, hi = self.ci
        s = (
            f"{self.strategy} on {self.family} ({self.sensor}): {MEASURE_LABEL[self.measure]} ~ n^{self.exponent:.3f} "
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
            "measure": self.measure,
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
        name = self.name or self.strategy
        out = []
        for a, b in zip(cuts, cuts[1:]):
            ns, rs = self.ns[a:b + 1], self.ratios[a:b + 1]
            try:
                slope, _, ci, _ = fit_loglog(ns, rs, self.level)
            except ValueError:
                continue
            th = _theorem_exponent(name, self.params, ns, self.level)
            out.append({"n_lo": ns[0], "n_hi": ns[-1], "exponent": slope, "ci": list(ci), "theorem_exponent": th})
        return out

    def __repr__(self) -> str:
        return f"<Fit {self.strategy}/{self.family} exponent={self.exponent:.3f}>"


#: What a growth fit can measure per run, and how its summary and plot name it. A 3-D run's d(S) is
#: a certified bracket lower <= d(S) <= upper (``optimum_kind: "bounds"``): ``ratio`` is then
#: walked/upper (the ratio's lower end) and ``ratio-upper`` walked/lower (its upper end); where no
#: optimum is computed (3-D prisms), ``per-n`` = walked/n is the ratio against the straight-line
#: lower bound d(S) >= n.
MEASURES = ("ratio", "ratio-upper", "per-n")
MEASURE_LABEL = {"ratio": "ratio", "ratio-upper": "walked/lower", "per-n": "walked/n"}

#: Most values of n an experiment takes, and most points per doubling (docs/limits.md).
MAX_NS = 10_000
MAX_PER_OCTAVE = 1_000


def _check_seeds(seeds: Any) -> int:
    if isinstance(seeds, bool) or not isinstance(seeds, numbers.Integral) or seeds < 1:
        raise MaplessError(f"seeds must be a positive integer, got {seeds!r}", kind="config")
    return int(seeds)


def parse_ns(spec: str, per_octave: int = 1) -> List[float]:
    """``"16..65536"`` → 16, 32, …, 65536 (``per_octave`` points per doubling); ``"16,100,1000"``
    → those values."""
    spec = spec.strip()
    if ".." in spec:
        a, b = spec.split("..", 1)
        lo, hi = float(a), float(b)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo > 0 and hi >= lo):
            raise ValueError(f"bad n range {spec!r}: expected finite LO..HI with 0 < LO <= HI")
        if isinstance(per_octave, bool) or not isinstance(per_octave, numbers.Integral) or not 1 <= per_octave <= MAX_PER_OCTAVE:
            raise ValueError(f"per_octave must be an integer in [1, {MAX_PER_OCTAVE}], got {per_octave!r}")
        k = per_octave
        points = k * math.log2(hi / lo) + 1
        if points > MAX_NS:
            raise ValueError(f"n range {spec!r} with {k} per octave is {points:.0f} values, more than {MAX_NS} (MAX_NS)")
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


def _task(strategy: str, params: Dict[str, Any], sensor: str, family: str, family_params: Dict[str, Any],
          n: float, seed: int, budget: Optional[Dict[str, Any]], optimum: bool = True) -> Dict[str, Any]:
    """A growth run as a runner task (see :mod:`.worker`): no blobs, nothing stores it."""
    return make_task(strategy, params, sensor, family=family, family_params=family_params, n=n, seed=seed,
                     budget=budget or None, blobs=False, optimum=optimum)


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
    measure: str = "ratio",
) -> Fit:
    """Fit the exponent of ratio = R(S)/d(S) against n on log-log axes.

    ``ns`` may be a list or a spec like ``"16..65536"``. For an adversary family (deterministic
    for a deterministic strategy) one run per n is made whatever ``seeds`` says. ``measure`` (one
    of :data:`MEASURES`) picks what is fitted: the ratio, walked/lower of a bracket, or walked/n.
    """
    if measure not in MEASURES:
        raise MaplessError(f"measure must be one of {', '.join(MEASURES)}, got {measure!r}", kind="config")
    if isinstance(ns, str):
        ns = parse_ns(ns)
    ns = [float(n) for n in ns]
    params = dict(params or {})
    family_params = dict(family_params or {})
    k = 1 if family.startswith("adversary:") else _check_seeds(seeds)
    ratios: List[List[float]] = []
    failures: List[str] = []
    if runner is not None:
        for n in ns:
            rs = []
            for seed in range(k):
                try:
                    walked, d = runner(strategy, family, n, seed, sensor, params, family_params)
                except RuntimeError as e:  # did not reach: left out of the fit, reported
                    failures.append(str(e))
                    continue
                ratio = walked / n if measure == "per-n" else ratio_spl(walked, d, True)[0]
                if ratio is not None:
                    rs.append(ratio)
            ratios.append(rs)
    else:
        tasks = [_task(strategy, params, sensor, family, family_params, n, seed, budget, measure != "per-n")
                 for n in ns for seed in range(k)]
        rows = run_tasks(tasks, jobs=1)  # in order, one at a time: an error stops here
        for n in ns:
            rs = []
            for row in (next(rows) for _ in range(k)):
                if row["reason"].startswith("error:"):
                    raise MaplessError(row["error"])
                if not row["reached"]:
                    failures.append(f"{strategy} did not reach the target on {family} n={n} seed={row['seed']}: "
                                    f"{row['reason']}")
                else:
                    v = _measured(row, n, measure)
                    if v is not None:
                        rs.append(v)
            ratios.append(rs)
    fit = _fit_of(strategy, family, sensor, ns, ratios, params, level)
    fit.failures = failures
    fit.measure = measure
    return fit


def _measured(row: Dict[str, Any], n: float, measure: str) -> Optional[float]:
    """The value ``measure`` fits for a run's row (None: not available, e.g. no optimum)."""
    if measure == "per-n":
        return float(row["walked"]) / n if row.get("walked") is not None else None
    return row["ratio_upper"] if measure == "ratio-upper" else row["ratio"]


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
    curve = theorem_curve(fit.name or fit.strategy, fit.params, fit.ns)
    if curve is not None:
        vals = curve[1]
        g_fit = sum(math.log(v) for v in line) / len(line)
        g_thm = sum(math.log(v) for v in vals) / len(vals)
        scale = math.exp(g_fit - g_thm)
        ax.plot(fit.ns, [scale * v for v in vals], "--", label=f"theorem: {fit.theorem} (scaled)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("n = |s − t|")
    ax.set_ylabel({"ratio": "ratio R(S)/d(S)", "ratio-upper": "R(S)/lower bound of d(S)",
                   "per-n": "R(S)/n (d(S) >= n)"}[fit.measure])
    ax.set_title(f"{fit.strategy} on {fit.family} ({fit.sensor})")
    ax.legend(fontsize=8)
    if own and path is not None:
        fig.tight_layout()
        atomic_savefig(fig, path, dpi=120)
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
        from ..pystrategy import split_spec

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
class Setup:
    """What a multi-strategy experiment ran: the strategies on the same scenes of a family."""

    family: str
    sensor: str
    ns: List[float]
    seeds: int
    family_params: Dict[str, Any]
    entries: List[Entry]

    def header(self, fmt: str) -> Dict[str, Any]:
        """The fields its JSON starts with (comparison, growth by |V|)."""
        from .. import __version__

        return {
            "format": fmt,
            "mapless_version": __version__,
            "family": self.family,
            "family_params": self.family_params,
            "sensor": self.sensor,
            "ns": self.ns,
            "seeds": list(range(self.seeds)),
            "entries": [{"strategy": e.strategy, "params": e.params, "label": e.label} for e in self.entries],
        }


@dataclass
class Comparison(Setup):
    """The growth of several strategies on the same scenes, and their head-to-head."""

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
        return _no_nan({
            **self.header("mapless/comparison@1"),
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


def _scene_result(rows: List[Dict[str, Any]], entries: List[Tuple[str, Dict[str, Any]]], family: str, n: float,
                  seed: int) -> Tuple[List[Optional[float]], List[Optional[float]], List[str]]:
    """The rows of one scene (family, n, seed), one per entry: (walked per entry, d(S) per entry,
    what failed). A run that does not reach the target (or an unreachable target) is recorded as
    None with its reason; the other runs count."""
    where = f"{family} n={n:g} seed={seed}"
    ws: List[Optional[float]] = []
    ds: List[Optional[float]] = []
    fails: List[str] = []
    adversary = family.startswith("adversary:")
    if not adversary and all(r["optimum"] is None and not r["reason"].startswith("error:") for r in rows):
        return [None] * len(entries), [None] * len(entries), [f"{where}: the target is unreachable"]
    d_scene = next((r["optimum"] for r in rows if r["optimum"] is not None), None)
    for (strategy, params), r in zip(entries, rows):
        if r["reason"].startswith("error:"):  # checked up front by the CLI; here it costs this run only
            ws.append(None)
            ds.append(None if adversary else d_scene)
            fails.append(f"{strategy} {json.dumps(params)} on {where}: {r['error']}")
        elif not r["reached"]:
            ws.append(None)
            if adversary:  # each run commits its own scene
                ds.append(None)
                fails.append(f"{strategy} did not reach the target on {family} n={n} seed={seed}: {r['reason']}")
            else:
                ds.append(d_scene)
                fails.append(f"{strategy} {json.dumps(params)} did not reach the target on {where}: {r['reason']}")
        else:
            ws.append(r["walked"])
            ds.append(r["optimum"] if adversary else d_scene)
    return ws, ds, fails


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
    k = 1 if family.startswith("adversary:") else _check_seeds(seeds)
    if isinstance(jobs, bool) or not isinstance(jobs, numbers.Integral) or jobs < 1:
        raise MaplessError(f"jobs must be a positive integer, got {jobs!r}", kind="config")
    jobs = int(jobs)
    scenes = [(i, s) for i in range(len(ns)) for s in range(k)]
    plain = [(e.strategy, dict(e.params)) for e in entries]
    t0 = time.time()
    if jobs > 1:  # largest scenes first, so the pool is not left waiting on one long task at the end
        scenes.sort(key=lambda t: -ns[t[0]])
    # One scene's runs are neighbours and go to one worker together (chunk): d(S) once per scene.
    tasks = [dict(_task(strategy, params, sensor, family, family_params, ns[i], s, budget), tag=(i, s, e))
             for i, s in scenes for e, (strategy, params) in enumerate(plain)]
    got: Dict[Tuple[int, int], Dict[int, Dict[str, Any]]] = {}
    results: Dict[Tuple[int, int], Tuple[List[Optional[float]], List[Optional[float]], List[str]]] = {}
    for row in run_tasks(tasks, jobs=jobs, chunk=len(plain)):
        i, s, e = row["tag"]
        got.setdefault((i, s), {})[e] = row
        if len(got[(i, s)]) == len(plain):
            results[(i, s)] = _scene_result([got[(i, s)][e] for e in range(len(plain))], plain, family, ns[i], s)
            if progress:
                progress(len(results), len(scenes))
    tasks = [(i, s) for i in range(len(ns)) for s in range(k)]
    walked = [[[results[(i, s)][0][e] for s in range(k)] for i in range(len(ns))] for e in range(len(entries))]
    optimum = [[results[(i, s)][1][0] for s in range(k)] for i in range(len(ns))]
    failures = [f for t in tasks for f in results[t][2]]
    fits = []
    for e, entry in enumerate(entries):
        ratios = [[got[(i, s)][e]["ratio"] for s in range(k)
                   if results[(i, s)][0][e] is not None and got[(i, s)][e]["ratio"] is not None]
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
    local = local_exponents(ns, ratios)
    curve = theorem_curve(strategy, params, ns)
    thm = curve[0] if curve is not None else None
    texp = _theorem_exponent(strategy, params, ns, level)
    return Fit(strategy, family, sensor, ns, ratios, slope, icpt, ci, level, r2, local, thm, texp,
               params=dict(params or {}), name=strategy)


def _theorem_exponent(strategy: str, params: Dict[str, Any], ns: List[float], level: float) -> Optional[float]:
    """The exponent the theorem's curve has on ``ns``, fitted as the runs are (None: no theorem)."""
    curve = theorem_curve(strategy, params, ns)
    if curve is None or len(set(ns)) < 2:
        return None
    return fit_loglog(ns, [[v] for v in curve[1]], level)[0]


def plot_comparison(cmp: Comparison, path: Optional[str] = None):
    """Two panels: every entry's ratio against n (runs, fitted line, theorem's curve) on log-log
    axes; and walked[0]/walked[e] on the same scenes against n (below 1: entry 0 walks less)."""
    import matplotlib

    if path is not None:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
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
        curve = theorem_curve(fit.name, fit.params, fit.ns)
        if curve is not None:
            # The theorem's curve through the entry's mean ratio at the largest n.
            last = [r for r in fit.ratios[-1]]
            if last:
                scale = (sum(last) / len(last)) / curve[1][-1]
                ax.plot(fit.ns, [scale * v for v in curve[1]], ":", color=col, label=f"  theorem {curve[0]} (through the last mean)")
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
        atomic_savefig(fig, path, dpi=120)
        plt.close(fig)
    return fig
