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


SPEC3 = """
name = "three"
sensors = ["tactile", "vision"]
seeds = 1
[[strategies]]
name = "spiral"
[[strategies]]
name = "greedy"
[[strategies]]
name = "wall-sweep"
[[families]]
name = "adversary:cuboid3"
n = [8, 16]
[[families]]
name = "cuboids-wall"
n = [8]
[[families]]
name = "rects-wall"
n = [8]
"""


def test_a_spec_mixes_2d_and_3d_pairing_each_strategy_with_its_dimension(tmp_path):
    # §7: the 3-D registry's spiral runs on 3-D families and adversary:cuboid3 (tactile only: vision
    # is skipped with a warning), never on 2-D ones; wall-sweep (2-D only) never on 3-D ones; greedy
    # (in both registries) on both. Each 3-D row carries d(S)'s certified bracket (exact where s sees
    # the plane, e.g. cuboids-wall n = 8 seed 0).
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        spec = parse_spec(SPEC3, path=str(tmp_path / "three.toml"))
    msgs = [str(x.message) for x in w]
    assert any("adversary:cuboid3 does not take the vision sensor" in m for m in msgs), msgs
    assert any("strategy spiral does not run on 2-D scenes" in m for m in msgs), msgs
    assert any("strategy wall-sweep does not run on 3-D scenes" in m for m in msgs), msgs
    got = sorted((t["family"], t["strategy"], t["sensor"]) for t in spec.tasks if t["n"] == 8)
    want = sorted([("adversary:cuboid3", s, "tactile") for s in ("spiral", "greedy")]
                  + [("cuboids-wall", s, x) for s in ("spiral", "greedy") for x in ("tactile", "vision")]
                  + [("rects-wall", s, x) for s in ("greedy", "wall-sweep") for x in ("tactile", "vision")])
    assert got == want
    db = str(tmp_path / "t.sqlite")
    run_bench(spec, db, jobs=1, progress=False, out=open(os.devnull, "w"))
    with Store(db, readonly=True) as st:
        rows = list(st.rows(["family", "strategy", "reached", "optimum_kind", "optimum_lower", "optimum_upper", "walked"]))
    three = [r for r in rows if r["family"] != "rects-wall"]
    assert three and all(r["reached"] and r["optimum_kind"] in ("bounds", "exact") for r in three), three
    assert any(r["optimum_kind"] == "bounds" for r in three), three
    assert all(r["optimum_lower"] <= r["optimum_upper"] <= r["walked"] * (1 + 1e-9) for r in three), three
