"""Write your own strategy in Python and hold it against the paper's.

A strategy is a class with ``navigate(self, robot, rng)``; it drives the :class:`Robot` it is
handed, the same door a Rust strategy gets (``crates/mapless-core/src/robot.rs``)::

    import mapless
    from mapless import Param, Until

    class Straight:
        \"\"\"Walk to the target; give up at the first obstacle.\"\"\"
        params = [Param.float("slack", 0.0, min=0.0, help="unused, for the example")]

        def __init__(self, slack=0.0):
            self.slack = slack

        def navigate(self, robot, rng):
            stop = robot.move_to(robot.target_point)
            if stop.kind == "target":
                return "reached"
            return "failed: hit an obstacle at " + str(stop.touch.point)

    world = mapless.World(scene, sensor="tactile", seed=0)
    result = world.run(Straight)                 # a RunResult, judged by the world

The robot (``mapless._core.Robot``): ``position``, ``target`` (scene@1 form), ``target_point``,
``bounds``, ``sensor``, ``walked`` / ``contacts`` / ``motions`` (the odometer), ``reached``,
``budget_exhausted``, ``distance_left``, ``trace``; ``move_to(q)``, ``follow(side, [Until...])``
(side ``"left"`` or ``"right"``), ``free_toward(q)``, ``into_touched(q)``, ``in_contact``,
``touch()``, ``look()``, ``known()``, ``ray_distances(k, max_range)``. Points go in as anything
with two numbers (tuples, lists, numpy arrays) and come out as numpy arrays. A motion returns a
``Stop`` whose ``kind`` is ``"arrived"``, ``"target"``, ``"contact"`` (with ``touch``),
``"met"`` (with ``index`` and ``until``), ``"budget"`` or ``"not_in_contact"``.

``navigate`` returns what the strategy concluded: ``None`` or ``"reached"``, or
``"unreachable: why"``, ``"failed: why"``, ``"budget: why"`` (or an :class:`Outcome`). The
world, not the strategy, decides whether the target was reached, with the same rules and
reasons as for a Rust run. Budgets apply as for Rust runs; a strategy that keeps moving after a
motion answered ``budget`` gets :class:`mapless.BudgetExhausted` raised inside it, recorded as
a budget stop. ``rng`` is a ``numpy.random.Generator`` seeded from the run's seed.

Declared parameters have the shape of the core's ``ParamSpec`` (:class:`Param`); they are
checked by the core's rules and passed to the class as keyword arguments. Optional class
attributes: ``name``, ``summary`` (default: the docstring's first line), ``citation``,
``sensors`` (default both), ``version`` (recorded in run files).

No peeking, by construction: the scene lives inside the Rust world; neither the robot nor the
world has a method or attribute that returns it (``tests/python/test_pyrobot.py`` tries the
obvious ways). Python is not a sandbox: code that walks the interpreter's frames or memory can
read whatever the calling program holds (the scene you loaded, for one).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _core
from ._json import dumps
from .errors import BudgetExhausted, ConfigError

__all__ = ["World", "Robot", "Until", "Stop", "Touch", "Known", "Param", "Outcome", "run_strategy", "goal_point"]

Robot = _core.Robot
Until = _core.Until
Stop = _core.Stop
Touch = _core.Touch
Known = _core.Known


@dataclass(frozen=True)
class Param:
    """A declared parameter, the shape of the core's ``ParamSpec``: name, type (``float``,
    ``int``, ``bool``, ``choice``), default, range (min, max), choices, help."""

    name: str
    type: str
    default: Any
    min: Optional[float] = None
    max: Optional[float] = None
    choices: Optional[Sequence[str]] = None
    help: str = ""

    @staticmethod
    def float(name: str, default: float, min: Optional[float] = None, max: Optional[float] = None, help: str = "") -> "Param":
        return Param(name, "float", default, min, max, None, help)

    @staticmethod
    def int(name: str, default: int, min: Optional[float] = None, max: Optional[float] = None, help: str = "") -> "Param":
        return Param(name, "int", default, min, max, None, help)

    @staticmethod
    def bool(name: str, default: bool, help: str = "") -> "Param":
        return Param(name, "bool", default, None, None, None, help)

    @staticmethod
    def choice(name: str, choices: Sequence[str], default: str, help: str = "") -> "Param":
        return Param(name, "choice", default, None, None, list(choices), help)

    def to_dict(self) -> Dict[str, Any]:
        return {"name": self.name, "type": self.type, "default": self.default, "min": self.min, "max": self.max,
                "choices": list(self.choices) if self.choices is not None else None, "help": self.help}


@dataclass(frozen=True)
class Outcome:
    """What a strategy concluded: ``kind`` is ``reached``, ``unreachable``, ``failed`` or
    ``budget``, ``why`` the reason (the core's ``Outcome``)."""

    kind: str
    why: str = ""

    @staticmethod
    def parse(value: Any) -> "Outcome":
        """From what ``navigate`` returned: None/True, an Outcome, or ``"kind[: why]"``."""
        if value is None or value is True:
            return Outcome("reached")
        if isinstance(value, Outcome):
            return value
        if isinstance(value, str):
            kind, _, why = value.partition(":")
            kind = kind.strip()
            if kind in ("reached", "unreachable", "failed", "budget"):
                return Outcome(kind, why.strip())
        raise TypeError(f"navigate() returned {value!r}: expected None, 'reached', 'unreachable: why', "
                        "'failed: why', 'budget: why' or a mapless.Outcome")


def goal_point(target: Dict[str, Any], p: Any) -> np.ndarray:
    """Where the robot heads from ``p`` (the core's ``blocks::goal_point``): the target point, or
    the foot of the perpendicular from ``p`` on the target wall. ``target`` is ``robot.target``.
    The arithmetic is the core's, operation for operation."""
    if target["kind"] == "point":
        return np.array(target["at"][:2], dtype=float)
    (px, py), (nx, ny) = target["point"][:2], target["normal"][:2]
    s = ((p[0] - px) * nx + (p[1] - py) * ny) / (nx * nx + ny * ny)
    return np.array([p[0] - nx * s, p[1] - ny * s])


def _instantiate(cls: type, params: Dict[str, Any]):
    try:
        return cls(**params)
    except TypeError as e:
        raise ConfigError(f"strategy {cls.__name__}: cannot be built with its parameters {params} ({e})") from None


def _drive(world: "_core.World", strategy: Any, seed: int) -> Outcome:
    """Hand the robot to the strategy; what it concluded (a budget raise is a budget stop)."""
    robot = world.robot()
    rng = np.random.default_rng(seed)
    try:
        if robot.reached:
            return Outcome("reached")
        return Outcome.parse(strategy.navigate(robot, rng))
    except BudgetExhausted as e:
        return Outcome("budget", str(e))


def run_strategy(world: "_core.World", cls: type, name: str, params: Dict[str, Any], sensor: str, seed: int,
                 optimum: bool = True, instance: Any = None) -> Dict[str, Any]:
    """Run strategy class ``cls`` (or the given ``instance`` of it) in ``world``, recorded as
    ``name`` (its ``module:Class`` reference): the mapless/run@1 dict, with the class's label,
    module, version and source hash under ``python``."""
    from . import pystrategy

    meta = pystrategy.describe(cls, name)
    if sensor not in meta["sensors"]:
        raise ConfigError(f"strategy {name} does not support the {sensor} sensor")
    if instance is None:
        resolved = pystrategy.resolve(cls, name, params)
        instance = _instantiate(cls, resolved)
    else:
        resolved = {p["name"]: getattr(instance, p["name"], p["default"]) for p in meta["params"]}
    out = _drive(world, instance, seed)
    d = world.finish(name, dumps(resolved), out.kind, out.why, bool(optimum))
    d["python"] = {k: meta[k] for k in ("label", "module", "class", "version", "source_sha256")}
    return d


class World:
    """The hidden world of one run, holding the scene inside the Rust core.

    ``World(scene, sensor="tactile", seed=0, max_distance=None, max_motions=None)`` (a Scene,
    a scene@1 dict, or a path); ``World.adversary("py-wall", n)`` for a world an online
    adversary builds. :meth:`robot` hands out the robot; :meth:`run` runs a strategy class, an
    instance or a reference on it and returns the :class:`mapless.RunResult`; :meth:`finish`
    ends a run driven by hand.
    """

    __slots__ = ("_w", "_sensor", "_seed", "_scene_name")

    def __init__(self, scene: Any, sensor: str = "tactile", seed: int = 0, max_distance: Optional[float] = None,
                 max_motions: Optional[int] = None) -> None:
        from .api import _check_seed, as_scene

        seed = _check_seed(seed)
        sc = as_scene(scene)
        self._w = _core.World(sc.handle, sensor, seed, max_distance, max_motions)
        self._sensor = sensor
        self._seed = seed
        self._scene_name = sc.name

    @classmethod
    def adversary(cls, name: str, n: float, sensor: str = "tactile", seed: int = 0,
                  max_distance: Optional[float] = None, max_motions: Optional[int] = None) -> "World":
        from .api import _check_seed

        seed = _check_seed(seed)
        w = cls.__new__(cls)
        w._w = _core.World.adversary(name, float(n), sensor, seed, max_distance, max_motions)
        w._sensor, w._seed, w._scene_name = sensor, seed, w._w.scene_name
        return w

    def robot(self) -> "Robot":
        """The robot (the same one each time)."""
        return self._w.robot()

    @property
    def finished(self) -> bool:
        return self._w.finished

    def run(self, strategy: Any, optimum: bool = True, **params: Any):
        """Run ``strategy`` (a class, an instance, or a ``module:Class`` reference; parameters as
        keyword arguments for a class or reference) and return the :class:`mapless.RunResult`.
        An instance's declared parameters are recorded from its attributes of the same name."""
        from . import pystrategy
        from .result import RunResult

        if isinstance(strategy, str):
            if not pystrategy.is_ref(strategy):
                raise ConfigError(f"strategy {strategy!r}: World.run takes a Python strategy (module:Class); "
                                  "mapless.run runs the registered ones")
            cls, name, inst = pystrategy.load(strategy), strategy, None
        elif isinstance(strategy, type):
            cls, inst = strategy, None
            name = f"{cls.__module__}:{cls.__qualname__}"
        else:
            if params:
                raise ConfigError("parameters go to the class, not to an instance")
            cls, inst = type(strategy), strategy
            name = f"{cls.__module__}:{cls.__qualname__}"
        return RunResult(run_strategy(self._w, cls, name, params, self._sensor, self._seed, optimum, inst))

    def finish(self, strategy: str = "by-hand", outcome: Any = None, optimum: bool = True):
        """End a run driven by hand (``robot = world.robot(); robot.move_to(...)``): the world's
        verdict as a :class:`mapless.RunResult`."""
        from .result import RunResult

        out = Outcome.parse(outcome)
        return RunResult(self._w.finish(strategy, "{}", out.kind, out.why, bool(optimum)))

    def __repr__(self) -> str:
        return repr(self._w)

