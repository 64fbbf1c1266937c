"""Pictures name every mark, show the trace's direction, never collide tick labels, and the
report's worst-run drawings zoom to the trace at a readable aspect."""

from __future__ import annotations

import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

import mapless
from mapless.bench.report import _detail_region
from mapless.plot import plot_scene, trace_region
from conftest import EXAMPLES


def _ax(scene, run, **kw):
    fig = Figure(figsize=kw.pop("figsize", (6, 5)))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    plot_scene(scene, run, ax=ax, **kw)
    return fig, ax


def test_legend_names_every_mark_revealed_outlines_included():
    s = mapless.Scene.load(EXAMPLES / "room.json")
    r = mapless.run(s, "bug2", max_motions=2)  # stops early: some obstacles never known
    fig, ax = _ax(s, r, optimum_path=mapless.optimum(s)["path"])
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    for want in ("obstacle revealed to the strategy", "obstacle (never known)", "bounds (room walls)", "target",
                 "shortest path (d(S))", "contact (1)", "stopped here", "start"):
        assert want in labels, (want, labels)
    assert any("arrows: direction" in x for x in labels)
    arrows = [c for c in ax.get_children() if type(c).__name__ == "Annotation"]
    assert len(arrows) >= 3  # arrowheads along the trace


@pytest.mark.parametrize("family,n,size", [("staircase", 256, (6, 5)), ("long-thin", 512, (6, 3)),
                                           ("rects-wall", 4096, (3, 3))])
def test_tick_labels_never_collide(family, n, size):
    s = mapless.generate(family, n, seed=0)
    fig, ax = _ax(s, None, figsize=size)
    r = fig.canvas.get_renderer()
    for axis, h in ((ax.xaxis, True), (ax.yaxis, False)):
        lo, hi = sorted(axis.get_view_interval())
        boxes = [t.get_window_extent(r) for t, loc in zip(axis.get_ticklabels(), axis.get_majorticklocs())
                 if t.get_text() and lo <= loc <= hi]
        spans = sorted((b.x0, b.x1) if h else (b.y0, b.y1) for b in boxes)
        assert len(spans) >= 2
        assert all(b0 >= a1 for (a0, a1), (b0, b1) in zip(spans, spans[1:])), (family, h, spans)


def test_worst_run_region_has_a_readable_aspect():
    s = mapless.generate("staircase", 256, seed=0)
    r = mapless.run(s, "bug2")
    x0, y0, x1, y1 = trace_region(s, r)
    w, h = x1 - x0, y1 - y0
    assert max(w / h, h / w) <= 2.5 + 1e-9
    tx, ty = r.trace[:, 0], r.trace[:, 1]
    assert x0 < tx.min() and tx.max() < x1 and y0 < ty.min() and ty.max() < y1


def test_a_dense_comb_gets_a_close_up_and_a_sparse_room_does_not():
    comb = mapless.generate("room-comb", 512, seed=0)
    r = mapless.run(comb, "bug2")
    d = _detail_region(comb, r, trace_region(comb, r), 5.6 * 80)
    assert d is not None and (d[2] - d[0]) < 0.2 * 512
    room = mapless.Scene.load(EXAMPLES / "room.json")
    r = mapless.run(room, "bug2")
    assert _detail_region(room, r, trace_region(room, r), 5.6 * 80) is None


def _collisions(fig, ax):
    r = fig.canvas.get_renderer()
    out = []
    for axis, h in ((ax.xaxis, True), (ax.yaxis, False)):
        lo, hi = sorted(axis.get_view_interval())
        spans = []
        for minor in (False, True):
            locs = axis.get_minorticklocs() if minor else axis.get_majorticklocs()
            for t, loc in zip(axis.get_ticklabels(minor=minor), locs):
                if t.get_text() and t.get_visible() and lo <= loc <= hi:
                    b = t.get_window_extent(r)
                    spans.append((b.x0, b.x1) if h else (b.y0, b.y1))
        spans.sort()
        out.append(any(b0 < a1 for (a0, a1), (b0, b1) in zip(spans, spans[1:])))
    return out


def test_declutter_hides_colliding_labels_of_fixed_log_ticks():
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    from mapless.plot import declutter_ticks

    fig = Figure(figsize=(6.4, 4.4))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ns = [16 * 2 ** k for k in range(13)]  # the report's growth plot: one tick per n, 16..65536
    ax.plot(ns, [1 + 0.01 * k for k in range(13)])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.yaxis.set_minor_formatter(ScalarFormatter())
    ax.set_xticks(ns)
    fig.canvas.draw()
    assert any(_collisions(fig, ax))  # what the report drew before
    declutter_ticks(ax)
    fig.canvas.draw()
    assert not any(_collisions(fig, ax))
    visible = [t.get_text() for t in ax.xaxis.get_ticklabels() if t.get_visible()]
    assert "16" in visible and len(visible) >= 4
