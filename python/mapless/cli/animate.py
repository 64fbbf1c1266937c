"""Subcommand ``mapless animate``: a run played back as a GIF or an mp4 (registered in mapless.cli)."""

from __future__ import annotations

import argparse

from . import command
from .common import CliError, load_run, load_scene
from ..errors import MaplessError


def _animate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("run", metavar="RUN.json", help="a mapless/run@1 file")
    p.add_argument("--scene", metavar="SCENE", default=None,
                   help="the run's scene file (not needed for an adversary's run, which holds its scene)")
    p.add_argument("-o", "--out", required=True, metavar="FILE.gif|FILE.mp4", help=".mp4 needs ffmpeg")
    p.add_argument("--frames", type=int, default=120, metavar="N", help="frames, evenly spaced in distance walked (default 120)")
    p.add_argument("--fps", type=int, default=20, metavar="F", help="frames per second (default 20)")
    p.add_argument("--show-hidden", action="store_true", help="draw the obstacles not yet known, faint and dotted")


@command("animate", "play a run back: the trace grows, obstacles appear when revealed (.gif, .mp4)", _animate_args)
def cmd_animate(args: argparse.Namespace) -> int:
    from ..animate import _check_out, animate

    if args.frames < 1 or args.fps < 1:
        raise CliError("--frames/--fps", "must be at least 1")
    try:
        _check_out(args.out)
    except MaplessError as e:
        raise CliError(args.out, str(e)) from None
    scene = load_scene(args.scene) if args.scene else None
    run = load_run(args.run, scene)
    try:
        animate(run, args.out, scene=scene, frames=args.frames, fps=args.fps, show_hidden=args.show_hidden)
    except MaplessError as e:
        raise CliError(args.run, str(e)) from None
    except OSError as e:
        raise CliError(args.out, e.strerror or str(e)) from None
    print(args.out)
    return 0
