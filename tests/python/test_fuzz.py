"""Issue 19: the hostile-input fuzzer in CI (bench/fuzz/hostile.py, a fixed seed and a budget;
its long runs are in BENCHMARKS.md), and property tests of the Python API: whatever a caller
passes, the API returns or raises a MaplessError, never another exception or a panic."""

from __future__ import annotations

import importlib.util
import math
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mapless
from mapless.errors import MaplessError

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))


def _hostile():
    spec = importlib.util.spec_from_file_location("hostile", os.path.join(ROOT, "bench", "fuzz", "hostile.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_cli_keeps_its_error_contract_under_the_fuzzer():
    """300 mutated scenes, run files, specs and stores (seed 7) through validate, run, optimum,
    plot, view, bench, report and export: exit 0/1/2, one line with 2, no traceback or panic,
    no hang (60 s a case), at most 4 GB. Capped at 240 s on a slow machine."""
    r = _hostile().fuzz(seconds=240, seed=7, case_timeout=60, memory_gb=4, max_cases=300)
    assert r["counts"]["cases"] >= 100, r["counts"]
    assert r["counts"]["exit2"] > 0 and r["counts"]["exit0"] > 0, r["counts"]  # it did reach both paths
    assert r["failures"] == [], "\n".join(f"{f['why']}: {' '.join(f['argv'])}" for f in r["failures"])


# -- the Python API under property tests ---------------------------------------------------------
json_values = st.recursive(
    st.none() | st.booleans() | st.integers(min_value=-(2**70), max_value=2**70)
    | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
    max_leaves=12,
)
numbers = st.one_of(st.integers(min_value=-(2**70), max_value=2**70), st.floats(allow_nan=True, allow_infinity=True))
point = st.lists(numbers, min_size=0, max_size=3)
obstacle = st.one_of(
    st.fixed_dictionaries({"kind": st.just("rect"), "min": point, "max": point}),
    st.fixed_dictionaries({"kind": st.just("polygon"), "vertices": st.lists(point, max_size=6)}),
    st.fixed_dictionaries({"kind": st.just("segment"), "from": point, "to": point}),
    json_values,
)
scene_dicts = st.fixed_dictionaries(
    {"format": st.sampled_from(["mapless/scene@1", "mapless/scene@2", ""]), "start": point,
     "target": st.one_of(st.fixed_dictionaries({"kind": st.just("point"), "at": point}),
                         st.fixed_dictionaries({"kind": st.just("wall"), "point": point, "normal": point}), json_values),
     "obstacles": st.lists(obstacle, max_size=4)},
    optional={"touching": st.sampled_from(["squeeze", "sealed", "glue", 3]), "dim": st.sampled_from([2, 3, 4, "2"]),
              "bounds": st.one_of(st.fixed_dictionaries({"min": point, "max": point}), json_values)},
)
PROPS = settings(max_examples=300, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))


@PROPS
@given(scene_dicts)
def test_scene_from_dict_and_runs_raise_only_mapless_errors(d):
    try:
        sc = mapless.Scene.from_dict(d)
    except MaplessError:
        return
    for strategy in ("bug2", "greedy"):
        try:
            r = mapless.run(sc, strategy, max_motions=2000)
        except MaplessError:
            continue
        assert isinstance(r.reached, bool) and (r.walked is None or r.walked >= 0)
    try:
        o = mapless.optimum(sc)
        assert o["optimum_kind"] in ("exact", "bounds", "unreachable")
    except MaplessError:
        pass


@PROPS
@given(st.sampled_from([f["name"] for f in mapless.families()]), numbers,
       st.one_of(st.integers(min_value=-(2**65), max_value=2**65), st.floats(), st.text(max_size=3)),
       st.dictionaries(st.text(max_size=8).filter(lambda k: k not in ("family", "n", "seed")), json_values, max_size=2))
def test_generate_raises_only_mapless_errors(family, n, seed, params):
    try:
        sc = mapless.generate(family, n, seed=seed, **params)
    except MaplessError:
        return
    assert isinstance(sc, mapless.Scene)


@PROPS
@given(st.sampled_from(["bug2", "greedy", "wall-sweep", "room-find", "point-to-point", "nope"]),
       st.sampled_from(["tactile", "vision", "sonar", ""]),
       st.one_of(st.none(), numbers), st.one_of(st.none(), st.integers(min_value=-(2**70), max_value=2**70)),
       st.dictionaries(st.sampled_from(["turn", "recursive", "k", "x"]), json_values, max_size=2))
def test_run_options_raise_only_mapless_errors(strategy, sensor, max_distance, max_motions, params):
    sc = mapless.generate("rects-point", 16, seed=3)
    try:
        r = mapless.run(sc, strategy, sensor=sensor, max_distance=max_distance, max_motions=max_motions, **params)
    except MaplessError:
        return
    assert math.isfinite(r.walked)


@PROPS
@given(json_values)
def test_run_result_from_dict_raises_only_mapless_errors(d):
    try:
        mapless.RunResult.from_dict(d if isinstance(d, dict) else {"x": d})
    except MaplessError:
        pass
