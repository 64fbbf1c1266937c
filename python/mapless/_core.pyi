"""Type stubs for the native module ``mapless._core`` (crates/mapless-py)."""

from typing import Any, Dict, List, Optional, Tuple

__version__: str

def load_scene(text: str) -> Dict[str, Any]:
    """Parse and validate mapless/scene@1 text; return the normalised scene. Raises SceneError."""

def validate(text: str) -> None:
    """Parse and validate mapless/scene@1 text. Raises SceneError naming the place."""

def run(
    scene_json: str,
    strategy: str,
    sensor: str = "tactile",
    params_json: str = "{}",
    seed: int = 0,
    max_distance: Optional[float] = None,
    max_motions: Optional[int] = None,
    optimum: bool = True,
) -> Dict[str, Any]:
    """Run a strategy; return the mapless/run@1 result, ``trace`` as an (N, 2) float64 array.
    With ``optimum``, d(S) is attached (``optimum``, ``optimum_kind``, ``ratio``, ...)."""

def optimum(scene_json: str) -> Dict[str, Any]:
    """d(S): ``optimum``, ``optimum_kind`` (exact/bounds/unreachable), ``optimum_lower``,
    ``optimum_upper`` and ``path`` (list of [x, y]). Raises UnsupportedError for 3-D scenes."""

def strategies() -> List[Dict[str, Any]]:
    """Every registered strategy with its citation, sensors and declared parameters."""

def theorem_curve(strategy: str, params: Optional[Dict[str, Any]], ns: List[float]) -> Optional[Tuple[str, List[float]]]:
    """The theorem's bound on the ratio of ``strategy`` (with ``params``, defaults filled) at each n:
    ``(label, values)`` (``"sqrt(n)"``, ``"2^sqrt(3 log n)"``), or None for a baseline. Raises
    ConfigError for an unknown strategy or a bad parameter."""

def version() -> str:
    """The core library's version."""

def random_rects(n: int, coverage: float = 0.25, seed: int = 0) -> Dict[str, Any]:
    """A seeded scene of ``n`` random axis-parallel rectangles (normalised mapless/scene@1 dict)."""
def movingai_scenes(map_text: str, scen_text: str, query: Optional[int] = None) -> List[Dict[str, Any]]: ...
def families() -> List[Dict[str, Any]]:
    """Every scene family: name, summary and declared parameters (same dicts as ``strategies()``)."""
def generate(family: str, n: float, seed: int = 0, params_json: str = "{}") -> Dict[str, Any]: ...
def run_adversary(
    name: str, n: float, strategy: str, sensor: str = "tactile", params_json: str = "{}", seed: int = 0, optimum: bool = True,
    max_distance: Optional[float] = None, max_motions: Optional[int] = None,
) -> Dict[str, Any]: ...
def adversaries() -> List[str]:
    """The adversaries' names (``py-wall``)."""

def adversary_infos() -> List[Dict[str, Any]]:
    """Every adversary: name, summary, sensors and declared parameters (same dicts as ``strategies()``)."""
def adversary_sensors(name: str) -> List[str]: ...
