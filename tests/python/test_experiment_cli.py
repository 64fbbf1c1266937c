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



def test_runs_that_fail_are_listed_and_the_rest_kept(tmp_path):
    # A budget of 20 motions stops some runs before the target: they are listed and left out of
    # the fits, the others are fitted, the JSON and the plot are written, exit code 1.
    js, png = tmp_path / "f.json", tmp_path / "f.png"
    r = cli("experiment", "growth", "--strategy", "bug2", "--versus", "greedy", "--family", "rects-room",
            "--n", "16..64", "--seeds", "3", "--max-motions", "20", "--json", str(js), "-o", str(png))
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and "did not reach the target; the fits use the others" in r.stdout
    d = json.loads(js.read_text())
    assert d["failures"] and all("budget" in f for f in d["failures"])
    failed = sum(w is None for e in d["walked"] for ws in e for w in ws)
    assert failed == len(d["failures"]) and failed < 2 * 3 * 3
    for e, fit in enumerate(d["fits"]):
        kept = [[w / o for w, o in zip(ws, os_) if w is not None] for ws, os_ in zip(d["walked"][e], d["optimum"])]
        assert [len(x) for x in fit["ratios"]] == [len(x) for x in kept]
    assert png.stat().st_size > 1000
    # The same in the single-strategy mode.
    js1 = tmp_path / "g.json"
    r = cli("experiment", "growth", "--strategy", "greedy", "--family", "rects-room", "--n", "16..64",
            "--seeds", "3", "--max-motions", "20", "--json", str(js1))
    assert r.returncode == 1 and "Traceback" not in r.stderr
    g = json.loads(js1.read_text())
    assert g["failures"] and sum(len(x) for x in g["ratios"]) + len(g["failures"]) == 9


def test_strategy_that_cannot_run_on_the_family_is_bad_input():
    for args in (["--strategy", "wall-sweep"], ["--strategy", "bug2", "--versus", "wall-sweep"]):
        r = cli("experiment", "growth", *args, "--family", "rects-room", "--n", "16..64")
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and "needs a wall target" in r.stderr, r.stderr
    r = cli("experiment", "growth", "--strategy", "bug2", "--family", "rects-room", "--n", "16")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --n: an exponent needs at least two values")
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "adversary:py-wall", "--family-param", "zz=3", "--n", "16,32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --family-param: adversary:py-wall takes no parameters")
    r = cli("experiment", "growth", "--strategy", "bug2", "--family", "rects-room", "--family-param", "ratio=0", "--n", "16,32")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: rects-room: ") and "ratio" in r.stderr


def test_windows_use_the_theorem_of_the_strategy_parameters(tmp_path):
    js = tmp_path / "w.json"
    r = cli("experiment", "growth", "--strategy", "room-find", "--param", "version=nonrecursive", "--family", "room-comb",
            "--n", "16,32,64,128", "--seeds", "1", "--json", str(js))
    assert r.returncode == 0, r.stderr
    d = json.loads(js.read_text())
    assert d["theorem"] == "sqrt(n)" and d["windows"] and all(abs(w["theorem_exponent"] - 0.5) < 1e-9 for w in d["windows"])


def test_growth_on_cuboid3_takes_the_3d_registry_and_the_bracket(tmp_path):
    # §7, Theorem 7.1: the 3-D registry's greedy on adversary:cuboid3 (tactile), walked/upper and
    # walked/lower of the certified bracket; both grow (Ω(n^{2/3}) for every deterministic strategy).
    fits = {}
    for measure in ("ratio", "ratio-upper", "per-n"):
        js = tmp_path / f"{measure}.json"
        r = cli("experiment", "growth", "--strategy", "greedy", "--family", "adversary:cuboid3", "--n", "8..64",
                "--measure", measure, "--json", str(js))
        assert r.returncode == 0, r.stderr
        fits[measure] = json.loads(js.read_text())
        assert fits[measure]["measure"] == measure and len(fits[measure]["ns"]) == 4
    lo = [r[0] for r in fits["ratio"]["ratios"]]
    hi = [r[0] for r in fits["ratio-upper"]["ratios"]]
    per_n = [r[0] for r in fits["per-n"]["ratios"]]
    assert all(a <= b for a, b in zip(lo, hi)), (lo, hi)
    assert all(b <= p * 1.0000001 for b, p in zip(hi, per_n)), "lower >= n: walked/lower <= walked/n"
    assert 0.3 < fits["ratio"]["exponent"] < 1.0, fits["ratio"]["exponent"]


def test_growth_on_prisms_fits_walked_per_n_and_the_3d_spiral_has_its_theorem():
    r = cli("experiment", "growth", "--strategy", "spiral", "--family", "cylinders-wall", "--n", "8,16", "--seeds", "2",
            "--measure", "per-n")
    assert r.returncode == 0, r.stderr
    assert "walked/n ~ n^" in r.stdout and "theorem n^(2/3)" in r.stdout
    # A 2-D strategy is not in the 3-D registry: named, exit 2.
    r = cli("experiment", "growth", "--strategy", "wall-sweep", "--family", "cuboids-wall", "--n", "8,16")
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: --strategy: unknown strategy 'wall-sweep'")
    r = cli("experiment", "growth", "--strategy", "spiral", "--family", "cuboids-wall", "--n", "8,16",
            "--measure", "per-n", "--versus", "greedy")
    assert r.returncode == 2 and "--measure" in r.stderr
