"""Subcommand ``mapless cone-graph``: G(S), §9's twelve-cone graph (Lemma 9.2), beside d(S)."""

from __future__ import annotations

import argparse
import json

from . import command
from .common import EXIT_OK, CliError, load_scene
from ..errors import MaplessError


def _args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", help="a mapless/scene@1 file (2-D)")
    p.add_argument("--json", action="store_true",
                   help="print the mapless/cone-graph@1 document (nodes, directed edges, |V|, s, t, l_st) with d_st")
    p.add_argument("--no-optimum", action="store_true", help="do not compute d(S) (large scenes)")


@command("cone-graph", "build G(S), the 12-cone graph of §9, and compare ℓ_st with d_st(S) (Lemma 9.2)", _args)
def cmd_cone_graph(args: argparse.Namespace) -> int:
    from ..api import cone_graph, optimum

    scene = load_scene(args.scene)
    try:
        g = cone_graph(scene)
        o = None if args.no_optimum else optimum(scene)
    except MaplessError as e:
        raise CliError(args.scene, str(e)) from None
    d = None if o is None else o["optimum"]
    l_st = g["l_st"]
    factor = l_st / d if (l_st is not None and d) else None
    if args.json:
        print(json.dumps({**g, "d_st": d, "factor": factor}))
        return EXIT_OK
    print(f"{args.scene}: G(S) has {len(g['nodes'])} nodes (|V| = {g['vertices']} vertices + s, t) "
          f"and {len(g['edges'])} directed edges (at most 12 per node)")
    if l_st is None:
        print("  no path from s to t in G(S)" + ("" if o is None else f"; d(S) is {o['optimum_kind']}"))
    elif d is None:
        print(f"  l_st = {l_st:.12g}")
    else:
        print(f"  l_st = {l_st:.12g}, d_st(S) = {d:.12g} ({o['optimum_kind']}): l_st/d_st = {factor:.6f} "
              f"(Lemma 9.2: at most 2.1)")
    return EXIT_OK
