"""The docs build in CI: the tutorial notebook executes (nbclient) and the API reference builds from
the docstrings (pdoc) into a temp dir, with any warning an error."""

from __future__ import annotations

import os
import warnings

import pytest

from conftest import REPO


def test_tutorial_notebook_executes(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    from nbclient import NotebookClient

    nb = nbformat.read(str(REPO / "docs" / "tutorial.ipynb"), as_version=4)
    os.environ.setdefault("MPLBACKEND", "Agg")
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors
    for f in ("room-bug2.png", "room-bug2.gif", "room-bug2.html", "growth.png"):
        assert (tmp_path / f).stat().st_size > 1000, f
    # the run's notebook picture is the viewer (text/html with the slider)
    html = [o["data"]["text/html"] for c in nb.cells for o in c.get("outputs", [])
            if o.get("output_type") == "execute_result" and "text/html" in o.get("data", {})]
    assert any("maplessViewer(" in h for h in html)


def test_api_reference_builds(tmp_path):
    pdoc = pytest.importorskip("pdoc")
    import pkgutil

    import mapless

    # every public module (mapless's __all__ lists names, so pdoc would not walk them itself)
    mods = ["mapless"] + [m.name for m in pkgutil.walk_packages(mapless.__path__, "mapless.")
                          if not any(part.startswith("_") for part in m.name.split("."))]
    assert len(mods) > 15
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # pdoc reports a module it cannot import as a warning
        # but a module listed here that a package's __all__ also names is only documented once
        warnings.filterwarnings("ignore", message="The module specification .* but a module with this name has already")
        pdoc.pdoc(*mods, output_directory=tmp_path)
    for mod in ("mapless", "mapless/viewer", "mapless/replay", "mapless/animate", "mapless/interop", "mapless/scene"):
        assert (tmp_path / f"{mod}.html").stat().st_size > 1000, mod
    assert "from_shapely" in (tmp_path / "mapless" / "scene.html").read_text()
