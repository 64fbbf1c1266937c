"""`mapless worst` (issue 17): the worst-scene search is reproducible, stores its trajectory,
counts its invalid candidates, writes its best scenes, and resumes after kill -9 into the very
search an uninterrupted run makes; the same search on Dask."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from mapless import _core
from mapless.bench.store import Store
from mapless.worst import WorstConfig, WorstError, propose_moves, propose_structural, search, snap_obstacle


def trajectory(db: str):
    con = sqlite3.connect(db)
    try:
        return con.execute("SELECT idx, generation, phase, move, parent, valid, why, scene_hash, reached, ratio, value"
                           " FROM worst_evals ORDER BY idx").fetchall()
    finally:
        con.close()


def small(**kw) -> WorstConfig:
    base = dict(strategy="greedy", family="staircase", n=24.0, evals=16, seed=3, popsize=4, mu=2)
    base.update(kw)
    return WorstConfig(**base)


def test_snap_and_moves_stay_on_the_lattice():
    o = snap_obstacle({"kind": "rect", "min": [0.4, 1.6], "max": [0.6, 3.5]})
    assert o == {"kind": "rect", "min": [0.0, 2.0], "max": [1.0, 4.0]}  # at least unit width
    assert snap_obstacle({"kind": "segment", "from": [0.5, -0.5], "to": [2.49, 2.51]})["to"] == [2.0, 3.0]
    import numpy as np

    rng = np.random.Generator(np.random.PCG64(1))
    scene = _core.generate("rects-wall", 32.0, 0, "{}")
    before = [json.dumps(o, sort_keys=True) for o in scene["obstacles"]]
    kinds = set()
    for _ in range(200):
        s, move = propose_moves(rng, scene, 32.0, 10 ** 6)
        kinds.update(m.split()[0] for m in move.split("; "))
        for o in s["obstacles"]:
            if json.dumps(o, sort_keys=True) in before:
                continue  # untouched
            pts = [o["min"], o["max"]] if o["kind"] == "rect" else o.get("vertices") or [o["from"], o["to"]]
            assert all(float(v).is_integer() for p in pts for v in p), (move, o)
        assert s["start"] == scene["start"] and s["target"] == scene["target"]
    assert kinds == {"move", "resize", "add", "remove"}



def test_structural_moves_stay_on_the_lattice_and_do_what_they_say():
    """The structural moves (copy, row, extend, align, close) keep every touched obstacle on the
    integer lattice and the start and target fixed; each kind appears; `align` puts the start's
    line through the rectangle k from one end; `close` makes two rectangles touch; a copy is
    the same rectangle moved by its size plus a gap."""
    import numpy as np

    rng = np.random.Generator(np.random.PCG64(2))
    scene = _core.generate("rects-wall", 32.0, 0, "{}")
    before = [json.dumps(o, sort_keys=True) for o in scene["obstacles"]]
    y = scene["start"][1]
    kinds = set()
    for _ in range(300):
        s, move = propose_structural(rng, scene, 32.0, 10 ** 6)
        kind = move.split()[0]
        kinds.add(kind)
        new = [o for o in s["obstacles"] if json.dumps(o, sort_keys=True) not in before]
        for o in new:
            assert all(float(v).is_integer() for p in (o["min"], o["max"]) for v in p), (move, o)
        assert s["start"] == scene["start"] and s["target"] == scene["target"]
        words = move.split()
        if kind == "align":
            o = s["obstacles"][int(words[1])]
            k = int(words[3])
            assert o["min"][1] < y < o["max"][1] or k == 0, (move, o)
            assert (o["max"][1] - y == k) if words[2] == "north" else (y - o["min"][1] == k), (move, o)
        elif kind == "close":
            o, q = s["obstacles"][int(words[1])], s["obstacles"][int(words[-1])]
            assert (o["max"][1] == q["min"][1]) if words[2] == "north" else (o["min"][1] == q["max"][1]), (move, o, q)
        elif kind == "copy":
            c, o = s["obstacles"][-1], snap_obstacle(scene["obstacles"][int(words[1])])
            w, h = o["max"][0] - o["min"][0], o["max"][1] - o["min"][1]
            dx, dy = c["min"][0] - o["min"][0], c["min"][1] - o["min"][1]
            assert (abs(dx) > w and dy == 0) or (dx == 0 and abs(dy) > h), (move, o, c)
            assert c["max"][0] - c["min"][0] == w and c["max"][1] - c["min"][1] == h
        elif kind == "row":
            assert len(s["obstacles"]) == len(scene["obstacles"]) + int(words[-1][1:])
    assert set(STRUCT) <= kinds, kinds
    # a bad --moves is one line
    with pytest.raises(WorstError, match="--moves"):
        search(small(moves="spiral"), ":memory:")


def test_structural_search_seeded_from_two_families(tmp_path):
    """A structural search starts from its family's scenes and those of --also-family, then
    proposes structural moves (stored with their names); the old searches' hash is unchanged."""
    assert small().search_hash() == WorstConfig(**{**small().__dict__}).search_hash()
    assert "moves" not in small().identity() and "also_families" not in small().identity()
    db = str(tmp_path / "s.sqlite")
    r = search(small(evals=24, family_scenes=2, moves="structural", also_families=["lopsided"]), db, jobs=1)
    rows = trajectory(db)
    fam = [m for (_, _, ph, m, *_rest) in rows if ph == "family"]
    assert fam == ["seed=3", "seed=4", "lopsided seed=3", "lopsided seed=4"]
    local = [m.split()[0] for (_, _, ph, m, *_rest) in rows if ph == "local"]
    assert set(local) & set(STRUCT), local
    assert r.evaluated == 24
    with pytest.raises(WorstError, match="nope"):
        search(small(also_families=["nope"]), str(tmp_path / "t.sqlite"))


STRUCT = ("copy", "row", "extend", "align", "close")

def test_search_is_reproducible_and_stores_its_trajectory(tmp_path):
    a, b = str(tmp_path / "a.sqlite"), str(tmp_path / "b.sqlite")
    ra = search(small(), a, jobs=1, out_dir=str(tmp_path / "out"))
    rb = search(small(), b, jobs=1)
    ta, tb = trajectory(a), trajectory(b)
    assert ta == tb and len(ta) == ra.proposed
    assert ra.evaluated == 16 and ra.stopped.startswith("done")
    phases = [r[2] for r in ta]
    assert phases[0] == "family" and "cma" in phases and "local" in phases
    # every candidate is counted once: run (valid), invalid or unreachable
    assert ra.evaluated + ra.invalid + ra.unreachable == ra.proposed
    assert sum(1 for r in ta if not r[5]) == ra.invalid + ra.unreachable
    assert all(r[6] for r in ta if not r[5])  # an invalid candidate says why
    with Store(a) as st:
        for r in ta:
            if r[5]:
                assert st.scene(r[7]) is not None  # its scene stored, its run too
        runs = st.conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        assert runs == len({r[7] for r in ta if r[5]})
        (srch,) = st.worst_searches()
        assert srch["stopped"].startswith("done") and srch["ended"] and json.loads(srch["config"])["seed"] == 3
    # the best scene file is a valid scene on which the strategy walks that ratio again
    best = ra.best[0]
    assert best.value == max(r[10] for r in ta if r[10] is not None)
    path = ra.files[0]
    scene = json.load(open(path))
    assert scene["worst"]["candidate"] == best.idx
    r = _core.run(json.dumps(scene), "greedy", "tactile", "{}", 3, None, None, True)
    assert r["ratio"] == pytest.approx(best.ratio, rel=1e-12)
    # another seed is another search
    rc = search(small(seed=4), a, jobs=1)
    assert rc.search_id != ra.search_id


def test_a_search_in_the_store_needs_resume(tmp_path):
    db = str(tmp_path / "a.sqlite")
    search(small(evals=6), db, jobs=1)
    with pytest.raises(WorstError, match="--resume"):
        search(small(evals=6), db, jobs=1)
    r = search(small(evals=6), db, jobs=1, resume=True)
    assert r.reused == r.proposed  # nothing run again


def test_interrupted_then_resumed_is_the_uninterrupted_search(tmp_path):
    ref, db = str(tmp_path / "ref.sqlite"), str(tmp_path / "cut.sqlite")
    cfg = small(strategy="bug2", family="rects-wall", n=32.0, evals=20)
    search(cfg, ref, jobs=1)
    part = search(cfg, db, jobs=1, stop_after=9)
    assert part.stopped.startswith("interrupted") and part.evaluated < 20
    done = search(cfg, db, jobs=1, resume=True)
    assert done.stopped.startswith("done") and done.reused >= 9
    assert trajectory(db) == trajectory(ref)


def test_bound_objective_and_bad_input(tmp_path):
    db = str(tmp_path / "a.sqlite")
    r = search(small(strategy="wall-sweep", objective="bound", evals=6), db, jobs=1)
    assert r.bound == pytest.approx(24 ** 0.5)
    assert r.best[0].value == pytest.approx(r.best[0].ratio / r.bound)
    with pytest.raises(WorstError, match="states no theorem bound"):
        search(small(objective="bound"), db, jobs=1)
    from mapless.cli import main

    for argv, where in [(["--strategy", "greedy", "--family", "nope", "--n", "16", "--evals", "4"], "nope"),
                        (["--strategy", "greedy", "--family", "staircase", "--n", "16", "--evals", "0"], "--evals"),
                        (["--strategy", "greedy", "--family", "staircase", "--n", "16", "--evals", "4",
                          "--objective", "bound"], "no theorem bound"),
                        (["--strategy", "tangent-bug", "--family", "staircase", "--n", "16", "--evals", "4"], "sensor")]:
        code = main(["worst", *argv, "--db", db, "--out", str(tmp_path / "o"), "--jobs", "1", "-q"])
        assert code == 2, argv


def count(db: str) -> int:
    con = sqlite3.connect(db, timeout=30)
    try:
        return con.execute("SELECT COUNT(*) FROM worst_evals").fetchone()[0]
    except sqlite3.OperationalError:
        return 0
    finally:
        con.close()


ARGS = ["--strategy", "bug2", "--family", "rects-wall", "--n", "48", "--evals", "150", "--seed", "5", "-q"]


def test_sigkill_mid_search_then_resume(tmp_path):
    db, ref = str(tmp_path / "cut.sqlite"), str(tmp_path / "ref.sqlite")
    cmd = [sys.executable, "-m", "mapless", "worst", *ARGS, "--out", str(tmp_path / "o")]
    p = subprocess.Popen(cmd + ["--db", db, "--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, start_new_session=True)
    deadline = time.time() + 120
    while count(db) < 20 and time.time() < deadline and p.poll() is None:
        time.sleep(0.02)
    assert p.poll() is None, "the search finished before it could be killed: raise --evals"
    os.killpg(p.pid, signal.SIGKILL)
    p.wait(timeout=30)
    p.stdout.close()
    p.stderr.close()
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    assert con.execute("SELECT ended, stopped FROM worst_searches").fetchall() == [(None, None)]
    cut = con.execute("SELECT COUNT(*) FROM worst_evals").fetchone()[0]
    con.close()
    r = subprocess.run(cmd + ["--db", db], capture_output=True, text=True)
    assert r.returncode == 2 and "--resume" in r.stderr
    r = subprocess.run(cmd + ["--db", db, "--resume", "--jobs", "2"], capture_output=True, text=True, timeout=600)
    assert r.returncode in (0, 1), r.stderr
    assert "done: 150 candidates run" in r.stdout
    r2 = subprocess.run(cmd + ["--db", ref, "--jobs", "1"], capture_output=True, text=True, timeout=600)
    assert r2.returncode in (0, 1), r2.stderr
    assert trajectory(db) == trajectory(ref) and len(trajectory(db)) > cut


def test_dask_search_is_the_local_search(tmp_path):
    pytest.importorskip("distributed")
    a, b = str(tmp_path / "a.sqlite"), str(tmp_path / "b.sqlite")
    search(small(evals=10), a, jobs=2)
    rb = search(small(evals=10), b, jobs=2, dask="local")
    assert trajectory(a) == trajectory(b)
    with Store(b) as st:
        assert st.experiments()[0]["executor"].startswith("dask:local")


def test_bench_spec_and_experiment_take_vision_range(tmp_path):
    """Issue 17: `vision:range=R` in bench specs and `mapless experiment`, checked as the core
    checks it (R a number >= 0), recorded as the sensor of each run."""
    from mapless.bench import parse_spec
    from mapless.bench.runner import run_bench
    from mapless.bench.spec import SpecError

    text = ('name = "range"\nsensors = ["vision:range=3", "vision"]\nseeds = 1\n'
            '[[strategies]]\nname = "tangent-bug"\n[[strategies]]\nname = "greedy"\n'
            '[[families]]\nname = "rects-wall"\nn = [16]\n')
    spec = parse_spec(text, path=str(tmp_path / "s.toml"))
    assert sorted({(t["strategy"], t["sensor"]) for t in spec.tasks}) == [
        ("greedy", "vision"), ("greedy", "vision:range=3"), ("tangent-bug", "vision"), ("tangent-bug", "vision:range=3")]
    db = str(tmp_path / "r.sqlite")
    with open(os.devnull, "w") as null:
        res = run_bench(spec, db, jobs=1, progress=False, out=null)
    assert res.ran == 4 and res.errors == 0
    con = sqlite3.connect(db)
    rows = con.execute("SELECT sensor, reached, run FROM runs WHERE strategy = 'tangent-bug' ORDER BY sensor").fetchall()
    con.close()
    assert [r[0] for r in rows] == ["vision", "vision:range=3"] and all(r[1] for r in rows)
    import zlib

    assert json.loads(zlib.decompress(rows[1][2]))["sensor"] == "vision:range=3"
    for bad in ["vision:range=-1", "vision:range=x", "vision:radius=3", "sonar"]:
        with pytest.raises(SpecError, match="sensor"):
            parse_spec(text.replace('"vision:range=3"', json.dumps(bad)), path=str(tmp_path / "s.toml"))
    r = subprocess.run([sys.executable, "-m", "mapless", "experiment", "growth", "--strategy", "tangent-bug",
                        "--family", "rects-wall", "--n", "16..32", "--seeds", "1", "--sensor", "vision:range=2",
                        "--json", str(tmp_path / "g.json")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "g.json").read_text())["sensor"] == "vision:range=2"
    r = subprocess.run([sys.executable, "-m", "mapless", "experiment", "growth", "--strategy", "tangent-bug",
                        "--family", "rects-wall", "--n", "16..32", "--sensor", "vision:range=-2"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "vision:range=R" in r.stderr.strip().splitlines()[-1]


WORST = os.path.join(os.path.dirname(__file__), "..", "..", "bench", "worst", "scenes")


@pytest.mark.parametrize("name", ["worst-wall-sweep-staircase-n256-1", "worst-wall-sweep-rects-wall-n128-1",
                                  "worst-point-to-point-rects-point-n128-1", "worst-room-find-room-comb-n128-1"])
def test_found_worst_scenes_stay_within_the_theorem_bound(name):
    """The worst scenes `mapless worst` found for the strategies with a theorem
    (bench/worst/evidence.py): each one reproduces its ratio, and that ratio is within 2x the
    theorem's curve at its n (found: at most 1.56x). A strategy change that makes one of them
    worse than that fails here, by name."""
    from mapless.worst import theorem_bound

    path = os.path.join(WORST, name + ".json")
    scene = json.load(open(path))
    w = scene["worst"]
    r = _core.run(json.dumps(scene), w["strategy"], w["sensor"], json.dumps(w["params"]), w["seed"], None, None, True)
    assert r["reached"], r["reason"]
    assert r["assumptions_met"], r["assumptions_broken"]  # inside the theorem's model
    assert r["ratio"] == pytest.approx(w["ratio"], rel=1e-9)
    bound = theorem_bound(w["strategy"], w["params"], w["n"])
    assert r["ratio"] <= 2.0 * bound, (r["ratio"], bound)


def test_dask_unreachable_scheduler_is_one_line(tmp_path, capsys):
    from mapless.cli import main

    code = main(["worst", "--strategy", "greedy", "--family", "staircase", "--n", "16", "--evals", "4",
                 "--db", str(tmp_path / "x.sqlite"), "--out", str(tmp_path / "o"), "--dask", "tcp://127.0.0.1:9",
                 "--dask-timeout", "2", "-q"])
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert code == 2 and err.startswith("mapless: error: --dask: cannot reach the Dask scheduler")
