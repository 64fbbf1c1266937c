"""Issue 19: hostile inputs through the CLI (tests/bad_inputs/expected.json: each case's argv and
its exact one-line message, exit 2), atomic writes, and workers that die with their parent."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import pytest

import mapless
from mapless.atomic import atomic_write

HERE = os.path.dirname(os.path.abspath(__file__))
D = os.path.relpath(os.path.join(HERE, "..", "bad_inputs"))
CASES = json.load(open(os.path.join(D, "expected.json")))


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input_gives_its_one_line_message(name, tmp_path):
    case = CASES[name]
    argv = []
    for x in case["argv"]:
        if x.startswith("{tmpcopy:"):
            f = x[len("{tmpcopy:"):-1]
            shutil.copy(os.path.join(D, f), tmp_path / f)
            x = str(tmp_path / f)
        argv.append(x.replace("{dir}", D).replace("{tmp}", str(tmp_path)))
    p = subprocess.run([sys.executable, "-m", "mapless", *argv], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    err = p.stderr.replace(D, "{dir}").replace(str(tmp_path), "{tmp}").strip()
    assert err == case["stderr"]
    assert "Traceback" not in p.stderr and "panicked" not in p.stderr


def test_foreign_sqlite_is_left_untouched(tmp_path):
    db = tmp_path / "f.sqlite"
    shutil.copy(os.path.join(D, "foreign.sqlite"), db)
    before = db.read_bytes()
    subprocess.run([sys.executable, "-m", "mapless", "bench", "--default", "--db", str(db)], capture_output=True, timeout=120)
    assert db.read_bytes() == before


@pytest.mark.parametrize("call", [
    lambda: mapless.generate("rects-point", 1e308),
    lambda: mapless.generate("rects-point", 64, seed=-1),
    lambda: mapless.generate("rects-point", 64, seed=1.5),
    lambda: mapless.generate("bricks", 64, brick_h=1e-300),
    lambda: mapless.run({"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [1, 0]},
                         "obstacles": []}, max_motions=2**64),
])
def test_python_api_errors_are_mapless_errors(call):
    with pytest.raises(mapless.MaplessError):
        call()


def test_experiment_api_refuses_zero_seeds_and_jobs():
    from mapless import experiments

    with pytest.raises(mapless.MaplessError, match="seeds"):
        experiments.growth("bug2", "rects-point", [16, 32], seeds=0)
    with pytest.raises(mapless.MaplessError, match="jobs"):
        experiments.compare([experiments.Entry("bug2", {})], "rects-point", [16, 32], seeds=1, jobs=0)


def test_deep_nesting_is_a_scene_error():
    d: dict = {}
    for _ in range(100_000):
        d = {"a": d}
    with pytest.raises(mapless.SceneError, match="nested too deeply"):
        mapless.Scene.from_dict(d)


def test_wall_normals_at_the_limits_are_normalised_exactly():
    for normal, d in [([1e308, 1e308], 200 ** 0.5), ([1e-320, 0], 20.0)]:
        sc = {"format": "mapless/scene@1", "start": [0, 0],
              "target": {"kind": "wall", "point": [10, 10] if normal[1] else [20, 0], "normal": normal}, "obstacles": []}
        o = mapless.optimum(sc)
        assert o["optimum_kind"] == "exact" and o["optimum"] == pytest.approx(d, rel=1e-15)


def test_target_equal_to_start_has_ratio_and_spl():
    sc = {"format": "mapless/scene@1", "start": [3, 4], "target": {"kind": "point", "at": [3, 4]}, "obstacles": []}
    r = mapless.run(sc, "bug2")
    assert r.optimum == 0 and str(r.optimum) == "0.0" and r.ratio == 1.0 and r.get("spl") == 1.0


def test_atomic_write_leaves_the_old_file_when_interrupted(tmp_path):
    out = tmp_path / "o.csv"
    out.write_text("old\n")
    with pytest.raises(RuntimeError):
        with atomic_write(str(out)) as f:
            f.write("partial")
            raise RuntimeError("killed")
    assert out.read_text() == "old\n"
    assert os.listdir(tmp_path) == ["o.csv"]


def test_kill_9_of_a_local_bench_leaves_no_workers(tmp_path):
    psutil = pytest.importorskip("psutil")
    p = subprocess.Popen([sys.executable, "-m", "mapless", "bench", "--default", "--db", str(tmp_path / "r.sqlite"),
                          "--jobs", "2"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    kids = []
    while time.time() < deadline:
        kids = psutil.Process(p.pid).children(recursive=True)
        if len(kids) >= 3:  # resource tracker + 2 workers
            break
        time.sleep(0.1)
    assert len(kids) >= 2, "the pool did not start"
    time.sleep(1.0)
    os.kill(p.pid, signal.SIGKILL)
    p.wait(timeout=30)
    deadline = time.time() + 30
    while time.time() < deadline and any(k.is_running() and k.status() != psutil.STATUS_ZOMBIE for k in kids):
        time.sleep(0.2)
    alive = [k.pid for k in kids if k.is_running() and k.status() != psutil.STATUS_ZOMBIE]
    assert alive == [], f"orphans left: {alive}"


def test_two_concurrent_resumes_split_the_work(tmp_path):
    """Two `bench --resume` on one store at once: every run stored once, and neither bench ran
    them all (each claims a run in the store before handing it to a worker)."""
    import re
    import sqlite3
    import textwrap

    spec = tmp_path / "spec.toml"
    spec.write_text(textwrap.dedent("""
        name = "split"
        seeds = 24
        [[strategies]]
        name = "bug2"
        [[strategies]]
        name = "greedy"
        [[families]]
        name = "rects-point"
        n = [128, 256]
        """))
    db = str(tmp_path / "r.sqlite")
    cmd = [sys.executable, "-m", "mapless", "bench", str(spec), "--db", db, "--jobs", "1", "--resume"]
    a = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    b = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    outs = [p.communicate(timeout=300) for p in (a, b)]
    assert a.returncode == 0 and b.returncode == 0, outs
    ran = [int(re.search(r"(\d+) runs in", out).group(1)) for out, _ in outs]
    con = sqlite3.connect(db)
    total, distinct = con.execute("SELECT COUNT(*), COUNT(DISTINCT key) FROM runs").fetchone()
    assert total == distinct == 2 * 2 * 2 * 24  # strategies × n × sensors × seeds
    assert sum(ran) == total, ran  # every run done once between the two (both would do all without claims)
    assert con.execute("SELECT COUNT(*) FROM claims").fetchone()[0] == 0
    con.close()


def test_a_claim_of_a_dead_bench_is_taken_over(tmp_path):
    from mapless.bench.store import Store

    with Store(str(tmp_path / "r.sqlite")) as st:
        import socket

        dead = f"{socket.gethostname()}:{2**22 + 12345}:00"
        assert st.claim("k1", dead)
        assert st.claim("k2", "otherhost:1:00")
        assert not st.claim("k2", "me:1:00")
        assert st.claim("k1", "me:1:00")  # the dead owner's claim is taken over


# -- kill -9 while an output is being written: the old file or the whole new one, never a part --

_KILL_SPEC = """
name = "killed-outputs"
seeds = 6
[[strategies]]
name = "bug2"
[[strategies]]
name = "greedy"
[[families]]
name = "rects-point"
n = [64, 128]
"""


@pytest.fixture(scope="module")
def small_store(tmp_path_factory):
    d = tmp_path_factory.mktemp("killstore")
    (d / "spec.toml").write_text(_KILL_SPEC)
    db = str(d / "r.sqlite")
    p = subprocess.run([sys.executable, "-m", "mapless", "bench", str(d / "spec.toml"), "--db", db, "--jobs", "1"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return db


def _kill_while_writing(argv, out, tmp_path, settle=0.0):
    """Start `mapless ARGV`, kill -9 it as soon as its temporary output file appears (plus
    `settle` seconds), and return whether the kill landed before the process finished."""
    p = subprocess.Popen([sys.executable, "-m", "mapless", *argv], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    prefix = "." + os.path.basename(out) + "."
    deadline = time.time() + 120
    while time.time() < deadline and p.poll() is None:
        if any(f.startswith(prefix) for f in os.listdir(tmp_path)):
            if settle:
                time.sleep(settle)
            break
        time.sleep(0.002)
    landed = p.poll() is None
    if landed:
        os.kill(p.pid, signal.SIGKILL)
    p.wait(timeout=30)
    return landed


@pytest.mark.parametrize("kind", ["report-html", "report-md", "csv", "parquet"])
def test_kill_9_while_writing_leaves_the_old_output_or_the_whole_new_one(kind, small_store, tmp_path):
    ext = {"report-html": "html", "report-md": "md", "csv": "csv", "parquet": "parquet"}[kind]
    out = str(tmp_path / f"out.{ext}")
    argv = (["report", small_store, "-o", out] if kind.startswith("report")
            else ["export", small_store, f"--{ext}", out])
    # the whole output, written once without a kill
    subprocess.run([sys.executable, "-m", "mapless", *argv], check=True, capture_output=True, timeout=300)
    whole = open(out, "rb").read()
    landed = 0
    # the listed settle times, then more immediate kills (up to 30 trials) until three have landed: a
    # quick writer (the Markdown report) can finish before the kill on a loaded machine
    settles = [0.0, 0.0, 0.01, 0.05, 0.2, 0.5] + [0.0] * 24
    for trial, settle in enumerate(settles):
        if trial >= 6 and landed >= 3:
            break
        with open(out, "wb") as f:
            f.write(b"OLD")
        landed += _kill_while_writing(argv, out, tmp_path, settle)
        got = open(out, "rb").read()
        if kind == "report-html":  # the page embeds the time it was made: compare its shape
            assert got == b"OLD" or (got.startswith(whole[:15]) and got.rstrip().endswith(b"</html>")), (trial, got[-80:])
        elif kind == "report-md":
            assert got == b"OLD" or len(got) == len(whole), (trial, len(got), len(whole))
        else:
            assert got in (b"OLD", whole), (trial, len(got), len(whole))
    assert landed >= 3, "the kills all came too late to test anything"


def test_plot_of_a_scene_with_a_10_mb_name_is_quick_and_cut(tmp_path):
    d = mapless.Scene.load(os.path.join(HERE, "..", "..", "examples", "scenes", "wall.json")).to_dict()
    d["name"] = "n" * 10_000_000
    f = tmp_path / "big-name.json"
    f.write_text(json.dumps(d))
    # a hang guard, not a timing test: before the cut this ran for minutes
    p = subprocess.run([sys.executable, "-m", "mapless", "plot", str(f), "-o", str(tmp_path / "p.svg")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    svg = (tmp_path / "p.svg").read_text()
    assert "n" * 79 + "…" in svg or "…" in svg
    assert "n" * 200 not in svg


def test_a_scene_is_parsed_once_per_run(monkeypatch):
    """Scene.load parses and validates in the core once; run, optimum, check and World use the
    parsed scene's handle, not a second parse of its JSON."""
    from mapless import _core

    calls = {"n": 0}
    real = _core.load_scene_handle

    def counting(text):
        calls["n"] += 1
        return real(text)

    monkeypatch.setattr(_core, "load_scene_handle", counting)
    sc = mapless.Scene.load(os.path.join(HERE, "..", "..", "examples", "scenes", "wall.json"))
    assert calls["n"] == 1
    r = mapless.run(sc, "bug2", sensor="vision")
    mapless.optimum(sc)
    mapless.check(sc, "wall-sweep")
    mapless.World(sc).robot()
    assert calls["n"] == 1
    assert r.walked == mapless.run(sc.to_dict(), "bug2", sensor="vision").walked
    import pickle

    again = pickle.loads(pickle.dumps(sc))  # a worker's copy: the dict travels, a handle is made there
    assert again == sc and mapless.run(again, "bug2", sensor="vision").walked == r.walked


def _store_variant(src, dst, sql):
    import sqlite3

    shutil.copy(src, dst)
    c = sqlite3.connect(dst)
    c.execute(sql)
    c.commit()
    c.close()
    return dst


def test_stores_and_files_at_the_limits_give_their_one_line(small_store, tmp_path):
    """Issue 19's remaining classes, each pinned to its exact line (exit 2, no traceback): a database
    path that is a /proc file or under a read-only file system, a run blob that is not zlib, a text
    ratio, a truncated database, /dev/zero as a scene."""
    import sqlite3

    t = str(tmp_path)
    spec = tmp_path / "spec.toml"
    spec.write_text(_KILL_SPEC)
    # every run blob broken: the report reads the blobs of the runs it draws (which ones is its choice)
    blob = _store_variant(small_store, t + "/blob.sqlite", "update runs set run = x'00112233'")
    text = _store_variant(small_store, t + "/text.sqlite", "update runs set ratio = 'abc'")
    with open(small_store, "rb") as f, open(t + "/trunc.sqlite", "wb") as g:
        g.write(f.read(3000))
    with sqlite3.connect(text) as c:
        text_first = c.execute("select min(id) from runs where ratio = 'abc'").fetchone()[0]
    cases = [
        (["bench", str(spec), "--db", "/proc/version"],
         "/proc/version: cannot open or write the database (unable to open database file; is the folder writable?)"),
        (["bench", str(spec), "--db", "/proc/sys/results.sqlite"],
         "/proc/sys/results.sqlite: cannot open or write the database (unable to open database file; is the folder writable?)"),
        (["report", blob, "-o", t + "/r.html"],
         re.compile(re.escape(f"{blob}: cannot read the store (runs.run of id ") + r"\d+" + re.escape(
             ": not a compressed JSON blob (Error -3 while decompressing data: incorrect header check))"))),
        (["report", text, "-o", t + "/r.md"],
         f"{text}: cannot read the store (runs.ratio of run {text_first}: expected a number, got str)"),
        (["export", text, "--parquet", t + "/o.parquet"],
         f"{t}/o.parquet: runs.ratio of run {text_first}: expected a number, got str"),
        (["export", text, "--csv", t + "/o.csv"], f"{t}/o.csv: runs.ratio of run {text_first}: expected a number, got str"),
        (["export", t + "/trunc.sqlite", "--csv", t + "/o2.csv"],
         f"{t}/trunc.sqlite: not a mapless results database (database disk image is malformed)"),
        (["bench", str(spec), "--db", t + "/trunc.sqlite"],
         f"{t}/trunc.sqlite: not a mapless results database (database disk image is malformed)"),
        (["validate", "/dev/zero"], "/dev/zero: scene is larger than 536870912 bytes (MAX_FILE_BYTES)"),
    ]
    for argv, line in cases:
        p = subprocess.run([sys.executable, "-m", "mapless", *argv], capture_output=True, text=True, timeout=120)
        assert p.returncode == 2, (argv, p.stderr)
        if isinstance(line, str):
            assert p.stderr.strip() == "mapless: error: " + line, (argv, p.stderr)
        else:
            assert p.stderr.count("\n") == 1 and line.fullmatch(p.stderr.strip()[len("mapless: error: "):]), (argv, p.stderr)
        assert "Traceback" not in p.stderr
    # nothing written where the input was refused
    assert not os.path.exists(t + "/o.parquet") and not os.path.exists(t + "/o.csv")


def test_reports_of_damaged_experiment_rows_and_non_positive_ratios(small_store, tmp_path):
    """Found by `bench/fuzz/hostile.py --seconds 300 --seed 2` (session 6): an experiments table
    without a column (KeyError), a blob in one of its text columns (TypeError in the Markdown table),
    and every ratio ≤ 0 (matplotlib refused the log axis). The first two are one line, exit 2; the
    third reports (such runs stay in the tables, out of the log plots)."""
    t = str(tmp_path)
    nocol = _store_variant(small_store, t + "/nocol.sqlite", "ALTER TABLE experiments DROP COLUMN started")
    blobname = _store_variant(small_store, t + "/blobname.sqlite", "update experiments set name = x'0102'")
    neg = _store_variant(small_store, t + "/neg.sqlite", "update runs set ratio = -1.0")
    for db, out, line in [
        (nocol, "r.html", f"{nocol}: cannot read the store (experiments: no column started (not the mapless results schema))"),
        (blobname, "r.md", f"{blobname}: cannot read the store (experiments.name of experiment 1: expected text, got bytes)"),
    ]:
        p = subprocess.run([sys.executable, "-m", "mapless", "report", db, "-o", t + "/" + out],
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 2 and p.stderr.strip() == "mapless: error: " + line, p.stderr
        assert not os.path.exists(t + "/" + out)
    p = subprocess.run([sys.executable, "-m", "mapless", "report", neg, "-o", t + "/neg.html"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert os.path.getsize(t + "/neg.html") > 1000
