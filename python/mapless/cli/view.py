"""Subcommand ``mapless view``: a run or a results store as one self-contained HTML page."""

from __future__ import annotations

import argparse

from . import command
from .common import CliError, load_run, load_scene
from ..errors import MaplessError


def is_sqlite(path: str) -> bool:
    try:
        with open(path, "rb") as f:
            return f.read(16) == b"SQLite format 3\x00"
    except OSError as e:
        raise CliError(path, e.strerror or str(e)) from None


def _view_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("input", metavar="RUN.json|results.sqlite", help="a mapless/run@1 file or a results store")
    p.add_argument("--scene", metavar="SCENE", default=None, help="the run's scene file (a run file only)")
    p.add_argument("--run", dest="ids", type=int, action="append", default=None, metavar="ID",
                   help="a store: only this run id (repeatable; default every run)")
    p.add_argument("-o", "--out", required=True, metavar="PAGE.html")


@command("view", "one self-contained HTML page to watch a run, or pick runs of a store", _view_args)
def cmd_view(args: argparse.Namespace) -> int:
    from ..viewer import run_page, store_page, write_page

    try:
        if is_sqlite(args.input):
            if args.scene:
                raise CliError("--scene", "only for a run file (a store holds its scenes)")
            text = store_page(args.input, args.ids)
            if '"runs":[]' in text:
                raise CliError(args.input, "no runs to show" + (" with these ids" if args.ids else ""))
        else:
            if args.ids:
                raise CliError("--run", "only for a results store")
            scene = load_scene(args.scene) if args.scene else None
            text = run_page(load_run(args.input, scene), scene)
    except MaplessError as e:
        raise CliError(args.input, str(e)) from None
    except Exception as e:  # a damaged store
        import sqlite3

        from ..bench.store import StoreError

        if isinstance(e, (sqlite3.Error, StoreError)):
            raise CliError(args.input, f"cannot read the store ({e})") from None
        raise
    try:
        write_page(args.out, text)
    except OSError as e:
        raise CliError(args.out, e.strerror or str(e)) from None
    print(args.out)
    return 0
