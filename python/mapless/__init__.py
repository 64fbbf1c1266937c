"""mapless: navigating in unfamiliar geometric terrain (Blum, Raghavan & Schieber, 1997).

>>> import mapless
>>> scene = mapless.Scene.load("examples/scenes/wall.json")   # doctest: +SKIP
>>> result = mapless.run(scene, "bug2", sensor="tactile")       # doctest: +SKIP
>>> result.reached, result.walked, result.trace.shape           # doctest: +SKIP
"""

from . import errors
from ._core import __version__
from .api import Optimum, adversaries, check, cone_graph, families, generate, optimum, run, run_adversary, strategies
from .errors import BudgetExhausted, ConfigError, MaplessError, SceneError, UnsupportedError
from .result import RunResult
from .scene import Scene
from .world import Known, Outcome, Param, Robot, Stop, Touch, Until, World

__all__ = [
    "Scene",
    "RunResult",
    "run",
    "run_adversary",
    "adversaries",
    "optimum",
    "cone_graph",
    "Optimum",
    "check",
    "strategies",
    "families",
    "generate",
    "errors",
    "MaplessError",
    "SceneError",
    "ConfigError",
    "UnsupportedError",
    "BudgetExhausted",
    "World",
    "Robot",
    "Until",
    "Stop",
    "Touch",
    "Known",
    "Param",
    "Outcome",
    "__version__",
]
