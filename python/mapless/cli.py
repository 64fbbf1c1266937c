"""The ``mapless`` command line.

Each subcommand is one function registered in :data:`COMMANDS` with :func:`command`::

    def _optimum_args(p):                 # add this subcommand's arguments
        p.add_argument("scene")

    @command("optimum", "compute d(S) for a scene", _optimum_args)
    def cmd_optimum(args) -> int:
        scene = load_scene(args.scene)      # errors name the file
        ...
        return 0

A subcommand that lives in another module (say ``mapless/bench/cli.py``) registers itself the
same way; list that module in :data:`COMMAND_MODULES` so that it is imported before parsing.

Bad input never shows a traceback: every :class:`mapless.MaplessError`, OSError and JSON error
becomes ONE line on stderr, ``mapless: error: FILE: what``, and exit code 2.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys
from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Sequence

from .errors import MaplessError

__all__ = ["main", "command", "COMMANDS", "CliError", "load_scene", "load_run"]

EXIT_OK = 0
EXIT_FAIL = 1  # the command ran but its job failed (e.g. a demo run that did not finish)
EXIT_USAGE = 2  # bad input: a bad file, option or parameter


class CliError(Exception):
    """A user-facing error: printed as ``mapless: error: WHERE: MESSAGE``, exit code 2."""

    def __init__(self, where: Optional[str], message: str) -> None:
        super().__init__(message)
        self.where = where
        self.message = message

    def line(self) -> str:
        msg = " ".join(str(self.message).split())  # one line, whatever the message held
        return f"mapless: error: {self.where}: {msg}" if self.where else f"mapless: error: {msg}"


@dataclass
class Command:
    name: str
    help: str
    configure: Optional[Callable[[argparse.ArgumentParser], None]]
    run: Callable[[argparse.Namespace], int]


#: name -> Command, in the order registered (the order `mapless --help` lists them).
COMMANDS: Dict[str, Command] = {}

#: Modules whose import registers more subcommands (with @command), imported by build_parser.
COMMAND_MODULES: List[str] = ["mapless.cli_optimum", "mapless.cli_gen", "mapless.cli_experiment", "mapless.cli_adversary",
                              "mapless.cli_animate",
                              "mapless.cli_view"]


def command(name: str, help: str, configure: Optional[Callable[[argparse.ArgumentParser], None]] = None):
    """Register ``fn(args) -> exit code`` as subcommand ``name``."""

    def deco(fn: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
        COMMANDS[name] = Command(name, help, configure, fn)
        return fn

    return deco


# -- helpers shared by subcommands ----------------------------------------------------------------
def _where(e: BaseException, default: str) -> str:
    return getattr(e, "filename", None) or getattr(e, "path", None) or default


def _os_message(e: OSError) -> str:
    return e.strerror or str(e)


def load_scene(path: str):
    """Scene.load with CLI errors that name the file."""
    from .scene import Scene

    try:
        return Scene.load(path)
    except OSError as e:
        raise CliError(path, _os_message(e)) from None
    except UnicodeDecodeError as e:
        raise CliError(path, f"not a text file ({e.reason})") from None
    except MaplessError as e:
        raise CliError(path, str(e)) from None


def load_run(path: str, scene=None):
    from .result import RunResult

    try:
        return RunResult.load(path, scene)
    except OSError as e:
        raise CliError(path, _os_message(e)) from None
    except UnicodeDecodeError as e:
        raise CliError(path, f"not a text file ({e.reason})") from None
    except (MaplessError, ValueError) as e:
        raise CliError(path, str(e)) from None


def parse_params(items: Sequence[str]) -> Dict[str, Any]:
    """``k=v`` strings to a dict. A value that parses as JSON (1.5, true, "x") is passed as that;
    anything else as its string. The core checks names, types and ranges."""
    out: Dict[str, Any] = {}
    for item in items or []:
        k, sep, v = item.partition("=")
        k = k.strip()
        if not sep or not k:
            raise CliError(f"--param {item}", "expected NAME=VALUE")
        try:
            out[k] = json.loads(v)
        except ValueError:
            out[k] = v
    return out


def _write_text(path: str, text: str) -> None:
    try:
        d = os.path.dirname(path)
        if d:
            os.makedirs(d, exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as e:
        raise CliError(path, _os_message(e)) from None


def _save_plot(scene, path: str, run=None, optimum_path=None) -> None:
    from .plot import save_plot

    try:
        d = os.path.dirname(path)
        if d:
            os.makedirs(d, exist_ok=True)
        save_plot(scene, path, run=run, optimum_path=optimum_path)
    except OSError as e:
        raise CliError(path, _os_message(e)) from None
    except MaplessError as e:
        raise CliError(path, str(e)) from None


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


def do_run(scene, scene_path: str, strategy: str, sensor: str = "tactile", params=None, seed: int = 0,
           max_distance: Optional[float] = None, max_motions: Optional[int] = None, optimum: bool = True):
    """mapless.run with CLI errors (naming the scene file: the core cannot tell which option)."""
    from .api import run

    try:
        return run(scene, strategy, sensor=sensor, seed=seed, max_distance=max_distance,
                   max_motions=max_motions, optimum=optimum, **(params or {}))
    except MaplessError as e:
        raise CliError(scene_path, str(e)) from None


def optimum_path(scene, scene_path: str):
    """The shortest path's vertices for drawing, or None when the core has no optimum for it."""
    from .api import optimum
    from .errors import UnsupportedError

    try:
        return optimum(scene).get("path") or None
    except UnsupportedError:
        return None
    except MaplessError as e:
        raise CliError(scene_path, str(e)) from None


@command("run", "run one strategy on a scene; print one summary line", _run_args)
def cmd_run(args: argparse.Namespace) -> int:
    params = parse_params(args.param)
    scene = load_scene(args.scene)
    result = do_run(scene, args.scene, args.strategy, args.sensor, params, args.seed,
                    args.max_distance, args.max_motions, args.optimum)
    line = result.summary(label=args.scene)
    if args.out:
        _write_text(args.out, result.to_json() + "\n")
        line += f" -> {args.out}"
    print(line)
    return EXIT_OK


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
    _save_plot(scene, args.out, run, path)
    print(args.out)
    return EXIT_OK


# -- validate -------------------------------------------------------------------------------------
def _validate_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenes", metavar="SCENE", nargs="+")


@command("validate", "check scene files; name the place of the first error", _validate_args)
def cmd_validate(args: argparse.Namespace) -> int:
    for path in args.scenes:
        scene = load_scene(path)
        print(f"{path}: ok ({scene!r})")
    return EXIT_OK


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


@command("strategies", "list the strategies, their citations, sensors and parameters", _strategies_args)
def cmd_strategies(args: argparse.Namespace) -> int:
    from .api import strategies

    infos = strategies()
    if args.json:
        print(json.dumps(infos, indent=2))
        return EXIT_OK
    for s in infos:
        print(f"{s['name']}: {s['summary']}")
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
        from .resources import examples_dir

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
            _write_text(base + ".json", result.to_json() + "\n")
            _save_plot(scene, base + ".png", result, best)
            label = os.path.basename(path) if packaged else path  # the shipped scenes by name
            line = f"{result.summary(label=label)} -> {base}.png"
            print(line, flush=True)
            lines.append(line)
    _write_text(os.path.join(args.out, "demo.txt"), "\n".join(lines) + "\n")
    print(f"{len(lines)} runs; pictures and mapless/run@1 files in {args.out}/")
    return EXIT_OK


from .bench import cli as _bench_cli  # noqa: E402,F401  (registers bench, export, report)


# -- entry point ----------------------------------------------------------------------------------
class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr and exit code 2."""

    def error(self, message: str) -> "NoReturn":  # type: ignore[name-defined]  # noqa: F821
        raise CliError(None, f"{message} (see `{self.prog} --help`)")


def build_parser() -> argparse.ArgumentParser:
    import importlib

    from . import __version__

    for module in COMMAND_MODULES:
        importlib.import_module(module)

    parser = _Parser(prog="mapless", description="Navigation in unfamiliar geometric terrain.")
    parser.add_argument("--version", action="version", version=f"mapless {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for c in COMMANDS.values():
        p = sub.add_parser(c.name, help=c.help, description=c.help)
        if c.configure is not None:
            c.configure(p)
        p.set_defaults(_run=c.run)
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "_run", None):
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        return int(args._run(args) or 0)
    except CliError as e:
        print(e.line(), file=sys.stderr)
        return EXIT_USAGE
    except MaplessError as e:
        print(CliError(_where(e, ""), str(e)).line(), file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:
        return EXIT_OK
    except OSError as e:
        print(CliError(_where(e, ""), _os_message(e)).line(), file=sys.stderr)
        return EXIT_USAGE
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        print(CliError(None, str(e)).line(), file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("mapless: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # python -m mapless.cli
    sys.exit(main())
