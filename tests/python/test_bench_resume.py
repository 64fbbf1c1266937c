"""kill -9 in the middle of a real `mapless bench`, then --resume: complete, no duplicates, DB intact."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
import warnings

from mapless.bench import load_spec

SPEC = textwrap.dedent("""
    name = "kill-me"
    sensors = ["tactile", "vision"]
    seeds = 12

    [[strategies]]
    name = "bug2"

    [[strategies]]
    name = "greedy"

    [[families]]
    name = "rects-point"
    n = [64, 256]
    """)


def count(db: str) -> int:
    con = sqlite3.connect(db, timeout=30)
    try:
        return con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.OperationalError:  # not created yet
        return 0
    finally:
        con.close()


def bench(spec: str, db: str, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "mapless", "bench", spec, "--db", db, "--jobs", "2", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def test_sigkill_mid_run_then_resume(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    db = str(tmp_path / "r.sqlite")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        keys = {t["key"] for t in load_spec(str(spec)).tasks}
    total = len(keys)
    assert total == 2 * 2 * 12 * 2

    p = bench(str(spec), db)
    deadline = time.time() + 90
    while count(db) < 10 and time.time() < deadline and p.poll() is None:
        time.sleep(0.05)
    assert p.poll() is None, "the run finished before it could be killed: make the spec bigger"
    os.killpg(p.pid, signal.SIGKILL)  # the parent and its workers, mid-run
    p.wait(timeout=30)
    p.stdout.close()
    p.stderr.close()
    assert p.returncode == -signal.SIGKILL

    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    done = con.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    assert 10 <= done < total
    assert con.execute("SELECT ended FROM experiments").fetchall() == [(None,)]
    con.close()

    r = subprocess.run([sys.executable, "-m", "mapless", "bench", str(spec), "--db", db], capture_output=True, text=True)
    assert r.returncode == 2 and "--resume" in r.stderr  # refuses to start over silently

    r = subprocess.run([sys.executable, "-m", "mapless", "bench", str(spec), "--db", db, "--resume", "--jobs", "2"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"{done} already stored" in r.stdout and f"{total - done} run now" in r.stdout

    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    stored = [k for (k,) in con.execute("SELECT key FROM runs")]
    assert len(stored) == total and set(stored) == keys  # complete, no duplicates
    (n_exp, ended), = con.execute("SELECT COUNT(*), MAX(ended) FROM experiments").fetchall()
    assert n_exp == 1 and ended is not None  # the resumed experiment, finished
    assert con.execute("SELECT COUNT(*) FROM runs WHERE reason LIKE 'error:%'").fetchone()[0] == 0
    con.close()
