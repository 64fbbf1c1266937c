"""MovingAI grid maps as mapless scenes.

A ``.map`` file (``type octile``, ``height H``, ``width W``, ``map``, then H rows) and its
``.scen`` file of queries become one scene per query: blocked cells merged into few maximal
rectangles, ``bounds`` the map's rectangle, ``"touching": "sealed"`` (the grid-map convention),
and start and goal the query's lattice points. See ``shared/maps/README.md`` for the conventions.

Orientation: the scene keeps the map as MovingAI's viewers draw it, row 0 at the top. The file's
grid has y south (row 0 first); scenes have y north, so grid point (x, y) is scene point
(x, H - y) and the blocked cell in column x, row y is the square [x, x+1] x [H-y-1, H-y]. A
reflection: every length, d(S) included, is the published one (``crates/mapless-core/src/movingai.rs``).
"""

from __future__ import annotations

import os
from typing import List, Optional

from . import _core
from .scene import Scene

__all__ = ["load_movingai", "default_scen_path"]


def default_scen_path(map_path: str) -> Optional[str]:
    """The scenario file beside a map, by the two usual names (``X.map.scen``, ``X.scen``)."""
    for cand in (map_path + ".scen", os.path.splitext(map_path)[0] + ".scen"):
        if os.path.exists(cand):
            return cand
    return None


def load_movingai(map_path: str, scen_path: Optional[str] = None, query: Optional[int] = None) -> List[Scene]:
    """Scenes for one query (``query``, 0-based) or all queries of a scenario file."""
    from .errors import ConfigError

    if query is not None and (isinstance(query, bool) or not isinstance(query, int) or query < 0):
        raise ConfigError(f"query must be a non-negative integer, got {query!r}")
    map_text, scen_text = _texts(map_path, scen_path)
    return [Scene.from_dict(d) for d in _core.movingai_scenes(map_text, scen_text, query)]


def _texts(map_path: str, scen_path: Optional[str]) -> "tuple[str, str]":
    """The map's text and its scenario's (given, or found beside the map)."""
    from .scene import read_text

    map_text = read_text(map_path, "map")
    if scen_path is None:
        scen_path = default_scen_path(map_path)
        if scen_path is None:
            raise FileNotFoundError(2, "no scenario file beside the map (give --scen)", map_path)
    return map_text, read_text(scen_path, "scenario")


def load_movingai_map(map_path: str, scen_path: Optional[str] = None) -> "tuple[Scene, List[dict]]":
    """The map as one scene (start and target of the first query) and every query of the
    scenario file as ``{sx, sy, tx, ty, scen_optimal}`` in the scene's coordinates: the obstacles
    are merged once, not copied into a scene per query."""
    map_text, scen_text = _texts(map_path, scen_path)
    d, qs = _core.movingai_map(map_text, scen_text)
    queries = [{"sx": a, "sy": b, "tx": c, "ty": e, "scen_optimal": o} for a, b, c, e, o in qs]
    return Scene.from_dict(d), queries
