"""Shared fixtures: repo paths and a runner for the `mapless` command line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import List

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples" / "scenes"
BAD = REPO / "tests" / "bad_scenes"


class Cli:
    def __init__(self, proc: subprocess.CompletedProcess) -> None:
        self.code = proc.returncode
        self.out = proc.stdout
        self.err = proc.stderr

    @property
    def err_lines(self) -> List[str]:
        return self.err.splitlines()

    @property
    def out_lines(self) -> List[str]:
        return self.out.splitlines()


def run_cli(*args: str, cwd: Path = REPO, timeout: float = 300) -> Cli:
    """`python -m mapless ARGS` in the test's interpreter (the one .venv/bin/mapless uses)."""
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", MPLBACKEND="Agg")
    proc = subprocess.run(
        [sys.executable, "-m", "mapless", *map(str, args)],
        cwd=str(cwd), env=env, capture_output=True, text=True, timeout=timeout,
    )
    return Cli(proc)


@pytest.fixture
def cli():
    return run_cli


def simple_scene(**over) -> dict:
    d = {
        "format": "mapless/scene@1",
        "name": "one-rect",
        "dim": 2,
        "start": [0, 0],
        "target": {"kind": "point", "at": [10, 0]},
        "obstacles": [{"kind": "rect", "min": [4, -1], "max": [6, 2]}],
    }
    d.update(over)
    return d


@pytest.fixture
def scene_dict() -> dict:
    return simple_scene()


@pytest.fixture
def scene_file(tmp_path: Path) -> Path:
    p = tmp_path / "one-rect.json"
    p.write_text(json.dumps(simple_scene()))
    return p


def example_paths() -> List[Path]:
    return sorted(EXAMPLES.glob("*.json"))
