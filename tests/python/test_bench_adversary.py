"""Online adversaries as bench families: `adversary:NAME` runs the strategy against the adversary,
stores the scene it committed, and measures d(S) on that scene; sensors the adversary refuses are
skipped with a warning."""

from __future__ import annotations

import os
import warnings


import mapless
from mapless.bench import parse_spec
from mapless.bench.runner import run_bench
from mapless.bench.store import Store
from mapless.cli import main

SPEC = """
name = "adv"
sensors = ["tactile", "vision"]
seeds = 1
[[strategies]]
name = "wall-sweep"
[[strategies]]
name = "bug2"
[[families]]
name = "adversary:py-wall"
n = [16, 64, 256]
"""


def test_adversary_family_runs_store_the_committed_scene(tmp_path):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        spec = parse_spec(SPEC, path=str(tmp_path / "adv.toml"))
    assert any("does not take the vision sensor" in str(x.message) for x in w)
    assert sorted((t["strategy"], t["sensor"], t["n"]) for t in spec.tasks) == sorted(
        (s, "tactile", n) for s in ("wall-sweep", "bug2") for n in (16, 64, 256))
    db = str(tmp_path / "a.sqlite")
    run_bench(spec, db, jobs=1, progress=False, out=open(os.devnull, "w"))
    with Store(db, readonly=True) as st:
        rows = list(st.rows(["strategy", "n", "walked", "optimum", "ratio", "reached", "scene_hash"]))
        assert len(rows) == 6 and all(r["reached"] for r in rows)
        for r in rows:
            scene = st.scene(r["scene_hash"])
            # The committed scene is the one the direct API commits, d(S) is measured on it, and
            # the strategy replays on it as a static scene with the same walk.
            direct = mapless.run_adversary("py-wall", r["n"], r["strategy"])
            assert abs(direct.walked - r["walked"]) <= 1e-9 * r["walked"]
            assert scene["obstacles"] == direct.scene.to_dict()["obstacles"]
            assert abs(mapless.optimum(scene)["optimum"] - r["optimum"]) <= 1e-9 * r["optimum"]
            assert abs(r["ratio"] - r["walked"] / r["optimum"]) <= 1e-12 * r["ratio"]
            replay = mapless.run(scene, r["strategy"], optimum=False)
            assert abs(replay.walked - r["walked"]) <= 1e-9 * r["walked"]


def test_adversary_family_takes_no_parameters(tmp_path, capsys):
    p = tmp_path / "bad.toml"
    p.write_text(SPEC.replace('n = [16, 64, 256]', 'n = [16]\nparams = { width = 2 }'))
    code = main(["bench", str(p), "--db", str(tmp_path / "x.sqlite")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert "families[0].params.width" in err and "no parameter" in err


def test_family_sensors_restrict_quietly_and_are_checked(tmp_path, capsys):
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        spec = parse_spec(SPEC.replace('n = [16, 64, 256]', 'n = [16]\nsensors = ["tactile"]'), path=str(tmp_path / "a.toml"))
    assert not [x for x in w if "sensor" in str(x.message)]
    assert {t["sensor"] for t in spec.tasks} == {"tactile"} and len(spec.tasks) == 2
    p = tmp_path / "bad.toml"
    p.write_text(SPEC.replace('n = [16, 64, 256]', 'n = [16]\nsensors = ["vision"]'))
    code = main(["bench", str(p), "--db", str(tmp_path / "x.sqlite")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert "families[0].sensors" in err and "does not take the vision sensor" in err


def test_a_spec_budget_applies_to_adversary_runs(tmp_path):
    spec = parse_spec(SPEC.replace('seeds = 1', 'seeds = 1\nbudget = { max_motions = 5 }').replace(
        'n = [16, 64, 256]', 'n = [64]\nsensors = ["tactile"]'), path=str(tmp_path / "b.toml"))
    db = str(tmp_path / "b.sqlite")
    run_bench(spec, db, jobs=1, progress=False, out=open(os.devnull, "w"))
    with Store(db, readonly=True) as st:
        rows = list(st.rows(["strategy", "reached", "reason", "motions"]))
    assert len(rows) == 2 and all(not r["reached"] and "budget" in r["reason"] and r["motions"] <= 5 for r in rows), rows
