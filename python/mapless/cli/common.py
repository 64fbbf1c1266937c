"""What every subcommand shares: :class:`CliError` (one line, exit code 2), the exit codes, and
loading scenes and runs, writing files and plots with errors that name the file."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Optional, Sequence

from ..atomic import atomic_write
from ..errors import MaplessError

__all__ = ["EXIT_OK", "EXIT_FAIL", "EXIT_USAGE", "CliError", "where", "os_message", "load_scene", "load_run", "parse_params", "write_text",
           "save_plot", "do_run", "optimum_path"]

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


# -- helpers shared by subcommands ----------------------------------------------------------------
def where(e: BaseException, default: str) -> str:
    return getattr(e, "filename", None) or getattr(e, "path", None) or default


def os_message(e: OSError) -> str:
    return e.strerror or str(e)


def load_scene(path: str):
    """Scene.load with CLI errors that name the file."""
    from ..scene import Scene

    try:
        return Scene.load(path)
    except OSError as e:
        raise CliError(path, os_message(e)) from None
    except UnicodeDecodeError as e:
        raise CliError(path, f"not a text file ({e.reason})") from None
    except MaplessError as e:
        raise CliError(path, str(e)) from None


def load_run(path: str, scene=None):
    from ..result import RunResult

    try:
        return RunResult.load(path, scene)
    except OSError as e:
        raise CliError(path, os_message(e)) from None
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


def write_text(path: str, text: str) -> None:
    try:
        d = os.path.dirname(path)
        if d:
            os.makedirs(d, exist_ok=True)
        with atomic_write(path) as f:
            f.write(text)
    except OSError as e:
        raise CliError(path, os_message(e)) from None


def save_plot(scene, path: str, run=None, optimum_path=None) -> None:
    """mapless.plot.save_plot with CLI errors that name the file."""
    from .. import plot

    try:
        d = os.path.dirname(path)
        if d:
            os.makedirs(d, exist_ok=True)
        plot.save_plot(scene, path, run=run, optimum_path=optimum_path)
    except OSError as e:
        raise CliError(path, os_message(e)) from None
    except MaplessError as e:
        raise CliError(path, str(e)) from None


def do_run(scene, scene_path: str, strategy: str, sensor: str = "tactile", params=None, seed: int = 0,
           max_distance: Optional[float] = None, max_motions: Optional[int] = None, optimum: bool = True):
    """mapless.run with CLI errors (naming the scene file: the core cannot tell which option)."""
    from ..api import run

    try:
        return run(scene, strategy, sensor=sensor, seed=seed, max_distance=max_distance,
                   max_motions=max_motions, optimum=optimum, **(params or {}))
    except MaplessError as e:
        raise CliError(scene_path, str(e)) from None


def optimum_path(scene, scene_path: str):
    """The shortest path's vertices for drawing, or None when the core has no optimum for it."""
    from ..api import optimum
    from ..errors import UnsupportedError

    try:
        return optimum(scene).get("path") or None
    except UnsupportedError:
        return None
    except MaplessError as e:
        raise CliError(scene_path, str(e)) from None
