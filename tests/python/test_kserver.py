"""mapless.kserver (§8, appendix): the binding's k-server API and the column fast path."""

import itertools

import pytest

import mapless
from mapless import kserver
from mapless.errors import MaplessError


def brute(n, start, req):
    """Every hole path, exhaustively (tiny lines only)."""
    best = None
    for path in itertools.product(range(n), repeat=len(req)):
        if any(h == r for h, r in zip(path, req)):
            continue
        cost = sum(abs(a - b) for a, b in zip((start,) + path, path))
        best = cost if best is None else min(best, cost)
    return best


def test_offline_cost_is_the_exhaustive_optimum_on_tiny_lines():
    for n in (2, 3, 4):
        for seed in range(6):
            req = kserver.requests("uniform", n, 5, seed=seed)
            for s in range(n):
                assert kserver.offline_cost(n, s, req) == brute(n, s, tuple(req))
                assert min(kserver.work_function(n, req, start=s)) == kserver.offline_cost(n, s, req)


def test_run_and_generators():
    req = kserver.requests("against-dc", 64, 500, start=32)
    d = kserver.run("deterministic", 64, 32, req)
    r = kserver.run("randomized", 64, 32, req, seed=3)
    assert d["online"] >= 500  # every request hits double coverage's hole
    assert r["offline"] == d["offline"] == kserver.offline_cost(64, 32, req)
    assert r == kserver.run("randomized", 64, 32, req, seed=3)
    assert kserver.interval_size(2 ** 14) == 104
    assert len(kserver.requests("corridor", 50, 3, start=0, width=5)) == 3 * 45


@pytest.mark.parametrize("call", [
    lambda: kserver.offline_cost(1, 0, []),
    lambda: kserver.offline_cost(5, 5, []),
    lambda: kserver.offline_cost(5, 0, [7]),
    lambda: kserver.run("sideways", 5, 0, [1]),
    lambda: kserver.requests("zigzag", 5, 3),
    lambda: kserver.requests("corridor", 5, 3, start=0, width=9),
])
def test_bad_input_is_one_line(call):
    with pytest.raises(MaplessError) as e:
        call()
    assert "\n" not in str(e.value) and "kserver" in str(e.value)


def test_fast_path_walks_what_the_world_walks():
    for fam in ("column-walls", "column-sweep"):
        sc = mapless.generate(fam, 64, seed=2)
        fast = kserver.randomized_wall_fast(sc, [0, 1])
        for f in fast:
            r = mapless.run(sc, "randomized-wall", sensor="vision", seed=f["seed"], optimum=False)
            assert r.reached and f["reached"]
            assert f["walked"] == r.walked
    with pytest.raises(MaplessError):
        kserver.randomized_wall_fast(mapless.generate("rects-wall", 20, seed=0), [0])


def test_randomized_wall_is_registered_with_its_theorem():
    info = {s["name"]: s for s in mapless.strategies()}["randomized-wall"]
    assert "§8" in info["citation"] and "8.1" in info["citation"]
    assert "column-scene" in info["preconditions"]
    assert info["sensors"] == ["vision"]
