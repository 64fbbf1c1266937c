"""The experiment engine: one fitter (scipy's t quantile, not a rounded table), one ratio/SPL,
parameters checked against their declarations, old family names, one CLI registry."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

import mapless
from mapless.bench.report import fit_exponent
from mapless.experiments import ParamError, check_params, fit_loglog, ratio_spl
from mapless.experiments.fit import t_quantile


def _by_hand(xs, ys, level):
    """Least squares and the slope's t interval, computed here (the t quantile from scipy)."""
    from scipy.stats import t

    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    m = len(lx)
    mx, my = sum(lx) / m, sum(ly) / m
    sxx = sum((x - mx) ** 2 for x in lx)
    slope = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sxx
    icpt = my - slope * mx
    sse = sum((y - icpt - slope * x) ** 2 for x, y in zip(lx, ly))
    half = t.ppf(0.5 + level / 2, m - 2) * math.sqrt(sse / (m - 2) / sxx)
    return slope, slope - half, slope + half


@pytest.mark.parametrize("m", [3, 4, 7, 13, 17, 45])
def test_report_and_growth_intervals_are_the_t_interval(m):
    # m - 2 degrees of freedom: 11, 15, 43 are not in a table of 1..10, 12, 15, 20, ...; rounding
    # them up to the next entry gives a narrower interval than the t distribution's.
    ns = [16.0 * 2 ** (i % 5) for i in range(m)]
    ratios = [2.0 * n ** 0.4 * (1.0 + 0.07 * math.sin(3.1 * i)) for i, n in enumerate(ns)]
    slope, lo, hi = _by_hand(ns, ratios, 0.95)
    rep = fit_exponent(ns, ratios)
    assert rep["slope"] == pytest.approx(slope, rel=1e-12)
    assert (rep["lo"], rep["hi"]) == (pytest.approx(lo, rel=1e-9), pytest.approx(hi, rel=1e-9))
    # growth's fitter on the same runs (grouped by n) gives the same interval: one function.
    groups = sorted(set(ns))
    g_slope, _, (g_lo, g_hi), _ = fit_loglog(groups, [[r for n, r in zip(ns, ratios) if n == g] for g in groups])
    assert (g_slope, g_lo, g_hi) == (pytest.approx(slope, rel=1e-12), pytest.approx(lo, rel=1e-9), pytest.approx(hi, rel=1e-9))


def test_t_quantile_is_students():
    from scipy.stats import t

    for df in (1, 2, 5, 11, 29, 1000):
        assert t_quantile(0.975, df) == t.ppf(0.975, df)
    assert t_quantile(0.975, 11) > 2.179  # the old table's value for 12 degrees of freedom


def test_ratio_and_spl_are_the_cores():
    scene = mapless.generate("rects-room", 32, seed=1)
    for budget in (None, 30):
        r = mapless.run(scene, "bug2", max_motions=budget)
        ratio, spl = ratio_spl(r.walked, r.optimum, r.reached)
        assert ratio == r.ratio and spl == r.get("spl")


def test_params_are_checked_against_the_declarations():
    decl = {s["name"]: s for s in mapless.strategies()}
    bug2 = decl["bug2"]["params"]
    assert check_params("strategy bug2", bug2, {"turn": "right"})["turn"] == "right"
    with pytest.raises(ParamError, match=r'^strategy bug2: parameter turn: expected one of left, right, got "up"$'):
        check_params("strategy bug2", bug2, {"turn": "up"})
    with pytest.raises(ParamError, match=r'^strategy bug2: unknown parameter "speed" \(known: '):
        check_params("strategy bug2", bug2, {"speed": 2})
    # the core refuses what the declarations refuse
    for bad in ({"turn": "up"}, {"speed": 2}):
        with pytest.raises(mapless.ConfigError):
            mapless.run(mapless.generate("rects-room", 16), "bug2", **bad)


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


@pytest.mark.parametrize("old, new", [("wall-rects", "rects-wall"), ("room-rects", "rects-room"),
                                      ("random-rects", "rects-point")])
def test_old_family_names_name_the_new_one(old, new):
    r = cli("experiment", "growth", "--strategy", "bug2", "--family", old, "--n", "16,32")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert f'"{new}"' in r.stderr, r.stderr


def test_every_command_module_registers_through_the_one_registry():
    from mapless import cli

    cli.build_parser()
    assert {"run", "plot", "validate", "strategies", "demo", "bench", "export", "report", "optimum", "families",
            "gen", "experiment", "adversary"} <= set(cli.COMMANDS)
    for c in cli.COMMANDS.values():
        assert c.run.__module__ in cli.COMMAND_MODULES or c.run.__module__.startswith("test"), c.name


def test_the_docs_example_spec_is_valid():
    import os
    import re

    from mapless.bench import parse_spec

    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    text = open(os.path.join(repo, "docs", "experiments.md"), encoding="utf-8").read()
    block = re.search(r"```toml\n(.*?)```", text, re.S).group(1)
    spec = parse_spec(block, path=os.path.join(repo, "spec.toml"))  # its scene path is relative to the repo
    assert {t["family"] for t in spec.tasks} >= {"rects-wall", "adversary:py-wall"}


def test_check_params_asks_the_core(monkeypatch):
    """The declared-parameter rule lives in the core (`_core.check_params`); Python only words
    the answer for spec keys: each refusal kind, the defaults, and that the core is asked."""
    from mapless import _core
    calls = []
    real = _core.check_params
    monkeypatch.setattr(_core, "check_params", lambda *a: calls.append(a) or real(*a))
    greedy = {s["name"]: s for s in mapless.strategies()}["greedy"]["params"]
    assert check_params("strategy greedy", greedy, {}) == {"max_hits": 100000}
    assert check_params("strategy greedy", greedy, {"max_hits": 3}) == {"max_hits": 3}
    for bad, why in [({"max_hits": 0}, "0 is out of range [1, inf]"), ({"max_hits": "3"}, 'expected an integer, got "3"'),
                     ({"max_hits": 2.5}, "expected an integer, got 2.5"), ({"max_hits": float("nan")}, "expected an integer, got NaN"),
                     ({"hits": 1}, 'strategy greedy has no parameter "hits" (known: max_hits)')]:
        with pytest.raises(ParamError) as e:
            check_params("strategy greedy", greedy, bad)
        assert e.value.message == why and "\n" not in e.value.line()
    assert len(calls) == 7
    # The raw answer: data, not a message.
    assert real("strategy greedy", json.dumps(greedy), '{"max_hits": -1}')["problem"] == {
        "key": "max_hits", "kind": "range", "value": -1.0, "min": 1.0, "max": None, "below": True}
