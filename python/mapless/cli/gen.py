"""Subcommands ``mapless gen`` and ``mapless families`` (registered in mapless.cli)."""

from __future__ import annotations

import argparse

from . import command
from .common import CliError, parse_params, write_text
from ..errors import MaplessError


def _gen_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("family", help="a scene family (see `mapless families`)")
    p.add_argument("--n", type=float, required=True, help="the paper's n: the distance from start to target")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--param", "-p", action="append", default=[], metavar="K=V", help="a family parameter")
    p.add_argument("-o", "--out", required=True, help="the scene file to write")


@command("gen", "write a seeded scene of a family", _gen_args)
def cmd_gen(args: argparse.Namespace) -> int:
    from ..api import generate

    from ..experiments.families import renamed

    params = parse_params(args.param)
    if renamed(args.family):
        raise CliError(args.family, renamed(args.family))
    try:
        scene = generate(args.family, args.n, args.seed, **params)
    except MaplessError as e:
        raise CliError(args.family, str(e)) from None
    write_text(args.out, scene.to_json())
    print(f"{args.out}: {args.family} n={args.n:g} seed={args.seed}, {len(scene.obstacles)} obstacles")
    return 0


def _families_args(p: argparse.ArgumentParser) -> None:
    pass


@command("families", "list the scene families and their parameters", _families_args)
def cmd_families(args: argparse.Namespace) -> int:
    from ..api import families

    for f in families():
        print(f"{f['name']}: {f['summary']}")
        for p in f["params"]:
            rng = ""
            if p.get("choices"):
                rng = " one of " + "|".join(p["choices"])
            elif p.get("min") is not None and p.get("max") is not None:
                rng = f" in [{p['min']:g}, {p['max']:g}]"
            elif p.get("min") is not None:
                rng = f", >= {p['min']:g}"
            elif p.get("max") is not None:
                rng = f", <= {p['max']:g}"
            print(f"    {p['name']} ({p['type']}, default {p['default']}{rng}): {p['help']}")
    return 0
