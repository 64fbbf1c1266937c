"""A run played back: the trace grows in time order, obstacles appear when they are revealed.

``animate(run, "run.gif")`` writes a GIF (matplotlib + Pillow) or, for ``.mp4``, a video through
ffmpeg (Debian package ``ffmpeg``; without it, a :class:`mapless.ConfigError` says so). Time is
the distance walked (the robot walks at unit speed), so the frames are evenly spaced in distance,
not in trace points: a long straight motion takes as long as it should.

Fog of war: an obstacle is drawn from the frame at which the strategy learned of it (the run's
``reveals``, :class:`mapless.replay.Timeline`); with ``show_hidden=True`` the ones not yet known
are drawn faint and dotted. Contacts (``contact_indices``) are marked as they happen, and the
title line shows the walked distance and the ratio to d(S) so far.
"""

from __future__ import annotations

import os
import shutil
from typing import Any, List, Optional

from .errors import ConfigError
from .replay import Timeline
from .result import RunResult
from .scene import PathLike, Scene

__all__ = ["animate", "FORMATS", "ffmpeg_path"]

FORMATS = (".gif", ".mp4")


def ffmpeg_path() -> Optional[str]:
    """The ffmpeg executable matplotlib would use, or None."""
    import matplotlib

    exe = matplotlib.rcParams.get("animation.ffmpeg_path", "ffmpeg")
    return shutil.which(exe) or shutil.which("ffmpeg")


def _check_out(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise ConfigError(f"cannot write {ext or 'a file without a suffix'}: expected {' or '.join(FORMATS)}")
    if ext == ".mp4" and ffmpeg_path() is None:
        raise ConfigError("cannot write .mp4: ffmpeg is not installed (Debian: apt-get install ffmpeg); "
                          "write a .gif instead")
    return ext


def animate(
    run: RunResult,
    path: PathLike,
    scene: Optional[Scene] = None,
    frames: int = 120,
    fps: int = 20,
    hold: int = 20,
    show_hidden: bool = False,
    width: float = 6.4,
    dpi: int = 80,
) -> str:
    """Write the replay of ``run`` to ``path`` (.gif or .mp4) and return the path.

    ``frames`` moments evenly spaced in distance walked, then the last one held for ``hold``
    frames. ``scene`` is needed when the run does not carry it (``run.scene``, or an
    adversary's ``final_scene``).
    """
    p = os.fspath(path)
    ext = _check_out(p)
    tl = Timeline(run, scene)
    fig, update, n_frames = _figure(tl, frames, 0, show_hidden, width)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    fig.set_dpi(dpi)
    d = os.path.dirname(p)
    if d:
        os.makedirs(d, exist_ok=True)
    images = []
    for f in range(n_frames):
        update(f)
        canvas.draw()
        images.append(bytes(canvas.buffer_rgba()))
    w, h = canvas.get_width_height()
    if ext == ".gif":
        _write_gif(p, images, (w, h), fps, hold)
    else:
        _write_mp4(p, images + images[-1:] * max(0, int(hold)), (w, h), fps)
    return p


def _write_gif(path: str, images: List[bytes], size: "tuple[int, int]", fps: int, hold: int) -> None:
    from PIL import Image

    frames = [Image.frombuffer("RGBA", size, b, "raw", "RGBA", 0, 1) for b in images]
    ms = max(20, int(round(1000 / fps)))
    durations = [ms] * len(frames)
    durations[-1] = ms * (1 + max(0, int(hold)))  # hold the last frame
    from .atomic import atomic_path

    with atomic_path(path) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=durations, loop=0,
                       optimize=False)


def _write_mp4(path: str, images: List[bytes], size: "tuple[int, int]", fps: int) -> None:
    import subprocess

    exe = ffmpeg_path()
    if exe is None:  # checked before drawing; ffmpeg vanished meanwhile
        raise ConfigError("cannot write .mp4: ffmpeg is not installed (Debian: apt-get install ffmpeg)")
    w, h = size
    # libx264 with yuv420p needs even sizes: pad by a pixel if needed
    cmd = [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", f"{w}x{h}", "-r", str(fps),
           "-i", "-", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-c:v", "libx264", "-f", "mp4"]
    from .atomic import atomic_path

    with atomic_path(path) as tmp:
        proc = subprocess.run(cmd + [tmp], input=b"".join(images), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if proc.returncode != 0:
            msg = proc.stderr.decode("utf-8", "replace").strip().splitlines()
            raise ConfigError(f"ffmpeg failed: {msg[-1] if msg else 'exit code ' + str(proc.returncode)}")


def _figure(tl: Timeline, frames: int, hold: int, show_hidden: bool, width: float):
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle

    from .plot import draw_target

    scene, run = tl.scene, tl.run
    d = scene.to_dict()
    x0, y0, x1, y1 = scene.extent()
    if tl.steps:
        x0, y0 = min(x0, float(tl.trace[:, 0].min())), min(y0, float(tl.trace[:, 1].min()))
        x1, y1 = max(x1, float(tl.trace[:, 0].max())), max(y1, float(tl.trace[:, 1].max()))
    pad = 0.06 * max(x1 - x0, y1 - y0, 1e-9)
    box = (x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    aspect = (box[3] - box[1]) / max(box[2] - box[0], 1e-12)
    fig = Figure(figsize=(width, min(max(0.66 * width * aspect, 2.5), 9.0) + 0.9))
    ax = fig.add_subplot()
    ax.set_xlim(box[0], box[2])
    ax.set_ylim(box[1], box[3])
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, lw=0.3, alpha=0.5)
    b = d.get("bounds")
    if b:
        (bx0, by0), (bx1, by1) = b["min"][:2], b["max"][:2]
        ax.add_patch(Rectangle((bx0, by0), bx1 - bx0, by1 - by0, fill=False, ec="#333", lw=2, zorder=1))
    outlines = list(scene.outlines())
    polys = {i: pts for i, (k, pts) in enumerate(outlines) if k != "segment" and pts}
    segs = {i: pts for i, (k, pts) in enumerate(outlines) if k == "segment" and pts}
    handles: List[Any] = []
    if show_hidden:
        ax.add_collection(PolyCollection(list(polys.values()), facecolors="none", edgecolors="#bbb",
                                         linestyles=":", linewidths=0.8, zorder=1))
        ax.add_collection(LineCollection(list(segs.values()), colors="#bbb", linestyles=":", linewidths=1, zorder=1))
        handles.append(Patch(fc="none", ec="#bbb", ls=":", label="not yet known"))
    known_polys = PolyCollection([], facecolors="#9aa0a6", edgecolors="#e08000", linewidths=1.2, alpha=0.9, zorder=2)
    known_segs = LineCollection([], colors="#e08000", linewidths=2.5, zorder=2)
    ax.add_collection(known_polys)
    ax.add_collection(known_segs)
    handles.append(Patch(fc="#9aa0a6", ec="#e08000", label="known (revealed) obstacle"))
    handles += draw_target(ax, d["target"], box)
    handles += ax.plot(*d["start"][:2], marker="o", ms=8, color="#2ca02c", ls="none", label="start", zorder=5)
    (trace_line,) = ax.plot([], [], color="#1f77b4", lw=1.6, label="trace", zorder=4)
    (contacts,) = ax.plot([], [], marker="o", ms=4, mfc="white", mec="#9467bd", mew=1.2, ls="none",
                          label="contact", zorder=6)
    (robot,) = ax.plot([], [], marker="o", ms=7, color="#1f77b4", mec="black", ls="none", label="robot", zorder=7)
    handles += [trace_line, contacts, robot]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, framealpha=0.8)
    title = ax.set_title("", fontsize=9, loc="left")
    ax.set_xlabel(f"{scene.label()}: {run.strategy}/{run.sensor} seed {run.seed}", fontsize=8)
    fig.tight_layout()

    moments = tl.frame_steps(frames)
    n_frames = len(moments) + max(0, int(hold))
    shown = {"known": -1}
    opt = run.optimum

    def update(f: int) -> Any:
        k, pos, s = moments[min(f, len(moments) - 1)]
        known = tl.known(k)
        if len(known) != shown["known"]:
            known_polys.set_verts([polys[i] for i in known if i in polys])
            known_segs.set_segments([segs[i] for i in known if i in segs])
            shown["known"] = len(known)
        pts = tl.trace[: k + 1]
        trace_line.set_data(list(pts[:, 0]) + [pos[0]], list(pts[:, 1]) + [pos[1]])
        c = tl.contacts(k)
        contacts.set_data(tl.trace[c, 0] if c else [], tl.trace[c, 1] if c else [])
        robot.set_data([pos[0]], [pos[1]])
        done = f >= len(moments) - 1
        txt = f"walked {s:.4g}"
        if opt:
            txt += f"   ratio so far {s / opt:.3g}  (d(S) = {opt:.4g})"
        txt += f"   known {len(known)}/{len(scene)}   contacts {len(c)}"
        if done:
            txt += "   — " + ("reached" if run.reached else (run.reason or "not reached"))
        title.set_text(txt)
        return trace_line, robot, contacts, known_polys, known_segs, title

    update(0)
    return fig, update, n_frames
