"""The basic subcommands: ``run``, ``plot``, ``validate``, ``strategies`` and ``demo``."""

from __future__ import annotations

import argparse
import glob
import json
import os
from typing import Any, Dict, List

from . import command
from .common import EXIT_FAIL, EXIT_OK, EXIT_USAGE, CliError, do_run, load_run, load_scene, optimum_path, parse_params, save_plot, write_text

# -- run ------------------------------------------------------------------------------------------
def _run_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="a mapless/scene@1 file")
    p.add_argument("--strategy", "-s", required=True, metavar="NAME", help="see `mapless strategies`")
    p.add_argument("--sensor", default="tactile", metavar="vision|tactile", help="default: tactile")
    p.add_argument("--param", "-p", action="append", default=[], metavar="K=V", help="a strategy parameter (repeatable)")
    p.add_argument("--seed", type=int, default=0, metavar="K")
    p.add_argument("--max-distance", type=float, default=None, metavar="D", help="distance budget")
    p.add_argument("--max-motions", type=int, default=None, metavar="M", help="motion budget")
    p.add_argument("--out", "-o", default=None, metavar="RUN.json", help="write the mapless/run@1 result here")
    p.add_argument("--no-optimum", dest="optimum", action="store_false",
                   help="do not compute d(S) (no optimum or ratio in the result)")
    p.add_argument("--queries", metavar="FILE.csv|FILE.scen", default=None,
                   help="a query file on the scene's map (see `optimum --queries`); with --query K")
    p.add_argument("--query", type=int, default=None, metavar="K", help="run query K (0-based) of --queries")


@command("run", "run one strategy on a scene; print one summary line (exit 0 reached, 1 not)", _run_args)
def cmd_run(args: argparse.Namespace) -> int:
    params = parse_params(args.param)
    scene = load_scene(args.scene)
    if (args.queries is None) != (args.query is None):
        raise CliError("--query" if args.queries else "--queries", "--queries FILE and --query K go together")
    if args.queries:
        scene = _query_scene(scene, args.queries, args.query)
    result = do_run(scene, args.scene, args.strategy, args.sensor, params, args.seed,
                    args.max_distance, args.max_motions, args.optimum)
    line = result.summary(label=args.scene)
    if args.out:
        write_text(args.out, result.to_json() + "\n")
        line += f" -> {args.out}"
    print(line)
    return EXIT_OK if result.reached else EXIT_FAIL  # 1: not reached (or unreachable); the file is written


def _query_scene(scene, path: str, k: int):
    from ..errors import MaplessError
    from ..queries import query_scene, read_queries

    try:
        qs = read_queries(path, scene)
    except OSError as e:
        raise CliError(path, e.strerror or str(e)) from None
    except MaplessError as e:
        raise CliError(path, str(e)) from None
    if not 0 <= k < len(qs):
        raise CliError("--query", f"query {k} does not exist: {path} has {len(qs)} (0 to {len(qs) - 1})")
    try:
        return query_scene(scene, qs[k])
    except MaplessError as e:
        raise CliError(f"{path}: query {k}", str(e)) from None


# -- plot -----------------------------------------------------------------------------------------
def _plot_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE")
    p.add_argument("run", metavar="RUN.json", nargs="?", default=None)
    p.add_argument("-o", "--out", required=True, metavar="FILE.png|FILE.svg")
    p.add_argument("--optimum", action="store_true", help="also draw a shortest path (d(S))")


@command("plot", "draw a scene (and a run's trace) to .png or .svg", _plot_args)
def cmd_plot(args: argparse.Namespace) -> int:
    scene = load_scene(args.scene)
    run = load_run(args.run, scene) if args.run else None
    path = optimum_path(scene, args.scene) if args.optimum else None
    save_plot(scene, args.out, run, path)
    print(args.out)
    return EXIT_OK


# -- validate -------------------------------------------------------------------------------------
def _validate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenes", metavar="SCENE", nargs="+")
    p.add_argument("--strategy", metavar="NAME", default=None,
                   help="also say which of the strategy's preconditions hold (exit 2 when one the strategy cannot run without is broken)")


@command("validate", "check scene files; name the place of the first error", _validate_args)
def cmd_validate(args: argparse.Namespace) -> int:
    from ..api import check
    from ..errors import MaplessError

    status = EXIT_OK
    for path in args.scenes:
        scene = load_scene(path)
        print(f"{path}: ok ({scene!r})")
        if args.strategy:
            try:
                checked = check(scene, args.strategy)
            except MaplessError as e:
                raise CliError(path, str(e)) from None
            for c in checked:
                mark = "holds" if c["holds"] else f"BROKEN ({c['severity']}): {c['detail']}"
                print(f"  {args.strategy} precondition {c['name']}: {mark}")
                if not c["holds"] and c["severity"] == "refuse":
                    status = EXIT_USAGE
    return status


# -- strategies -----------------------------------------------------------------------------------
def _fmt_param(p: Dict[str, Any]) -> str:
    s = f"{p['name']} ({p['type']}, default {json.dumps(p['default'])}"
    lo, hi = p.get("min"), p.get("max")
    if lo is not None or hi is not None:
        s += f", range [{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}]"
    if p.get("choices"):
        s += f", one of {', '.join(p['choices'])}"
    s += ")"
    if p.get("help"):
        s += f": {p['help']}"
    return s


def _strategies_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print the declarations as JSON")
    p.add_argument("--dim", choices=["2", "3", "all"], default=None,
                   help="which strategies: 2-D, 3-D (§7) or all (default: text lists both, the 3-D ones marked "
                        "[3-D]; --json lists the 2-D ones, as before, so 2-D loops over it are unchanged)")


@command("strategies", "list the strategies, their citations, sensors and parameters", _strategies_args)
def cmd_strategies(args: argparse.Namespace) -> int:
    from ..api import strategies, strategies3

    dim = args.dim or ("2" if args.json else "all")
    infos = [] if dim == "3" else strategies()
    infos3 = strategies3() if dim in ("3", "all") else []
    if args.json:
        print(json.dumps(infos + infos3, indent=2))
        return EXIT_OK
    rows = [(s, "") for s in infos] + [(s, " [3-D]") for s in infos3]
    for s, mark in rows:
        print(f"{s['name']}{mark}: {s['summary']}")
        print(f"    citation: {s['citation']}")
        print(f"    sensors:  {', '.join(s['sensors'])}")
        if s["params"]:
            print("    params:")
            for p in s["params"]:
                print(f"      {_fmt_param(p)}")
        else:
            print("    params:   none")
    return EXIT_OK


# -- demo -----------------------------------------------------------------------------------------
def _demo_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scenes", default=None, metavar="DIR",
                   help="a folder of scene files (default: the example scenes shipped with mapless)")
    p.add_argument("--out", "-o", default="out", metavar="DIR")
    p.add_argument("--strategy", action="append", default=None, metavar="NAME", help="default: bug2 and greedy")
    p.add_argument("--sensor", default="tactile", metavar="vision|tactile")


@command("demo", "the main job: run bug2 and greedy on the example scenes, draw each run to out/", _demo_args)
def cmd_demo(args: argparse.Namespace) -> int:
    packaged = args.scenes is None
    if packaged:
        from ..resources import examples_dir

        args.scenes = examples_dir()
    paths = sorted(glob.glob(os.path.join(args.scenes, "*.json")))
    if not paths:
        raise CliError(args.scenes, "no scene files (*.json) here")
    strategies = args.strategy or ["bug2", "greedy"]
    lines: List[str] = []
    for path in paths:
        scene = load_scene(path)
        stem = os.path.splitext(os.path.basename(path))[0]
        best = optimum_path(scene, path)
        for name in strategies:
            result = do_run(scene, path, name, args.sensor)
            base = os.path.join(args.out, f"{stem}-{name}")
            write_text(base + ".json", result.to_json() + "\n")
            save_plot(scene, base + ".png", result, best)
            label = os.path.basename(path) if packaged else path  # the shipped scenes by name
            line = f"{result.summary(label=label)} -> {base}.png"
            print(line, flush=True)
            lines.append(line)
    write_text(os.path.join(args.out, "demo.txt"), "\n".join(lines) + "\n")
    print(f"{len(lines)} runs; pictures and mapless/run@1 files in {args.out}/")
    return EXIT_OK
