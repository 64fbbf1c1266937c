"""The viewer in headless Chromium (Debian's `chromium`, driven by Playwright for Python with that
executable; never `playwright install`). scripts/test.sh installs chromium when it is missing and
it runs as root; under CI (CI=true) a missing browser or Playwright is a failure, not a skip.

Each test loads a page written by `mapless view`, steps the slider, and checks that the drawn
trace and the obstacles drawn as known at step k are the run file's; screenshots go to
$MAPLESS_SCREENSHOTS (default: the test's tmp dir)."""

from __future__ import annotations

import os
import shutil

import pytest

from mapless.cli import main
from viewer_util import expected_at, room_run, small_store

CANDIDATES = ("chromium", "chromium-browser", "/usr/bin/chromium", "/usr/lib/chromium/chromium")


def chromium_path():
    exe = os.environ.get("MAPLESS_CHROMIUM")
    if exe:
        return exe if os.path.exists(exe) else None
    for c in CANDIDATES:
        p = shutil.which(c) or (c if os.path.isabs(c) and os.path.exists(c) else None)
        if p:
            return p
    return None


def _need(what: str):
    msg = f"VIEWER BROWSER TEST NOT RUN: {what} (scripts/test.sh installs it as root; apt-get install -y chromium)"
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(msg + " — required under CI")
    pytest.skip(msg)


@pytest.fixture(scope="module")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _need("Playwright for Python is not installed (pip install playwright)")
    exe = chromium_path()
    if exe is None:
        _need("no chromium executable")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, headless=True, args=["--no-sandbox"])
        yield b
        b.close()


def _open(browser, path):
    page = browser.new_page(viewport={"width": 1300, "height": 900})
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.goto("file://" + str(path))
    page.wait_for_selector(".mv-trace")
    return page, errors


def _drawn(page):
    """(trace points, known obstacle ids, unknown ids, visible contacts) as the page draws them."""
    return page.evaluate("""() => {
        const pts = (document.querySelector('.mv-trace').getAttribute('points') || '').trim();
        const trace = pts ? pts.split(/\\s+/).map(p => p.split(',').map(Number)) : [];
        const ids = sel => Array.from(document.querySelectorAll(sel)).map(e => Number(e.dataset.ob)).sort((a, b) => a - b);
        const contacts = Array.from(document.querySelectorAll('.mv-contacts circle'))
            .filter(c => c.style.display !== 'none').length;
        return {trace, known: ids('.mv-ob.mv-known'), unknown: ids('.mv-ob.mv-unknown'), contacts,
                step: Number(document.querySelector('.mv-step').value),
                status: document.querySelector('.mv-status').textContent};
    }""")


def _shots(tmp_path):
    d = os.environ.get("MAPLESS_SCREENSHOTS") or str(tmp_path)
    os.makedirs(d, exist_ok=True)
    return d


def test_run_page_steps_match_the_run_file(browser, tmp_path):
    r = room_run()
    rf, sf, page_file = tmp_path / "run.json", tmp_path / "scene.json", tmp_path / "run.html"
    r.save(rf)
    r.scene.save(sf)
    assert main(["view", str(rf), "--scene", str(sf), "-o", str(page_file)]) == 0
    d = r.to_dict()
    n_ob, last = len(r.scene), len(r.trace) - 1
    page, errors = _open(browser, page_file)
    # opens at the end of the run
    got = _drawn(page)
    assert got["step"] == last and got["trace"] == d["trace"] and "reached" in got["status"]
    reveal_steps = sorted({ev["trace_index"] for ev in d["reveals"]})
    steps = sorted({0, 1, reveal_steps[0], reveal_steps[len(reveal_steps) // 2], reveal_steps[-1] - 1, last // 2, last})
    for k in steps:
        page.locator(".mv-step").fill(str(k))  # the slider, as a user drags it (an input event)
        got = _drawn(page)
        trace, known = expected_at(d, k)
        assert got["step"] == k
        assert got["trace"] == trace, k
        assert got["known"] == known, k
        assert got["unknown"] == sorted(set(range(n_ob)) - set(known)), k
        assert got["contacts"] == sum(1 for i in d["contact_indices"] if i <= k)
        assert f"known {len(known)} / {n_ob}" in got["status"]
    k = reveal_steps[len(reveal_steps) // 2]
    page.locator(".mv-step").fill(str(k))
    page.screenshot(path=os.path.join(_shots(tmp_path), "viewer-run-step.png"), full_page=True)
    # fog of war hides the unknown ones
    page.locator(".mv-fog").check()
    hidden = page.evaluate("() => Array.from(document.querySelectorAll('.mv-ob.mv-unknown'))"
                           ".every(e => getComputedStyle(e).display === 'none')")
    assert hidden
    # play advances the step; pause stops it
    page.locator(".mv-step").fill("0")
    page.locator(".mv-play").click()
    page.wait_for_function("() => Number(document.querySelector('.mv-step').value) > 0")
    page.locator(".mv-play").click()
    s1 = _drawn(page)["step"]
    page.wait_for_timeout(150)
    assert _drawn(page)["step"] == s1
    # zoom (wheel) shrinks the view box, pan (drag) moves it, "fit view" restores it
    vb0 = page.evaluate("() => document.querySelector('.mv-svg').getAttribute('viewBox')")
    box = page.locator(".mv-svg").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, -300)
    vb1 = page.evaluate("() => document.querySelector('.mv-svg').getAttribute('viewBox')")
    assert float(vb1.split()[2]) < float(vb0.split()[2])
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 80, box["y"] + box["height"] / 2 + 40)
    page.mouse.up()
    vb2 = page.evaluate("() => document.querySelector('.mv-svg').getAttribute('viewBox')")
    assert vb2.split()[0] != vb1.split()[0] and vb2.split()[2] == vb1.split()[2]
    page.locator(".mv-reset").click()
    assert page.evaluate("() => document.querySelector('.mv-svg').getAttribute('viewBox')") == vb0
    assert errors == []


def test_store_page_filters_and_opens_runs(browser, tmp_path):
    db = small_store(str(tmp_path / "r.sqlite"))
    page_file = tmp_path / "store.html"
    assert main(["view", db, "-o", str(page_file)]) == 0
    page, errors = _open(browser, page_file)
    visible = "() => Array.from(document.querySelectorAll('.mv-runs tbody tr')).filter(r => r.style.display !== 'none').length"
    assert page.evaluate(visible) == 8
    page.select_option(".mv-filter-family", "staircase")
    assert page.evaluate(visible) == 4
    page.select_option(".mv-filter-strategy", "greedy")
    assert page.evaluate(visible) == 2
    page.select_option(".mv-filter-n", "16")
    assert page.evaluate(visible) == 1
    row = page.locator(".mv-runs tbody tr:visible")
    rid = int(row.get_attribute("data-run"))
    row.click()
    assert page.evaluate("() => document.getElementById('mapless-viewer').dataset.run") == str(rid)
    from mapless.bench.store import Store

    with Store(db, readonly=True) as st:
        d = st.run_result(rid)
    k = len(d["trace"]) // 2
    page.locator(".mv-step").fill(str(k))
    got = _drawn(page)
    trace, known = expected_at(d, k)
    assert got["trace"] == trace and got["known"] == known
    page.screenshot(path=os.path.join(_shots(tmp_path), "viewer-store.png"), full_page=True)
    # #run=ID opens that run
    page2, errors2 = _open(browser, f"{page_file}#run=3")
    assert page2.evaluate("() => document.getElementById('mapless-viewer').dataset.run") == "3"
    assert errors == [] and errors2 == []
