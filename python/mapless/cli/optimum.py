"""Subcommands ``mapless optimum`` and ``mapless import movingai`` (registered in mapless.cli)."""

from __future__ import annotations

import argparse
import json
import os

from . import command
from .common import CliError, load_scene
from ..errors import MaplessError


def _optimum_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", help="a mapless/scene@1 file")
    p.add_argument("--json", action="store_true", help="print {optimum, optimum_kind, optimum_lower, optimum_upper, path}")


@command("optimum", "compute d(S), the shortest obstacle-free path length, exactly", _optimum_args)
def cmd_optimum(args: argparse.Namespace) -> int:
    from ..api import optimum

    scene = load_scene(args.scene)
    try:
        o = optimum(scene)
    except MaplessError as e:
        raise CliError(args.scene, str(e)) from None
    if args.json:
        print(json.dumps(o))
        return 0
    kind = o["optimum_kind"]
    if kind == "unreachable":
        print(f"{args.scene}: unreachable (no obstacle-free path from the start to the target)")
    elif kind == "exact":
        print(f"{args.scene}: d(S) = {o['optimum']:.12g} (exact), path of {len(o['path'])} vertices")
    else:
        print(f"{args.scene}: {o['optimum_lower']:.12g} <= d(S) <= {o['optimum_upper']:.12g} (certified bounds)")
    return 0


def _import_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("format", choices=["movingai"], help="the input format")
    p.add_argument("map", help="a MovingAI .map file")
    p.add_argument("--scen", help="its .scen file (default: MAP.scen or MAP.map.scen beside it)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--query", type=int, help="only this query (0-based line of the .scen file)")
    g.add_argument("--all", action="store_true", help="every query (the default)")
    p.add_argument("-o", "--out", required=True, help="folder for the scene files")


@command("import", "turn a MovingAI grid map and its queries into scene files", _import_args)
def cmd_import(args: argparse.Namespace) -> int:
    from ..movingai import load_movingai

    try:
        scenes = load_movingai(args.map, args.scen, None if args.all else args.query)
    except OSError as e:
        raise CliError(e.filename or args.map, e.strerror or str(e)) from None
    except MaplessError as e:
        raise CliError(args.scen or args.map, str(e)) from None
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        raise CliError(args.out, e.strerror or str(e)) from None
    first = args.query or 0
    for k, s in enumerate(scenes):
        path = os.path.join(args.out, f"{s.name or 'query'}-q{first + k:03d}.json")
        try:
            s.save(path)
        except OSError as e:
            raise CliError(path, e.strerror or str(e)) from None
    print(f"{args.map}: wrote {len(scenes)} scene(s) to {args.out}")
    return 0
