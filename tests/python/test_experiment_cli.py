"""`mapless experiment growth` end to end (small n range)."""

from __future__ import annotations

import json
import subprocess
import sys


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


def test_growth_on_the_adversary_fits_an_exponent_and_plots(tmp_path):
    out, js = tmp_path / "g.png", tmp_path / "g.json"
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "adversary:py-wall",
            "--n", "16..1024", "-o", str(out), "--json", str(js))
    assert r.returncode == 0, r.stderr
    d = json.loads(js.read_text())
    assert len(d["ns"]) == 7 and d["theorem"] == "sqrt(n)"
    lo, hi = d["ci"]
    assert lo < d["exponent"] < hi
    # Papadimitriou-Yannakakis: every deterministic strategy pays Omega(sqrt n) here; the sweep
    # pays O(sqrt n). On 16..1024 the fit must be near 1/2, far from 0 and from 1.
    assert 0.3 < d["exponent"] < 0.75, d["exponent"]
    assert out.stat().st_size > 1000


def test_growth_bad_input_is_one_line_exit_2():
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "no-such", "--n", "16..64")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "rects-wall", "--n", "64..16")
    assert r.returncode == 2 and "--n" in r.stderr


def test_growth_unknown_strategy_names_the_option():
    r = cli("experiment", "growth", "--strategy", "nope", "--family", "rects-wall", "--n", "16..32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --strategy: unknown strategy")


def test_versus_runs_both_on_the_same_scenes_and_reports_the_head_to_head(tmp_path):
    out, js = tmp_path / "c.png", tmp_path / "c.json"
    r = cli("experiment", "growth", "--strategy", "room-find", "--param", "version=recursive",
            "--versus", "room-find:version=nonrecursive", "--versus", "bug2", "--family", "room-comb",
            "--n", "16..256", "--seeds", "2", "--jobs", "2", "-o", str(out), "--json", str(js))
    assert r.returncode == 0, r.stderr
    d = json.loads(js.read_text())
    assert d["format"] == "mapless/comparison@1" and d["seeds"] == [0, 1] and d["mapless_version"]
    labels = [e["label"] for e in d["entries"]]
    assert labels == ["room-find (version=recursive)", "room-find (version=nonrecursive)", "bug2"]
    # The same scenes: one d(S) per (n, seed), shared by every entry's ratio.
    for e, fit in enumerate(d["fits"]):
        for i, n in enumerate(d["ns"]):
            for k in range(2):
                assert abs(fit["ratios"][i][k] - d["walked"][e][i][k] / d["optimum"][i][k]) < 1e-9
    # The head-to-head is walked[0] / walked[e] on the same scene.
    hh = d["head_to_head"]["bug2"]
    for (n, mean, lo, hi), i in zip(hh, range(len(d["ns"]))):
        q = [a / b for a, b in zip(d["walked"][0][i], d["walked"][2][i])]
        assert abs(mean - sum(q) / len(q)) < 1e-12 and lo == min(q) and hi == max(q)
    assert "walked room-find (version=recursive) / bug2" in r.stdout
    assert out.stat().st_size > 1000
    # jobs do not change results: one process gives the same distances.
    js1 = tmp_path / "c1.json"
    r = cli("experiment", "growth", "--strategy", "room-find", "--param", "version=recursive",
            "--versus", "room-find:version=nonrecursive", "--versus", "bug2", "--family", "room-comb",
            "--n", "16..256", "--seeds", "2", "--json", str(js1))
    assert r.returncode == 0, r.stderr
    assert json.loads(js1.read_text())["walked"] == d["walked"]


def test_versus_bad_spec_is_one_line_exit_2():
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "nope:x=1", "--family", "room-comb", "--n", "16..32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --versus: unknown strategy 'nope'")
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "greedy:x", "--family", "room-comb", "--n", "16..32")
    assert r.returncode == 2 and "--versus" in r.stderr and r.stderr.count("\n") == 1
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "greedy", "--jobs", "0", "--family", "room-comb", "--n", "16..32")
    assert r.returncode == 2 and "--jobs" in r.stderr


def test_versus_bad_parameter_names_the_option():
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "room-find:version=bogus", "--family", "room-comb", "--n", "16..32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --versus: strategy room-find: parameter version")
    r = cli("experiment", "growth", "--strategy", "room-find", "--param", "m=3", "--versus", "bug2", "--family", "room-comb", "--n", "16..32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --param: strategy room-find: unknown parameter")


def test_versus_keeps_going_when_runs_fail_and_says_so(tmp_path):
    # wall-sweep refuses a point target: its runs fail, bug2's are kept and fitted; exit code 1,
    # the JSON and the plot are written with the failures listed (nothing computed is lost).
    js, png = tmp_path / "f.json", tmp_path / "f.png"
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "wall-sweep", "--family", "rects-room",
            "--n", "16..64", "--seeds", "2", "--json", str(js), "-o", str(png))
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and "6 run(s) did not reach the target" in r.stdout
    d = json.loads(js.read_text())
    assert len(d["failures"]) == 6 and all("needs a wall target" in f for f in d["failures"])
    assert d["walked"][1] == [[None, None]] * 3 and all(w is not None for ws in d["walked"][0] for w in ws)
    assert d["fits"][0]["exponent"] is not None and d["fits"][1]["exponent"] is None
    assert png.stat().st_size > 1000


def test_growth_keeps_the_runs_that_reached_and_lists_the_others(tmp_path):
    js, png = tmp_path / "g.json", tmp_path / "g.png"
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "rects-room", "--n", "16..64",
            "--seeds", "2", "--json", str(js), "-o", str(png))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "no plot" in r.stdout and not png.exists()
    d = json.loads(js.read_text())
    assert len(d["failures"]) == 6 and d["exponent"] is None and d["ratios"] == [[], [], []]
