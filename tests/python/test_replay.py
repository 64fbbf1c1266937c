"""Replay: the Timeline (what was known at step k), `mapless animate` (GIF, mp4) and its errors."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

import mapless
from mapless.animate import _figure, animate
from mapless.cli import main
from mapless.replay import Timeline


@pytest.fixture(scope="module")
def room_run():
    scene = mapless.generate("rects-room", 32, seed=1)
    return mapless.run(scene, "room-find", sensor="tactile")


def test_timeline_known_and_contacts_follow_the_run_file(room_run):
    r = room_run
    tl = Timeline(r)
    assert tl.steps == len(r.trace) and tl.steps > 50
    first = {}
    for ev in r.reveals:
        first.setdefault(ev["obstacle"], ev["trace_index"])
    assert len(first) >= 5
    for k in range(tl.steps):
        assert tl.known(k) == sorted(ob for ob, i in first.items() if i <= k)
    # contacts are located: one trace index per contact, in order, each where a motion was blocked
    ci = r.get("contact_indices")
    assert len(ci) == r.contacts >= 5 and ci == sorted(ci)
    assert tl.contacts(tl.steps - 1) == ci and tl.contacts(0) == [i for i in ci if i == 0]
    assert tl.walked_at(tl.steps - 1) == pytest.approx(r.walked, rel=1e-12)
    assert tl.ratio_at(tl.steps - 1) == pytest.approx(r.ratio, rel=1e-12)
    assert tl.walked_at(0) == 0.0 and tl.known(-5) == tl.known(0) and tl.known(10**9) == tl.known(tl.steps - 1)


def test_frames_are_evenly_spaced_in_distance(room_run):
    tl = Timeline(room_run)
    fr = tl.frame_steps(50)
    s = np.array([x[2] for x in fr])
    assert len(fr) == 50 and s[0] == 0 and s[-1] == pytest.approx(room_run.walked)
    assert np.allclose(np.diff(s), s[-1] / 49)
    ks = [x[0] for x in fr]
    assert ks == sorted(ks) and ks[-1] == tl.steps - 1
    # the robot's position is on the trace: between trace[k] and trace[k+1]
    for k, p, dist in fr[1:-1]:
        a, b = tl.trace[k], tl.trace[min(k + 1, tl.steps - 1)]
        assert np.hypot(*(p - a)) + np.hypot(*(b - p)) == pytest.approx(np.hypot(*(b - a)), abs=1e-9)
        assert tl.walked[k] - 1e-9 <= dist <= tl.walked[min(k + 1, tl.steps - 1)] + 1e-9


def test_obstacles_appear_in_the_animation_when_revealed(room_run):
    tl = Timeline(room_run)
    fig, update, n = _figure(tl, 40, 0, False, 5.0)
    moments = tl.frame_steps(40)
    seen = []
    for f in range(n):
        update(f)
        drawn = sum(len(c.get_paths()) for c in fig.axes[0].collections)
        seen.append(drawn)
        assert drawn == len(tl.known(moments[f][0])), f
    assert seen[0] < seen[-1] and seen == sorted(seen)
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    for mark in ("known (revealed) obstacle", "start", "target", "trace", "contact", "robot"):
        assert mark in labels, labels
    assert "walked" in fig.axes[0].get_title(loc="left")


def test_animate_cli_writes_a_gif(tmp_path, room_run):
    run_file = tmp_path / "run.json"
    scene_file = tmp_path / "scene.json"
    room_run.save(run_file)
    room_run.scene.save(scene_file)
    out = tmp_path / "run.gif"
    assert main(["animate", str(run_file), "--scene", str(scene_file), "-o", str(out), "--frames", "12"]) == 0
    from PIL import Image

    im = Image.open(out)
    assert im.format == "GIF" and im.n_frames >= 10
    im.seek(0)
    first = np.asarray(im.convert("RGB"), dtype=int)
    im.seek(im.n_frames - 1)
    last = np.asarray(im.convert("RGB"), dtype=int)
    assert np.abs(first - last).sum() > 0  # the trace grew, obstacles appeared


def test_animate_needs_the_scene_and_says_so(tmp_path, room_run, capsys):
    run_file = tmp_path / "run.json"
    room_run.save(run_file)
    assert main(["animate", str(run_file), "-o", str(tmp_path / "x.gif")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--scene" in err and str(run_file) in err


def test_animate_refuses_other_suffixes_and_missing_ffmpeg(tmp_path, room_run, capsys, monkeypatch):
    run_file = tmp_path / "run.json"
    room_run.save(run_file)
    assert main(["animate", str(run_file), "-o", str(tmp_path / "x.avi")]) == 2
    assert ".gif or .mp4" in capsys.readouterr().err
    import mapless.animate as am

    monkeypatch.setattr(am, "ffmpeg_path", lambda: None)
    assert main(["animate", str(run_file), "-o", str(tmp_path / "x.mp4")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "ffmpeg is not installed" in err and "apt-get install ffmpeg" in err


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg not installed (optional: .mp4 output)")
def test_animate_mp4_with_ffmpeg(tmp_path, room_run):
    out = animate(room_run, tmp_path / "run.mp4", frames=10, hold=2)
    import subprocess

    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-show_entries", "stream=nb_read_frames",
                            "-of", "json", out], capture_output=True, text=True)
    assert probe.returncode == 0 and int(json.loads(probe.stdout)["streams"][0]["nb_read_frames"]) == 12


def test_adversary_run_replays_on_its_committed_scene(tmp_path):
    r = mapless.run_adversary("py-wall", 16, "bug2")
    d = r.to_dict()
    tl = Timeline(mapless.RunResult(d))  # no scene given: the run holds the adversary's scene
    assert len(tl.scene) >= 1 and tl.known(tl.steps - 1)
