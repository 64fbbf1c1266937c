"""Scenes draw themselves as SVG (no matplotlib); plot.py writes PNG and SVG pictures."""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET

import pytest

import mapless
from mapless.plot import plot_scene, save_plot

from conftest import EXAMPLES, example_paths


@pytest.mark.parametrize("path", example_paths(), ids=lambda p: p.stem)
def test_repr_svg_is_valid_svg(path):
    s = mapless.Scene.load(path)
    svg = s._repr_svg_()
    assert svg.startswith("<svg")
    root = ET.fromstring(svg)
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    shapes = [e for e in root.iter() if e.tag.rsplit("}", 1)[-1] in ("polygon", "polyline")]
    assert len(shapes) == len(s)
    circles = [e for e in root.iter() if e.tag.endswith("circle")]
    assert len(circles) == (2 if s.target["kind"] == "point" else 1)  # start (+ target point)
    if s.target["kind"] == "wall":
        assert any(e.tag.endswith("line") for e in root.iter())


def test_repr_svg_does_not_import_matplotlib():
    import subprocess

    code = (
        "import sys, mapless; s = mapless.Scene.load('examples/scenes/room.json'); s._repr_svg_(); repr(s);"
        "assert 'matplotlib' not in sys.modules, 'matplotlib imported'"
    )
    from conftest import REPO

    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_save_plot_png_and_svg(tmp_path):
    s = mapless.Scene.load(EXAMPLES / "nonconvex.json")
    r = mapless.run(s, "greedy")
    png = save_plot(s, tmp_path / "a.png", run=r, optimum_path=mapless.optimum(s)["path"])
    svg = save_plot(s, tmp_path / "a.svg", run=r)
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    assert b"<svg" in open(svg, "rb").read(400)


def test_save_plot_rejects_other_suffixes(tmp_path):
    s = mapless.Scene.load(EXAMPLES / "room.json")
    with pytest.raises(mapless.ConfigError):
        save_plot(s, tmp_path / "a.jpg")


def test_plot_scene_on_given_axes():
    from matplotlib.figure import Figure

    s = mapless.Scene.load(EXAMPLES / "segment.json")
    ax = Figure().add_subplot()
    assert plot_scene(s, run=mapless.run(s, "bug2"), ax=ax) is ax
    assert ax.get_title().startswith("segment")
