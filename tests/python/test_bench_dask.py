"""The same spec on a Dask LocalCluster (loopback) and on local processes: the same rows."""

from __future__ import annotations

import os

import pytest

from mapless.bench import parse_spec
from mapless.bench.runner import run_bench

from test_bench import SMALL, SMALL_RUNS, rows_of

pytest.importorskip("distributed")


def test_dask_local_cluster_matches_local_processes(tmp_path):
    spec = parse_spec(SMALL, path=str(tmp_path / "s.toml"))
    a, b = str(tmp_path / "local.sqlite"), str(tmp_path / "dask.sqlite")
    with open(os.devnull, "w") as null:
        ra = run_bench(spec, a, jobs=2, progress=False, out=null)
        rb = run_bench(spec, b, jobs=2, dask="local", progress=False, out=null)
    assert ra.ran == rb.ran == SMALL_RUNS
    assert rb.executor.startswith("dask:local")
    la, lb = rows_of(a), rows_of(b)
    assert len(la) == SMALL_RUNS and la == lb


def test_dask_unreachable_scheduler_is_one_line(tmp_path, capsys):
    from mapless.cli import main

    spec = tmp_path / "s.toml"
    spec.write_text(SMALL)
    # a port on loopback where nothing listens
    code = main(["bench", str(spec), "--db", str(tmp_path / "x.sqlite"), "--dask", "tcp://127.0.0.1:9",
                 "--dask-timeout", "2"])
    err = capsys.readouterr().err.strip().splitlines()[-1]  # after the spec's warning line
    assert code == 2 and err.startswith("mapless: error: --dask: cannot reach the Dask scheduler") 
