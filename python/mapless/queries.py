"""Query files: many start–target pairs on one map scene (``mapless optimum SCENE --queries
FILE``, ``mapless run SCENE --queries FILE --query K``, ``mapless import movingai`` writes one).

Two formats, told apart by the suffix:

- ``.csv``: a header ``sx,sy,tx,ty`` (more columns allowed and kept, e.g. ``scen_optimal``), then one
  row per query in the scene's coordinates;
- ``.scen``: a MovingAI scenario file, its grid points turned into the scene's coordinates as
  ``mapless import movingai`` does ((x, y) → (x, H − y), H the map's height = the scene's bounds).
"""

from __future__ import annotations

import csv
import io
import math
from typing import Any, Dict, List, Optional

from .errors import SceneError
from .scene import Scene, read_text

__all__ = ["read_queries", "write_queries", "query_scene", "QUERY_COLUMNS"]

QUERY_COLUMNS = ["sx", "sy", "tx", "ty"]


def write_queries(path: str, rows: List[Dict[str, Any]]) -> None:
    """Write ``rows`` (dicts with at least the four coordinates) as a query CSV, atomically."""
    from .atomic import atomic_write

    cols = QUERY_COLUMNS + [c for c in (rows[0] if rows else {}) if c not in QUERY_COLUMNS]
    with atomic_write(path, newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow(r)


def _num(v: str, where: str) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise SceneError(f"{where}: not a number: {v!r}"[:200], kind="parse") from None
    if not math.isfinite(x):
        raise SceneError(f"{where}: not a finite number: {v!r}", kind="parse")
    return x


def read_queries(path: str, scene: Optional[Scene] = None) -> List[Dict[str, Any]]:
    """The queries of ``path`` as dicts with ``sx, sy, tx, ty`` (floats) and any other column.
    A ``.scen`` needs the map's ``scene`` (its bounds give the grid's height). SceneError naming
    the line for a bad row."""
    text = read_text(path, "query file")
    if path.endswith(".scen"):
        if scene is None or scene.bounds is None:
            raise SceneError("a .scen query file needs the map's scene with its bounds (the grid's height)", kind="parse")
        height = float(scene.bounds["max"][1])
        out = []
        for i, line in enumerate(text.splitlines()):
            f = line.split()
            if not f or (i == 0 and f[0] == "version"):
                continue
            if len(f) < 9:
                raise SceneError(f"line {i + 1}: expected 9 columns, got {len(f)}", kind="parse")
            sx, sy, gx, gy = (_num(f[k], f"line {i + 1}, column {k + 1}") for k in (4, 5, 6, 7))
            out.append({"sx": sx, "sy": height - sy, "tx": gx, "ty": height - gy,
                        "scen_optimal": _num(f[8], f"line {i + 1}, column 9")})
        return out
    rows = list(csv.DictReader(io.StringIO(text)))
    if rows and not all(c in rows[0] for c in QUERY_COLUMNS):
        raise SceneError(f"expected the columns {','.join(QUERY_COLUMNS)} in the header", kind="parse")
    out = []
    for i, r in enumerate(rows):
        d: Dict[str, Any] = dict(r)
        for c in QUERY_COLUMNS:
            d[c] = _num(r.get(c), f"line {i + 2}, column {c}")
        out.append(d)
    return out


def query_scene(scene: Scene, q: Dict[str, Any]) -> Scene:
    """``scene`` with the start and point target of query ``q`` (validated as a whole scene)."""
    d = scene.to_dict()
    d["start"] = [q["sx"], q["sy"]]
    d["target"] = {"kind": "point", "at": [q["tx"], q["ty"]]}
    return Scene.from_dict(d)

