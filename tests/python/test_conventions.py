"""One meaning per name: n is the paper's distance everywhere (scene files too), the obstacle count
is `obstacles`; a store written with the old column name is read, and renamed when written to."""

from __future__ import annotations

import json
import os
import sqlite3
import textwrap

import pytest

import mapless
from mapless.bench import parse_spec
from mapless.bench.runner import run_bench
from mapless.bench.store import Store
from conftest import EXAMPLES


def test_scene_distance_is_the_papers_n():
    assert mapless.Scene.load(EXAMPLES / "room.json").distance() == pytest.approx(10.0)
    for fam, n in (("rects-wall", 64), ("rects-point", 100)):
        assert mapless.generate(fam, n, seed=2).distance() == pytest.approx(n)


def _spec(tmp_path):
    return parse_spec(textwrap.dedent(f"""
        name = "conv"
        sensors = ["tactile"]
        seeds = 1
        [[strategies]]
        name = "bug2"
        [[scenes]]
        path = {json.dumps(str(EXAMPLES / "room.json"))}
        [[families]]
        name = "rects-wall"
        n = [16]
        """))


def test_store_n_is_the_distance_and_obstacles_the_count(tmp_path):
    db = str(tmp_path / "r.sqlite")
    run_bench(_spec(tmp_path), db, jobs=1, progress=False, out=open(os.devnull, "w"))
    with Store(db, readonly=True) as st:
        rows = {r["family"] or "file": r for r in st.rows(["family", "n", "obstacles"])}
    room = mapless.Scene.load(EXAMPLES / "room.json")
    assert rows["file"]["n"] == pytest.approx(room.distance()) and rows["file"]["obstacles"] == len(room)
    assert rows["rects-wall"]["n"] == 16 and rows["rects-wall"]["obstacles"] > 0


def test_a_store_with_the_old_column_name_is_read_and_renamed(tmp_path):
    db = str(tmp_path / "old.sqlite")
    run_bench(_spec(tmp_path), db, jobs=1, progress=False, out=open(os.devnull, "w"))
    con = sqlite3.connect(db)
    con.execute("ALTER TABLE runs RENAME COLUMN obstacles TO n_obstacles")  # as written before the rename
    con.commit()
    con.close()
    with Store(db, readonly=True) as st:  # read as it is
        assert all(r["obstacles"] > 0 for r in st.rows(["obstacles"]))
    with Store(db) as st:  # renamed when opened for writing
        assert "obstacles" in st._run_columns() and "n_obstacles" not in st._run_columns()
        assert all(r["obstacles"] > 0 for r in st.rows(["obstacles"]))
