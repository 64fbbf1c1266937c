"""One task -> one row. Runs in a worker process (local pool or Dask worker); pure function of
the task apart from the timings and the worker's identity.

The row carries the compressed scene (zlib of its JSON) and the compressed mapless/run@1
result (with its trace) for the report's drawings, unless the task says ``blobs = False``
(growth and compare store nothing). A task's ``tag``, if any, is copied into its row. The parent
writes rows; workers never touch the database.
"""

from __future__ import annotations

import hashlib
import json
import os
import socket
import subprocess
import threading
import time
import zlib
from collections import OrderedDict
from typing import Any, Dict, List, Optional, Tuple
from ..errors import UnsupportedError

__all__ = ["execute", "execute_many", "git_commit", "scene_for", "ratio_spl"]

_OPT_CACHE: "OrderedDict[str, Tuple[Dict[str, Any], float]]" = OrderedDict()
_OPT_CACHE_SIZE = 32
# One parsed scene per scene (its JSON text, hash and core handle), shared by every strategy and
# sensor run on it in this process; and one optimum index (the core's ShortestPaths) per map,
# shared by every scene with the same obstacles, bounds and touching rule (the queries of one
# MovingAI map, the start/target variants of a family), whatever their start and target.
_SCENE_CACHE: "OrderedDict[str, Tuple[Dict[str, Any], str, str, Any]]" = OrderedDict()
_SCENE_CACHE_SIZE = 32
_INDEX_CACHE: "OrderedDict[str, Any]" = OrderedDict()
_INDEX_CACHE_SIZE = 8
_CACHE_LOCK = threading.Lock()
_COMMIT: Optional[str] = None


def git_commit() -> str:
    """The commit of the mapless source this process runs ("" if not a git checkout);
    ``+dirty`` when the work tree has changes."""
    global _COMMIT
    if _COMMIT is None:
        here = os.path.dirname(os.path.abspath(__file__))
        try:
            head = subprocess.run(["git", "-C", here, "rev-parse", "--short=12", "HEAD"], capture_output=True,
                                  text=True, timeout=10)
            c = head.stdout.strip() if head.returncode == 0 else ""
            if c:
                st = subprocess.run(["git", "-C", here, "status", "--porcelain", "--untracked-files=no"],
                                    capture_output=True, text=True, timeout=10)
                if st.returncode == 0 and st.stdout.strip():
                    c += "+dirty"
        except (OSError, subprocess.SubprocessError):
            c = ""
        _COMMIT = c
    return _COMMIT


def scene_for(task: Dict[str, Any]) -> Dict[str, Any]:
    """The task's scene as the core's normalised dict."""
    from .. import _core
    from . import families

    if task.get("family"):
        return families.get(task["family"]).generate(task["n"], task["seed"], task.get("family_params") or {})
    return _core.load_scene(task["scene_json"])


def ratio_spl(walked: float, d: Optional[float], reached: bool) -> Tuple[Optional[float], Optional[float]]:
    """(ratio, SPL) of a run that walked ``walked`` on a scene whose optimum is ``d`` (None when
    unknown): the core's definitions (``RunResult::to_value`` in crates/mapless-core/src/run.rs),
    for runs whose optimum is computed once per scene here instead of once per run there."""
    if d is None:
        return None, None
    from ..result import ratio_and_spl

    return ratio_and_spl(walked, d, reached)


def _adversary_of(task: Dict[str, Any]) -> Optional[str]:
    """The adversary's name for an ``adversary:NAME`` family task, else None."""
    fam = task.get("family") or ""
    return fam[len("adversary:"):] if fam.startswith("adversary:") else None


def _lru_get(cache: "OrderedDict[str, Any]", key: Optional[str]) -> Any:
    if key is None:
        return None
    with _CACHE_LOCK:  # Dask may run tasks in threads of one worker process
        hit = cache.get(key)
        if hit is not None:
            cache.move_to_end(key)
        return hit


def _lru_put(cache: "OrderedDict[str, Any]", key: str, value: Any, size: int) -> None:
    with _CACHE_LOCK:
        cache[key] = value
        while len(cache) > size:
            cache.popitem(last=False)


def _scene_key(task: Dict[str, Any]) -> Optional[str]:
    """The identity of a task's scene: (family, n, seed, parameters) for a family, the hash of
    its text for a scene file; None for an adversary (its scene is made by the run)."""
    if not task.get("family"):
        text = task.get("scene_json")
        return "json:" + hashlib.sha256(text.encode()).hexdigest() if isinstance(text, str) else None
    if _adversary_of(task) is not None:
        return None
    return json.dumps([task["family"], task["n"], task["seed"], task.get("family_params") or {}], sort_keys=True)


def _parsed(scene: Dict[str, Any], key: Optional[str] = None) -> Tuple[Dict[str, Any], str, str, Any]:
    """(scene, its JSON text, its hash, its core SceneHandle): parsed once per scene and process."""
    from .. import _core

    hit = _lru_get(_SCENE_CACHE, key)
    if hit is not None:
        return hit
    scene_json = json.dumps(scene, separators=(",", ":"))
    shash = hashlib.sha256(scene_json.encode()).hexdigest()[:24]
    hit = _lru_get(_SCENE_CACHE, shash)
    if hit is None:
        _, handle = _core.load_scene_handle(scene_json)
        hit = (scene, scene_json, shash, handle)
        _lru_put(_SCENE_CACHE, shash, hit, _SCENE_CACHE_SIZE)
    if key is not None:
        _lru_put(_SCENE_CACHE, key, hit, _SCENE_CACHE_SIZE)
    return hit


def _map_key(scene: Dict[str, Any]) -> str:
    """The hash of what the optimum index depends on: the dim, bounds, obstacles and touching rule
    (not the start, target, name or other fields, which differ between the queries of one map)."""
    rest = {k: scene.get(k) for k in ("dim", "bounds", "obstacles", "touching")}
    return hashlib.sha256(json.dumps(rest, separators=(",", ":"), sort_keys=True).encode()).hexdigest()[:24]


def _optimum(scene: Dict[str, Any], handle: Any, key: str) -> Tuple[Dict[str, Any], float]:
    """d(S) of the scene, once per scene (``key``, its hash) and process; 2-D scenes are queried on
    the optimum index of their map (one per map, built on the first scene of that map; the same
    search as ``_core.optimum``, bit for bit: ``optimum::index_tests``)."""
    from .. import _core

    hit = _lru_get(_OPT_CACHE, key)
    if hit is not None:
        return hit
    t0 = time.process_time()
    target = scene.get("target") or {}
    if scene.get("dim", 2) == 2 and target.get("kind") in ("point", "wall"):
        mkey = _map_key(scene)
        ix = _lru_get(_INDEX_CACHE, mkey)
        if ix is None:
            ix = _core.OptimumIndex(handle)
            _lru_put(_INDEX_CACHE, mkey, ix, _INDEX_CACHE_SIZE)
        s = tuple(scene["start"])
        if target["kind"] == "point":
            opt = ix.query(s, tuple(target["at"]))
        else:
            opt = ix.query_wall(s, tuple(target["point"]), tuple(target["normal"]))
    else:
        try:
            opt = _core.optimum(handle)
        except UnsupportedError as e:
            if scene.get("dim", 2) != 3:
                raise
            # 3-D prisms: the optimum bracket handles boxes only; the run keeps no ratio (growth's
            # measure "per-n" fits walked/n against the straight-line bound instead).
            opt = {"optimum": None, "optimum_kind": None, "optimum_status": f"not computed: {e}"}
    opt.pop("path", None)
    out = (opt, time.process_time() - t0)
    _lru_put(_OPT_CACHE, key, out, _OPT_CACHE_SIZE)
    return out


def execute(task: Dict[str, Any]) -> Dict[str, Any]:
    """Run one task; return its row (see store.RUN_COLUMNS). Never raises for a failed run: an
    error becomes ``reason = "error: ..."`` with ``reached = 0``."""
    from .. import __version__, pystrategy

    wall0 = time.time()
    row: Dict[str, Any] = {
        "key": task["key"], "strategy": task["strategy"], "params": json.dumps(task.get("params") or {}, sort_keys=True),
        "sensor": task["sensor"], "family": task.get("family"),
        "family_params": json.dumps(task["family_params"], sort_keys=True) if task.get("family_params") is not None else None,
        "scene": task.get("scene"), "n": task["n"], "seed": task["seed"],
        "budget": json.dumps(task["budget"], sort_keys=True) if task.get("budget") else None,
        "walked": None, "optimum": None, "optimum_kind": None, "ratio": None, "spl": None, "reached": 0,
        "optimum_lower": None, "optimum_upper": None, "ratio_upper": None,
        "reason": "", "contacts": None, "motions": None, "obstacles": None, "cpu_seconds": None,
        "optimum_seconds": None, "version": __version__, "git_commit": git_commit(),
        "worker": f"{socket.gethostname()}:{os.getpid()}", "scene_hash": None, "scene_blob": None, "run_blob": None,
    }
    if "tag" in task:  # the caller's label for the task (compare: which entry on which scene)
        row["tag"] = task["tag"]
    try:
        adv = _adversary_of(task)
        r = None
        if adv is not None:
            # The adversary builds the scene during the run: run first, store the committed scene.
            budget = task.get("budget") or {}
            t0 = time.process_time()
            r = pystrategy.run_adversary(adv, float(task["n"]), task["strategy"], task["sensor"],
                                    json.dumps(task.get("params") or {}), int(task["seed"]), False,
                                    budget.get("max_distance"), budget.get("max_motions"))
            row["cpu_seconds"] = time.process_time() - t0
            scene = r["final_scene"]
            scene, scene_json, shash, handle = _parsed(scene)
        else:
            skey = _scene_key(task)
            hit = _lru_get(_SCENE_CACHE, skey)
            scene, scene_json, shash, handle = hit if hit is not None else _parsed(scene_for(task), skey)
        row["scene_hash"] = shash
        row["scene_blob"] = zlib.compress(scene_json.encode(), 6) if task.get("blobs", True) else None
        row["obstacles"] = len(scene.get("obstacles", []))
        if row["scene"] is None:
            row["scene"] = scene.get("name") or f"{task['family']}-{task['n']}-{task['seed']}"
        if r is None:
            budget = task.get("budget") or {}
            t0 = time.process_time()
            r = pystrategy.run(handle, task["strategy"], task["sensor"], json.dumps(task.get("params") or {}),
                          int(task["seed"]), budget.get("max_distance"), budget.get("max_motions"), False)
            row["cpu_seconds"] = time.process_time() - t0
        keep = task.get("blobs", True)  # growth and compare keep no blobs: nothing stores them
        trace = r.pop("trace")
        if keep:
            r["trace"] = trace.tolist()
        final = r.get("final_scene")  # an adversary's committed scene: d(S) is measured on it
        from .vertices import vertex_count

        row["vertices"] = vertex_count(final if final is not None else scene)  # |V| (§9), of that scene
        if task.get("optimum", True) is False:  # the caller fits walked/n: no d(S)
            opt, osec = {"optimum": None, "optimum_kind": None}, 0.0
        elif final is not None and final is not scene:
            final, _, fhash, fhandle = _parsed(final)
            opt, osec = _optimum(final, fhandle, fhash)
        else:
            opt, osec = _optimum(scene, handle, shash)
        row["optimum_seconds"] = osec
        d = opt.get("optimum")
        d = None if d is None or d != d else float(d)
        reached = bool(r.get("reached"))
        walked = float(r.get("walked", 0.0))
        row.update(walked=walked, optimum=d, optimum_kind=opt.get("optimum_kind"), reached=int(reached),
                   reason=str(r.get("reason", "")), contacts=int(r.get("contacts", 0)), motions=int(r.get("motions", 0)))
        row["ratio"], row["spl"] = ratio_spl(walked, d, reached)
        lo, up = opt.get("optimum_lower"), opt.get("optimum_upper")
        row["optimum_lower"] = None if lo is None or lo != lo else float(lo)
        row["optimum_upper"] = None if up is None or up != up else float(up)
        # the ratio's bracket: walked/upper <= walked/d(S) <= walked/lower
        row["ratio_upper"] = ratio_spl(walked, row["optimum_lower"], reached)[0] if row["optimum_lower"] is not None else None
        for k in ("optimum", "optimum_kind", "optimum_lower", "optimum_upper", "optimum_gap"):
            if k in opt:
                r[k] = opt[k]
        if opt.get("optimum_kind") == "bounds":
            r["ratio_lower"] = row["ratio"]
            r["ratio_upper"] = row["ratio_upper"]
        if row["ratio"] is not None:
            r["ratio"] = row["ratio"]
        if row["spl"] is not None:
            r["spl"] = row["spl"]
        if keep:
            row["run_blob"] = zlib.compress(json.dumps(r, separators=(",", ":")).encode(), 6)
    except (KeyboardInterrupt, SystemExit):
        raise
    except BaseException as e:  # MaplessError, a Rust panic (PanicException), a bug: recorded, not fatal
        msg = " ".join(str(e).split()) or type(e).__name__
        row["reached"] = 0
        row["reason"] = f"error: {type(e).__name__}: {msg}"[:2000]
        row["error"] = msg  # not stored: growth and compare name it in their messages
    row["wall_seconds"] = time.time() - wall0
    return row


def execute_many(tasks: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """Several tasks in one call (fewer round trips for short runs)."""
    return [execute(t) for t in tasks]
