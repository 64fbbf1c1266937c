"""Strategies written in Python, named by reference: ``my_module:MyStrategy`` (imported, with
the current directory on the path) or ``path/to/file.py:MyStrategy`` (loaded from the file).

A Python strategy is a class with ``navigate(self, robot, rng)`` and, optionally, declared
parameters (see :mod:`mapless.world`). Wherever a strategy name goes (``mapless.run``,
``mapless run --strategy``, bench specs, ``experiment growth --strategy/--versus``), a
reference goes too: :func:`run` and :func:`run_adversary` have the signatures of the native
``_core.run`` and ``_core.run_adversary`` and send a registered name to the core and a
reference to :func:`mapless.world.run_strategy`. This module is the one place that tells the
two apart (:func:`is_ref`).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import inspect
import json
import os
import re
import sys
from typing import Any, Dict, Optional, Tuple

from . import _core
from ._json import dumps
from .errors import ConfigError

__all__ = ["is_ref", "split_spec", "load", "info", "resolve", "run", "run_adversary", "known"]

#: ``MODULE:Class`` with MODULE a dotted name or a path ending in .py; Class an identifier.
_REF = re.compile(r"^(?P<mod>(?:[A-Za-z_][\w]*(?:\.[A-Za-z_]\w*)*)|(?:.+\.py)):(?P<cls>[A-Za-z_]\w*)$")
_CACHE: Dict[str, type] = {}


def is_ref(name: Any) -> bool:
    """Is ``name`` a Python strategy reference (``module:Class`` or ``file.py:Class``) rather
    than a registered strategy's name?"""
    return isinstance(name, str) and not name.startswith("adversary:") and _REF.match(name) is not None


def split_spec(spec: str) -> Tuple[str, str]:
    """``(name, rest)`` of ``NAME[:K=V,...]`` where NAME may itself be a reference with a colon
    (``examples/strategies/bug2.py:Bug2:turn=right``)."""
    parts = spec.split(":")
    for k in range(len(parts), 0, -1):
        head = ":".join(parts[:k])
        if is_ref(head):
            return head, ":".join(parts[k:])
    name, _, rest = spec.partition(":")
    return name, rest


def _import(ref: str) -> type:
    m = _REF.match(ref)
    if m is None:
        raise ConfigError(f"strategy {ref!r}: expected module:Class or path/to/file.py:Class")
    mod, cls_name = m.group("mod"), m.group("cls")
    if mod.endswith(".py"):
        path = os.path.abspath(mod)
        if not os.path.isfile(path):
            raise ConfigError(f"strategy {ref}: no such file {mod}")
        modname = "mapless_user_" + hashlib.sha256(path.encode()).hexdigest()[:12]
        module = sys.modules.get(modname)
        if module is None:
            spec = importlib.util.spec_from_file_location(modname, path)
            if spec is None or spec.loader is None:
                raise ConfigError(f"strategy {ref}: cannot load {mod}")
            module = importlib.util.module_from_spec(spec)
            sys.modules[modname] = module
            try:
                spec.loader.exec_module(module)
            except Exception as e:
                del sys.modules[modname]
                raise ConfigError(f"strategy {ref}: importing {mod} failed: {type(e).__name__}: {e}") from None
    else:
        added = os.getcwd() not in sys.path
        if added:
            sys.path.insert(0, os.getcwd())
        try:
            module = importlib.import_module(mod)
        except ImportError as e:
            raise ConfigError(f"strategy {ref}: cannot import {mod} ({e})") from None
        finally:
            if added:
                sys.path.remove(os.getcwd())
    cls = getattr(module, cls_name, None)
    if not inspect.isclass(cls):
        raise ConfigError(f"strategy {ref}: {mod} has no class {cls_name}")
    if not callable(getattr(cls, "navigate", None)):
        raise ConfigError(f"strategy {ref}: class {cls_name} has no navigate(robot, rng) method")
    return cls


def load(ref: str) -> type:
    """The strategy class a reference names (imported once per process)."""
    key = ref
    if ref.split(":")[0].endswith(".py"):
        key = os.path.abspath(ref.rsplit(":", 1)[0]) + ":" + ref.rsplit(":", 1)[1]
    if key not in _CACHE:
        _CACHE[key] = _import(ref)
    return _CACHE[key]


def _specs(cls: type) -> list:
    out = []
    for p in getattr(cls, "params", None) or []:
        out.append(p.to_dict() if hasattr(p, "to_dict") else dict(p))
    return out


def info(ref: str) -> Dict[str, Any]:
    """What ``mapless.strategies()`` says of a registered strategy, for a reference: name,
    summary, citation, sensors, params (the core's shape), plus module, class and version."""
    return describe(load(ref), ref)


def describe(cls: type, name: str) -> Dict[str, Any]:
    """:func:`info` of a strategy class, recorded under ``name``."""
    doc = (inspect.getdoc(cls) or "").strip().splitlines()
    src = None
    try:
        path = inspect.getsourcefile(cls)
        if path:
            with open(path, "rb") as f:
                src = hashlib.sha256(f.read()).hexdigest()
    except (OSError, TypeError):
        pass
    sensors = list(getattr(cls, "sensors", ("vision", "tactile")))
    return {
        "name": name,
        "label": str(getattr(cls, "name", cls.__name__)),
        "summary": str(getattr(cls, "summary", None) or (doc[0] if doc else "")),
        "citation": str(getattr(cls, "citation", "")),
        "sensors": sensors,
        "params": _specs(cls),
        "module": name.rsplit(":", 1)[0] if is_ref(name) else cls.__module__,
        "class": cls.__name__,
        "version": getattr(cls, "version", None),
        "source_sha256": src,
    }


def resolve(cls: type, name: str, params: Dict[str, Any]) -> Dict[str, Any]:
    """Check ``params`` against the class's declarations with the core's rules (names, types,
    ranges); fill defaults. Raises ConfigError naming the strategy and the parameter."""
    try:
        given = dumps(params, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise ConfigError(f"strategy {name}: parameters must be JSON numbers, strings or booleans ({e})") from None
    return _core.resolve_params(f"strategy {name}", dumps(_specs(cls)), given)


def known(name: str, registered) -> bool:
    """Is ``name`` runnable: a registered name or a loadable reference? (Raises ConfigError for a
    reference that does not load, with the reason.)"""
    if is_ref(name):
        load(name)
        return True
    return name in registered


def run(scene_json: Any, strategy: str, sensor: str = "tactile", params_json: str = "{}", seed: int = 0,
        max_distance: Optional[float] = None, max_motions: Optional[int] = None, optimum: bool = True) -> Dict[str, Any]:
    """``_core.run`` for a registered name or a Python reference: the mapless/run@1 dict.
    ``scene_json`` is JSON text or a ``_core.SceneHandle`` (``Scene.handle``: no second parse)."""
    if not is_ref(strategy):
        return _core.run(scene_json, strategy, sensor, params_json, seed, max_distance, max_motions, optimum)
    from .world import run_strategy

    world = _core.World(scene_json, sensor, int(seed), max_distance, max_motions)
    return run_strategy(world, load(strategy), strategy, json.loads(params_json or "{}"), sensor, int(seed), optimum)


def run_adversary(name: str, n: float, strategy: str, sensor: str = "tactile", params_json: str = "{}", seed: int = 0,
                  optimum: bool = True, max_distance: Optional[float] = None,
                  max_motions: Optional[int] = None) -> Dict[str, Any]:
    """``_core.run_adversary`` for a registered name or a Python reference."""
    if not is_ref(strategy):
        return _core.run_adversary(name, n, strategy, sensor, params_json, seed, optimum, max_distance, max_motions)
    from .world import run_strategy

    world = _core.World.adversary(name, float(n), sensor, int(seed), max_distance, max_motions)
    return run_strategy(world, load(strategy), strategy, json.loads(params_json or "{}"), sensor, int(seed), optimum)


def spec_entry(entry: Dict[str, Any], registry: Dict[str, Any], base_dir: Optional[str]) -> Dict[str, Any]:
    """A bench spec's ``[[strategies]]`` entry whose ``name`` is a reference: the file path
    resolved against the spec's folder (then written relative to the current directory if it is
    below it, else absolute, so that every worker loads the same file), and its info added to
    ``registry`` (the spec checks parameters and sensors against
    it like a registered strategy's). Other entries are returned as they are. Raises ConfigError
    for a reference that does not load."""
    name = entry.get("name") if isinstance(entry, dict) else None
    if not is_ref(name):
        return entry
    mod, cls = name.rsplit(":", 1)
    if mod.endswith(".py"):
        cand = os.path.join(base_dir, mod) if base_dir and not os.path.isabs(mod) else mod
        path = os.path.abspath(cand if os.path.isfile(cand) else mod)
        rel = os.path.relpath(path)
        name = (rel if not rel.startswith("..") else path) + ":" + cls
    if name not in registry:
        registry[name] = info(name)
    return dict(entry, name=name)
