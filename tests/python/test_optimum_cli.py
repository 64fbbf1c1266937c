"""`mapless optimum` and `mapless import movingai` from the command line."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import mapless
from conftest import EXAMPLES

MAPS = os.environ.get("MAPLESS_MAPS", "")


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


def test_optimum_prints_exact_length_and_json():
    r = cli("optimum", str(EXAMPLES / "sealed.json"))
    assert r.returncode == 0, r.stderr
    assert "d(S) = 25.6963839252" in r.stdout and "(exact)" in r.stdout
    r = cli("optimum", str(EXAMPLES / "sealed.json"), "--json")
    d = json.loads(r.stdout)
    assert d["optimum_kind"] == "exact"
    assert d["path"][0] == [0.0, 0.0] and d["path"][-1] == [20.0, 0.0]
    assert d["optimum"] == pytest.approx(52 ** 0.5 + 10 + 72 ** 0.5, rel=1e-12)


def test_optimum_unreachable_is_said_not_infinite():
    r = cli("optimum", str(EXAMPLES / "unreachable.json"))
    assert r.returncode == 0 and "unreachable" in r.stdout
    d = json.loads(cli("optimum", str(EXAMPLES / "unreachable.json"), "--json").stdout)
    assert d["optimum_kind"] == "unreachable" and d["optimum"] is None


def test_optimum_bad_scene_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "mapless/scene@1", "start": [0, 0]')
    r = cli("optimum", str(bad))
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and str(bad) in r.stderr and "Traceback" not in r.stderr


@pytest.mark.skipif(not os.path.isdir(MAPS), reason="MAPLESS_MAPS not set (scripts/test.sh sets it)")
def test_import_movingai_query_and_all(tmp_path):
    m = os.path.join(MAPS, "arena.map")
    r = cli("import", "movingai", m, "--query", "10", "-o", str(tmp_path / "one"))
    assert r.returncode == 0, r.stderr
    files = os.listdir(tmp_path / "one")
    assert len(files) == 1
    s = mapless.Scene.load(tmp_path / "one" / files[0])
    assert s.touching == "sealed" and s.bounds == {"min": [0.0, 0.0], "max": [49.0, 49.0]}
    # The published Euclidean optimum for query 10 (shared/maps/arena.euclid.csv).
    import csv

    rows = list(csv.DictReader(open(os.path.join(MAPS, "arena.euclid.csv"))))
    ref = float(rows[10]["polyanya_ref_len"])
    assert mapless.optimum(s)["optimum"] == pytest.approx(ref, abs=1e-4)
    r = cli("import", "movingai", m, "--all", "-o", str(tmp_path / "all"))
    assert r.returncode == 0 and len(os.listdir(tmp_path / "all")) == 160


def test_import_movingai_errors_name_the_file(tmp_path):
    r = cli("import", "movingai", str(tmp_path / "missing.map"), "-o", str(tmp_path))
    assert r.returncode == 2 and "missing.map" in r.stderr and "Traceback" not in r.stderr
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight x\n")
    (tmp_path / "bad.map.scen").write_text("version 1\n")
    r = cli("import", "movingai", str(bad), "-o", str(tmp_path / "o"))
    assert r.returncode == 2 and r.stderr.startswith("mapless: error: ") and "Traceback" not in r.stderr
