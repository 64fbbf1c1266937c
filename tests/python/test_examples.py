"""Every example scene, each strategy, both sensors, against the offline optimum d(S)."""

from __future__ import annotations

import json

import pytest

import mapless

from conftest import EXAMPLES, example_paths

CASES = [(p, s, sen) for p in example_paths() for s in ("bug2", "greedy") for sen in ("tactile", "vision")]

def test_each_case_has_an_example():
    names = {p.stem for p in example_paths()}
    assert {"wall", "room", "touching", "segment", "nonconvex", "sealed", "unreachable"} <= names
    kinds = {o["kind"] for p in example_paths() for o in json.loads(p.read_text())["obstacles"]}
    assert {"rect", "polygon", "segment"} <= kinds
    assert json.loads((EXAMPLES / "wall.json").read_text())["target"]["kind"] == "wall"
    room = mapless.Scene.load(EXAMPLES / "room.json")
    assert room.bounds and room.start[0] == room.bounds["min"][0]  # start on the west wall
    assert mapless.Scene.load(EXAMPLES / "sealed.json").touching == "sealed"


@pytest.mark.parametrize("path, strategy, sensor", CASES, ids=lambda x: getattr(x, "stem", x))
def test_run_agrees_with_the_optimum(path, strategy, sensor):
    scene = mapless.Scene.load(path)
    r = mapless.run(scene, strategy, sensor=sensor)
    assert r.trace[0].tolist() == [float(x) for x in scene.start]
    assert r.walked == pytest.approx(r.trace_length(), rel=1e-9, abs=1e-9)
    kind = r.optimum_kind
    if kind == "unreachable":
        assert not r.reached, "reached a target that the optimum says is unreachable"
        if strategy == "bug2":
            assert r.reason.startswith("unreachable"), r.reason
    else:
        assert kind == "exact"
        if r.reached:
            assert r.walked >= r.optimum * (1 - 1e-9)
            assert r.ratio == pytest.approx(r.walked / r.optimum)
        if strategy == "bug2":
            assert r.reached, f"bug2 must reach a reachable target: {r.reason}"


def test_greedy_is_trapped_by_the_u():
    r = mapless.run(EXAMPLES / "nonconvex.json", "greedy")
    assert not r.reached and r.reason.startswith("failed")
    assert mapless.run(EXAMPLES / "nonconvex.json", "bug2").reached


def test_touching_squeeze_goes_straight_through():
    r = mapless.run(EXAMPLES / "touching.json", "bug2")
    assert r.reached and r.walked == pytest.approx(20.0)
