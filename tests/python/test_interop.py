"""Scenes to and from shapely, GeoJSON and occupancy grids; MovingAI maps keep row 0 at the top."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest

import mapless
from conftest import EXAMPLES
from mapless.interop import grid_rects

shapely = pytest.importorskip("shapely")
from shapely.geometry import GeometryCollection, LineString, MultiPolygon, Point, Polygon, box, shape  # noqa: E402


def test_to_shapely_keeps_every_obstacle_in_order():
    for path in sorted(EXAMPLES.glob("*.json")):
        sc = mapless.Scene.load(path)
        gc = sc.to_shapely()
        assert isinstance(gc, GeometryCollection) and len(gc.geoms) == len(sc)
        for g, ob in zip(gc.geoms, sc.obstacles):
            if ob["kind"] == "segment":
                assert isinstance(g, LineString) and g.length > 0
            else:
                assert isinstance(g, Polygon) and g.area > 0 and g.is_valid


def test_shapely_round_trip_is_the_same_scene():
    for path in sorted(EXAMPLES.glob("*.json")):
        sc = mapless.Scene.load(path)
        b = sc.bounds
        back = mapless.Scene.from_shapely(sc.to_shapely(), sc.start, sc.target,
                                          bounds=(b["min"] + b["max"]) if b else None, name=sc.name,
                                          touching=sc.touching)
        assert back.obstacles == sc.obstacles, path.name
        assert back.start == sc.start and back.target == sc.target and back.bounds == sc.bounds


def test_from_shapely_kinds_and_errors():
    sc = mapless.Scene.from_shapely([box(2, -1, 4, 1), Polygon([(6, -1), (8, 0), (6, 1)]),
                                     LineString([(10, -2), (10, 0), (11, 2)]),
                                     MultiPolygon([box(-3, 3, -2, 4), box(-3, -4, -2, -3)])],
                                    Point(0, 0), (14, 0))
    assert [o["kind"] for o in sc.obstacles] == ["rect", "polygon", "segment", "segment", "rect", "rect"]
    r = mapless.run(sc, "bug2")
    assert r.reached
    with pytest.raises(mapless.SceneError, match="holes"):
        mapless.Scene.from_shapely([Polygon([(0, 0), (9, 0), (9, 9), (0, 9)], [[(3, 3), (6, 3), (6, 6), (3, 6)]])],
                                   (-1, -1), (20, 20))
    with pytest.raises(mapless.SceneError, match="overlap"):
        mapless.Scene.from_shapely([box(0, 0, 2, 2), box(1, 1, 3, 3)], (-1, -1), (5, 5))


def test_geo_interface_and_geojson_round_trip(tmp_path):
    for path in sorted(EXAMPLES.glob("*.json")):
        sc = mapless.Scene.load(path)
        gi = sc.__geo_interface__
        assert gi["type"] == "FeatureCollection"
        roles = [f["properties"]["role"] for f in gi["features"]]
        assert roles.count("obstacle") == len(sc) and roles.count("start") == 1 and roles.count("target") == 1
        for f in gi["features"]:  # every geometry is valid GeoJSON that shapely reads
            assert shape(f["geometry"]).is_valid
        out = tmp_path / (path.stem + ".geojson")
        text = sc.to_geojson(out)
        assert json.loads(out.read_text()) == json.loads(text)
        for source in (out, text, gi, sc):
            back = mapless.Scene.from_geojson(source)
            assert back.obstacles == sc.obstacles and back.start == sc.start, path.name
            assert back.target == sc.target and back.bounds == sc.bounds and back.touching == sc.touching
    # plain GeoJSON from elsewhere: obstacles only, start and target given
    fc = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
                                                     "geometry": box(3, -1, 5, 1).__geo_interface__}]}
    sc = mapless.Scene.from_geojson(fc, start=(0, 0), target=(8, 0))
    assert sc.obstacles == [{"kind": "rect", "min": [3.0, -1.0], "max": [5.0, 1.0]}]
    with pytest.raises(mapless.SceneError, match="start and target"):
        mapless.Scene.from_geojson(fc)
    with pytest.raises(mapless.SceneError, match="GeoJSON"):
        mapless.Scene.from_geojson("{not json")


def test_grid_rects_cover_each_blocked_cell_once():
    rng = np.random.default_rng(3)
    for _ in range(50):
        g = rng.random((rng.integers(1, 9), rng.integers(1, 9))) < 0.45
        cover = np.zeros(g.shape, int)
        for r0, c0, r1, c1 in grid_rects(g):
            cover[r0:r1, c0:c1] += 1
        assert (cover == g.astype(int)).all()


def test_from_grid_row_zero_is_at_the_top_and_sealed():
    cells = np.array([[1, 0, 0],
                      [0, 0, 0]], dtype=bool)
    sc = mapless.Scene.from_grid(cells, cell=2.0, start=(5, 1), target=(0.5, 0.5))
    assert sc.touching == "sealed"
    assert sc.bounds == {"min": [0.0, 0.0], "max": [6.0, 4.0]}
    assert sc.obstacles == [{"kind": "rect", "min": [0.0, 2.0], "max": [2.0, 4.0]}]  # top-left
    # two diagonal cells touch at a corner: sealed, so no path through the pinch
    pinch = np.array([[1, 0], [0, 1]], dtype=bool)
    sc = mapless.Scene.from_grid(pinch, start=(0.5, 0.5), target=(1.5, 1.5))
    assert mapless.optimum(sc)["optimum_kind"] == "unreachable"
    with pytest.raises(mapless.SceneError, match="2-D"):
        mapless.Scene.from_grid(np.zeros(4, bool), start=(0, 0), target=(1, 1))


MAPS = os.environ.get("MAPLESS_MAPS", "")


@pytest.mark.skipif(not os.path.isdir(MAPS), reason="MAPLESS_MAPS not set (scripts/test.sh sets it)")
def test_movingai_keeps_row_zero_at_the_top():
    from mapless.movingai import load_movingai

    path = os.path.join(MAPS, "arena.map")
    lines = open(path).read().splitlines()
    h = int(lines[1].split()[1])
    rows = lines[4:4 + h]
    (sc,) = load_movingai(path, query=0)
    occupied = set()
    for ob in sc.obstacles:
        (x0, y0), (x1, y1) = ob["min"], ob["max"]
        for x in range(int(x0), int(x1)):
            for y in range(int(y0), int(y1)):
                occupied.add((x, y))
    for r, row in enumerate(rows):  # file row r is scene y in [h-r-1, h-r]
        for c, ch in enumerate(row):
            assert ((c, h - r - 1) in occupied) == (ch not in ".GS"), (r, c)
    # the same drawing as the grid importer, and the query's start is (sx, H - sy)
    scen = open(os.path.join(MAPS, "arena.scen")).read().splitlines()[1].split()
    assert sc.start == [float(scen[4]), float(h - int(scen[5]))]
    g = mapless.Scene.from_grid(np.array([[ch not in ".GS" for ch in row] for row in rows]),
                                start=sc.start, target=sc.target["at"])
    assert mapless.optimum(g)["optimum"] == pytest.approx(mapless.optimum(sc)["optimum"], rel=1e-12)
