"""Pictures of scenes and runs. matplotlib is imported only when a picture is drawn.

Drawing lives here, never inside an algorithm: a run is drawn after it ends, from its result.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any, List, Optional, Sequence

from .errors import ConfigError
from .result import RunResult
from .scene import PathLike, Scene, wall_line

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

__all__ = ["plot_scene", "save_plot", "trace_region", "declutter_ticks"]

FORMATS = (".png", ".svg")


def plot_scene(
    scene: Scene,
    run: Optional[RunResult] = None,
    ax: "Optional[Axes]" = None,
    optimum_path: Optional[Sequence[Sequence[float]]] = None,
    title: Optional[str] = None,
    region: Optional[Sequence[float]] = None,
    legend: str = "best",
) -> "Axes":
    """Draw the bounds, obstacles, start, target and, if given, a run's trace and an optimal path.

    Obstacles that the run revealed are outlined in orange; arrowheads along the trace show its
    direction; contacts are marked. The legend names every kind of mark drawn. ``region``
    (xmin, ymin, xmax, ymax) shows only that part (see :func:`trace_region`); ``legend="below"``
    puts the legend under the axes instead of over the drawing. Returns the axes.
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
    kinds_drawn = {"revealed": False, "hidden": False}
    for i, (kind, pts) in enumerate(scene.outlines()):
        if not pts:
            continue
        ec = "#e08000" if i in revealed else "#444"
        kinds_drawn["revealed" if i in revealed else "hidden"] = True
        if kind == "segment":
            (ax_, ay), (bx, by) = pts
            ax.plot([ax_, bx], [ay, by], color=ec, lw=2.5, solid_capstyle="round", zorder=2)
        else:
            ls = "--" if kind == "box" else "-"
            ax.add_patch(mpatches.Polygon(pts, closed=True, fc="#9aa0a6", ec=ec, lw=1.2, ls=ls, alpha=0.9, zorder=2))
    handles = []
    if kinds_drawn["hidden"]:
        handles.append(mpatches.Patch(fc="#9aa0a6", ec="#444", label="obstacle" + (" (never known)" if run is not None else "")))
    if kinds_drawn["revealed"]:
        handles.append(mpatches.Patch(fc="#9aa0a6", ec="#e08000", lw=1.5, label="obstacle revealed to the strategy"))
    if b:
        handles.append(mpatches.Patch(fill=False, ec="#333", lw=2, label="bounds (room walls)"))
    x0, y0, x1, y1 = scene.extent()
    if run is not None and len(run.trace):
        x0, y0 = min(x0, float(run.trace[:, 0].min())), min(y0, float(run.trace[:, 1].min()))
        x1, y1 = max(x1, float(run.trace[:, 0].max())), max(y1, float(run.trace[:, 1].max()))
    span = max(x1 - x0, y1 - y0, 1e-9)
    pad = 0.06 * span
    box = tuple(region) if region is not None else (x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    handles += draw_target(ax, d["target"], box)
    if optimum_path is not None and len(optimum_path):
        xs = [float(p[0]) for p in optimum_path]
        ys = [float(p[1]) for p in optimum_path]
        handles += ax.plot(xs, ys, color="#2ca02c", lw=1.5, ls=":", label="shortest path (d(S))", zorder=3)
    smap = ((run.get("strategy_record") or {}).get("map") if run is not None else None) or None
    if smap and smap.get("nodes"):
        # The map the strategy built (rao-map, §9): its visibility edges and visited vertices.
        nodes = smap["nodes"]
        for k, (a, c) in enumerate(smap.get("edges") or []):
            h = ax.plot([nodes[a][0], nodes[c][0]], [nodes[a][1], nodes[c][1]], color="#c5b0d5", lw=0.6, zorder=3,
                        label=f"the strategy's map ({len(smap['edges'])} edges)" if k == 0 else None)
            if k == 0:
                handles += h
        vis = [nodes[i] for i in smap.get("visited") or []]
        if vis:
            handles += ax.plot([p[0] for p in vis], [p[1] for p in vis], marker=".", ms=5, color="#9467bd", ls="none",
                               label=f"visited in its map ({len(vis)})", zorder=5)
    if run is not None and len(run.trace):
        label = f"{run.strategy}/{run.sensor}: walked {run.walked:.4g} (arrows: direction)"
        handles += ax.plot(run.trace[:, 0], run.trace[:, 1], color="#1f77b4", lw=1.6, label=label, zorder=4)
        _direction_arrows(ax, run.trace, box)
        ci = [i for i in (run.get("contact_indices") or []) if 0 <= i < len(run.trace)]
        if ci:
            handles += ax.plot(run.trace[ci, 0], run.trace[ci, 1], marker="o", ms=4, mfc="white", mec="#9467bd",
                               mew=1.2, ls="none", label=f"contact ({len(ci)})", zorder=6)
        if not run.reached:
            handles += ax.plot(*run.trace[-1], marker="X", ms=9, color="#1f77b4", mec="white", ls="none",
                               label="stopped here", zorder=6)
    handles += ax.plot(*d["start"][:2], marker="o", ms=8, color="#2ca02c", ls="none", label="start", zorder=5)
    ax.set_xlim(box[0], box[2])
    ax.set_ylim(box[1], box[3])
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3, alpha=0.5)
    if title is None:
        title = scene.label()
        if run is not None:
            title += f" — {'reached' if run.reached else run.reason}"
    ax.set_title(title, fontsize=10)
    if legend == "below":
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=7, framealpha=0.9)
    else:
        ax.legend(handles=handles, loc="best", fontsize=8, framealpha=0.8)
    declutter_ticks(ax)
    return ax


def draw_target(ax: "Axes", target: Any, box: Sequence[float]) -> List[Any]:
    """The target (a red star, or a wall's dashed line across ``box``); its legend handles."""
    if target["kind"] == "wall":
        seg = wall_line(target, tuple(box))  # type: ignore[arg-type]
        if not seg:
            return []
        (ax_, ay), (bx, by) = seg
        return ax.plot([ax_, bx], [ay, by], color="#d62728", lw=2, ls="--", label="target wall", zorder=3)
    return ax.plot(*target["at"][:2], marker="*", ms=14, color="#d62728", ls="none", label="target", zorder=5)


def _direction_arrows(ax: "Axes", trace: Any, box: Sequence[float], count: int = 6) -> None:
    """Arrowheads on the trace, evenly spaced in distance walked, inside ``box``."""
    import numpy as np

    if len(trace) < 2:
        return
    seg = np.hypot(*np.diff(trace, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(cum[-1])
    if total <= 0:
        return
    size = 0.012 * max(box[2] - box[0], box[3] - box[1])
    for k in range(1, count + 1):
        s = total * k / (count + 1)
        i = int(np.searchsorted(cum, s, side="right")) - 1
        i = min(max(i, 0), len(seg) - 1)
        if seg[i] <= 0:
            continue
        u = (trace[i + 1] - trace[i]) / seg[i]
        p = trace[i] + (s - cum[i]) * u
        if not (box[0] <= p[0] <= box[2] and box[1] <= p[1] <= box[3]):
            continue
        ax.annotate("", xy=(p[0] + size * u[0], p[1] + size * u[1]), xytext=(p[0] - size * u[0], p[1] - size * u[1]),
                    arrowprops=dict(arrowstyle="-|>", color="#1f77b4", lw=1.2, mutation_scale=12), zorder=4)


def declutter_ticks(ax: "Axes", min_gap_px: float = 4.0) -> None:
    """No two tick labels of an axis touch: a linear axis with automatic ticks gets fewer, nicer
    ticks; then, on any axis (fixed ticks, log scales, minor labels), a label that would touch
    the one before it is hidden, major labels kept first."""
    from matplotlib.ticker import AutoLocator, MaxNLocator

    fig = ax.figure
    canvas = fig.canvas
    if not hasattr(canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = FigureCanvasAgg(fig)
    renderer = canvas.get_renderer()

    def shown(axis: Any, minor: bool = False) -> List[Any]:
        lo, hi = sorted(axis.get_view_interval())
        locs = axis.get_minorticklocs() if minor else axis.get_majorticklocs()
        return [t for t, loc in zip(axis.get_ticklabels(minor=minor), locs)
                if t.get_text() and t.get_visible() and lo <= loc <= hi]

    def redraw() -> None:
        fig.draw_without_rendering() if hasattr(fig, "draw_without_rendering") else canvas.draw()

    for axis in (ax.xaxis, ax.yaxis):  # start over (a second call after a layout change)
        for t in axis.get_ticklabels() + axis.get_ticklabels(minor=True):
            t.set_visible(True)
    redraw()
    for axis, horizontal in ((ax.xaxis, True), (ax.yaxis, False)):
        if axis.get_scale() == "linear" and isinstance(axis.get_major_locator(), AutoLocator):
            for nbins in (7, 5, 4, 3, 2):
                if not _overlap([t.get_window_extent(renderer) for t in shown(axis)], horizontal, min_gap_px):
                    break
                axis.set_major_locator(MaxNLocator(nbins=nbins, steps=[1, 2, 2.5, 5, 10]))
                redraw()
        # greedy: keep majors that do not touch a kept one, then minors likewise
        kept: List[Any] = []
        for minor in (False, True):
            for t in sorted(shown(axis, minor), key=lambda t: _span(t.get_window_extent(renderer), horizontal)):
                sp = _span(t.get_window_extent(renderer), horizontal)
                if any(sp[0] < k[1] + min_gap_px and k[0] < sp[1] + min_gap_px for k in kept):
                    t.set_visible(False)
                else:
                    kept.append(sp)


def _span(bb: Any, horizontal: bool) -> "tuple[float, float]":
    return (bb.x0, bb.x1) if horizontal else (bb.y0, bb.y1)


def _overlap(boxes: List[Any], horizontal: bool, gap: float) -> bool:
    spans = sorted((bb.x0, bb.x1) if horizontal else (bb.y0, bb.y1) for bb in boxes)
    return any(b0 < a1 + gap for (a0, a1), (b0, b1) in zip(spans, spans[1:]))


def trace_region(scene: Scene, run: RunResult, max_aspect: float = 2.5) -> "tuple[float, float, float, float]":
    """The part of the scene worth drawing for a run: the trace, the start and a point target,
    padded, then widened along its short side so that neither side is more than ``max_aspect``
    times the other (a staircase or a long thin scene stays readable)."""
    pts = [scene.start[:2]]
    t = scene.target
    if t["kind"] == "point":
        pts.append(t["at"][:2])
    xs = [float(p[0]) for p in pts] + ([float(v) for v in run.trace[:, 0]] if len(run.trace) else [])
    ys = [float(p[1]) for p in pts] + ([float(v) for v in run.trace[:, 1]] if len(run.trace) else [])
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    w, h = x1 - x0, y1 - y0
    span = max(w, h, 1e-9)
    pad = 0.08 * span
    x0, x1, y0, y1 = x0 - pad, x1 + pad, y0 - pad, y1 + pad
    w, h = x1 - x0, y1 - y0
    if h * max_aspect < w:
        grow = (w / max_aspect - h) / 2
        y0, y1 = y0 - grow, y1 + grow
    elif w * max_aspect < h:
        grow = (h / max_aspect - w) / 2
        x0, x1 = x0 - grow, x1 + grow
    return x0, y0, x1, y1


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


def picture_path(path: PathLike) -> "tuple[str, str]":
    """The path as a string and its suffix, which must be one the plots write (else ConfigError)."""
    p = os.fspath(path)
    ext = os.path.splitext(p)[1].lower()
    if ext not in FORMATS:
        raise ConfigError(f"cannot write {ext or 'a file without a suffix'}: expected {' or '.join(FORMATS)}")
    return p, ext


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
    p, ext = picture_path(path)
    if scene.dim == 3:
        # §7's scenes: the 3-D axes and the yz projection (mapless.plot3)
        from .plot3 import save_plot3

        return save_plot3(scene, p, run=run, optimum_path=optimum_path, title=title)
    from matplotlib.figure import Figure

    fig = Figure(figsize=fig_kw.pop("figsize", None) or _figsize(scene, run), **fig_kw)
    ax = fig.add_subplot()
    plot_scene(scene, run=run, ax=ax, optimum_path=optimum_path, title=title)
    fig.tight_layout()
    declutter_ticks(ax)  # again: the layout changed the axes' size
    from .atomic import atomic_savefig

    atomic_savefig(fig, p, dpi=120 if ext == ".png" else None)
    return p
