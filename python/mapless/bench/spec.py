"""Experiment specs (TOML): what to run, checked up front, expanded into independent tasks.

A spec names strategies (with parameter grids), sensors, scene families (a generator, its
parameter grid and n values) and scene files or folders, seeds and budgets::

    name = "small"
    sensors = ["tactile"]            # default for every strategy (default: every sensor it has)
    seeds = 3                        # K = seeds 0..K-1, or a list [0, 5, 9]
    budget = { max_distance = 5e4 }  # optional; default: the core's budget for each scene

    [[strategies]]
    name = "bug2"
    params = { turn = ["left", "right"] }   # a list is swept (grid), a scalar is fixed
    # sensors = ["tactile"]                 # override the top-level sensors
    # families = ["rects-room"]             # run only on these families (default: all)
    # optional = true                       # not registered yet: skip with a warning

    [[families]]
    name = "rects-point"             # a core family (`mapless families`)
    n = [16, 64, 256]
    params = { density = 0.25 }      # a grid too
    # seeds = 5                      # override the top-level seeds
    # sensors = ["tactile"]          # run this family's scenes with these sensors only

    [[scenes]]
    path = "examples/scenes"         # a file or a folder of *.json, relative to the spec file

Every combination strategy x params x sensor x (family x family params x n | scene) x seed x
budget is one task. A task is a plain dict (it crosses process and Dask boundaries) and has a
run key: a hash of what determines its result, so a store holds each run once.

A bad spec raises :class:`SpecError` naming the key and the value
(``strategies[1].name: unknown strategy "foo" (known: greedy, bug2)``).
"""

from __future__ import annotations

import glob
import hashlib
import itertools
import json
import os
import sys
import warnings
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Tuple

from ..experiments import families as fam
from ..experiments.params import ParamError, check_params
from ..experiments.runner import make_task, run_key

__all__ = ["Spec", "SpecError", "load_spec", "parse_spec", "run_key", "default_spec_path", "SENSORS", "sensor_error"]

SENSORS = ("vision", "tactile")


def sensor_error(s: Any) -> Optional[str]:
    """None if ``s`` names a sensor: ``vision``, ``tactile`` or ``vision:range=R`` with R a
    number >= 0 (``inf`` allowed: the core's ``SensorKind::parse_spec``); else what is wrong."""
    if s in SENSORS:
        return None
    if isinstance(s, str) and s.startswith("vision:"):
        rest = s[len("vision:"):]
        if rest.startswith("range="):
            try:
                r = float(rest[len("range="):].strip())
            except ValueError:
                r = float("nan")
            if r == r and r >= 0:
                return None
        return f"sensor {_j(s)}: expected vision:range=R with R a number >= 0"
    return f"unknown sensor {_j(s)} (known: {', '.join(SENSORS)}, vision:range=R)"
TOP_KEYS = {"format", "name", "description", "sensors", "seeds", "budget", "budgets", "strategies", "families",
            "scenes"}
STRATEGY_KEYS = {"name", "params", "sensors", "families", "optional", "label"}
FAMILY_KEYS = {"name", "n", "params", "seeds", "sensors", "optional", "budget", "budgets"}
SCENE_KEYS = {"path", "seeds", "budget", "budgets", "optional"}
BUDGET_KEYS = {"max_distance", "max_motions"}


class SpecError(ValueError):
    """A bad spec: ``at`` is the key (``strategies[1].name``), the message names the value."""

    def __init__(self, at: Optional[str], message: str) -> None:
        super().__init__(f"{at}: {message}" if at else message)
        self.at = at
        self.message = message


def default_spec_path() -> str:
    """The default spec shipped with the package (``mapless/data/default.toml``)."""
    return os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "default.toml")


def _toml_loads(text: str) -> Dict[str, Any]:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.9/3.10
        import tomli as tomllib  # type: ignore[no-redef]
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(None, f"not valid TOML ({e})") from None
    except RecursionError:
        raise SpecError(None, "not valid TOML (nested too deeply)") from None


def _j(v: Any) -> str:
    try:
        return json.dumps(v)
    except (TypeError, ValueError):
        return repr(v)


@dataclass
class Spec:
    """A checked spec: ``tasks`` in a stable order (all runs of one scene together)."""

    name: str
    text: str
    path: Optional[str]
    tasks: List[Dict[str, Any]]
    skipped: List[str] = field(default_factory=list)  # warnings: strategies/families not available

    @property
    def hash(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]


# -- value checks -------------------------------------------------------------------------------
def _check_keys(d: Any, allowed: Iterable[str], at: str) -> Dict[str, Any]:
    if not isinstance(d, dict):
        raise SpecError(at or None, f"expected a table, got {_j(d)}")
    for k in d:
        if k not in allowed:
            where = f"{at}.{k}" if at else k
            raise SpecError(where, f"unknown key (known: {', '.join(sorted(allowed))})")
    return d


def _seeds(v: Any, at: str) -> List[int]:
    if isinstance(v, bool):
        raise SpecError(at, f"expected a count or a list of seeds, got {_j(v)}")
    if isinstance(v, int):
        if not 1 <= v <= 10**6:
            raise SpecError(at, f"a seed count must be in 1..1000000, got {v}")
        return list(range(v))
    if isinstance(v, list) and v:
        for i, s in enumerate(v):
            if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**63:
                raise SpecError(f"{at}[{i}]", f"a seed must be a non-negative integer, got {_j(s)}")
        if len(set(v)) != len(v):
            raise SpecError(at, f"repeated seeds in {_j(v)}")
        return list(v)
    raise SpecError(at, f"expected a count or a non-empty list of seeds, got {_j(v)}")


def _ns(v: Any, at: str) -> List[int]:
    vals = v if isinstance(v, list) else [v]
    if not vals:
        raise SpecError(at, "expected at least one n")
    for i, x in enumerate(vals):
        if isinstance(x, bool) or not isinstance(x, int) or x < 1:
            raise SpecError(f"{at}[{i}]" if isinstance(v, list) else at, f"n must be a positive integer, got {_j(x)}")
    if len(set(vals)) != len(vals):
        raise SpecError(at, f"repeated n values in {_j(v)}")
    return list(vals)


def _budgets(d: Dict[str, Any], at: str, inherited: List[Optional[Dict[str, Any]]]) -> List[Optional[Dict[str, Any]]]:
    if "budget" in d and "budgets" in d:
        raise SpecError(f"{at}budgets" if at else "budgets", "give either budget or budgets, not both")
    if "budget" in d:
        raw, key = [d["budget"]], f"{at}budget"
    elif "budgets" in d:
        raw, key = d["budgets"], f"{at}budgets"
        if not isinstance(raw, list) or not raw:
            raise SpecError(key, f"expected a non-empty list of budget tables, got {_j(raw)}")
    else:
        return inherited
    out: List[Optional[Dict[str, Any]]] = []
    for i, b in enumerate(raw):
        bat = key if "budget" in d else f"{key}[{i}]"
        _check_keys(b, BUDGET_KEYS, bat)
        nb: Dict[str, Any] = {}
        if "max_distance" in b:
            x = b["max_distance"]
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not x > 0 or x != x or x == float("inf"):
                raise SpecError(f"{bat}.max_distance", f"expected a positive number, got {_j(x)}")
            nb["max_distance"] = float(x)
        if "max_motions" in b:
            x = b["max_motions"]
            if isinstance(x, bool) or not isinstance(x, int) or x < 1:
                raise SpecError(f"{bat}.max_motions", f"expected a positive integer, got {_j(x)}")
            nb["max_motions"] = x
        out.append(nb or None)
    return out


def _grid(params: Any, at: str) -> List[Dict[str, Any]]:
    """``{a = [1, 2], b = "x"}`` -> [{a: 1, b: "x"}, {a: 2, b: "x"}] (keys in sorted order)."""
    if params is None:
        return [{}]
    if not isinstance(params, dict):
        raise SpecError(at, f"expected a table of parameters, got {_j(params)}")
    keys = sorted(params)
    axes = []
    for k in keys:
        v = params[k]
        vals = v if isinstance(v, list) else [v]
        if not vals:
            raise SpecError(f"{at}.{k}", "an empty list sweeps nothing")
        for x in vals:
            if not isinstance(x, (bool, int, float, str)):
                raise SpecError(f"{at}.{k}", f"expected a number, string or boolean (or a list of them), got {_j(x)}")
        axes.append(vals)
    return [dict(zip(keys, combo)) for combo in itertools.product(*axes)]


def _check_strategy_params(info: Dict[str, Any], grid: List[Dict[str, Any]], at: str) -> None:
    for combo in grid:
        try:
            check_params(f"strategy {info['name']}", info["params"], combo)
        except ParamError as e:
            raise SpecError(f"{at}.{e.key}", e.message) from None


def _base(sensor: str) -> str:
    """``vision:range=R`` is the vision sensor (for what a strategy or family takes)."""
    return sensor.split(":")[0]


def _sensors(v: Any, at: str) -> List[str]:
    vals = v if isinstance(v, list) else [v]
    if not vals:
        raise SpecError(at, "expected at least one sensor")
    for i, s in enumerate(vals):
        bad = sensor_error(s)
        if bad:
            raise SpecError(f"{at}[{i}]" if isinstance(v, list) else at, bad)
    return list(dict.fromkeys(vals))


def _named(entry: Any, keys: Any, at: str, known: Any, noun: str, desc: str, state: str, warn: Any) -> Optional[str]:
    """The checked ``name`` of a ``[[strategies]]`` or ``[[families]]`` entry, or None when it is
    ``optional`` and not known (skipped with a warning)."""
    _check_keys(entry, keys, at)
    name = entry.get("name")
    if not isinstance(name, str):
        raise SpecError(f"{at}.name", f"expected a {noun} name, got {_j(name)}")
    optional = _optional(entry, at)
    if name not in known:
        if noun == "family" and fam.renamed(name):
            raise SpecError(f"{at}.name", fam.renamed(name))
        if optional:
            warn(f"{at}: {desc} {_j(name)} is not {state} yet: skipped")
            return None
        raise SpecError(f"{at}.name", f"unknown {desc} {_j(name)} (known: {', '.join(known)})")
    return name


def _python_strategy(entry: Any, registry: Dict[str, Any], path: Optional[str], at: str) -> Any:
    """A strategy written in Python (``name = "file.py:Class"``, relative to the spec, or
    ``"module:Class"``): loaded and checked like a registered one (:mod:`mapless.pystrategy`)."""
    from .. import pystrategy
    from ..errors import ConfigError

    try:
        return pystrategy.spec_entry(entry, registry, os.path.dirname(os.path.abspath(path)) if path else None)
    except ConfigError as e:
        if isinstance(entry, dict) and entry.get("optional") is True:
            return entry
        raise SpecError(f"{at}.name", str(e)) from None


def _optional(d: Dict[str, Any], at: str) -> bool:
    v = d.get("optional", False)
    if not isinstance(v, bool):
        raise SpecError(f"{at}.optional", f"expected true or false, got {_j(v)}")
    return v


def _scene_dim(sjson: str) -> int:
    """A scene file's "dim" (2 when absent or unreadable: the scene check names a bad file)."""
    try:
        d = json.loads(sjson).get("dim", 2)
        return d if d in (2, 3) else 2
    except (ValueError, AttributeError):
        return 2


# -- the spec -----------------------------------------------------------------------------------
def parse_spec(text: str, path: Optional[str] = None, strategies: Optional[List[Dict[str, Any]]] = None,
               check_families: bool = True) -> Spec:
    """Check a spec's text and expand it into tasks. Raises :class:`SpecError`.

    ``strategies`` defaults to ``mapless.strategies()`` (the registry); a strategy or family
    marked ``optional = true`` that is not available is skipped with a warning (in
    ``Spec.skipped`` and through :mod:`warnings`).
    """
    dims: Dict[str, set] = {}  # the dimensions each registered name runs in (empty: not checked)
    if strategies is None:
        from ..api import strategies as _strategies, strategies3 as _strategies3

        # §7's 3-D registry beside the 2-D one: a name only there (spiral) is added; a name in both
        # (greedy) keeps its 2-D declaration and runs in both (a run dispatches on the scene's dim).
        two, three = list(_strategies()), list(_strategies3())
        for x, d in [(x, 2) for x in two] + [(x, 3) for x in three]:
            dims.setdefault(x["name"], set()).add(d)
        names2 = {x["name"] for x in two}
        strategies = two + [x for x in three if x["name"] not in names2]
    registry = {s["name"]: s for s in strategies}
    known_families = fam.families()
    d = _toml_loads(text)
    _check_keys(d, TOP_KEYS, "")
    if "format" in d and d["format"] != "mapless/bench@1":
        raise SpecError("format", f'expected "mapless/bench@1", got {_j(d["format"])}')
    name = d.get("name", os.path.splitext(os.path.basename(path))[0] if path else "spec")
    if not isinstance(name, str):
        raise SpecError("name", f"expected a string, got {_j(name)}")
    top_sensors = _sensors(d["sensors"], "sensors") if "sensors" in d else None
    top_seeds = _seeds(d["seeds"], "seeds") if "seeds" in d else [0]
    top_budgets = _budgets(d, "", [None])
    skipped: List[str] = []

    def warn(msg: str) -> None:
        skipped.append(msg)
        warnings.warn(msg, stacklevel=3)

    # strategies
    raw_strats = d.get("strategies")
    if not isinstance(raw_strats, list) or not raw_strats:
        raise SpecError("strategies", f"expected a non-empty array of tables ([[strategies]]), got {_j(raw_strats)}")
    strats: List[Tuple[str, List[Dict[str, Any]], List[str], Optional[List[str]]]] = []
    for i, s in enumerate(raw_strats):
        at = f"strategies[{i}]"
        s = _python_strategy(s, registry, path, at)
        sname = _named(s, STRATEGY_KEYS, at, registry, "strategy", "strategy", "registered", warn)
        if sname is None:
            continue
        info = registry[sname]
        grid = _grid(s.get("params"), f"{at}.params")
        _check_strategy_params(info, grid, f"{at}.params")
        if "sensors" in s:
            sens = _sensors(s["sensors"], f"{at}.sensors")
            for j, x in enumerate(sens):
                if _base(x) not in info["sensors"]:
                    raise SpecError(f"{at}.sensors", f"strategy {sname} does not take the {x} sensor "
                                                     f"(it takes: {', '.join(info['sensors'])})")
        else:
            sens = [x for x in (top_sensors or list(info["sensors"])) if _base(x) in info["sensors"]]
            if not sens:
                raise SpecError(f"{at}.name", f"strategy {sname} takes none of the sensors {_j(top_sensors)} "
                                              f"(it takes: {', '.join(info['sensors'])})")
        only = None
        if "families" in s:
            only = s["families"]
            if not isinstance(only, list) or not all(isinstance(x, str) for x in only):
                raise SpecError(f"{at}.families", f"expected a list of family names, got {_j(only)}")
        strats.append((sname, grid, sens, only))

    # families
    fam_entries: List[Tuple[str, Dict[str, Any], int, int, List[Optional[Dict[str, Any]]], str, Optional[List[str]]]] = []
    raw_fams = d.get("families", [])
    if not isinstance(raw_fams, list):
        raise SpecError("families", f"expected an array of tables ([[families]]), got {_j(raw_fams)}")
    declared_families = set()
    for i, f in enumerate(raw_fams):
        at = f"families[{i}]"
        if isinstance(f, dict) and isinstance(f.get("name"), str):
            declared_families.add(f["name"])
        fname = _named(f, FAMILY_KEYS, at, known_families, "family", "scene family", "available", warn)
        if fname is None:
            continue
        family = known_families[fname]
        if "n" not in f:
            raise SpecError(f"{at}.n", "missing (the sizes to generate, e.g. n = [16, 64, 256])")
        ns = _ns(f["n"], f"{at}.n")
        grid = _grid(f.get("params"), f"{at}.params")
        for combo in grid:
            try:
                family.check_params(combo)
            except fam.FamilyError as e:
                raise SpecError(f"{at}.params" + (f".{e.key}" if e.key else ""), e.message) from None
        seeds = _seeds(f["seeds"], f"{at}.seeds") if "seeds" in f else top_seeds
        fsens = None
        if "sensors" in f:  # run this family's scenes with these sensors only
            fsens = _sensors(f["sensors"], f"{at}.sensors")
            for x in fsens:
                if family.sensors is not None and _base(x) not in family.sensors:
                    raise SpecError(f"{at}.sensors", f"{fname} does not take the {x} sensor "
                                                     f"(it takes: {', '.join(family.sensors) or 'none'})")
        budgets = _budgets(f, f"{at}.", top_budgets)
        if check_families and not family.adversary:  # generate the smallest scene once, so a bad parameter fails here
            for combo in grid:
                try:
                    family.generate(min(ns), seeds[0], combo)
                except fam.FamilyError as e:
                    raise SpecError(f"{at}.params" + (f".{e.key}" if e.key else ""), e.message) from None
                except Exception as e:  # the core's SceneError / ConfigError
                    raise SpecError(f"{at}", f"family {fname} with n = {min(ns)}, params {_j(combo)}: {e}") from None
        for combo in grid:
            for n in ns:
                for seed in seeds:
                    fam_entries.append((fname, combo, n, seed, budgets, at, fsens))

    # scene files
    scene_entries: List[Tuple[str, str, float, int, List[Optional[Dict[str, Any]]]]] = []
    raw_scenes = d.get("scenes", [])
    if not isinstance(raw_scenes, list):
        raise SpecError("scenes", f"expected an array of tables ([[scenes]]), got {_j(raw_scenes)}")
    base = os.path.dirname(os.path.abspath(path)) if path else os.getcwd()
    for i, s in enumerate(raw_scenes):
        at = f"scenes[{i}]"
        _check_keys(s, SCENE_KEYS, at)
        p = s.get("path")
        if not isinstance(p, str) or not p:
            raise SpecError(f"{at}.path", f"expected a scene file or folder, got {_j(p)}")
        full = p if os.path.isabs(p) else os.path.normpath(os.path.join(base, p))
        if os.path.isdir(full):
            files = sorted(glob.glob(os.path.join(full, "*.json")))
            if not files:
                raise SpecError(f"{at}.path", f"no scene files (*.json) in {_j(p)}")
        elif os.path.isfile(full):
            files = [full]
        elif _optional(s, at):
            warn(f"{at}: no such file or folder: {_j(p)}: skipped")
            continue
        else:
            raise SpecError(f"{at}.path", f"no such file or folder: {_j(p)}")
        seeds = _seeds(s["seeds"], f"{at}.seeds") if "seeds" in s else top_seeds
        budgets = _budgets(s, f"{at}.", top_budgets)
        for fpath in files:
            from ..scene import Scene
            from ..errors import MaplessError

            try:
                with open(fpath, encoding="utf-8") as fh:
                    stext = fh.read()
                sc = Scene.from_json(stext)
            except (OSError, UnicodeDecodeError) as e:
                raise SpecError(f"{at}.path", f"{fpath}: {getattr(e, 'strerror', None) or e}") from None
            except MaplessError as e:
                raise SpecError(f"{at}.path", f"{fpath}: {e}") from None
            rel = os.path.relpath(fpath, base) if not os.path.isabs(p) else fpath
            sjson = sc.to_json(indent=None)
            for seed in seeds:
                scene_entries.append((rel, sjson, sc.distance(), seed, budgets))  # n: the paper's distance

    for i, (sname, _, _, only) in enumerate(strats):
        if only:
            for x in only:
                if x not in declared_families:
                    raise SpecError(f"strategies[{i}].families", f"{_j(x)} is not one of the spec's families "
                                                                 f"({', '.join(sorted(declared_families)) or 'none'})")
    if not fam_entries and not scene_entries:
        raise SpecError("families", "the spec names no scenes: give [[families]] or [[scenes]]")

    # expand: scene-major order, so that the runs of one scene are neighbours (optimum cache)
    tasks: List[Dict[str, Any]] = []

    refused = set()

    def add(base_task: Dict[str, Any], budgets: List[Optional[Dict[str, Any]]], family: Optional[str],
            declared: Optional[List[str]] = None, dim: int = 2) -> None:
        fam_sensors = known_families[family].sensors if family is not None else None
        for budget in budgets:
            for sname, grid, sens, only in strats:
                if family is not None and only is not None and family not in only:
                    continue
                if sname in dims and dim not in dims[sname]:
                    if (sname, dim) not in refused:  # a 2-D strategy on a 3-D scene or the reverse
                        refused.add((sname, dim))
                        warn(f"strategy {sname} does not run on {dim}-D scenes ({family or base_task.get('scene')}): "
                             f"those runs are skipped")
                    continue
                if family is None and only is not None:
                    continue  # restricted to families: no scene files
                for params in grid:
                    for sensor in sens:
                        if declared is not None and sensor not in declared:
                            continue  # the family entry's own `sensors`
                        if fam_sensors is not None and _base(sensor) not in fam_sensors:
                            if (family, sensor) not in refused:
                                refused.add((family, sensor))
                                msg = (f"{family} does not take the {sensor} sensor "
                                       f"(it takes: {', '.join(fam_sensors) or 'none'}): those runs are skipped")
                                warn(msg)
                            continue
                        tasks.append(make_task(sname, params, sensor, budget=budget, **base_task))

    for fname, combo, n, seed, budgets, _at, fsens in fam_entries:
        add({"family": fname, "family_params": combo, "scene": None, "scene_id": None, "scene_json": None,
             "n": n, "seed": seed}, budgets, fname, fsens, known_families[fname].dim if dims else 2)
    for rel, sjson, n, seed, budgets in scene_entries:
        sid = "sha256:" + hashlib.sha256(sjson.encode()).hexdigest()[:16]
        add({"family": None, "family_params": None, "scene": rel, "scene_id": sid, "scene_json": sjson,
             "n": n, "seed": seed}, budgets, None, None, _scene_dim(sjson) if dims else 2)
    if not tasks:
        raise SpecError("strategies", "no runs: every strategy was skipped or restricted away")
    seen = set()
    unique = []
    for t in tasks:
        if t["key"] not in seen:
            seen.add(t["key"])
            unique.append(t)
    return Spec(name=name, text=text, path=path, tasks=unique, skipped=skipped)


def load_spec(path: str, **kw: Any) -> Spec:
    """Read and check a spec file. OSError if unreadable, :class:`SpecError` if bad."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return parse_spec(text, path=path, **kw)


def describe(task: Dict[str, Any]) -> str:
    """``bug2/tactile turn=left on rects-point n=64 seed 3`` (for messages)."""
    params = ",".join(f"{k}={v}" for k, v in sorted((task.get("params") or {}).items()))
    where = task["family"] if task.get("family") else task.get("scene")
    return f"{task['strategy']}/{task['sensor']}{' ' + params if params else ''} on {where} n={task['n']} seed {task['seed']}"


def label(strategy: str, sensor: str, params: Any) -> str:
    """A strategy cell's label: ``bug2/tactile`` or ``bug2/tactile turn=right``."""
    if isinstance(params, str):
        params = json.loads(params) if params else {}
    ps = " ".join(f"{k}={v}" for k, v in sorted((params or {}).items()))
    return f"{strategy}/{sensor}" + (f" {ps}" if ps else "")
