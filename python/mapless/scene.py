"""Scenes in the mapless/scene@1 format (shared/scene-format.md), parsed and validated by the core.

A :class:`Scene` holds the core's normalised form (polygons counter-clockwise, unknown fields
kept). It is a plain value: build it with :meth:`Scene.load`, :meth:`Scene.from_dict` or
:meth:`Scene.from_json`; write it with :meth:`Scene.to_json`. In a notebook it draws itself
(``_repr_svg_``) without matplotlib.
"""

from __future__ import annotations

import copy
import json
import os
from typing import Any, Dict, Iterator, List, Optional, Sequence, Tuple, Union

from . import _core
from ._json import dumps
from .errors import MaplessError

__all__ = ["Scene", "PathLike", "SCENE_FORMAT_NAME"]

SCENE_FORMAT_NAME = "mapless/scene@1"

PathLike = Union[str, "os.PathLike[str]"]
Point = Tuple[float, float]


#: The largest scene, run or map file read (bytes): checked while reading, so a huge file or
#: an endless one (/dev/zero) is an error, not a MemoryError (docs/limits.md).
MAX_FILE_BYTES = 512 * 1024 * 1024


def read_text(path: str, what: str = "file") -> str:
    """The UTF-8 text of ``path``, at most :data:`MAX_FILE_BYTES`. OSError if it cannot be read;
    SceneError (kind "parse") if it is too large or not UTF-8."""
    from .errors import SceneError

    with open(path, "rb") as f:
        raw = f.read(MAX_FILE_BYTES + 1)
    if len(raw) > MAX_FILE_BYTES:
        raise SceneError(f"{what} is larger than {MAX_FILE_BYTES} bytes (MAX_FILE_BYTES)", kind="parse")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SceneError(f"{what} is not UTF-8 text (byte {e.start}: {raw[e.start:e.start + 1]!r})", kind="parse") from None


class Scene:
    """A validated mapless/scene@1 scene."""

    __slots__ = ("_d", "path", "_h")

    def __init__(self, data: Dict[str, Any], path: Optional[str] = None, handle: Any = None) -> None:
        # `data` must already be the core's normalised dict; use the constructors below.
        # `handle` is the core's parsed copy of the same scene (a `_core.SceneHandle`): runs,
        # optima and checks use it, so a scene is parsed and validated once, not once per call.
        self._d = data
        self.path = path
        self._h = handle

    def __getstate__(self) -> Dict[str, Any]:
        # The handle lives in this process's core; a pickled scene (a worker's task) travels as
        # its dict and makes its own handle when first used.
        return {"_d": self._d, "path": self.path}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        self._d = state["_d"]
        self.path = state.get("path")
        self._h = None

    @property
    def handle(self) -> Any:
        """The core's parsed scene (``_core.SceneHandle``), made once and kept."""
        if self._h is None:
            self._h = _core.load_scene_handle(self.to_json(indent=None))[1]
        return self._h

    # -- constructors -------------------------------------------------------------------------
    @classmethod
    def from_json(cls, text: str) -> "Scene":
        """Parse and validate JSON text. Raises :class:`mapless.SceneError` naming the place."""
        data, handle = _core.load_scene_handle(text)
        return cls(data, handle=handle)

    @classmethod
    def from_dict(cls, data: Dict[str, Any]) -> "Scene":
        """Validate a dict shaped like mapless/scene@1."""
        if isinstance(data, Scene):
            return data
        if not isinstance(data, dict):
            from .errors import SceneError

            raise SceneError(f"expected a scene as a dict, got {type(data).__name__}", kind="parse")
        from .errors import SceneError

        try:
            text = dumps(data, allow_nan=True)
        except RecursionError:
            raise SceneError("nested too deeply (a scene is at most 128 levels deep)", kind="parse") from None
        except (TypeError, ValueError) as e:
            raise SceneError(f"not JSON-serialisable ({e})", kind="parse") from None
        return cls.from_json(text)

    @classmethod
    def load(cls, path: PathLike) -> "Scene":
        """Read and validate a scene file. OSError if it cannot be read, SceneError if it is bad
        (the error's ``path`` attribute names the file)."""
        p = os.fspath(path)
        try:
            text = read_text(p, "scene")
            scene = cls.from_json(text)
        except MaplessError as e:
            e.path = p  # type: ignore[attr-defined]
            raise
        scene.path = p
        return scene

    # -- other tools (mapless.interop) ---------------------------------------------------------
    @classmethod
    def from_shapely(cls, geoms: Any, start: Any, target: Any, bounds: Any = None, name: str = "",
                     touching: Optional[str] = None) -> "Scene":
        """Obstacles from shapely geometries (:func:`mapless.interop.from_shapely`)."""
        from .interop import from_shapely

        return from_shapely(geoms, start, target, bounds, name, touching)

    def to_shapely(self) -> Any:
        """The obstacles as a shapely GeometryCollection, in order (:func:`mapless.interop.to_shapely`)."""
        from .interop import to_shapely

        return to_shapely(self)

    @property
    def __geo_interface__(self) -> Dict[str, Any]:
        """The scene as a GeoJSON FeatureCollection (obstacles, start, target, bounds; :mod:`mapless.interop`)."""
        from .interop import geo_interface

        return geo_interface(self)

    @classmethod
    def from_geojson(cls, source: Any, start: Any = None, target: Any = None, bounds: Any = None,
                     touching: Optional[str] = None) -> "Scene":
        """A scene from GeoJSON text, a dict, a file or a ``__geo_interface__`` object
        (:func:`mapless.interop.from_geojson`)."""
        from .interop import from_geojson

        return from_geojson(source, start, target, bounds, touching)

    def to_geojson(self, path: Optional[PathLike] = None, indent: Optional[int] = None) -> str:
        """GeoJSON text (and a file if ``path``), readable by :meth:`from_geojson`."""
        from .interop import to_geojson

        return to_geojson(self, path, indent)

    @classmethod
    def from_grid(cls, cells: Any, cell: float = 1.0, start: Any = None, target: Any = None,
                  origin: Tuple[float, float] = (0.0, 0.0), name: str = "grid") -> "Scene":
        """A sealed scene from an occupancy grid, ``cells[row, col]`` true = blocked, row 0 at the
        top, each cell ``cell`` wide (:func:`mapless.interop.from_grid`)."""
        from .interop import from_grid

        return from_grid(cells, cell, start, target, origin, name)

    # -- writing ------------------------------------------------------------------------------
    def to_dict(self) -> Dict[str, Any]:
        """The normalised scene as a new dict (safe to modify)."""
        return copy.deepcopy(self._d)

    def to_json(self, indent: Optional[int] = 2) -> str:
        return json.dumps(self._d, indent=indent)

    def save(self, path: PathLike) -> None:
        from .atomic import atomic_write

        with atomic_write(os.fspath(path)) as f:
            f.write(self.to_json())
            f.write("\n")

    # -- fields -------------------------------------------------------------------------------
    def label(self, limit: int = 80) -> str:
        """The name for a title or a caption: ``"scene"`` if empty, cut to ``limit`` characters with an
        ellipsis (a 10 MB name is a valid scene; drawing it whole would take minutes)."""
        name = self.name or "scene"
        return name if len(name) <= limit else name[: max(1, limit - 1)] + "…"

    @property
    def name(self) -> str:
        return str(self._d.get("name", ""))

    @property
    def dim(self) -> int:
        return int(self._d.get("dim", 2))

    @property
    def start(self) -> List[float]:
        return list(self._d["start"])

    @property
    def target(self) -> Dict[str, Any]:
        return copy.deepcopy(self._d["target"])

    @property
    def bounds(self) -> Optional[Dict[str, List[float]]]:
        b = self._d.get("bounds")
        return copy.deepcopy(b) if b is not None else None

    @property
    def obstacles(self) -> List[Dict[str, Any]]:
        return copy.deepcopy(self._d["obstacles"])

    @property
    def touching(self) -> str:
        return str(self._d.get("touching", "squeeze"))

    def distance(self) -> float:
        """The paper's n: the distance from the start to the target (a point), or to the target
        wall's line or plane. The obstacle count is ``len(scene)``.

        >>> Scene.from_dict({"format": "mapless/scene@1", "start": [0, 0], "obstacles": [],
        ...                  "target": {"kind": "wall", "point": [7, 3], "normal": [2, 0]}}).distance()
        7.0
        """
        import math

        s = [float(v) for v in self._d["start"]]
        t = self._d["target"]
        if t["kind"] == "wall":
            p = [float(v) for v in t["point"]]
            nrm = [float(v) for v in t["normal"]]
            return abs(sum((a - b) * c for a, b, c in zip(s, p, nrm))) / math.sqrt(sum(c * c for c in nrm))
        return math.dist(s, [float(v) for v in t["at"]])

    def __len__(self) -> int:
        """The number of obstacles."""
        return len(self._d["obstacles"])

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scene) and self._d == other._d

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        try:
            n = len(self._d.get("obstacles", []))
            kind = self._d.get("target", {}).get("kind", "?")
            name = self._d.get("name") or "unnamed"
            extra = ", sealed" if self._d.get("touching") == "sealed" else ""
            return f"<Scene {name!r}: {self._d.get('dim', 2)}-D, {n} obstacle{'s' if n != 1 else ''}, {kind} target{extra}>"
        except Exception:  # __repr__ never fails
            return "<Scene>"

    # -- drawing ------------------------------------------------------------------------------
    def outlines(self) -> Iterator[Tuple[str, List[Point]]]:
        """(kind, outline) for each obstacle in the x-y plane; boxes give their x-y footprint."""
        for ob in self._d["obstacles"]:
            yield ob["kind"], outline(ob)

    def extent(self) -> Tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) covering the bounds, the obstacles, the start and a point target."""
        pts: List[Sequence[float]] = [self._d["start"]]
        t = self._d["target"]
        pts.append(t["at"] if t["kind"] == "point" else t["point"])
        b = self._d.get("bounds")
        if b:
            pts += [b["min"], b["max"]]
        for _, o in self.outlines():
            pts += o
        xs = [float(p[0]) for p in pts]
        ys = [float(p[1]) for p in pts]
        return min(xs), min(ys), max(xs), max(ys)

    def _repr_svg_(self) -> str:
        return to_svg(self)


def outline(ob: Dict[str, Any]) -> List[Point]:
    """An obstacle's outline in the x-y plane (two points for a segment)."""
    k = ob["kind"]
    if k in ("rect", "box"):
        (x0, y0), (x1, y1) = ob["min"][:2], ob["max"][:2]
        return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    if k == "polygon":
        return [(float(x), float(y)) for x, y in ob["vertices"]]
    if k == "segment":
        return [tuple(ob["from"][:2]), tuple(ob["to"][:2])]  # type: ignore[list-item]
    return []


def wall_line(target: Dict[str, Any], box: Tuple[float, float, float, float]) -> Optional[Tuple[Point, Point]]:
    """The part of a wall target's line inside ``box`` (xmin, ymin, xmax, ymax), or None."""
    px, py = target["point"][:2]
    nx, ny = target["normal"][:2]
    dx, dy = -ny, nx  # direction of the line
    x0, y0, x1, y1 = box
    ts: List[float] = []
    if dx != 0:
        ts += [(x0 - px) / dx, (x1 - px) / dx]
    if dy != 0:
        ts += [(y0 - py) / dy, (y1 - py) / dy]
    eps = 1e-9 * max(1.0, abs(x1 - x0), abs(y1 - y0))
    inside = [t for t in ts if x0 - eps <= px + t * dx <= x1 + eps and y0 - eps <= py + t * dy <= y1 + eps]
    if len(inside) < 2:
        return None
    a, b = min(inside), max(inside)
    return (px + a * dx, py + a * dy), (px + b * dx, py + b * dy)


def _fmt(x: float) -> str:
    return f"{x:.6g}"


def to_svg(scene: Scene, width: int = 400) -> str:
    """A standalone SVG picture of the scene: bounds, obstacles, start (green), target (red)."""
    x0, y0, x1, y1 = scene.extent()
    span = max(x1 - x0, y1 - y0, 1e-9)
    pad = 0.06 * span
    x0, y0, x1, y1 = x0 - pad, y0 - pad, x1 + pad, y1 + pad
    w, h = x1 - x0, y1 - y0
    height = max(60, min(4 * width, int(round(width * h / w))))
    r = 0.012 * max(w, h)
    # y grows upward in scenes, downward in SVG: flip inside one group.
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="{_fmt(x0)} {_fmt(-y1)} {_fmt(w)} {_fmt(h)}" preserveAspectRatio="xMidYMid meet">',
        f"<title>{_escape(repr(scene))}</title>",
        '<g transform="scale(1,-1)">',
    ]
    b = scene._d.get("bounds")
    if b:
        bx0, by0 = b["min"][:2]
        bx1, by1 = b["max"][:2]
        parts.append(
            f'<rect x="{_fmt(bx0)}" y="{_fmt(by0)}" width="{_fmt(bx1 - bx0)}" height="{_fmt(by1 - by0)}" '
            'fill="#fcfcfa" stroke="#333" stroke-width="2" vector-effect="non-scaling-stroke"/>'
        )
    for kind, pts in scene.outlines():
        if not pts:
            continue
        coords = " ".join(f"{_fmt(x)},{_fmt(y)}" for x, y in pts)
        if kind == "segment":
            parts.append(
                f'<polyline points="{coords}" fill="none" stroke="#444" stroke-width="2.5" '
                'vector-effect="non-scaling-stroke"/>'
            )
        else:
            dash = ' stroke-dasharray="4 2"' if kind == "box" else ""
            parts.append(
                f'<polygon points="{coords}" fill="#9aa0a6" fill-opacity="0.85" stroke="#444" '
                f'stroke-width="1" vector-effect="non-scaling-stroke"{dash}/>'
            )
    t = scene._d["target"]
    if t["kind"] == "wall":
        seg = wall_line(t, (x0, y0, x1, y1))
        if seg:
            (ax, ay), (bx, by) = seg
            parts.append(
                f'<line x1="{_fmt(ax)}" y1="{_fmt(ay)}" x2="{_fmt(bx)}" y2="{_fmt(by)}" stroke="#d62728" '
                'stroke-width="2" stroke-dasharray="6 3" vector-effect="non-scaling-stroke"/>'
            )
    else:
        tx, ty = t["at"][:2]
        parts.append(f'<circle cx="{_fmt(tx)}" cy="{_fmt(ty)}" r="{_fmt(r)}" fill="#d62728"/>')
    sx, sy = scene._d["start"][:2]
    parts.append(f'<circle cx="{_fmt(sx)}" cy="{_fmt(sy)}" r="{_fmt(r)}" fill="#2ca02c"/>')
    parts.append("</g></svg>")
    return "\n".join(parts)


def _escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
