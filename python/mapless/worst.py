"""``mapless worst``: search scene space for a strategy's worst scene (issue 17).

The search maximises ``R(S)/d(S)`` (``objective = "ratio"``) or ``R(S)/d(S)`` divided by the
strategy's theorem bound at the scene's n (``objective = "bound"``: √n for wall-sweep and
point-to-point, Theorems 2.4 and 4.1; 2^√(3 log n) for recursive room-find, Theorem 3.1; read
from the core's registry through :func:`mapless.experiments.theorem.theorem_curve`; the baselines
state none). Within one search n is fixed (start and target never move), so both objectives rank
scenes alike; the bound only scales what is reported.

Three phases, generation by generation (every candidate of a generation is proposed before any
is evaluated, so a generation runs in parallel):

1. ``family``: the family's own scenes at seeds ``seed .. seed + k - 1`` (default parameters),
   and as many of each of ``also_families`` (default parameters).
2. ``cma``: CMA-ES (the ``cma`` package, Hansen's pycma) over the family's continuous
   parameters (its declared ``float`` parameters with a range), each mapped to [0, 1]; the
   generator's seed is that of the best family scene. Skipped for a family with none.
3. ``local``: a (μ + λ) search on the integer lattice from the best scenes found so far. Each
   child applies one to three moves to a parent drawn from the μ best: move an obstacle by an
   integer vector, resize a rectangle (one side by an integer), add an integer rectangle, remove
   an obstacle. Every obstacle a move touches is snapped to integer coordinates, so touching
   obstacles, starts on edges and other ties arise by construction (the exactness issue).
   With ``moves = "structural"`` half of the children take one structural move instead
   (:func:`propose_structural`: copy a wall, continue a row, extend a wall, align a wall's end
   with the start's line, close a gap), the pieces the hand-built hard families are made of.

Every candidate is validated (``_core.validate``) before it is run; an invalid one is stored in
the trajectory with its reason and skipped (it does not count against ``evals``); so is a valid
one whose target is unreachable. ``evals`` counts the candidates run; at most ``8 * evals + 64``
candidates are proposed in all (the search says so when it stops there). A run that does not
reach a reachable target is stored with ``reached = 0`` and counted as ``unreached``: for a
strategy with a guarantee it is a finding (a bug or a budget too small), named in the summary.

Determinism and resume: the proposals are a function of the search's seed and of the results of
the earlier generations only (one numpy ``Generator(PCG64)`` for the lattice moves, CMA-ES seeded
with the same seed), and every result is stored in the store's ``worst_evals`` table in its own
transaction as it finishes. Resuming (after kill -9 too) replays the search from the start: each
proposal already stored takes its stored result, the rest are run. The replayed search is the
search that would have run without the kill (a test checks this).

Store (the bench store's file, :mod:`mapless.bench.store`): every candidate run is a row of
``runs`` (key from the scene's hash, as a scene-file run: ``mapless report`` and ``export`` see
them) under an ``experiments`` row named ``worst:STRATEGY:FAMILY:nN``, plus the tables
``worst_searches`` and ``worst_evals`` (schema in the store's docstring).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Dict, Iterator, List, Optional, Tuple

__all__ = ["WorstConfig", "WorstError", "WorstResult", "search", "propose_moves", "propose_structural", "snap_obstacle",
           "theorem_bound"]

#: phases, in order
PHASES = ("family", "cma", "local")


class WorstError(Exception):
    """A user-facing error (one line, exit code 2)."""


@dataclass
class WorstConfig:
    strategy: str
    family: str
    n: float
    evals: int
    params: Dict[str, Any] = field(default_factory=dict)
    sensor: str = "tactile"
    family_params: Dict[str, Any] = field(default_factory=dict)
    seed: int = 0
    objective: str = "ratio"
    budget: Optional[Dict[str, Any]] = None
    #: family scenes tried first (phase 1); CMA population; local (μ, λ)
    family_scenes: int = 4
    popsize: int = 6
    mu: int = 3
    #: share of ``evals`` given to CMA-ES when the family has continuous parameters
    cma_share: float = 0.4
    #: the most obstacles a lattice move may leave (None: twice the family scene's, at least 16)
    max_obstacles: Optional[int] = None
    #: the local moves: "lattice" (move / resize / add / remove) or "structural" (those and the
    #: structural ones: copy, row, extend, align, close; see :func:`propose_structural`)
    moves: str = "lattice"
    #: more families whose scenes (default parameters, the same seeds and n) join phase 1
    also_families: List[str] = field(default_factory=list)

    def identity(self) -> Dict[str, Any]:
        d = asdict(self)
        # searches stored before these fields existed keep their hash
        if d["moves"] == "lattice":
            del d["moves"]
        if not d["also_families"]:
            del d["also_families"]
        return d

    def search_hash(self) -> str:
        text = json.dumps(self.identity(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass
class Candidate:
    idx: int
    generation: int
    phase: str
    move: str
    parent: Optional[int]
    x: Optional[List[float]]
    scene: Optional[Dict[str, Any]]
    why: str = ""  # why it is invalid ("" when valid)


@dataclass
class Eval:
    idx: int
    generation: int
    phase: str
    move: str
    parent: Optional[int]
    valid: bool
    why: str
    scene_hash: Optional[str]
    run_key: Optional[str]
    reached: Optional[bool]
    ratio: Optional[float]
    value: Optional[float]
    scene: Optional[Dict[str, Any]] = None


@dataclass
class WorstResult:
    search_id: int
    experiment_id: int
    evaluated: int
    invalid: int
    unreachable: int
    unreached: int
    reused: int
    proposed: int
    stopped: str
    bound: Optional[float]
    best: List[Eval]
    files: List[str]
    seconds: float


def theorem_bound(strategy: str, params: Dict[str, Any], n: float) -> Optional[float]:
    """The strategy's theorem bound on its ratio at n (None: it states none)."""
    from .experiments.theorem import theorem_curve

    c = theorem_curve(strategy, params, [float(n)])
    return None if c is None else float(c[1][0])


# -- the lattice moves --------------------------------------------------------------------------

def _rint(v: float) -> float:
    return float(math.floor(v + 0.5))


def snap_obstacle(o: Dict[str, Any]) -> Dict[str, Any]:
    """The obstacle with every coordinate rounded to the nearest integer (a rectangle keeps at
    least unit width and height)."""
    o = json.loads(json.dumps(o))
    k = o.get("kind")
    if k == "rect":
        lo = [_rint(v) for v in o["min"]]
        hi = [_rint(v) for v in o["max"]]
        hi = [max(h, l + 1.0) for l, h in zip(lo, hi)]
        o["min"], o["max"] = lo, hi
    elif k == "polygon":
        o["vertices"] = [[_rint(v) for v in p] for p in o["vertices"]]
    elif k == "segment":
        o["from"] = [_rint(v) for v in o["from"]]
        o["to"] = [_rint(v) for v in o["to"]]
    return o


def _translate(o: Dict[str, Any], dx: float, dy: float) -> Dict[str, Any]:
    o = json.loads(json.dumps(o))
    k = o.get("kind")
    if k == "rect":
        o["min"] = [o["min"][0] + dx, o["min"][1] + dy]
        o["max"] = [o["max"][0] + dx, o["max"][1] + dy]
    elif k == "polygon":
        o["vertices"] = [[p[0] + dx, p[1] + dy] for p in o["vertices"]]
    elif k == "segment":
        o["from"] = [o["from"][0] + dx, o["from"][1] + dy]
        o["to"] = [o["to"][0] + dx, o["to"][1] + dy]
    return o


def _box_of(scene: Dict[str, Any]) -> Tuple[float, float, float, float]:
    """Where an added obstacle may go: the bounds, else the box around start, target and the
    obstacles (a wall target: its foot point), grown by a quarter of its size."""
    b = scene.get("bounds")
    if b:
        return b["min"][0], b["min"][1], b["max"][0], b["max"][1]
    pts = [scene["start"]]
    t = scene["target"]
    pts.append(t["at"] if t.get("kind") == "point" else t["point"])
    for o in scene.get("obstacles", []):
        if o.get("kind") == "rect":
            pts += [o["min"], o["max"]]
        elif o.get("kind") == "polygon":
            pts += o["vertices"]
        elif o.get("kind") == "segment":
            pts += [o["from"], o["to"]]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    w, h = max(xs) - min(xs), max(ys) - min(ys)
    g = 0.25 * max(w, h, 4.0)
    return min(xs) - g, min(ys) - g, max(xs) + g, max(ys) + g


def propose_moves(rng: Any, scene: Dict[str, Any], n: float, max_obstacles: int) -> Tuple[Dict[str, Any], str]:
    """One to three lattice moves applied to ``scene`` (a copy): (the new scene, what was done)."""
    s = json.loads(json.dumps(scene))
    obs = s.setdefault("obstacles", [])
    done = []
    scale = max(1, int(n) // 8)
    for _ in range(int(rng.integers(1, 4))):
        kinds = ["move", "resize", "add", "remove"]
        if not obs:
            kinds = ["add"]
        elif len(obs) >= max_obstacles:
            kinds = ["move", "resize", "remove"]
        what = kinds[int(rng.integers(len(kinds)))]
        # steps of every size from 1 to n/8, small ones likelier (ties need the small ones)
        step = int(min(scale, max(1, round(2.0 ** rng.uniform(0, math.log2(scale + 1))))))
        if what == "add":
            x0, y0, x1, y1 = _box_of(s)
            w = int(rng.integers(1, max(2, scale) + 1))
            h = int(rng.integers(1, max(2, scale) + 1))
            ax = _rint(rng.uniform(x0, max(x0, x1 - w)))
            ay = _rint(rng.uniform(y0, max(y0, y1 - h)))
            obs.append({"kind": "rect", "min": [ax, ay], "max": [ax + w, ay + h]})
            done.append(f"add {len(obs) - 1} [{ax:g},{ay:g}]+[{w},{h}]")
            continue
        i = int(rng.integers(len(obs)))
        if what == "remove":
            obs.pop(i)
            done.append(f"remove {i}")
        elif what == "move":
            dx, dy = [(step if rng.integers(2) else -step) if rng.integers(3) else 0 for _ in range(2)]
            if dx == 0 and dy == 0:
                dx = step
            obs[i] = snap_obstacle(_translate(obs[i], dx, dy))
            done.append(f"move {i} by [{dx},{dy}]")
        else:  # resize: a rectangle's side by ±step; another kind: one vertex by ±step
            o = snap_obstacle(obs[i])
            side = int(rng.integers(4))
            d = step if rng.integers(2) else -step
            if o["kind"] == "rect":
                key, ax = ("min", side % 2) if side < 2 else ("max", side % 2)
                o[key][ax] += d
                if o["max"][ax] - o["min"][ax] < 1:
                    o[key][ax] -= d
                    d = 0
            elif o["kind"] == "polygon":
                v = int(rng.integers(len(o["vertices"])))
                o["vertices"][v][side % 2] += d
            elif o["kind"] == "segment":
                o["from" if side < 2 else "to"][side % 2] += d
            obs[i] = o
            done.append(f"resize {i} side {side} by {d}")
    return s, "; ".join(done)


#: the structural moves (:func:`propose_structural`)
STRUCTURAL = ("copy", "row", "extend", "align", "close")


def _rects(obs: List[Dict[str, Any]]) -> List[int]:
    return [i for i, o in enumerate(obs) if o.get("kind") == "rect"]


def _start_line(scene: Dict[str, Any]) -> float:
    return float(scene["start"][1])


def propose_structural(rng: Any, scene: Dict[str, Any], n: float, max_obstacles: int) -> Tuple[Dict[str, Any], str]:
    """One structural move on ``scene`` (a copy), on the integer lattice: what hard scenes are
    made of, which one-obstacle moves reach only by chance (issue 17: the hand-built families
    are rows of aligned walls whose ends the robot's line meets, gaps closed):

    - ``copy i``: a copy of rectangle i beside it (east, west, north or south), a gap of 1..n/8;
    - ``row i j``: continue the progression of rectangles i, j (j one of i's three nearest):
      k copies of j moved by q·(j − i), q = 1..k, k from 1 to n/8 (a staircase is a long row);
    - ``extend i``: rectangle i twice as long on one side (its long axis);
    - ``align i``: rectangle i moved along y so that the start's line meets it near one end
      (1..√n from its end), as the staircase's walls do;
    - ``close i``: rectangle i grown north or south until it touches the nearest rectangle that
      overlaps it in x on that side (a gap closed).

    A move that does not apply (no rectangle, nothing to close) falls back to a lattice move. The
    result may overlap other obstacles: validation decides, as for every candidate."""
    s = json.loads(json.dumps(scene))
    obs = s.setdefault("obstacles", [])
    rs = _rects(obs)
    what = STRUCTURAL[int(rng.integers(len(STRUCTURAL)))]
    full = len(obs) >= max_obstacles
    if not rs or (full and what in ("copy", "row")):
        return propose_moves(rng, scene, n, max_obstacles)
    scale = max(1, int(n) // 8)
    i = rs[int(rng.integers(len(rs)))]
    o = snap_obstacle(obs[i])
    (x0, y0), (x1, y1) = o["min"], o["max"]
    w, h = x1 - x0, y1 - y0
    if what == "copy":
        g = int(rng.integers(1, scale + 1))
        d = int(rng.integers(4))
        dx, dy = [(w + g, 0), (-(w + g), 0), (0, h + g), (0, -(h + g))][d]
        obs.append(snap_obstacle(_translate(o, dx, dy)))
        return s, f"copy {i} by [{dx:g},{dy:g}]"
    if what == "row":
        if len(rs) < 2:
            return propose_moves(rng, scene, n, max_obstacles)
        # j: one of the three rectangles nearest to i (a row is made of neighbours)
        near = sorted((r for r in rs if r != i), key=lambda r: (abs(obs[r]["min"][0] - x0) + abs(obs[r]["min"][1] - y0), r))[:3]
        j = near[int(rng.integers(len(near)))]
        oj = snap_obstacle(obs[j])
        dx, dy = oj["min"][0] - x0, oj["min"][1] - y0
        # k more of the row at once (1 .. n/8, small k likelier): a staircase is a long row
        k = int(min(scale, max(1, round(2.0 ** rng.uniform(0, math.log2(scale + 1))))))
        k = max(1, min(k, max_obstacles - len(obs)))
        for q in range(1, k + 1):
            obs.append(snap_obstacle(_translate(oj, q * dx, q * dy)))
        return s, f"row {i} {j} by [{dx:g},{dy:g}] x{k}"
    if what == "extend":
        north = bool(rng.integers(2))
        if h >= w:
            if north:
                o["max"][1] = y1 + h
            else:
                o["min"][1] = y0 - h
        else:
            if north:
                o["max"][0] = x1 + w
            else:
                o["min"][0] = x0 - w
        obs[i] = o
        return s, f"extend {i} {'max' if north else 'min'}"
    if what == "align":
        y = _start_line(s)
        k = int(rng.integers(1, max(2, int(math.isqrt(max(1, int(n))))) + 1))
        k = min(k, max(1, int(h) - 1)) if h > 1 else 0
        top = bool(rng.integers(2))
        # the line y meets the rectangle k from its north end (top) or its south end
        ny0 = (y + k - h) if top else (y - k)
        o = snap_obstacle(_translate(o, 0, ny0 - y0))
        obs[i] = o
        return s, f"align {i} {'north' if top else 'south'} {k}"
    # close
    north = bool(rng.integers(2))
    best = None
    for r in rs:
        if r == i:
            continue
        q = snap_obstacle(obs[r])
        if q["max"][0] <= x0 or q["min"][0] >= x1:
            continue  # no overlap in x
        gap = q["min"][1] - y1 if north else y0 - q["max"][1]
        if gap > 0 and (best is None or gap < best[0]):
            best = (gap, r)
    if best is None:
        return propose_moves(rng, scene, n, max_obstacles)
    if north:
        o["max"][1] = y1 + best[0]
    else:
        o["min"][1] = y0 - best[0]
    obs[i] = o
    obs[best[1]] = snap_obstacle(obs[best[1]])  # the one it now touches, on the lattice too
    return s, f"close {i} {'north' if north else 'south'} to {best[1]}"


def _validate(scene: Dict[str, Any]) -> str:
    """"" if the core accepts the scene, else its one-line reason."""
    from . import _core

    try:
        _core.validate(json.dumps(scene, separators=(",", ":")))
    except Exception as e:  # MaplessError and the core's other refusals
        return " ".join(str(e).split())[:500] or type(e).__name__
    return ""


# -- the continuous parameters ------------------------------------------------------------------

def continuous_params(family: Any, fixed: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The family's float parameters, less those the user fixed, each with the range searched:
    its declared [min, max]; a parameter declared with a minimum and no maximum is searched up to
    max(4 × default, min + 4) (the generators read 0 as "choose from n" for several of them)."""
    out = []
    for p in family.params:
        if p.get("type") != "float" or p["name"] in fixed:
            continue
        lo, hi = p.get("min"), p.get("max")
        if lo is None or not math.isfinite(lo):
            continue
        if hi is None or not math.isfinite(hi):
            hi = max(4.0 * float(p.get("default") or 0.0), lo + 4.0)
        if hi <= lo:
            continue
        q = dict(p)
        q["min"], q["max"] = float(lo), float(hi)
        out.append(q)
    return out


def _decode(x: List[float], ps: List[Dict[str, Any]]) -> Dict[str, Any]:
    out = {}
    for v, p in zip(x, ps):
        v = min(1.0, max(0.0, float(v)))
        out[p["name"]] = p["min"] + v * (p["max"] - p["min"])
    return out


# -- the search ---------------------------------------------------------------------------------

class _Trajectory:
    """The stored evaluations of one search, by index (the replay's cache)."""

    def __init__(self, store: Any, search_id: int) -> None:
        self.store = store
        self.search_id = search_id
        self.rows = {r["idx"]: r for r in store.worst_evals(search_id)}


def _task_for(cfg: WorstConfig, cand: Candidate) -> Dict[str, Any]:
    from .experiments.runner import make_task

    sj = json.dumps(cand.scene, separators=(",", ":"), sort_keys=True)
    sid = hashlib.sha256(sj.encode()).hexdigest()[:24]
    t = make_task(cfg.strategy, cfg.params, cfg.sensor, scene=cand.scene.get("name"), scene_id=sid, scene_json=sj,
                  n=float(cfg.n), seed=int(cfg.seed), budget=cfg.budget)
    return t


def _eval_of(cand: Candidate, row: Optional[Dict[str, Any]], cfg: WorstConfig, bound: Optional[float]) -> Eval:
    """The evaluation of a candidate from its worker row (None: invalid before running)."""
    if row is None:
        return Eval(cand.idx, cand.generation, cand.phase, cand.move, cand.parent, False, cand.why, None, None, None,
                    None, None, cand.scene)
    if row["reason"].startswith("error:"):
        return Eval(cand.idx, cand.generation, cand.phase, cand.move, cand.parent, False, row["reason"],
                    row.get("scene_hash"), row["key"], None, None, None, cand.scene)
    if row.get("optimum") is None:
        return Eval(cand.idx, cand.generation, cand.phase, cand.move, cand.parent, False, "unreachable target",
                    row.get("scene_hash"), row["key"], None, None, None, cand.scene)
    reached = bool(row["reached"])
    ratio = row.get("ratio") if reached else None
    value = None
    if ratio is not None:
        value = ratio / bound if (cfg.objective == "bound" and bound) else ratio
    return Eval(cand.idx, cand.generation, cand.phase, cand.move, cand.parent, True, "", row.get("scene_hash"),
                row["key"], reached, ratio, value, cand.scene)


def search(cfg: WorstConfig, db: str, jobs: Optional[int] = None, dask: Optional[str] = None,
           resume: bool = False, out_dir: Optional[str] = None, keep: int = 3,
           log: Optional[Callable[[str], None]] = None, executor: Any = None,
           stop_after: Optional[int] = None, dask_timeout: float = 30.0) -> WorstResult:
    """Run (or resume) the search ``cfg`` into the store ``db``; write the ``keep`` best scenes
    to ``out_dir``. ``stop_after``: stop after that many new evaluations (tests)."""
    import numpy as np

    from . import __version__
    from .bench.store import Store
    from .experiments import families as fams
    from .experiments.executors import make_executor
    from .experiments.worker import git_commit

    log = log or (lambda s: None)
    if cfg.objective not in ("ratio", "bound"):
        raise WorstError(f"--objective must be ratio or bound, got {cfg.objective!r}")
    if cfg.moves not in ("lattice", "structural"):
        raise WorstError(f"--moves must be lattice or structural, got {cfg.moves!r}")
    if cfg.evals < 1:
        raise WorstError(f"--evals must be at least 1, got {cfg.evals}")
    try:
        fam = fams.get(cfg.family)
    except fams.FamilyError as e:
        raise WorstError(e.line) from None
    if fam.adversary:
        raise WorstError(f"{cfg.family} builds its scene during the run: search a scene family instead")
    try:
        fp = fam.check_params(cfg.family_params)
    except fams.FamilyError as e:
        raise WorstError(e.line) from None
    try:
        bound = theorem_bound(cfg.strategy, cfg.params, cfg.n)
    except Exception as e:
        raise WorstError(f"strategy {cfg.strategy}: {' '.join(str(e).split())}") from None
    if cfg.objective == "bound" and bound is None:
        raise WorstError(f"{cfg.strategy} states no theorem bound: use --objective ratio")
    cont = continuous_params(fam, cfg.family_params)
    also = []
    for a in cfg.also_families:
        try:
            f2 = fams.get(a)
        except fams.FamilyError as e:
            raise WorstError(e.line) from None
        if f2.adversary:
            raise WorstError(f"{a} builds its scene during the run: only scene families seed a search")
        also.append(f2)

    store = Store(db)
    t0 = time.time()
    shash = cfg.search_hash()
    try:
        old = store.worst_search(shash)
        if old is not None and not resume:
            raise WorstError(f"this search is already in {db} (search {old['id']}): pass --resume to go on with it, "
                             "or use another --db or --seed")
        executor = executor or make_executor(jobs, dask, dask_timeout)
        try:
            if old is None:
                exp_id = store.begin_experiment(f"worst:{cfg.strategy}:{cfg.family}:n{cfg.n:g}",
                                                json.dumps(cfg.identity(), sort_keys=True), shash, executor.name,
                                                __version__, git_commit(), cfg.evals)
                search_id = store.begin_worst(exp_id, shash, cfg.identity())
            else:
                exp_id, search_id = int(old["experiment_id"]), int(old["id"])
                store.reopen_experiment(exp_id, executor.name)
                store.reopen_worst(search_id)
            traj = _Trajectory(store, search_id)
            state = _Search(cfg, fam, fp, cont, bound, store, traj, executor, exp_id, search_id, log, stop_after)
            state.also = also
            stopped = state.run(np)
            store.end_worst(search_id, stopped)
            store.end_experiment(exp_id)
        finally:
            executor.close()
        best = state.best(keep)
        files = _write_best(out_dir, cfg, best) if out_dir else []
        return WorstResult(search_id, exp_id, state.evaluated, state.invalid, state.unreachable, state.unreached,
                           state.reused, state.proposed, stopped, bound, best, files, time.time() - t0)
    finally:
        store.close()


class _Search:
    def __init__(self, cfg: WorstConfig, fam: Any, fp: Dict[str, Any], cont: List[Dict[str, Any]],
                 bound: Optional[float], store: Any, traj: _Trajectory, executor: Any, exp_id: int, search_id: int,
                 log: Callable[[str], None], stop_after: Optional[int]) -> None:
        self.cfg, self.fam, self.fp, self.cont, self.bound = cfg, fam, fp, cont, bound
        self.store, self.traj, self.executor = store, traj, executor
        self.exp_id, self.search_id, self.log = exp_id, search_id, log
        self.stop_after = stop_after
        self.evals: List[Eval] = []
        self.by_key: Dict[str, Eval] = {}
        self._np_state: Any = None  # CMA-ES's own numpy global state (see _cma)
        self.evaluated = self.invalid = self.unreachable = self.unreached = self.reused = self.proposed = 0
        self.new = 0
        self.idx = 0
        self.generation = 0
        self.max_proposed = 8 * cfg.evals + 64
        self.max_obstacles = cfg.max_obstacles
        self.also: List[Any] = []

    # the evaluations, best first (ties: the earlier)
    def best(self, k: int) -> List[Eval]:
        ok = [e for e in self.evals if e.value is not None]
        ok.sort(key=lambda e: (-e.value, e.idx))
        return ok[:k]

    def _left(self) -> int:
        return self.cfg.evals - self.evaluated

    def _scene(self, params: Dict[str, Any], seed: int) -> Tuple[Optional[Dict[str, Any]], str]:
        try:
            s = self.fam.generate(self.cfg.n, seed, params)
        except Exception as e:
            return None, " ".join(str(e).split())[:500] or type(e).__name__
        return s, ""

    def _candidate(self, phase: str, move: str, parent: Optional[int], x: Optional[List[float]],
                   scene: Optional[Dict[str, Any]], why: str = "") -> Candidate:
        c = Candidate(self.idx, self.generation, phase, move, parent, x, scene, why)
        if scene is not None and not why:
            scene["name"] = f"worst-{self.cfg.strategy}-{self.cfg.family}-n{self.cfg.n:g}-{self.idx}"
            c.why = _validate(scene)
        self.idx += 1
        return c

    def _evaluate(self, cands: List[Candidate]) -> List[Eval]:
        """Evaluate one generation: stored results first, the rest on the executor; each new
        result stored (run row + trajectory row) in its own transactions as it finishes."""
        from .bench.store import claim_owner

        out: Dict[int, Eval] = {}
        todo: List[Tuple[Candidate, Dict[str, Any]]] = []
        for c in cands:
            self.proposed += 1
            stored = self.traj.rows.get(c.idx)
            if stored is not None:
                out[c.idx] = _eval_from_stored(stored, c)
                self.reused += 1
                continue
            if c.why or c.scene is None:
                e = _eval_of(c, None, self.cfg, self.bound)
                self.store.add_worst_eval(self.search_id, e, c.x)
                out[c.idx] = e
                continue
            t = _task_for(self.cfg, c)
            seen = self.by_key.get(t["key"])
            if seen is not None:  # the same scene again (a move and its inverse): its result
                e = Eval(c.idx, c.generation, c.phase, c.move, c.parent, seen.valid, seen.why, seen.scene_hash,
                         seen.run_key, seen.reached, seen.ratio, seen.value, c.scene)
                self.store.add_worst_eval(self.search_id, e, c.x)
                out[c.idx] = e
                continue
            todo.append((c, t))
        if todo:
            by_key: Dict[str, List[Candidate]] = {}
            for c, t in todo:
                by_key.setdefault(t["key"], []).append(c)
            tasks = list({t["key"]: t for _, t in todo}.values())
            self.executor.chunk = 1
            for row in self.executor.run(iter(tasks)):
                self.store.add_run(self.exp_id, row)
                for c in by_key[row["key"]]:
                    e = _eval_of(c, row, self.cfg, self.bound)
                    self.store.add_worst_eval(self.search_id, e, c.x)
                    out[c.idx] = e
                    self.new += 1
        evs = [out[c.idx] for c in cands]
        for e in evs:
            self.evals.append(e)
            if e.run_key:
                self.by_key.setdefault(e.run_key, e)
            if not e.valid:
                if e.why == "unreachable target":
                    self.unreachable += 1
                else:
                    self.invalid += 1
            else:
                self.evaluated += 1
                if not e.reached:
                    self.unreached += 1
        self.generation += 1
        b = self.best(1)
        self.log(f"generation {self.generation - 1} ({cands[0].phase if cands else '-'}): {len(cands)} candidates, "
                 f"{self.evaluated}/{self.cfg.evals} run, best {b[0].value:.4g}" if b else
                 f"generation {self.generation - 1}: no valid candidate yet")
        return evs

    def _stop(self) -> Optional[str]:
        if self._left() <= 0:
            return f"done: {self.evaluated} candidates run (--evals {self.cfg.evals})"
        if self.proposed >= self.max_proposed:
            return (f"stopped: {self.proposed} candidates proposed, {self.evaluated} valid run "
                    f"(at most 8·evals + 64 are proposed)")
        if self.stop_after is not None and self.new >= self.stop_after:
            return f"interrupted after {self.new} new evaluations"
        return None

    def run(self, np: Any) -> str:
        cfg = self.cfg
        rng = np.random.Generator(np.random.PCG64(cfg.seed))
        # 1. the family's scenes
        k = max(1, min(cfg.family_scenes, cfg.evals))
        cands = []
        for i in range(k):
            s, why = self._scene(self.fp, cfg.seed + i)
            cands.append(self._candidate("family", f"seed={cfg.seed + i}", None, None, s, why))
        for other in self.also:
            for i in range(k):
                try:
                    s, why = other.generate(cfg.n, cfg.seed + i, {}), ""
                except Exception as e:
                    s, why = None, " ".join(str(e).split())[:500] or type(e).__name__
                cands.append(self._candidate("family", f"{other.name} seed={cfg.seed + i}", None, None, s, why))
        fam_evals = self._evaluate(cands)
        why = self._stop()
        if why:
            return why
        valid = [e for e in fam_evals if e.valid and e.scene is not None]
        if self.max_obstacles is None:
            base = max([len(e.scene.get("obstacles", [])) for e in valid] or [8])
            self.max_obstacles = max(16, 2 * base)
        best_fam = self.best(1)
        own = fam_evals[:k]
        gen_seed = cfg.seed + (own.index(best_fam[0]) if best_fam and best_fam[0] in own else 0)
        # 2. CMA-ES over the continuous parameters
        if self.cont:
            why = self._cma(gen_seed)
            if why:
                return why
        # 3. (μ + λ) on the lattice
        while True:
            elite = self.best(cfg.mu)
            if not elite:
                # nothing valid yet: more family scenes
                base_seed = cfg.seed + self.idx
                s, w = self._scene(self.fp, base_seed)
                self._evaluate([self._candidate("family", f"seed={base_seed}", None, None, s, w)])
            else:
                cands = []
                for _ in range(min(cfg.popsize, max(1, self._left()))):
                    p = elite[int(rng.integers(len(elite)))]
                    if cfg.moves == "structural" and rng.integers(2):
                        s, move = propose_structural(rng, p.scene, cfg.n, self.max_obstacles)
                    else:
                        s, move = propose_moves(rng, p.scene, cfg.n, self.max_obstacles)
                    cands.append(self._candidate("local", move, p.idx, None, s))
                self._evaluate(cands)
            why = self._stop()
            if why:
                return why

    def _cma(self, gen_seed: int) -> Optional[str]:
        try:
            import cma
        except ImportError:
            raise WorstError("the CMA-ES phase needs the cma package: pip install cma") from None
        cfg = self.cfg
        d = len(self.cont)
        dims = max(2, d)  # pycma needs two or more dimensions: a dummy one for a single parameter
        x0 = []
        for p in self.cont:
            v = self.fp.get(p["name"], p.get("default", p["min"]))
            x0.append((float(v) - p["min"]) / (p["max"] - p["min"]))
        x0 += [0.5] * (dims - d)
        budget = int(cfg.cma_share * cfg.evals)
        import numpy as np

        outer = np.random.get_state()
        es = cma.CMAEvolutionStrategy(x0, 0.3, {"seed": int(cfg.seed) + 1, "popsize": cfg.popsize,
                                                "bounds": [0.0, 1.0], "verbose": -9, "verb_log": 0,
                                                "verb_disp": 0})
        # pycma draws from numpy's global generator: it gets a state of its own, so that what
        # else runs in this process (a replay skips runs) never changes its draws
        self._np_state = np.random.get_state()
        np.random.set_state(outer)
        spent = 0
        while spent < budget:
            outer = np.random.get_state()
            np.random.set_state(self._np_state)
            xs = es.ask()
            self._np_state = np.random.get_state()
            np.random.set_state(outer)
            cands = []
            for x in xs:
                params = dict(self.fp)
                params.update(_decode(list(x[:d]), self.cont))
                s, why = self._scene(params, gen_seed)
                mv = "cma " + ", ".join(f"{k}={v:.4g}" for k, v in params.items() if k in {p['name'] for p in self.cont})
                cands.append(self._candidate("cma", mv + f" seed={gen_seed}", None, [float(v) for v in x[:d]], s, why))
            evs = self._evaluate(cands)
            spent += sum(1 for e in evs if e.valid)
            # CMA-ES minimises; an invalid or unreached candidate gets the worst value of its generation
            vals = [e.value for e in evs if e.value is not None]
            worst = min(vals) if vals else 0.0
            outer = np.random.get_state()
            np.random.set_state(self._np_state)
            es.tell(xs, [-(e.value if e.value is not None else worst) for e in evs])
            self._np_state = np.random.get_state()
            np.random.set_state(outer)
            why = self._stop()
            if why:
                return why
            if es.stop() and not es.stop().get("maxiter"):
                self.log(f"cma: stopped ({', '.join(es.stop())})")
                break
        return None


def _eval_from_stored(r: Dict[str, Any], c: Candidate) -> Eval:
    if r["move"] != c.move:
        raise WorstError(f"the stored search differs from this one at candidate {c.idx} "
                         f"(stored {r['move']!r}, proposed {c.move!r}): not the same mapless version?")
    return Eval(c.idx, c.generation, c.phase, c.move, c.parent, bool(r["valid"]), r["why"] or "", r["scene_hash"],
                r["run_key"], None if r["reached"] is None else bool(r["reached"]), r["ratio"], r["value"], c.scene)


def _write_best(out_dir: str, cfg: WorstConfig, best: List[Eval]) -> List[str]:
    """The best scenes as scene files (atomic writes): ``worst-STRATEGY-FAMILY-nN-RANK.json``."""
    from .atomic import atomic_write

    os.makedirs(out_dir, exist_ok=True)
    files = []
    for rank, e in enumerate(best, 1):
        s = dict(e.scene)
        s["name"] = f"worst-{cfg.strategy}-{cfg.family}-n{cfg.n:g}-{rank}"
        s["worst"] = {"strategy": cfg.strategy, "params": cfg.params, "sensor": cfg.sensor, "family": cfg.family,
                      "n": cfg.n, "seed": cfg.seed, "candidate": e.idx, "move": e.move, "ratio": e.ratio,
                      "objective": cfg.objective, "value": e.value}
        path = os.path.join(out_dir, s["name"] + ".json")
        with atomic_write(path, "w") as f:
            json.dump(s, f, indent=1)
            f.write("\n")
        files.append(path)
    return files
