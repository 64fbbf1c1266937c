"""Helpers shared by the viewer tests: a run with many reveals, a small store, the page's data."""

from __future__ import annotations

import json
import os
import re
import textwrap

import mapless

VIEW_SPEC = textwrap.dedent("""
    name = "view-small"
    sensors = ["tactile"]
    seeds = 1

    [[strategies]]
    name = "bug2"

    [[strategies]]
    name = "greedy"

    [[families]]
    name = "rects-room"
    n = [16, 32]

    [[families]]
    name = "staircase"
    n = [8, 16]
    """)


def room_run():
    scene = mapless.generate("rects-room", 32, seed=1)
    return mapless.run(scene, "room-find", sensor="tactile")


def small_store(path: str) -> str:
    from mapless.bench import parse_spec
    from mapless.bench.runner import run_bench

    run_bench(parse_spec(VIEW_SPEC), path, jobs=1, progress=False,
              out=open(os.devnull, "w"))
    return path


def page_data(html: str) -> dict:
    m = re.search(r'<script id="mapless-data" type="application/json">(.*?)</script>', html, re.S)
    assert m, "no data block in the page"
    return json.loads(m.group(1).replace("<\\/", "</"))


def expected_at(run_dict: dict, k: int):
    """(trace points, known obstacles) at step k, straight from the run file."""
    trace = run_dict["trace"][: k + 1]
    known = sorted({ev["obstacle"] for ev in run_dict["reveals"] if ev["trace_index"] <= k})
    return trace, known
