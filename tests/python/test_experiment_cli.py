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
