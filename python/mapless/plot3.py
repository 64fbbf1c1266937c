"""Pictures of 3-D scenes and runs (§7): matplotlib's 3-D axes beside a yz projection.

The left panel draws the cuboids and prisms (general cylinders along x) as shaded faces, the
bounds as a wire box, the start, the target (a point, or the plane as a translucent rectangle
over the drawing's extent), a run's trace and contacts, and an optimal path (for a bracket, the
upper bound's path). The right panel looks along x at the yz-plane: obstacle sections (boxes as
rectangles, prisms as their polygons) and the trace's yz projection, where §7.1's spiral about
the x-axis shows as a spiral. matplotlib is imported only when a picture is drawn.
"""

from __future__ import annotations

from typing import Any, List, Optional, Sequence

from .errors import ConfigError
from .result import RunResult
from .scene import PathLike, Scene

__all__ = ["save_plot3", "plot_scene3"]

FACE = "#9aa0a6"
EDGE = "#444"
REVEALED = "#e08000"


def _box_faces(lo: Sequence[float], hi: Sequence[float]) -> List[List[Sequence[float]]]:
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    c = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0), (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    idx = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 3, 7, 4)]
    return [[c[i] for i in f] for f in idx]


def _prism_faces(x: Sequence[float], section: Sequence[Sequence[float]]) -> List[List[Sequence[float]]]:
    x0, x1 = x
    k = len(section)
    faces = [[(x0, y, z) for y, z in section], [(x1, y, z) for y, z in section]]
    for i in range(k):
        (ya, za), (yb, zb) = section[i], section[(i + 1) % k]
        faces.append([(x0, ya, za), (x0, yb, zb), (x1, yb, zb), (x1, ya, za)])
    return faces


def _extent(scene: Scene, run: Optional[RunResult], extra: Optional[Sequence[Sequence[float]]]) -> "tuple[list, list]":
    d = scene.to_dict()
    pts: List[Sequence[float]] = [d["start"]]
    t = d["target"]
    if t.get("kind") == "point":
        pts.append(t["at"])
    for o in d.get("obstacles", []):
        if o.get("kind") == "box":
            pts += [o["min"], o["max"]]
        elif o.get("kind") == "prism":
            pts += [(o["x"][0], y, z) for y, z in o["section"]] + [(o["x"][1], y, z) for y, z in o["section"]]
    if d.get("bounds"):
        pts += [d["bounds"]["min"], d["bounds"]["max"]]
    if run is not None and len(run.trace):
        pts += [run.trace.min(axis=0).tolist(), run.trace.max(axis=0).tolist()]
    if extra:
        pts += [list(p) for p in extra]
    lo = [min(float(p[k]) for p in pts) for k in range(3)]
    hi = [max(float(p[k]) for p in pts) for k in range(3)]
    if t.get("kind") == "wall":
        n, p = t["normal"], t["point"]
        for k in range(3):
            if n[k] != 0 and all(n[j] == 0 for j in range(3) if j != k):
                lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
    return lo, hi


def _plane_patch(point: Sequence[float], normal: Sequence[float], lo: Sequence[float], hi: Sequence[float]) -> Optional[list]:
    """The plane's rectangle over the drawing's box, for a plane whose normal has a dominant axis."""
    k = max(range(3), key=lambda j: abs(normal[j]))
    if normal[k] == 0:
        return None
    i, j = [a for a in range(3) if a != k]
    corners = []
    for a, b in [(lo[i], lo[j]), (hi[i], lo[j]), (hi[i], hi[j]), (lo[i], hi[j])]:
        p = [0.0, 0.0, 0.0]
        p[i], p[j] = a, b
        # solve n·(p − point) = 0 for p[k]
        p[k] = point[k] - (normal[i] * (a - point[i]) + normal[j] * (b - point[j])) / normal[k]
        corners.append(tuple(p))
    return corners


def plot_scene3(
    scene: Scene,
    run: Optional[RunResult] = None,
    fig: Any = None,
    optimum_path: Optional[Sequence[Sequence[float]]] = None,
    title: Optional[str] = None,
) -> "tuple[Any, Any]":
    """Draw a 3-D scene (and run) into ``fig``: the 3-D axes and the yz projection. Returns both axes."""
    import matplotlib.patches as mpatches
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if run is not None and (run.trace.ndim != 2 or (len(run.trace) and run.trace.shape[1] != 3)):
        raise ConfigError("the run's trace is not 3-D ([x, y, z] points) but the scene is")
    if fig is None:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(13, 6))
    d = scene.to_dict()
    revealed = {ev["obstacle"] for ev in run.reveals} if run is not None else set()
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ay = fig.add_subplot(1, 2, 2)
    lo, hi = _extent(scene, run, optimum_path)
    faces, colors = [], []
    handles: List[Any] = []
    kinds = set()
    for i, o in enumerate(d.get("obstacles", [])):
        ec = REVEALED if i in revealed else EDGE
        if o.get("kind") == "box":
            f = _box_faces(o["min"], o["max"])
            (x0, y0, z0), (x1, y1, z1) = o["min"], o["max"]
            ay.add_patch(mpatches.Rectangle((y0, z0), y1 - y0, z1 - z0, fc=FACE, ec=ec, lw=0.8, alpha=0.35, zorder=2))
            kinds.add("cuboid")
        elif o.get("kind") == "prism":
            f = _prism_faces(o["x"], o["section"])
            ay.add_patch(mpatches.Polygon(o["section"], closed=True, fc=FACE, ec=ec, lw=0.8, alpha=0.35, zorder=2))
            kinds.add("prism")
        else:
            raise ConfigError(f"obstacles[{i}]: a {o.get('kind')} in a 3-D scene cannot be drawn")
        faces += f
        colors += [ec] * len(f)
    if faces:
        pc = Poly3DCollection(faces, facecolor=FACE, edgecolor=colors, linewidths=0.4, alpha=0.45)
        ax.add_collection3d(pc)
        label = " and ".join(sorted(kinds)) + ("s" if len(d["obstacles"]) > 1 else "")
        handles.append(mpatches.Patch(fc=FACE, ec=EDGE, label=f"{len(d['obstacles'])} {label}"))
    if revealed:
        handles.append(mpatches.Patch(fc=FACE, ec=REVEALED, label="revealed to the strategy"))
    b = d.get("bounds")
    if b:
        bf = _box_faces(b["min"], b["max"])
        ax.add_collection3d(Poly3DCollection(bf, facecolor=(0, 0, 0, 0), edgecolor="#333", linewidths=0.8))
        (_, y0, z0), (_, y1, z1) = b["min"], b["max"]
        ay.add_patch(mpatches.Rectangle((y0, z0), y1 - y0, z1 - z0, fill=False, ec="#333", lw=1.5, zorder=1))
        handles.append(mpatches.Patch(fill=False, ec="#333", label="bounds"))
    t = d["target"]
    if t.get("kind") == "point":
        handles += ax.plot(*[[c] for c in t["at"]], marker="*", ms=12, color="#d62728", ls="none", label="target")
        ay.plot(t["at"][1], t["at"][2], marker="*", ms=12, color="#d62728", ls="none", zorder=6)
    else:
        quad = _plane_patch(t["point"], t["normal"], lo, hi)
        if quad is not None:
            ax.add_collection3d(Poly3DCollection([quad], facecolor="#d62728", alpha=0.15, edgecolor="#d62728"))
            n = t["normal"]
            handles.append(mpatches.Patch(fc="#d62728", alpha=0.3, label=f"target plane (normal {n[0]:g}, {n[1]:g}, {n[2]:g})"))
    if optimum_path is not None and len(optimum_path):
        p = list(zip(*[list(map(float, q)) for q in optimum_path]))
        handles += ax.plot(p[0], p[1], p[2], color="#2ca02c", lw=1.5, ls=":", label="shortest path (upper bound's path)")
        ay.plot(p[1], p[2], color="#2ca02c", lw=1.2, ls=":", zorder=4)
    if run is not None and len(run.trace):
        tr = run.trace
        label = f"{run.strategy}/{run.sensor}: walked {run.walked:.4g}"
        handles += ax.plot(tr[:, 0], tr[:, 1], tr[:, 2], color="#1f77b4", lw=1.2, label=label)
        ay.plot(tr[:, 1], tr[:, 2], color="#1f77b4", lw=1.0, zorder=5)
        ci = [i for i in (run.get("contact_indices") or []) if 0 <= i < len(tr)]
        if ci:
            handles += ax.plot(tr[ci, 0], tr[ci, 1], tr[ci, 2], marker="o", ms=3, mfc="white", mec="#9467bd", ls="none",
                               label=f"contact ({len(ci)})")
        if not run.reached:
            handles += ax.plot([tr[-1, 0]], [tr[-1, 1]], [tr[-1, 2]], marker="X", ms=9, color="#1f77b4", ls="none",
                               label="stopped here")
    s = d["start"]
    handles += ax.plot([s[0]], [s[1]], [s[2]], marker="o", ms=7, color="#2ca02c", ls="none", label="start")
    ay.plot(s[1], s[2], marker="o", ms=7, color="#2ca02c", ls="none", zorder=6)
    span = max(h - l for l, h in zip(lo, hi)) or 1.0
    pad = 0.04 * span
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_zlim(lo[2] - pad, hi[2] + pad)
    try:
        ax.set_box_aspect([max(h - l, 1e-9 * span) + 2 * pad for l, h in zip(lo, hi)])
    except Exception:  # pragma: no cover - older matplotlib
        pass
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ay.set_xlim(lo[1] - pad, hi[1] + pad)
    ay.set_ylim(lo[2] - pad, hi[2] + pad)
    ay.set_aspect("equal")
    ay.set_xlabel("y")
    ay.set_ylabel("z")
    ay.grid(True, lw=0.3, alpha=0.5)
    ay.set_title("projection on the yz-plane (looking along x)", fontsize=9)
    if title is None:
        title = scene.label()
        if run is not None:
            title += f" — {'reached' if run.reached else run.reason}"
    ax.set_title(title, fontsize=10)
    ax.legend(handles=handles, loc="upper left", fontsize=7, framealpha=0.8)
    return ax, ay


def save_plot3(
    scene: Scene,
    path: PathLike,
    run: Optional[RunResult] = None,
    optimum_path: Optional[Sequence[Sequence[float]]] = None,
    title: Optional[str] = None,
) -> str:
    """Write the 3-D picture (.png or .svg, by the suffix); return the path."""
    from .plot import picture_path

    p, ext = picture_path(path)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(13, 6))
    plot_scene3(scene, run=run, fig=fig, optimum_path=optimum_path, title=title)
    fig.tight_layout()
    from .atomic import atomic_savefig

    atomic_savefig(fig, p, dpi=110 if ext == ".png" else None)
    return p
