"""The `mapless` command line: exit codes, one-line errors, files written."""

from __future__ import annotations

import json
import os
import shutil
import sys
from pathlib import Path

import pytest

from conftest import EXAMPLES, REPO, run_cli

WALL = "examples/scenes/wall.json"


def no_traceback(r):
    assert "Traceback" not in r.err and "Traceback" not in r.out


def one_error_line(r, *parts):
    assert r.code == 2, (r.out, r.err)
    no_traceback(r)
    assert len(r.err_lines) == 1, r.err
    line = r.err_lines[0]
    assert line.startswith("mapless: error: ")
    for p in parts:
        assert p in line, line
    return line


def test_console_script_is_installed_beside_python():
    exe = Path(sys.executable).with_name("mapless")
    assert exe.exists() or shutil.which("mapless"), "the mapless console script"


def test_help_and_version():
    r = run_cli("--help")
    assert r.code == 0
    for c in ("run", "plot", "validate", "strategies", "demo"):
        assert c in r.out
    r = run_cli("--version")
    assert r.code == 0 and r.out.startswith("mapless ")


def test_no_command_is_usage_error():
    r = run_cli()
    assert r.code == 2 and "Traceback" not in r.err


def test_run_prints_one_summary_line_and_writes_run_file(tmp_path):
    out = tmp_path / "sub" / "run.json"
    r = run_cli("run", WALL, "--strategy", "bug2", "--sensor", "vision", "--seed", "3", "--out", out)
    assert r.code == 0, r.err
    assert r.err == ""
    assert len(r.out_lines) == 1
    line = r.out_lines[0]
    assert line.startswith(f"{WALL} bug2/vision seed 3: reached, walked ")
    assert line.endswith(f"-> {out}")
    d = json.loads(out.read_text())
    assert d["format"] == "mapless/run@1"
    assert d["strategy"] == "bug2" and d["sensor"] == "vision" and d["seed"] == 3
    assert d["reached"] is True and d["scene"] == "wall"
    assert d["trace"][0] == [0.0, 0.0]
    assert "optimum" in d and "ratio" in d


def test_run_params_and_budget(tmp_path):
    out = tmp_path / "r.json"
    r = run_cli("run", WALL, "-s", "bug2", "--param", "turn=right", "--max-motions", "2", "--no-optimum", "-o", out)
    assert r.code == 1, r.err  # not reached: exit code 1, the result still written
    d = json.loads(out.read_text())
    assert d["params"] == {"turn": "right"}
    assert d["reached"] is False and d["reason"].startswith("budget")
    assert "optimum" not in d
    assert len(r.out_lines) == 1 and "budget" in r.out_lines[0]


def test_run_numeric_param_as_string():
    r = run_cli("run", WALL, "-s", "greedy", "--param", "max_hits=50", "--no-optimum")
    assert r.code == 0, r.err


@pytest.mark.parametrize(
    "args, parts",
    [
        (["--strategy", "nope"], [WALL, 'unknown strategy "nope" (known: ']),
        (["--strategy", "bug2", "--sensor", "sonar"], [WALL, 'unknown sensor "sonar"']),
        (["--strategy", "bug2", "--param", "turn"], ["--param turn", "expected NAME=VALUE"]),
        (["--strategy", "bug2", "--param", "=x"], ["--param =x", "expected NAME=VALUE"]),
        (["--strategy", "bug2", "--param", "speed=3"], [WALL, 'unknown parameter "speed"']),
        (["--strategy", "bug2", "--param", "turn=up"], [WALL, "parameter turn"]),
        (["--strategy", "greedy", "--param", "max_hits=lots"], [WALL, "parameter max_hits"]),
        (["--strategy", "greedy", "--param", "max_hits=0"], [WALL, "below the minimum"]),
        (["--strategy", "bug2", "--seed", "x"], ["--seed", "invalid int value"]),
        (["--strategy", "bug2", "--max-distance", "-1"], [WALL, "max_distance"]),
        (["--strategy", "bug2", "--max-motions", "-1"], [WALL, "max_motions"]),
        ([], ["--strategy"]),
    ],
)
def test_run_bad_options_give_one_line(args, parts):
    one_error_line(run_cli("run", WALL, *args), *parts)


def test_run_missing_scene_file_names_it():
    one_error_line(run_cli("run", "no/such/scene.json", "-s", "bug2"), "no/such/scene.json: No such file or directory")


def test_scene_is_a_directory():
    one_error_line(run_cli("validate", "examples"), "examples: Is a directory")


def test_binary_scene_file(tmp_path):
    p = tmp_path / "bin.json"
    p.write_bytes(b"\xff\xfe\x00garbage")
    one_error_line(run_cli("validate", p), str(p))


def test_unwritable_out(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    one_error_line(run_cli("run", WALL, "-s", "bug2", "--out", blocker / "run.json"), str(blocker))


def test_validate_examples():
    paths = [str(p.relative_to(REPO)) for p in sorted(EXAMPLES.glob("*.json"))]
    r = run_cli("validate", *paths)
    assert r.code == 0, r.err
    assert len(r.out_lines) == len(paths)
    assert all(": ok (<Scene " in line for line in r.out_lines)


def test_strategies_lists_citation_sensors_and_params():
    r = run_cli("strategies")
    assert r.code == 0, r.err
    assert "bug2:" in r.out and "greedy:" in r.out
    assert "citation: Lumelsky & Stepanov" in r.out
    assert "sensors:  vision, tactile" in r.out
    assert "turn (choice, default \"left\", one of left, right)" in r.out
    assert "max_hits (int, default 100000, range [1, inf])" in r.out
    j = run_cli("strategies", "--json")
    assert {s["name"] for s in json.loads(j.out)} >= {"bug2", "greedy"}


@pytest.mark.parametrize("suffix, magic", [(".png", b"\x89PNG\r\n\x1a\n"), (".svg", b"<svg")])
def test_plot_scene_and_run(tmp_path, suffix, magic):
    run_file = tmp_path / "run.json"
    assert run_cli("run", WALL, "-s", "greedy", "-o", run_file).code == 0
    pic = tmp_path / f"wall{suffix}"
    r = run_cli("plot", WALL, run_file, "-o", pic, "--optimum")
    assert r.code == 0, r.err
    data = pic.read_bytes()
    assert len(data) > 1000 and magic in data[:400]
    pic2 = tmp_path / f"scene-only{suffix}"
    assert run_cli("plot", "examples/scenes/room.json", "-o", pic2).code == 0
    assert pic2.stat().st_size > 1000


def test_plot_bad_suffix_and_bad_run(tmp_path):
    one_error_line(run_cli("plot", WALL, "-o", tmp_path / "x.pdf"), "x.pdf", "expected .png or .svg")
    bad = tmp_path / "run.json"
    bad.write_text('{"format": "mapless/scene@1"}')
    one_error_line(run_cli("plot", WALL, bad, "-o", tmp_path / "x.png"), str(bad), 'expected "mapless/run@1"')
    bad.write_text("{")
    one_error_line(run_cli("plot", WALL, bad, "-o", tmp_path / "x.png"), str(bad), "not valid JSON")
    one_error_line(run_cli("plot", WALL, tmp_path / "none.json", "-o", tmp_path / "x.png"), "none.json", "No such file")


def test_unknown_subcommand():
    one_error_line(run_cli("frobnicate"), "invalid choice")


def test_demo_writes_pictures(tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    for name in ("wall.json", "nonconvex.json"):
        shutil.copy(EXAMPLES / name, scenes / name)
    out = tmp_path / "out"
    r = run_cli("demo", "--scenes", scenes, "--out", out)
    assert r.code == 0, r.err
    for stem in ("wall", "nonconvex"):
        for s in ("bug2", "greedy"):
            png = out / f"{stem}-{s}.png"
            assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
            assert json.loads((out / f"{stem}-{s}.json").read_text())["format"] == "mapless/run@1"
    assert len((out / "demo.txt").read_text().splitlines()) == 4


def test_demo_with_no_scenes(tmp_path):
    one_error_line(run_cli("demo", "--scenes", tmp_path, "--out", tmp_path / "o"), str(tmp_path), "no scene files")


def test_cli_table_is_extensible():
    from mapless import cli

    @cli.command("hello-test", "say hello", lambda p: p.add_argument("who"))
    def hello(args):
        print(f"hello {args.who}")
        return 0

    try:
        assert cli.main(["hello-test", "you"]) == 0
    finally:
        del cli.COMMANDS["hello-test"]


def test_validate_with_a_strategy_names_each_precondition(tmp_path):
    # wall-sweep on a point target: the precondition it cannot run without is broken (exit 2).
    r = run_cli("validate", str(EXAMPLES / "room.json"), "--strategy", "wall-sweep")
    assert r.code == 2, r.out + r.err
    assert any("precondition wall-target: BROKEN (refuse)" in line for line in r.out_lines), r.out
    # room-find on a room with its start at a corner, t at the centre, rectangles apart.
    room = {"format": "mapless/scene@1", "dim": 2, "start": [0, 0], "target": {"kind": "point", "at": [10, 10]},
            "bounds": {"min": [0, 0], "max": [20, 20]}, "obstacles": [{"kind": "rect", "min": [3, 6], "max": [5, 14]}]}
    path = tmp_path / "room.json"
    path.write_text(json.dumps(room))
    r = run_cli("validate", str(path), "--strategy", "room-find")
    assert r.code == 0, r.out + r.err
    lines = [line for line in r.out_lines if "precondition" in line]
    assert len(lines) == 7 and all(line.endswith(": holds") for line in lines), r.out
    # The example room has a triangle and a start off the corners.
    r = run_cli("validate", str(EXAMPLES / "room.json"), "--strategy", "room-find")
    assert r.code == 2
    assert any("precondition oriented-rectangles: BROKEN (refuse)" in line for line in r.out_lines), r.out
    assert any("precondition start-at-corner: BROKEN (assume)" in line for line in r.out_lines), r.out


def test_run_refuses_a_scene_outside_the_model_in_one_line():
    r = run_cli("run", str(EXAMPLES / "room.json"), "--strategy", "wall-sweep")
    assert r.code == 2
    assert r.out == ""
    assert len(r.err.strip().splitlines()) == 1 and "precondition wall-target" in r.err, r.err


def test_exit_codes_reached_not_reached_bad_input(tmp_path):
    """0 reached, 1 not reached or unreachable (the file still written), 2 bad input; --help says so."""
    assert run_cli("run", "examples/scenes/room.json", "-s", "bug2").code == 0
    out = tmp_path / "u.json"
    r = run_cli("run", "examples/scenes/unreachable.json", "-s", "bug2", "-o", out)
    assert r.code == 1 and json.loads(out.read_text())["reached"] is False and "unreachable" in r.out
    assert run_cli("run", "examples/scenes/room.json", "-s", "greedy", "-p", "max_hits=0").code == 2
    assert run_cli("run", "examples/scenes/room.json", "-s", "nope").code == 2
    h = run_cli("--help")
    assert "exit codes:" in h.out and "1  run, adversary: not reached" in h.out


def test_every_command_with_parameters_takes_p():
    from mapless.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    with_params = []
    for name, p in sub.choices.items():
        for a in p._actions:
            if "--param" in a.option_strings:
                assert "-p" in a.option_strings, name
                with_params.append(name)
    assert {"run", "gen", "adversary", "experiment"} <= set(with_params)
