"""The bad-scene corpus: each file in tests/bad_scenes/ with its exact expected error.

tests/bad_scenes/expected.json maps each file to the message the core gives for it (the part
after ``FILE: `` on the CLI's one line).
"""

from __future__ import annotations

import json

import pytest

import mapless

from conftest import BAD, run_cli

EXPECTED = json.loads((BAD / "expected.json").read_text(encoding="utf-8"))
FILES = sorted(p.name for p in BAD.glob("*.json") if p.name != "expected.json")

# The cases the foundation issue names, each with at least one file here.
REQUIRED = [
    "truncated.json", "not_json.json", "wrong_format.json", "unknown_kind.json", "wrong_coords.json",
    "nan.json", "infinity.json", "self_intersecting.json", "overlap.json", "start_inside.json",
    "target_inside.json", "start_outside_bounds.json", "target_outside_bounds.json",
    "zero_length_segment.json", "bad_bounds.json",
]


def test_corpus_is_complete():
    assert set(FILES) == set(EXPECTED), "every bad scene needs an expected message, and vice versa"
    assert set(REQUIRED) <= set(FILES)


@pytest.mark.parametrize("name", FILES)
def test_api_raises_scene_error_with_exact_message(name):
    with pytest.raises(mapless.SceneError) as ei:
        mapless.Scene.load(BAD / name)
    assert str(ei.value) == EXPECTED[name]
    assert ei.value.kind in ("parse", "invalid")


@pytest.mark.parametrize("name", FILES)
def test_cli_validate_prints_one_line_and_exits_2(name):
    path = f"tests/bad_scenes/{name}"
    r = run_cli("validate", path)
    assert r.code == 2, r.err
    assert "Traceback" not in r.err
    assert r.out == ""
    assert r.err_lines == [f"mapless: error: {path}: {EXPECTED[name]}"]


@pytest.mark.parametrize("name", ["truncated.json", "overlap.json", "nan.json"])
def test_cli_run_and_plot_report_the_same(name, tmp_path):
    path = f"tests/bad_scenes/{name}"
    for args in (["run", path, "--strategy", "bug2"], ["plot", path, "-o", str(tmp_path / "x.png")]):
        r = run_cli(*args)
        assert r.code == 2 and "Traceback" not in r.err
        assert r.err_lines == [f"mapless: error: {path}: {EXPECTED[name]}"]


def test_overlap_message_names_both_indices():
    assert "obstacles[2] and obstacles[3]" in EXPECTED["overlap.json"]
