"""Scene families from Python and the command line."""

from __future__ import annotations

import subprocess
import sys

import mapless


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


def test_families_are_listed_with_parameters():
    names = {f["name"] for f in mapless.families()}
    assert {"rects-wall", "rects-room", "rects-point", "bricks", "staircase", "lopsided", "long-thin"} <= names
    r = cli("families")
    assert r.returncode == 0 and "rects-wall" in r.stdout and "density (float" in r.stdout


def test_generate_is_seeded_and_valid():
    a = mapless.generate("rects-point", 64, seed=5)
    b = mapless.generate("rects-point", 64, seed=5)
    c = mapless.generate("rects-point", 64, seed=6)
    assert a.to_json() == b.to_json() and a.to_json() != c.to_json()
    mapless.Scene.from_json(a.to_json())  # validates


def test_gen_cli_writes_a_scene_and_rejects_bad_input(tmp_path):
    out = tmp_path / "s.json"
    r = cli("gen", "bricks", "--n", "49", "--seed", "2", "-o", str(out))
    assert r.returncode == 0, r.stderr
    s = mapless.Scene.load(out)
    assert len(s.obstacles) > 0
    r = cli("gen", "no-such-family", "--n", "4", "-o", str(out))
    assert r.returncode == 2 and "unknown family" in r.stderr and "Traceback" not in r.stderr
    r = cli("gen", "rects-wall", "--n", "16", "--param", "density=2", "-o", str(out))
    assert r.returncode == 2 and "density" in r.stderr and r.stderr.count("\n") == 1
