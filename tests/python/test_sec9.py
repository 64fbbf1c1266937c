"""§9 from Python: G(S) (`mapless.cone_graph`, `mapless cone-graph`), the §9 strategies and the
map rao-map records in its run file (drawn by `mapless plot`)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import mapless

SQUARE = {
    "format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [4, 0]},
    "obstacles": [{"kind": "rect", "min": [1, -1], "max": [3, 1]}],
}


def cli(*args):
    return subprocess.run([sys.executable, "-m", "mapless", *args], capture_output=True, text=True)


def test_cone_graph_api_on_one_square():
    g = mapless.cone_graph(mapless.Scene.from_dict(SQUARE))
    assert g["format"] == "mapless/cone-graph@1"
    assert g["vertices"] == 4 and len(g["nodes"]) == 6
    assert g["nodes"][g["s"]] == [0.0, 0.0] and g["nodes"][g["t"]] == [4.0, 0.0]
    d = mapless.optimum(mapless.Scene.from_dict(SQUARE))["optimum"]
    assert g["l_st"] == pytest.approx(d, rel=1e-12)  # over the top: the same path
    assert all(0 <= e["cone"] < 12 and e["length"] > 0 for e in g["edges"])
    assert len(g["edges"]) <= 12 * len(g["nodes"])


def test_cone_graph_cli_text_json_and_bad_input(tmp_path):
    p = tmp_path / "sq.json"
    p.write_text(json.dumps(SQUARE))
    r = cli("cone-graph", str(p))
    assert r.returncode == 0, r.stderr
    assert "|V| = 4" in r.stdout and "l_st/d_st = 1.000000" in r.stdout
    d = json.loads(cli("cone-graph", str(p), "--json").stdout)
    assert d["factor"] == pytest.approx(1.0) and d["d_st"] == pytest.approx(2 * 2 ** 0.5 + 2)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**SQUARE, "obstacles": [{"kind": "polygon", "vertices": [[0, 1], [1, 1]]}]}))
    r = cli("cone-graph", str(bad))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "bad.json" in r.stderr


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_section_9_strategies_reach_on_random_polygons(seed):
    s = mapless.generate("random-polygons", 16, seed=seed)
    for name in ["rao-map", "cone-walk"]:
        r = mapless.run(s, name, sensor="vision", seed=seed)
        assert r.reached, (name, r.reason)
        assert r.ratio >= 1.0 - 1e-12


def test_rao_map_records_its_map_and_plot_draws_it(tmp_path):
    pytest.importorskip("matplotlib")
    s = mapless.generate("random-polygons", 16, seed=1)
    r = mapless.run(s, "rao-map", sensor="vision")
    m = r.get("strategy_record")["map"]
    assert m["visited"][0] == 0 and m["nodes"][0] == [0.0, 0.0]
    assert all(0 <= a < len(m["nodes"]) and 0 <= b < len(m["nodes"]) for a, b in m["edges"])
    # The cone walk keeps no map: nothing recorded.
    assert mapless.run(s, "cone-walk", sensor="vision").get("strategy_record") is None
    import matplotlib

    matplotlib.use("Agg")
    from mapless.plot import plot_scene

    ax = plot_scene(s, r)
    labels = [h.get_label() for h in ax.get_legend().legend_handles]
    assert any("the strategy's map" in x for x in labels) and any("visited in its map" in x for x in labels)


def test_strategies_listed_with_citations():
    by = {s["name"]: s for s in mapless.strategies()}
    assert "Theorem 9.3" in by["cone-walk"]["citation"] and "§9" in by["rao-map"]["citation"]
    assert by["cone-walk"]["sensors"] == ["vision"]
    assert "random-polygons" in [f["name"] for f in mapless.families()]


def test_viewer_page_carries_rao_maps_map():
    from mapless.viewer import run_entry, run_page

    s = mapless.generate("random-polygons", 16, seed=1)
    r = mapless.run(s, "rao-map", sensor="vision")
    e = run_entry(r, s)
    m = r.get("strategy_record")["map"]
    assert len(e["map"]["edges"]) == len(m["edges"]) and len(e["map"]["visited"]) == len(m["visited"])
    assert "mv-map" in run_page(r, s)
    assert "map" not in run_entry(mapless.run(s, "bug2", sensor="vision"), s)
