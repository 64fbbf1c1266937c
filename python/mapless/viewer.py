"""Runs in a browser: one self-contained HTML page (inline SVG + a little JS, no server, no CDN,
no external URL), or a notebook cell.

- :func:`run_page` — one run: play/pause, a step slider, zoom (wheel) and pan (drag), obstacles
  known at the step filled and outlined in orange, the ones not yet known dashed (or hidden:
  "fog of war"), contacts, the walked distance and the ratio so far.
- :func:`store_page` — every run of a results store (or some of them, ``ids``), with a list to
  pick from filtered by family, strategy and n. ``#run=ID`` in the page's address opens run ID.
- :func:`notebook_html` — the viewer as a notebook cell (``RunResult._repr_html_``).

The page's JavaScript is ``mapless/data/viewer.js`` (and its style ``viewer.css``); the data it
reads comes from :class:`mapless.replay.Timeline`, so the page, the animation and the tests
agree on what is known at step k.
"""

from __future__ import annotations

import hashlib
import html
import json
import os
import uuid
from typing import Any, Dict, Iterable, List, Optional, Tuple

from .replay import Timeline
from .result import RunResult
from .scene import PathLike, Scene, wall_line

__all__ = ["run_page", "store_page", "notebook_html", "viewer_data", "run_entry", "write_page"]

_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def _asset(name: str) -> str:
    with open(os.path.join(_DATA, name), encoding="utf-8") as f:
        return f.read()


def _box(scene: Scene, trace: Any) -> Tuple[float, float, float, float]:
    x0, y0, x1, y1 = scene.extent()
    if len(trace):
        x0, y0 = min(x0, float(trace[:, 0].min())), min(y0, float(trace[:, 1].min()))
        x1, y1 = max(x1, float(trace[:, 0].max())), max(y1, float(trace[:, 1].max()))
    pad = 0.04 * max(x1 - x0, y1 - y0, 1e-9)
    return x0 - pad, y0 - pad, x1 + pad, y1 + pad


def _scene_data(scene: Scene, box: Tuple[float, float, float, float]) -> Dict[str, Any]:
    d = scene.to_dict()
    b = d.get("bounds")
    t = d["target"]
    if t["kind"] == "wall":
        seg = wall_line(t, box)
        target: Dict[str, Any] = {"kind": "wall", "seg": [list(seg[0]), list(seg[1])] if seg else [[0, 0], [0, 0]]}
    else:
        target = {"kind": "point", "at": list(t["at"][:2])}
    return {
        "name": scene.label(200),
        "bounds": (list(b["min"][:2]) + list(b["max"][:2])) if b else None,
        "obstacles": [{"kind": "seg" if k == "segment" else "poly", "pts": [list(p) for p in pts]}
                      for k, pts in scene.outlines()],
        "start": list(d["start"][:2]),
        "target": target,
    }


def run_entry(run: RunResult, scene: Optional[Scene] = None, run_id: Any = 1, scenes: Optional[Dict[str, Any]] = None,
              **meta: Any) -> Dict[str, Any]:
    """One run for the viewer; its scene is added to ``scenes`` (keyed by content) if given."""
    tl = Timeline(run, scene)
    box = _box(tl.scene, tl.trace)
    sd = _scene_data(tl.scene, box)
    key = hashlib.sha256(json.dumps(sd, sort_keys=True).encode()).hexdigest()[:16]
    if scenes is not None:
        scenes.setdefault(key, sd)
    e = tl.to_dict()
    e.update({"id": run_id, "scene": key, "box": list(box), "family": meta.pop("family", None) or "scene file",
              "n": meta.pop("n", len(tl.scene))})
    e.update(meta)
    return e


def viewer_data(entries: List[Dict[str, Any]], scenes: Dict[str, Any], title: str = "mapless") -> Dict[str, Any]:
    return {"title": title, "scenes": scenes, "runs": entries, "hash": True}


def _json(data: Dict[str, Any]) -> str:
    # safe inside <script>: no "</" (closing tag) and no HTML comment openers
    return json.dumps(data, separators=(",", ":")).replace("</", "<\\/").replace("<!--", "<\\!--")


def _page(data: Dict[str, Any], title: str) -> str:
    return (
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
        f"<title>{html.escape(title)}</title><style>body{{margin:12px}}{_asset('viewer.css')}</style></head><body>\n"
        '<div id="mapless-viewer"></div>\n'
        f"<script>\n{_asset('viewer.js')}\n</script>\n"
        f'<script id="mapless-data" type="application/json">{_json(data)}</script>\n'
        "<script>maplessViewer(document.getElementById('mapless-viewer'), "
        "JSON.parse(document.getElementById('mapless-data').textContent));</script>\n"
        "</body></html>\n"
    )


def run_page(run: RunResult, scene: Optional[Scene] = None, title: Optional[str] = None) -> str:
    """The HTML page of one run (``scene``: see :class:`mapless.replay.Timeline`)."""
    scenes: Dict[str, Any] = {}
    e = run_entry(run, scene, 1, scenes)
    t = title or e["label"]
    return _page(viewer_data([e], scenes, t), t)


def notebook_html(run: RunResult, scene: Optional[Scene] = None) -> str:
    """The viewer as a self-contained notebook cell (a unique element id, the script inline)."""
    scenes: Dict[str, Any] = {}
    e = run_entry(run, scene, 1, scenes)
    data = viewer_data([e], scenes, e["label"])
    data["hash"] = False
    uid = "mapless-" + uuid.uuid4().hex[:12]
    return (f"<style>{_asset('viewer.css')}</style><div id=\"{uid}\"></div>"
            f"<script>{_asset('viewer.js')}\nmaplessViewer(document.getElementById('{uid}'), {_json(data)});</script>")


def store_entries(db: PathLike, ids: Optional[Iterable[int]] = None) -> Tuple[List[Dict[str, Any]], Dict[str, Any]]:
    """Viewer entries for the runs of a results store (all of them, or ``ids``)."""
    from .bench.store import Store, _blob

    want = None if ids is None else {int(i) for i in ids}
    entries: List[Dict[str, Any]] = []
    scenes: Dict[str, Any] = {}
    scene_cache: Dict[str, Scene] = {}
    with Store(os.fspath(db), readonly=True) as st:
        cols = ["id", "family", "scene", "scene_hash", "strategy", "sensor", "params", "n", "seed"]
        for r in st.rows(cols):
            if want is not None and r["id"] not in want:
                continue
            raw = st.conn.execute("SELECT run FROM runs WHERE id = ?", (r["id"],)).fetchone()[0]
            if raw is None or not r["scene_hash"]:
                continue
            d = _blob(raw, f"runs.run of run {r['id']}")
            if r["scene_hash"] not in scene_cache:
                sd = st.scene(r["scene_hash"])
                if sd is None:
                    continue
                scene_cache[r["scene_hash"]] = Scene.from_dict(sd)
            run = RunResult.from_dict(d, scene=scene_cache[r["scene_hash"]])
            params = json.loads(r["params"] or "{}")
            strategy = r["strategy"] + ("" if not params else "[" + ",".join(f"{k}={v}" for k, v in sorted(params.items())) + "]")
            entries.append(run_entry(run, None, r["id"], scenes, family=r["family"], n=r["n"], strategy=strategy,
                                     label=f"run {r['id']}: {r['scene']} {run.summary(label='')}".replace("  ", " ")))
    return entries, scenes


def store_page(db: PathLike, ids: Optional[Iterable[int]] = None, title: Optional[str] = None) -> str:
    """The HTML page of a results store's runs, with the run list and its filters."""
    entries, scenes = store_entries(db, ids)
    t = title or f"mapless runs: {os.path.basename(os.fspath(db))}"
    return _page(viewer_data(entries, scenes, t), t)


def write_page(path: PathLike, text: str) -> str:
    p = os.fspath(path)
    d = os.path.dirname(p)
    if d:
        os.makedirs(d, exist_ok=True)
    from .atomic import atomic_write

    with atomic_write(p) as f:
        f.write(text)
    return p
