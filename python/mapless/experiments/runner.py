"""The one runner: a task (a plain dict: what to run on which scene) -> a row (walked, d(S),
ratio, SPL, reason, timings; :func:`mapless.experiments.worker.execute`), on an executor
(:mod:`mapless.experiments.executors`: this process, local processes or a Dask cluster).

``mapless bench`` builds its tasks from a TOML spec (:mod:`mapless.bench.spec`) and stores the
rows (:mod:`mapless.bench.store`); ``growth`` and ``compare`` (:mod:`.growth`) build theirs
from their arguments and fit the rows.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any, Dict, Iterable, Iterator, Optional

from .executors import Executor, make_executor

__all__ = ["make_task", "run_key", "run_tasks"]


def run_key(task: Dict[str, Any]) -> str:
    """The hash of what determines a run's result (not the version: see the store's docs)."""
    ident = {k: task.get(k) for k in ("strategy", "params", "sensor", "family", "family_params", "scene_id", "n",
                                      "seed", "budget")}
    text = json.dumps(ident, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def make_task(strategy: str, params: Dict[str, Any], sensor: str, *, family: Optional[str] = None,
              family_params: Optional[Dict[str, Any]] = None, scene: Optional[str] = None,
              scene_id: Optional[str] = None, scene_json: Optional[str] = None, n: Any, seed: int,
              budget: Optional[Dict[str, Any]] = None, blobs: bool = True, optimum: bool = True) -> Dict[str, Any]:
    """One run: ``strategy`` with ``params`` and ``sensor`` on a family's scene (``family``,
    ``family_params``, ``n``, ``seed``) or a scene file's (``scene``, ``scene_id``, ``scene_json``).
    ``blobs``: the row carries the compressed scene and run (for a store). ``optimum=False``: d(S) is
    not computed (the row's optimum and ratio stay None; growth's ``per-n`` measure needs none)."""
    t = {"family": family, "family_params": family_params, "scene": scene, "scene_id": scene_id,
         "scene_json": scene_json, "n": n, "seed": seed, "strategy": strategy, "params": params, "sensor": sensor,
         "budget": budget}
    if not blobs:
        t["blobs"] = False
    if not optimum:
        t["optimum"] = False
    t["key"] = run_key(t)
    return t


def run_tasks(tasks: Iterable[Dict[str, Any]], jobs: Optional[int] = 1, dask: Optional[str] = None,
              chunk: int = 1, executor: Optional[Executor] = None) -> Iterator[Dict[str, Any]]:
    """The rows of ``tasks`` as they finish (in order on one job), ``chunk`` tasks per round
    trip to a worker; the executor (made from ``jobs``/``dask`` unless given) is closed at the end."""
    ex = executor or make_executor(jobs, dask)
    ex.chunk = max(1, chunk)
    try:
        yield from ex.run(tasks)
    finally:
        ex.close()
