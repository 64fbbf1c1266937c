"""Runner throughput: runs/s on 1 and 2 cores, local processes against Dask (LocalCluster on
127.0.0.1), on one fixed spec. Each configuration runs the spec into a fresh database, and its
rows are checked to be the same as the first configuration's.

    .venv/bin/python bench/runner/throughput.py [--seeds 100] [--repeat 2]

Prints a Markdown table (the one in BENCHMARKS.md, "Experiment runner").
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
import warnings

from mapless.bench import parse_spec
from mapless.experiments.executors import LocalExecutor
from mapless.bench.runner import run_bench
from mapless.bench.store import Store

SPEC = """
name = "throughput"
sensors = ["tactile"]
seeds = {seeds}

[[strategies]]
name = "greedy"

[[strategies]]
name = "bug2"

[[families]]
name = "rects-point"
n = [16, 64, 256]

[[families]]
name = "rects-room"
n = [16, 32, 64]
"""

COMPARED = ["key", "walked", "optimum", "ratio", "reached", "reason", "contacts"]


def rows(db: str):
    with Store(db, readonly=True) as s:
        return sorted(tuple(r[c] for c in COMPARED) for r in s.rows(COMPARED))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=2, help="best of this many runs per configuration")
    args = ap.parse_args()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        spec = parse_spec(SPEC.format(seeds=args.seeds), path="throughput.toml")
    configs = [("inline (this process)", dict(jobs=1)), ("local processes, 1", dict(jobs=None, _workers=1)),
               ("local processes, 2", dict(jobs=2)), ("Dask LocalCluster, 1 worker", dict(jobs=1, dask="local")),
               ("Dask LocalCluster, 2 workers", dict(jobs=2, dask="local"))]
    reference = None
    out = []
    cpu = os.cpu_count()
    with tempfile.TemporaryDirectory() as tmp, open(os.devnull, "w") as null:
        for name, base_kw in configs:
            best = None
            for rep in range(args.repeat):
                db = os.path.join(tmp, f"{len(out)}-{rep}.sqlite")
                kw = dict(base_kw)
                if kw.pop("_workers", None) == 1:  # a pool of one process (not inline): process overhead
                    kw["executor"] = LocalExecutor(1)
                t0 = time.perf_counter()
                res = run_bench(spec, db, progress=False, out=null, **kw)
                wall = time.perf_counter() - t0
                got = rows(db)
                if reference is None:
                    reference = got
                assert got == reference, f"{name}: rows differ from the first configuration"
                # res.seconds: from the first task submitted to the last row stored (start-up excluded);
                # wall: the whole call, cluster or pool start-up included.
                if best is None or res.seconds < best[0]:
                    best = (res.seconds, wall, res.ran)
            secs, wall, ran = best
            out.append((name, ran, secs, ran / secs, wall))
            print(f"{name}: {ran} runs, {secs:.2f} s ({ran / secs:.1f} runs/s), {wall:.2f} s with start-up",
                  file=sys.stderr, flush=True)
    base = {r[0]: r[3] for r in out}
    print(f"{len(spec.tasks)} runs per configuration, best of {args.repeat}; {cpu} cores; rows identical in every configuration.\n")
    print("| executor | runs | seconds (runs only) | runs/s | vs local processes, same cores | seconds with start-up |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, ran, secs, rate, wall in out:
        ref = None
        if name.startswith("Dask") and "1 worker" in name:
            ref = base["local processes, 1"]
        elif name.startswith("Dask"):
            ref = base["local processes, 2"]
        rel = f"{rate / ref:.2f}x" if ref else ""
        print(f"| {name} | {ran} | {secs:.2f} | {rate:.1f} | {rel} | {wall:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
