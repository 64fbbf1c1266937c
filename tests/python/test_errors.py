"""One exception hierarchy under mapless.MaplessError."""

from __future__ import annotations

import json

import pytest

import mapless
from mapless import ConfigError, MaplessError, SceneError, UnsupportedError, errors

from conftest import BAD


def test_hierarchy():
    assert mapless.errors is errors
    for cls in (SceneError, ConfigError, UnsupportedError):
        assert issubclass(cls, MaplessError)
    assert issubclass(SceneError, ValueError)
    assert issubclass(ConfigError, ValueError)
    assert issubclass(MaplessError, Exception)
    assert errors.SceneError is SceneError


@pytest.mark.parametrize(
    "text, kind",
    [("{", "parse"), ("nope", "parse"), (json.dumps({"format": "x"}), "invalid")],
)
def test_scene_errors_from_the_core(text, kind):
    with pytest.raises(SceneError) as ei:
        mapless.Scene.from_json(text)
    assert type(ei.value) is SceneError
    assert ei.value.kind == kind


def test_invalid_error_names_the_place():
    with pytest.raises(SceneError) as ei:
        mapless.Scene.load(BAD / "wrong_coords.json")
    assert ei.value.at == "obstacles[0].vertices[1]"
    assert str(ei.value).startswith("obstacles[0].vertices[1]: ")


def test_overlap_error_names_both_obstacles():
    with pytest.raises(SceneError) as ei:
        mapless.Scene.load(BAD / "overlap.json")
    e = ei.value
    assert e.kind == "invalid" and e.obstacles == (2, 3)
    assert "obstacles[2]" in str(e) and "obstacles[3]" in str(e)


def test_config_error_from_the_core(scene_dict):
    with pytest.raises(ConfigError) as ei:
        mapless.run(scene_dict, "no-such-strategy")
    assert type(ei.value) is ConfigError and ei.value.kind == "config" and ei.value.at is None


def test_unsupported_error_from_the_core():
    d = {
        "format": "mapless/scene@1", "dim": 3, "start": [0, 0, 0],
        "target": {"kind": "point", "at": [10, 0, 0]},
        # The 3-D optimum brackets prisms in squeeze scenes only (session 6): sealed with a prism is unsupported.
        "touching": "sealed",
        "obstacles": [{"kind": "prism", "x": [4, 5], "section": [[1, 1], [2, 1], [2, 2], [1, 2]]}],
    }
    with pytest.raises(UnsupportedError) as ei:
        mapless.optimum(d)
    assert ei.value.kind == "unsupported" and "prisms in squeeze scenes only" in str(ei.value)


def test_catch_all_with_base_class(scene_dict):
    with pytest.raises(MaplessError):
        mapless.Scene.from_json("[]")
    with pytest.raises(MaplessError):
        mapless.run(scene_dict, "bug2", sensor="sonar")


def test_python_side_errors_can_be_raised_by_users():
    e = SceneError("x: bad", kind="invalid", at="x")
    assert (str(e), e.kind, e.at) == ("x: bad", "invalid", "x")


def test_three_d_scene_cannot_run_in_the_2d_world(cli, tmp_path):
    d = {
        "format": "mapless/scene@1", "dim": 3, "start": [0, 0, 0],
        "target": {"kind": "point", "at": [10, 0, 0]},
        "obstacles": [{"kind": "box", "min": [4, -1, -1], "max": [6, 1, 1]}],
    }
    # wall-sweep is 2-D only (bug2, greedy and point-to-point have 3-D versions since session 6).
    with pytest.raises(UnsupportedError):
        mapless.run(d, "wall-sweep")
    p = tmp_path / "box.json"
    p.write_text(json.dumps(d))
    r = cli("run", p, "--strategy", "wall-sweep")
    assert r.code == 2 and "Traceback" not in r.err
    assert len(r.err_lines) == 1 and r.err_lines[0].startswith(f"mapless: error: {p}: the 2-D world cannot run a 3-D scene")


def test_a_sealed_3d_scene_is_refused_in_one_line(cli, tmp_path):
    # The 3-D world implements touching = squeeze only (world3's module doc): a sealed 3-D scene is
    # refused rather than run under squeeze (which could walk a seam the sealed optimum forbids).
    d = {
        "format": "mapless/scene@1", "dim": 3, "start": [0, 0, 0], "touching": "sealed",
        "target": {"kind": "wall", "point": [10, 0, 0], "normal": [1, 0, 0]},
        "obstacles": [{"kind": "box", "min": [2, -2, -1], "max": [3, 0, 1]},
                      {"kind": "box", "min": [2, 0, -1], "max": [3, 2, 1]}],
    }
    with pytest.raises(UnsupportedError):
        mapless.run(d, "spiral")
    p = tmp_path / "sealed3.json"
    p.write_text(json.dumps(d))
    r = cli("run", p, "--strategy", "spiral")
    assert r.code == 2 and "Traceback" not in r.err
    assert len(r.err_lines) == 1 and "squeeze" in r.err_lines[0] and "sealed" in r.err_lines[0], r.err
