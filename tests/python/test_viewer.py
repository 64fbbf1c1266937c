"""`mapless view`: one self-contained page (no URL to fetch), holding exactly the run's data."""

from __future__ import annotations

import re

import pytest

import mapless
from mapless.cli import main
from mapless.viewer import notebook_html, run_page, store_page
from viewer_util import page_data, room_run, small_store


def _no_external_urls(html: str) -> None:
    # the only URL-like text is the SVG namespace name (never fetched)
    urls = set(re.findall(r"https?://[^\s\"'<>)]+", html))
    assert urls <= {"http://www.w3.org/2000/svg"}, urls
    assert not re.search(r"<link|@import|<img|<iframe|\bsrc=|fetch\(|XMLHttpRequest", html)


def test_run_page_is_self_contained_and_holds_the_run(tmp_path):
    r = room_run()
    html = run_page(r)
    _no_external_urls(html)
    data = page_data(html)
    (e,) = data["runs"]
    assert e["trace"] == r.trace.tolist()
    first = {}
    for ev in r.reveals:
        first.setdefault(ev["obstacle"], ev["trace_index"])
    assert sorted(map(tuple, e["reveals"])) == sorted((i, ob) for ob, i in first.items())
    assert e["contacts"] == r.get("contact_indices")
    sc = data["scenes"][e["scene"]]
    assert len(sc["obstacles"]) == len(r.scene) and sc["start"] == r.scene.start


def test_view_cli_run_file_and_errors(tmp_path, capsys):
    r = room_run()
    rf, sf = tmp_path / "run.json", tmp_path / "scene.json"
    r.save(rf)
    r.scene.save(sf)
    out = tmp_path / "page.html"
    assert main(["view", str(rf), "--scene", str(sf), "-o", str(out)]) == 0
    assert page_data(out.read_text())["runs"][0]["trace"] == r.trace.tolist()
    capsys.readouterr()
    assert main(["view", str(rf), "-o", str(out)]) == 2  # no scene
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--scene" in err
    assert main(["view", str(tmp_path / "missing.json"), "-o", str(out)]) == 2
    assert "missing.json" in capsys.readouterr().err
    wrong = tmp_path / "wrong.json"
    mapless.Scene.from_dict({"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [1, 0]},
                             "obstacles": []}).save(wrong)
    assert main(["view", str(rf), "--scene", str(wrong), "-o", str(out)]) == 2
    assert "is this the run's scene" in capsys.readouterr().err


def test_store_page_lists_every_run_with_filters(tmp_path, capsys):
    db = small_store(str(tmp_path / "r.sqlite"))
    html = store_page(db)
    _no_external_urls(html)
    data = page_data(html)
    assert len(data["runs"]) == 8
    assert {e["family"] for e in data["runs"]} == {"rects-room", "staircase"}
    assert {e["strategy"] for e in data["runs"]} == {"bug2", "greedy"}  # the spec set no parameters
    assert {e["n"] for e in data["runs"]} == {8, 16, 32}
    out = tmp_path / "store.html"
    assert main(["view", db, "-o", str(out), "--run", "1", "--run", "2"]) == 0
    assert [e["id"] for e in page_data(out.read_text())["runs"]] == [1, 2]
    capsys.readouterr()
    assert main(["view", db, "-o", str(out), "--run", "999"]) == 2
    assert "no runs" in capsys.readouterr().err


def test_notebook_repr_is_the_viewer():
    r = room_run()
    h = r._repr_html_()
    assert h is not None and "maplessViewer(document.getElementById('mapless-" in h
    _no_external_urls(h)
    assert mapless.RunResult(r.to_dict())._repr_html_() is None  # no scene: the plain repr
    assert notebook_html(r) != notebook_html(r)  # a fresh element id each time


def test_report_links_each_worst_run_to_its_viewer_page(tmp_path):
    import re as _re

    db = small_store(str(tmp_path / "r.sqlite"))
    out = tmp_path / "report.html"
    assert main(["report", db, "-o", str(out)]) == 0
    page = tmp_path / "report-runs.html"
    text = out.read_text()
    links = _re.findall(r'href="report-runs.html#run=(\d+)"', text)
    figures = text.count("<figure>")
    assert figures >= 4 and len(links) == figures  # every worst-run drawing links to its run
    ids = [e["id"] for e in page_data(page.read_text())["runs"]]
    assert sorted(ids) == sorted({int(i) for i in links})


def test_report_tables_sort_and_filter_in_the_page(tmp_path):
    db = small_store(str(tmp_path / "r.sqlite"))
    out = tmp_path / "report.html"
    assert main(["report", db, "-o", str(out)]) == 0
    text = out.read_text()
    assert text.count('<table class="sortable">') >= 3 and text.count('class="tfilter"') >= 3
    assert "table.sortable" in text  # the inline script
    assert set(re.findall(r"https?://[^\s\"'<>)]+", text)) <= {"http://www.w3.org/2000/svg"}
    assert all(src.startswith("data:image/png;base64,") for src in re.findall(r'src="([^"]*)"', text))


def test_report_progress_counts_every_picture(tmp_path):
    from mapless.bench.report import build, plot_count
    from mapless.bench.store import Store

    db = small_store(str(tmp_path / "r.sqlite"))
    seen = []
    with Store(db, readonly=True) as st:
        build(st, "html", progress=seen.append)
        assert len(seen) == plot_count(st) == 2 * 2 + 2 * 2  # two families: growth + box, two worst runs each


def test_view_of_a_sqlite_file_that_is_not_a_store(tmp_path, capsys):
    import sqlite3

    other = tmp_path / "other.sqlite"
    sqlite3.connect(str(other)).execute("CREATE TABLE t (x)").connection.commit()
    assert main(["view", str(other), "-o", str(tmp_path / "p.html")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a mapless results database" in err and "Traceback" not in err
