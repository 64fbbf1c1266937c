"""Online adversaries from Python and the CLI: the committed scene is saved, d(S) is computed on
it, and the run replays on it as a static scene."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import mapless


def cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True, cwd=cwd)


@pytest.mark.parametrize("n", [16, 37.5, 100])
def test_run_adversary_commits_a_scene_the_run_replays_on(n):
    r = mapless.run_adversary("py-wall", n, "wall-sweep")
    assert r.reached and r.scene is not None and len(r.scene) > 0
    # d(S) is that of the committed scene.
    assert abs(r.optimum - mapless.optimum(r.scene)["optimum"]) < 1e-9
    replay = mapless.run(r.scene, "wall-sweep")
    assert replay.reached and abs(replay.walked - r.walked) <= 1e-9 * r.walked
    assert replay.trace.shape == r.trace.shape and abs(replay.trace - r.trace).max() < 1e-9


def test_adversary_refuses_vision_and_unknown_names():
    with pytest.raises(mapless.UnsupportedError, match="tactile"):
        mapless.run_adversary("py-wall", 64, "wall-sweep", sensor="vision")
    with pytest.raises(mapless.MaplessError):
        mapless.run_adversary("nope", 64, "wall-sweep")
    assert "py-wall" in mapless.adversaries()


def test_cli_adversary_saves_scene_run_and_plot(tmp_path):
    sc, run, png = tmp_path / "final.json", tmp_path / "run.json", tmp_path / "a.png"
    r = cli("adversary", "py-wall", "--n", "64", "--strategy", "bug2", "--scene-out", str(sc), "-o", str(run), "--plot", str(png))
    assert r.returncode == 0, r.stderr
    assert "committed scene" in r.stdout and png.stat().st_size > 1000
    d = json.loads(run.read_text())
    assert d["final_scene"]["obstacles"] == json.loads(sc.read_text())["obstacles"]
    # Replay from the command line walks the same distance.
    rr = cli("run", str(sc), "--strategy", "bug2", "-o", str(tmp_path / "replay.json"))
    assert rr.returncode == 0, rr.stderr
    assert abs(json.loads((tmp_path / "replay.json").read_text())["walked"] - d["walked"]) <= 1e-9 * d["walked"]


def test_cli_adversary_bad_input_is_one_line_exit_2():
    for args, where in [(["nope", "--n", "64"], "nope: unknown adversary"),
                        (["py-wall", "--n", "64", "--sensor", "vision"], "adversary py-wall: "),
                        (["py-wall", "--n", "0"], "--n: expected a positive number"),
                        (["py-wall", "--n", "64", "--strategy", "nope"], "adversary py-wall: ")]:
        r = cli("adversary", *args)
        assert r.returncode == 2, (args, r.stdout, r.stderr)
        assert r.stderr.startswith("mapless: error: " + where) and r.stderr.count("\n") == 1, r.stderr
        assert "Traceback" not in r.stderr
