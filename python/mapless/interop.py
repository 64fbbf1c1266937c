"""Scenes to and from other tools: shapely geometries, GeoJSON (``__geo_interface__``), and
occupancy grids. The :class:`mapless.Scene` methods of the same names call these.

GeoJSON layout (a FeatureCollection, what ``Scene.__geo_interface__`` returns and
:func:`to_geojson` writes): one Feature per obstacle (``Polygon``, or ``LineString`` for a
segment; properties ``{"role": "obstacle", "index": i, "kind": k}``), one for the start
(``Point``, ``role: start``), one for the target (``Point`` with ``role: target``; a wall target
is the ``Point`` on it with its ``normal`` in the properties), one for the bounds (``Polygon``,
``role: bounds``) if any; the collection's ``properties`` hold ``format``, ``name`` and
``touching``. Reading accepts the same, or any FeatureCollection / geometry whose polygons and
lines are the obstacles when ``start`` and ``target`` are given.

Grids: ``from_grid(cells, cell=c)`` reads ``cells[row, col]`` (true = blocked) with row 0 at the
*top*, as the array prints and as images and MovingAI maps are drawn: cell (row, col) is the
square [col·c, (col+1)·c] × [(H−row−1)·c, (H−row)·c] (plus ``origin``). The scene is sealed
(touching blocked cells form one solid, the grid-map convention) and bounded by the grid.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

from .errors import SceneError
from .scene import SCENE_FORMAT_NAME, PathLike, Scene, outline

__all__ = ["to_shapely", "from_shapely", "geo_interface", "from_geojson", "to_geojson", "from_grid", "grid_rects"]


def _target(target: Any) -> Dict[str, Any]:
    """A target dict from a dict, an (x, y) point, or a shapely Point."""
    if isinstance(target, dict):
        return target
    if hasattr(target, "x") and hasattr(target, "y"):
        return {"kind": "point", "at": [float(target.x), float(target.y)]}
    x, y = target
    return {"kind": "point", "at": [float(x), float(y)]}


def _point(p: Any) -> List[float]:
    if hasattr(p, "x") and hasattr(p, "y"):
        return [float(p.x), float(p.y)]
    x, y = p[:2]
    return [float(x), float(y)]


def _ring(coords: Sequence[Sequence[float]]) -> List[List[float]]:
    pts = [[float(c[0]), float(c[1])] for c in coords]
    if len(pts) > 1 and pts[0] == pts[-1]:
        pts = pts[:-1]
    return pts


def _is_rect(pts: List[List[float]]) -> Optional[Tuple[List[float], List[float]]]:
    if len(pts) != 4:
        return None
    xs, ys = sorted({p[0] for p in pts}), sorted({p[1] for p in pts})
    if len(xs) == 2 and len(ys) == 2 and {tuple(p) for p in pts} == {(x, y) for x in xs for y in ys}:
        return [xs[0], ys[0]], [xs[1], ys[1]]
    return None


def _obstacles_from_geometry(g: Dict[str, Any], where: str, out: List[Dict[str, Any]]) -> None:
    """Obstacles from a GeoJSON geometry dict (Polygon, MultiPolygon, LineString, ...)."""
    t = g.get("type")
    c = g.get("coordinates")
    if t == "Polygon":
        if len(c) > 1:
            raise SceneError(f"{where}: a polygon with holes is not a mapless obstacle (give the holes' "
                             "complement as separate polygons)", kind="invalid", at=where)
        pts = _ring(c[0])
        rect = _is_rect(pts)
        out.append({"kind": "rect", "min": rect[0], "max": rect[1]} if rect else {"kind": "polygon", "vertices": pts})
    elif t == "MultiPolygon":
        for i, poly in enumerate(c):
            _obstacles_from_geometry({"type": "Polygon", "coordinates": poly}, f"{where}[{i}]", out)
    elif t == "LineString":
        pts = [[float(p[0]), float(p[1])] for p in c]
        for a, b in zip(pts, pts[1:]):
            out.append({"kind": "segment", "from": a, "to": b})
    elif t == "MultiLineString":
        for i, line in enumerate(c):
            _obstacles_from_geometry({"type": "LineString", "coordinates": line}, f"{where}[{i}]", out)
    elif t == "GeometryCollection":
        for i, sub in enumerate(g.get("geometries", [])):
            _obstacles_from_geometry(sub, f"{where}[{i}]", out)
    elif t in ("Point", "MultiPoint"):
        raise SceneError(f"{where}: a {t} is not an obstacle (give start and target separately)", kind="invalid", at=where)
    else:
        raise SceneError(f"{where}: unknown geometry type {t!r}", kind="invalid", at=where)


def _build(obstacles: List[Dict[str, Any]], start: Any, target: Any, bounds: Any = None, name: str = "",
           touching: Optional[str] = None) -> Scene:
    if start is None or target is None:
        raise SceneError("start and target are needed (not found in the input)", kind="invalid")
    d: Dict[str, Any] = {"format": SCENE_FORMAT_NAME, "dim": 2, "start": _point(start), "target": _target(target),
                         "obstacles": obstacles}
    if name:
        d["name"] = name
    if bounds is not None:
        if isinstance(bounds, dict):
            d["bounds"] = bounds
        else:
            x0, y0, x1, y1 = [float(v) for v in bounds]
            d["bounds"] = {"min": [x0, y0], "max": [x1, y1]}
    if touching:
        d["touching"] = touching
    return Scene.from_dict(d)


# -- shapely -------------------------------------------------------------------------------------
def _shapely_geom(ob: Dict[str, Any]) -> Any:
    from shapely.geometry import LineString, Polygon

    pts = outline(ob)
    return LineString(pts) if ob["kind"] == "segment" else Polygon(pts)


def to_shapely(scene: Scene) -> Any:
    """The obstacles as a shapely ``GeometryCollection`` (Polygons, LineStrings for segments), in
    the scene's order. Start, target and bounds are :attr:`Scene.start` etc."""
    from shapely.geometry import GeometryCollection

    if scene.dim != 2:
        raise SceneError("only 2-D scenes convert to shapely", kind="invalid")
    return GeometryCollection([_shapely_geom(ob) for ob in scene._d["obstacles"]])


def from_shapely(geoms: Any, start: Any, target: Any, bounds: Any = None, name: str = "",
                 touching: Optional[str] = None) -> Scene:
    """A scene whose obstacles are ``geoms``: a shapely geometry (Polygon, MultiPolygon,
    LineString, GeometryCollection, ...) or an iterable of them. Axis-parallel rectangles become
    ``rect`` obstacles, other polygons ``polygon``, each line piece a ``segment``. ``start`` and
    ``target`` are points ((x, y) or shapely Points; a target may also be a mapless target dict);
    ``bounds`` is (xmin, ymin, xmax, ymax), a shapely geometry (its bounding box) or None."""
    items = list(geoms.geoms) if hasattr(geoms, "geoms") and not hasattr(geoms, "exterior") else (
        [geoms] if hasattr(geoms, "__geo_interface__") else list(geoms))
    obstacles: List[Dict[str, Any]] = []
    for i, g in enumerate(items):
        _obstacles_from_geometry(g.__geo_interface__, f"geometry {i}", obstacles)
    if bounds is not None and hasattr(bounds, "bounds"):
        bounds = bounds.bounds
    return _build(obstacles, start, target, bounds, name, touching)


# -- GeoJSON -------------------------------------------------------------------------------------
def _feature(geometry: Optional[Dict[str, Any]], **props: Any) -> Dict[str, Any]:
    return {"type": "Feature", "geometry": geometry, "properties": props}


def _poly(pts: Iterable[Sequence[float]]) -> Dict[str, Any]:
    ring = [[float(x), float(y)] for x, y in pts]
    return {"type": "Polygon", "coordinates": [ring + ring[:1]]}


def geo_interface(scene: Scene) -> Dict[str, Any]:
    """The scene as a GeoJSON FeatureCollection dict (module docs for the layout)."""
    if scene.dim != 2:
        raise SceneError("only 2-D scenes have a GeoJSON form", kind="invalid")
    d = scene._d
    feats = []
    for i, ob in enumerate(d["obstacles"]):
        pts = outline(ob)
        geom = ({"type": "LineString", "coordinates": [list(map(float, p)) for p in pts]} if ob["kind"] == "segment"
                else _poly(pts))
        feats.append(_feature(geom, role="obstacle", index=i, kind=ob["kind"]))
    feats.append(_feature({"type": "Point", "coordinates": [float(v) for v in d["start"][:2]]}, role="start"))
    t = d["target"]
    if t["kind"] == "wall":
        feats.append(_feature({"type": "Point", "coordinates": [float(v) for v in t["point"][:2]]}, role="target",
                              kind="wall", normal=[float(v) for v in t["normal"][:2]]))
    else:
        feats.append(_feature({"type": "Point", "coordinates": [float(v) for v in t["at"][:2]]}, role="target", kind="point"))
    b = d.get("bounds")
    if b:
        (x0, y0), (x1, y1) = b["min"][:2], b["max"][:2]
        feats.append(_feature(_poly([(x0, y0), (x1, y0), (x1, y1), (x0, y1)]), role="bounds"))
    return {"type": "FeatureCollection", "features": feats,
            "properties": {"format": SCENE_FORMAT_NAME, "name": scene.name, "touching": scene.touching}}


def to_geojson(scene: Scene, path: Optional[PathLike] = None, indent: Optional[int] = None) -> str:
    """The GeoJSON text of :func:`geo_interface`; also written to ``path`` if given."""
    text = json.dumps(geo_interface(scene), indent=indent)
    if path is not None:
        import os

        from .atomic import atomic_write

        with atomic_write(os.fspath(path)) as f:
            f.write(text + "\n")
    return text


def from_geojson(source: Any, start: Any = None, target: Any = None, bounds: Any = None,
                 touching: Optional[str] = None) -> Scene:
    """A scene from GeoJSON: a dict, JSON text, a file path, or an object with
    ``__geo_interface__``. Features with ``role`` start/target/bounds set those (arguments
    override them); every other polygon or line is an obstacle."""
    import os

    if hasattr(source, "__geo_interface__"):
        g = source.__geo_interface__
    elif isinstance(source, dict):
        g = source
    elif isinstance(source, (str, os.PathLike)) and not str(source).lstrip().startswith("{"):
        with open(os.fspath(source), encoding="utf-8") as f:
            g = json.load(f)
    else:
        try:
            g = json.loads(source)
        except ValueError as e:
            raise SceneError(f"not valid GeoJSON ({e})", kind="parse") from None
    if not isinstance(g, dict) or "type" not in g:
        raise SceneError("not a GeoJSON object (no \"type\")", kind="parse")
    feats = g["features"] if g["type"] == "FeatureCollection" else (
        [g] if g["type"] == "Feature" else [_feature(g)])
    props0 = g.get("properties") or {}
    obstacles: List[Dict[str, Any]] = []
    s, t, b = None, None, None
    for i, f in enumerate(feats):
        p = f.get("properties") or {}
        geom = f.get("geometry")
        role = p.get("role", "obstacle")
        where = f"features[{i}]"
        if geom is None:
            raise SceneError(f"{where}: no geometry", kind="invalid", at=where)
        if role == "start":
            s = geom["coordinates"]
        elif role == "target":
            if p.get("kind") == "wall":
                t = {"kind": "wall", "point": [float(v) for v in geom["coordinates"][:2]],
                     "normal": [float(v) for v in p["normal"][:2]]}
            else:
                t = {"kind": "point", "at": [float(v) for v in geom["coordinates"][:2]]}
        elif role == "bounds":
            ring = geom["coordinates"][0]
            xs, ys = [c[0] for c in ring], [c[1] for c in ring]
            b = (min(xs), min(ys), max(xs), max(ys))
        else:
            _obstacles_from_geometry(geom, where, obstacles)
    return _build(obstacles, start if start is not None else s, target if target is not None else t,
                  bounds if bounds is not None else b, str(props0.get("name") or ""),
                  touching or props0.get("touching"))


# -- grids ---------------------------------------------------------------------------------------
def grid_rects(cells: Any) -> List[Tuple[int, int, int, int]]:
    """Blocked cells merged into rectangles (row0, col0, row1, col1), half-open, covering each
    blocked cell exactly once: runs in each row, merged down while the next row has the same run."""
    import numpy as np

    g = np.asarray(cells, dtype=bool)
    if g.ndim != 2:
        raise SceneError(f"a grid must be a 2-D array, got {g.ndim} dimensions", kind="invalid")
    done: List[Tuple[int, int, int, int]] = []
    active: Dict[Tuple[int, int], int] = {}  # run (c0, c1) -> first row
    for r in range(g.shape[0] + 1):
        runs = set()
        if r < g.shape[0]:
            row = g[r]
            c = 0
            while c < len(row):
                if row[c]:
                    c0 = c
                    while c < len(row) and row[c]:
                        c += 1
                    runs.add((c0, c))
                else:
                    c += 1
        nxt = {}
        for run, r0 in active.items():
            if run in runs:
                nxt[run] = r0
            else:
                done.append((r0, run[0], r, run[1]))
        for run in runs:
            nxt.setdefault(run, r)
        active = nxt
    return sorted(done)


def from_grid(cells: Any, cell: float = 1.0, start: Any = None, target: Any = None,
              origin: Tuple[float, float] = (0.0, 0.0), name: str = "grid") -> Scene:
    """A sealed scene from an occupancy grid (``cells[row, col]`` true = blocked, row 0 at the
    top; module docs). ``start`` and ``target`` are scene points (x, y); bounds are the grid."""
    import numpy as np

    g = np.asarray(cells, dtype=bool)
    if g.ndim != 2 or g.size == 0:
        raise SceneError(f"a grid must be a non-empty 2-D array, got shape {g.shape}", kind="invalid")
    if not cell > 0:
        raise SceneError(f"cell must be positive, got {cell}", kind="invalid")
    h, w = g.shape
    ox, oy = float(origin[0]), float(origin[1])
    obstacles = [{"kind": "rect", "min": [ox + c0 * cell, oy + (h - r1) * cell], "max": [ox + c1 * cell, oy + (h - r0) * cell]}
                 for r0, c0, r1, c1 in grid_rects(g)]
    return _build(obstacles, start, target, (ox, oy, ox + w * cell, oy + h * cell), name, "sealed")
