"""§9's mazes from Python and the CLI: `experiment growth --by vertices`, adversary:maze7, the maze
families (the Rust tests, crates/mapless-core/tests/maze7.rs and maze_families.rs, hold the
theorem's checks; these check the front end)."""

from __future__ import annotations

import json
import subprocess
import sys

import mapless
from mapless.experiments import Entry
from mapless.experiments.vertices import VERTEX_BOUNDS, by_vertices, vertex_count


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


def test_by_vertices_on_the_adversary_pays_theorem_9_1(tmp_path):
    out, js = tmp_path / "v.png", tmp_path / "v.json"
    r = cli("experiment", "growth", "--by", "vertices", "--strategy", "bug2", "--versus", "greedy",
            "--family", "adversary:maze7", "--n", "20,40,60", "--sensor", "vision", "-o", str(out), "--json", str(js))
    # greedy loops in the maze (it says so): the run exits 1 listing it, bug2's points are kept
    assert r.returncode == 1, r.stderr
    assert "greedy on adversary:maze7 n=20 seed=0 did not reach the target" in r.stdout
    d = json.loads(js.read_text())
    assert d["format"] == "mapless/growth-vertices@1"
    bug2 = d["points"][0]
    assert [p["vertices"] for p in bug2] == [6 * 2 + 10, 6 * 4 + 10, 6 * 6 + 10]
    lower = VERTEX_BOUNDS["9.1"][1]
    assert all(p["ratio"] >= lower(p["vertices"]) for p in bug2), bug2
    assert d["fits"][0]["slope"] > 1 / 6  # grows at least like the bound
    assert out.stat().st_size > 1000


def test_by_vertices_random_maze7_in_python():
    g = by_vertices([Entry("bug2")], "maze7", [20, 40], seeds=8, sensor="tactile")
    assert not g.failures
    vs = sorted({v for _, _, v, _ in g.points[0]})
    assert vs == [22, 34]
    # Over the seeds the open passage varies, and with it bug2's ratio.
    rs = [r for _, _, v, r in g.points[0] if v == 34]
    assert max(rs) > 2 * min(rs)


def test_bound_needs_by_vertices_and_bad_bound_is_exit_2():
    r = cli("experiment", "growth", "--strategy", "bug2", "--family", "maze7", "--n", "20,40", "--bound", "9.1")
    assert r.returncode == 2 and "--bound" in r.stderr and "Traceback" not in r.stderr
    r = cli("experiment", "growth", "--by", "vertices", "--strategy", "bug2", "--family", "maze7", "--n", "20,40",
            "--bound", "3V")
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_maze_families_and_adversary_are_listed_and_count_vertices():
    names = {f["name"] for f in mapless.families()}
    assert {"maze7", "perfect-maze", "spiral", "cup-comb"} <= names
    assert "maze7" in mapless.adversaries()
    s = mapless.generate("maze7", 40.0, seed=3, passages=9)
    assert vertex_count(s.to_dict()) == 6 * 9 + 10
    r = mapless.run_adversary("maze7", 50.0, "bug2", sensor="vision")
    assert r.reached and vertex_count(r.scene.to_dict()) == 6 * 5 + 10
