"""Files shipped inside the package: the example scenes and the default experiment spec.

They live in ``mapless/data/`` (package data of the wheel; ``examples/scenes`` in a source
checkout is a link to the same folder), so ``mapless demo`` and ``mapless bench --default`` work
wherever mapless is installed.

>>> import mapless.resources as res
>>> sorted(os.path.basename(p) for p in res.example_scenes())[:2]
['nonconvex.json', 'room.json']
"""

from __future__ import annotations

import glob
import os
from typing import List

__all__ = ["data_path", "examples_dir", "example_scenes", "example_scene", "default_spec_path"]

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def data_path(*parts: str) -> str:
    """A path inside the package's data folder."""
    return os.path.join(DATA, *parts)


def examples_dir() -> str:
    """The folder of example scenes (one case per file)."""
    return data_path("scenes")


def example_scenes() -> List[str]:
    """The example scene files, sorted."""
    return sorted(glob.glob(os.path.join(examples_dir(), "*.json")))


def example_scene(name: str):
    """The example scene ``name`` (``"wall"`` or ``"wall.json"``) as a :class:`mapless.Scene`."""
    from .scene import Scene

    stem = name[:-5] if name.endswith(".json") else name
    path = os.path.join(examples_dir(), stem + ".json")
    if not os.path.exists(path):
        from .errors import ConfigError

        names = ", ".join(os.path.basename(p)[:-5] for p in example_scenes())
        raise ConfigError(f"no example scene {name!r} (there are: {names})")
    return Scene.load(path)


def default_spec_path() -> str:
    """The default experiment spec (``mapless bench --default``)."""
    return data_path("default.toml")
