"""Run by scripts/test.sh in a fresh venv outside the checkout, with only the built wheel (and
pytest) installed: the package, its data and the CLI work without the source tree."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import mapless
from mapless import resources

CHECKOUT = os.environ.get("MAPLESS_CHECKOUT", "")


def test_imported_from_the_wheel_not_the_checkout():
    here = os.path.realpath(mapless.__file__)
    assert "site-packages" in here
    if CHECKOUT:
        assert not here.startswith(os.path.realpath(CHECKOUT) + os.sep)
    assert mapless._core.__file__.endswith(".abi3.so")


def test_packaged_scenes_and_default_spec():
    names = sorted(os.path.basename(p) for p in resources.example_scenes())
    assert {"wall.json", "room.json", "sealed.json"} <= set(names)
    assert os.path.exists(resources.default_spec_path())
    r = mapless.run(resources.example_scene("wall"), "bug2")
    assert r.reached and r.ratio >= 1


def test_cli_run_view_and_default_spec_check(tmp_path):
    scene = resources.example_scenes()[0]
    out = tmp_path / "run.json"
    p = subprocess.run([sys.executable, "-m", "mapless", "run", scene, "-s", "bug2", "-o", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert json.loads(out.read_text())["format"] == "mapless/run@1"
    page = tmp_path / "page.html"
    p = subprocess.run([sys.executable, "-m", "mapless", "view", str(out), "--scene", scene, "-o", str(page)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "maplessViewer" in page.read_text()
    # the default spec parses where it is installed (its scene folder is package data)
    from mapless.bench import load_spec

    spec = load_spec(resources.default_spec_path())
    files = {t["scene"] for t in spec.tasks if not t["family"]}
    assert len(files) == len(resources.example_scenes()) and not spec.skipped
