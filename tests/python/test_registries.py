"""The core's registries seen from Python: theorem curves, and one parameter shape for all three."""

import math

import pytest

from mapless import _core
from mapless.errors import ConfigError

NS = [1.0, 2.0, 10.0, 64.0, 1000.0]


def test_theorem_curve_sqrt_n():
    for s, params in [("wall-sweep", None), ("point-to-point", {}), ("room-find", {"version": "nonrecursive"})]:
        label, values = _core.theorem_curve(s, params, NS)
        assert label == "sqrt(n)"
        assert values == pytest.approx([math.sqrt(n) for n in NS], rel=1e-12)


def test_theorem_curve_recursive_room_find():
    for params in [None, {"version": "recursive"}]:
        label, values = _core.theorem_curve("room-find", params, NS)
        assert label == "2^sqrt(3 log n)"
        # log2 clamped at n = 2, as the experiment's curve always was.
        want = [2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0))) for n in NS]
        assert values == pytest.approx(want, rel=1e-12)
        assert values[0] == values[1]


def test_theorem_curve_baselines_and_errors():
    assert _core.theorem_curve("greedy", None, NS) is None
    assert _core.theorem_curve("bug2", {}, NS) is None
    with pytest.raises(ConfigError, match='unknown strategy "nope"'):
        _core.theorem_curve("nope", None, NS)
    with pytest.raises(ConfigError, match="strategy room-find: parameter version"):
        _core.theorem_curve("room-find", {"version": "sideways"}, NS)
    with pytest.raises(ConfigError, match='unknown parameter "speed"'):
        _core.theorem_curve("wall-sweep", {"speed": 3}, NS)


def test_one_param_shape_for_strategies_families_adversaries():
    keys = {"name", "type", "default", "min", "max", "choices", "help"}
    infos = _core.strategies() + _core.families() + _core.adversary_infos()
    assert {a["name"] for a in _core.adversary_infos()} == set(_core.adversaries())
    for info in infos:
        assert info["name"] and info["summary"]
        for p in info["params"]:
            assert set(p) == keys and p["type"] in {"float", "int", "bool", "choice", "text"}
    assert any(p["name"] == "density" for f in _core.families() for p in f["params"])
    assert _core.adversary_infos()[0]["sensors"] == ["tactile"]


def test_room_find_recurrence_within_theorem_3_1_and_rising_by_depth():
    """Theorem 3.1's proof, T(n) ≤ 2⌈n/m⌉(T(m) + 8n), evaluated exactly, is within the paper's
    closed form c·n·2^√(3 log n), c = 16(2 + √2), for n = 1 .. 2^100; and its ratio to the curve
    is a step function of the recursion's depth: flat within a depth, a jump at each new depth
    (why room-find's ratio / curve rises on the measured range: issue 17, bench/worst)."""
    from mapless.experiments.theorem import ROOM_FIND_C, room_find_depth, room_find_ratio_bound, room_find_recurrence

    def curve(n):
        return 2.0 ** math.sqrt(3.0 * math.log2(max(n, 2.0)))

    worst = max(room_find_recurrence(2.0 ** (i / 20)) / (ROOM_FIND_C * 2.0 ** (i / 20) * curve(2.0 ** (i / 20)))
                for i in range(2001))
    assert 0.5 < worst <= 1.0
    assert [room_find_depth(n) for n in (8, 9, 200, 256, 20000, 25000)] == [0, 1, 1, 2, 2, 3]
    # within depth 1 (n = 32..128) the ratio to the curve stays within 4%; at depth 2 it is 1.5x more
    r = {n: room_find_recurrence(n) / n / curve(n) for n in (32, 64, 128, 256, 1024, 4096)}
    assert max(r[32], r[64], r[128]) / min(r[32], r[64], r[128]) < 1.04
    assert 1.4 < r[256] / r[128] < 1.7 and max(r[256], r[1024], r[4096]) / min(r[256], r[1024], r[4096]) < 1.04
    assert room_find_ratio_bound(1024) == pytest.approx(room_find_recurrence(1024) / (math.sqrt(2) * 1024))
