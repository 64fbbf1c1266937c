"""Pictures of scenes and runs. matplotlib is imported only when a picture is drawn.

Drawing lives here, never inside an algorithm: a run is drawn after it ends, from its result.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any, Optional, Sequence

from .errors import ConfigError
from .result import RunResult
from .scene import PathLike, Scene, wall_line

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

__all__ = ["plot_scene", "save_plot"]

FORMATS = (".png", ".svg")


def plot_scene(
    scene: Scene,
    run: Optional[RunResult] = None,
    ax: "Optional[Axes]" = None,
    optimum_path: Optional[Sequence[Sequence[float]]] = None,
    title: Optional[str] = None,
) -> "Axes":
    """Draw the bounds, obstacles, start, target and, if given, a run's trace and an optimal path.

    Obstacles that the run revealed are outlined in orange. Returns the axes.
    """
    import matplotlib.patches as mpatches

    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 6))
    d = scene.to_dict()
    revealed = {ev["obstacle"] for ev in run.reveals} if run is not None else set()
    b = d.get("bounds")
    if b:
        (x0, y0), (x1, y1) = b["min"][:2], b["max"][:2]
        ax.add_patch(mpatches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="#333", lw=2, zorder=1))
    for i, (kind, pts) in enumerate(scene.outlines()):
        if not pts:
            continue
        ec = "#e08000" if i in revealed else "#444"
        if kind == "segment":
            (ax_, ay), (bx, by) = pts
            ax.plot([ax_, bx], [ay, by], color=ec, lw=2.5, solid_capstyle="round", zorder=2)
        else:
            ls = "--" if kind == "box" else "-"
            ax.add_patch(mpatches.Polygon(pts, closed=True, fc="#9aa0a6", ec=ec, lw=1.2, ls=ls, alpha=0.9, zorder=2))
    x0, y0, x1, y1 = scene.extent()
    if run is not None and len(run.trace):
        x0, y0 = min(x0, float(run.trace[:, 0].min())), min(y0, float(run.trace[:, 1].min()))
        x1, y1 = max(x1, float(run.trace[:, 0].max())), max(y1, float(run.trace[:, 1].max()))
    span = max(x1 - x0, y1 - y0, 1e-9)
    pad = 0.06 * span
    box = (x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    t = d["target"]
    if t["kind"] == "wall":
        seg = wall_line(t, box)
        if seg:
            (ax_, ay), (bx, by) = seg
            ax.plot([ax_, bx], [ay, by], color="#d62728", lw=2, ls="--", label="target wall", zorder=3)
    else:
        ax.plot(*t["at"][:2], marker="*", ms=14, color="#d62728", ls="none", label="target", zorder=5)
    if optimum_path is not None and len(optimum_path):
        xs = [float(p[0]) for p in optimum_path]
        ys = [float(p[1]) for p in optimum_path]
        ax.plot(xs, ys, color="#2ca02c", lw=1.5, ls=":", label="shortest path", zorder=3)
    if run is not None and len(run.trace):
        label = f"{run.strategy}/{run.sensor}: walked {run.walked:.4g}"
        ax.plot(run.trace[:, 0], run.trace[:, 1], color="#1f77b4", lw=1.6, label=label, zorder=4)
        if not run.reached:
            ax.plot(*run.trace[-1], marker="X", ms=9, color="#1f77b4", mec="white", ls="none",
                    label="stopped here", zorder=6)
    ax.plot(*d["start"][:2], marker="o", ms=8, color="#2ca02c", ls="none", label="start", zorder=5)
    ax.set_xlim(box[0], box[2])
    ax.set_ylim(box[1], box[3])
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3, alpha=0.5)
    if title is None:
        title = scene.name or "scene"
        if run is not None:
            title += f" — {'reached' if run.reached else run.reason}"
    ax.set_title(title, fontsize=10)
    ax.legend(loc="best", fontsize=8, framealpha=0.8)
    return ax


def _figsize(scene: Scene, run: Optional[RunResult], width: float = 8.0) -> "tuple[float, float]":
    """A figure as wide as ``width`` inches, as tall as the drawing needs (plus the title)."""
    try:
        x0, y0, x1, y1 = scene.extent()
        if run is not None and len(run.trace):
            x0, y0 = min(x0, float(run.trace[:, 0].min())), min(y0, float(run.trace[:, 1].min()))
            x1, y1 = max(x1, float(run.trace[:, 0].max())), max(y1, float(run.trace[:, 1].max()))
        aspect = (y1 - y0) / max(x1 - x0, 1e-12)
    except Exception:
        aspect = 0.8
    return width, min(max(width * aspect, 3.0), 11.0) + 0.7


def save_plot(
    scene: Scene,
    path: PathLike,
    run: Optional[RunResult] = None,
    optimum_path: Optional[Sequence[Sequence[float]]] = None,
    title: Optional[str] = None,
    **fig_kw: Any,
) -> str:
    """Draw and write a .png or .svg picture (chosen by the file's suffix); return the path.

    Uses a bare matplotlib Figure, so it needs no display and changes no global backend.
    """
    p = os.fspath(path)
    ext = os.path.splitext(p)[1].lower()
    if ext not in FORMATS:
        raise ConfigError(f"cannot write {ext or 'a file without a suffix'}: expected {' or '.join(FORMATS)}")
    from matplotlib.figure import Figure

    fig = Figure(figsize=fig_kw.pop("figsize", None) or _figsize(scene, run), **fig_kw)
    ax = fig.add_subplot()
    plot_scene(scene, run=run, ax=ax, optimum_path=optimum_path, title=title)
    fig.tight_layout()
    fig.savefig(p, dpi=120 if ext == ".png" else None)
    return p
