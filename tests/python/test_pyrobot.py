"""The Python robot (mapless.World / Robot) and strategies written in Python.

- Bug2 written in Python (examples/strategies/bug2.py) walks exactly the Rust bug2's path on the
  property-test scenes (the core's own generator, `_core.property_scene`) under both sensors.
- A strategy cannot reach the hidden scene through the obvious doors.
- Outcomes are judged by the world, budgets end every run, parameters are the core's rules.
"""

import copy
import gc
import json
import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

import mapless
from mapless import BudgetExhausted, ConfigError, Param, Until, World, _core

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUG2 = os.path.join(REPO, "examples", "strategies", "bug2.py") + ":Bug2"
MAPLESS = os.path.join(os.path.dirname(sys.executable), "mapless")


@pytest.mark.parametrize("sensor", ["vision", "tactile"])
def test_python_bug2_walks_the_rust_bug2_path_on_the_property_scenes(sensor):
    runs = 0
    for seed in range(600):
        scene = mapless.Scene.from_dict(_core.property_scene(seed))
        for turn in (["left", "right"] if seed % 10 == 0 else ["left"]):
            a = mapless.run(scene, "bug2", sensor=sensor, seed=seed, optimum=False, turn=turn)
            b = mapless.run(scene, BUG2, sensor=sensor, seed=seed, optimum=False, turn=turn)
            assert b.reason == a.reason, f"seed {seed} {turn}: {b.reason} vs {a.reason}"
            assert b.trace.shape == a.trace.shape, f"seed {seed} {turn}: {b.trace.shape} vs {a.trace.shape}"
            assert np.abs(b.trace - a.trace).max() <= 1e-12 * max(1.0, np.abs(a.trace).max()), f"seed {seed}"
            assert (b.walked, b.motions, b.contacts) == (a.walked, a.motions, a.contacts), f"seed {seed}"
            runs += 1
    assert runs == 660


@pytest.mark.parametrize("sensor", ["vision", "tactile"])
def test_python_bug2_walks_the_rust_path_on_sealed_grids_and_proves_the_same_targets_unreachable(sensor):
    # The sealed-grid property test's scenes (grid rects only, touching: sealed), where pockets wall
    # targets off: Bug2's "unreachable" (back at the hit point) must come out of the Python one too.
    # The rings of four touching rects round the start or the target are world_property.rs's.
    def overlap(o, q):
        return all(max(o["min"][k], q["min"][k]) < min(o["max"][k], q["max"][k]) for k in (0, 1))

    reasons = set()
    for seed in range(300):
        d = _core.property_scene(10_000 + seed, True)
        d["obstacles"] = [o for o in d["obstacles"] if o["kind"] == "rect"]
        if seed % 2 == 0:
            cx, cy = d["start"] if seed % 4 == 0 else d["target"]["at"]
            cx, cy, r = float(round(cx)), float(round(cy)), 2.0 + seed % 3
            gap = 1.0 if seed % 3 == 0 else 0.0
            ring = [((cx - r, cy - r), (cx + r, cy - r + 1)), ((cx - r, cy + r - 1), (cx + r - gap, cy + r)),
                    ((cx - r, cy - r + 1), (cx - r + 1, cy + r - 1)), ((cx + r - 1, cy - r + 1), (cx + r, cy + r - 1))]
            ring = [{"kind": "rect", "min": list(a), "max": list(b)} for a, b in ring]
            d["obstacles"] = [o for o in d["obstacles"] if not any(overlap(o, q) for q in ring)] + ring
        d["touching"] = "sealed"
        try:
            scene = mapless.Scene.from_dict(d)
        except mapless.SceneError:
            continue
        a = mapless.run(scene, "bug2", sensor=sensor, optimum=False)
        b = mapless.run(scene, BUG2, sensor=sensor, optimum=False)
        assert (b.reason, b.walked, b.trace.shape) == (a.reason, a.walked, a.trace.shape), f"seed {seed}"
        assert np.array_equal(a.trace, b.trace), f"seed {seed}"
        reasons.add(a.reason.split(":")[0])
    assert reasons == {"reached", "unreachable"}


def test_python_bug2_against_the_adversary_walks_the_rust_path():
    a = mapless.run_adversary("py-wall", 64, "bug2")
    b = mapless.run_adversary("py-wall", 64, BUG2)
    assert a.reached and b.reached
    assert np.array_equal(a.trace, b.trace)
    assert b.get("final_scene") == a.get("final_scene") and b.optimum == a.optimum


def test_the_property_scene_helper_is_the_core_generator():
    s = _core.property_scene(3)
    assert s["name"] == "random-3" and "bounds" not in s
    assert _core.property_scene(5)["bounds"] == {"min": [-30.0, -30.0], "max": [30.0, 30.0]}  # seed % 4 == 1
    assert _core.property_scene(3) == s and _core.property_scene(4) != s


# -- no peeking ---------------------------------------------------------------------------------

#: A hidden obstacle far above a long wall: never touched, never in sight from below the wall.
HIDDEN = {"kind": "rect", "min": [17.3125, 29.0625], "max": [19.4375, 31.8125]}
HIDDEN_NUMBERS = {17.3125, 29.0625, 19.4375, 31.8125, 18.375, 30.4375}
PEEK_SCENE = {
    "format": "mapless/scene@1", "name": "peek", "start": [0, 0], "target": {"kind": "point", "at": [10, 0]},
    "obstacles": [{"kind": "rect", "min": [3, -1], "max": [4, 1]},
                  {"kind": "rect", "min": [-50, 5], "max": [50, 6]}, HIDDEN],
}


def _numbers(x, depth=0, seen=None):
    """Every float reachable from x (containers, arrays, attributes of mapless objects)."""
    seen = set() if seen is None else seen
    if id(x) in seen or depth > 6:
        return
    seen.add(id(x))
    if isinstance(x, bool):
        return
    if isinstance(x, (int, float, np.floating, np.integer)):
        yield float(x)
    elif isinstance(x, np.ndarray):
        yield from (float(v) for v in x.ravel())
    elif isinstance(x, str):
        for tok in x.replace("(", " ").replace(")", " ").replace(",", " ").replace("[", " ").replace("]", " ").split():
            try:
                yield float(tok)
            except ValueError:
                pass
    elif isinstance(x, dict):
        for k, v in x.items():
            yield from _numbers(k, depth + 1, seen)
            yield from _numbers(v, depth + 1, seen)
    elif isinstance(x, (list, tuple, set, frozenset)):
        for v in x:
            yield from _numbers(v, depth + 1, seen)
    elif type(x).__module__.startswith("mapless"):
        yield from _numbers(repr(x), depth + 1, seen)
        for name in dir(x):
            if name.startswith("__") or name in ("finish", "move_to", "follow"):
                continue
            try:
                v = getattr(x, name)
                if callable(v):
                    v = v()
            except Exception:
                continue
            yield from _numbers(v, depth + 1, seen)


def _probe(robot, world_handles):
    """Everything a strategy can reach without moving: attributes, zero-argument methods,
    __dict__, gc referents, pickling, copying, and the binding's functions called on the handles."""
    found = []
    for obj in [robot, *world_handles]:
        found += list(_numbers(obj))
        assert not hasattr(obj, "__dict__") or not any(
            isinstance(v, (dict, list, str)) and set(_numbers(v)) & HIDDEN_NUMBERS for v in vars(obj).values())
        for ref in gc.get_referents(obj):
            if ref is type(obj):
                continue
            found += list(_numbers(ref))
        for attempt in (pickle.dumps, copy.copy, copy.deepcopy, lambda o: o.__reduce_ex__(2)):
            try:
                out = attempt(obj)
            except Exception:
                continue
            found += list(_numbers(out if not isinstance(out, bytes) else out.decode("latin-1")))
    for name in dir(_core):
        fn = getattr(_core, name)
        if not callable(fn) or isinstance(fn, type):
            continue
        for h in [robot, *world_handles]:
            try:
                found += list(_numbers(fn(h)))
            except Exception:
                pass
    return found


@pytest.mark.parametrize("sensor", ["vision", "tactile"])
def test_a_python_strategy_cannot_reach_the_hidden_obstacle(sensor):
    world = World(PEEK_SCENE, sensor=sensor)
    seen = {}

    class Peeker:
        def navigate(self, robot, rng):
            assert not hasattr(robot, "__dict__")
            with pytest.raises((TypeError, pickle.PicklingError)):
                pickle.dumps(robot)
            assert gc.get_referents(robot) in ([], [type(robot)])
            seen["before"] = _probe(robot, [world, world._w, rng])
            stop = robot.move_to(robot.target_point)    # touches the near rect, sees the wall
            robot.follow("left", [Until.line(robot.position, robot.target_point), Until.full_loop()])
            robot.look()
            seen["after"] = _probe(robot, [world, world._w, rng])
            seen["known"] = sorted(k.id for k in robot.known())
            seen["stop"] = stop.kind
            return "failed: only looking"

    r = world.run(Peeker)
    assert seen["stop"] == "contact"
    for k in ("before", "after"):
        assert seen[k], "the probe found nothing at all: it is not looking"
        assert not set(seen[k]) & HIDDEN_NUMBERS, f"{k}: a hidden coordinate leaked: {set(seen[k]) & HIDDEN_NUMBERS}"
    # Under vision the robot knows what it saw (the near rect, the long wall), never obstacle 2.
    assert seen["known"] == ([0, 1] if sensor == "vision" else [])
    assert 3.0 in seen["after"] and (4.0 in seen["after"] or sensor == "tactile")  # sensed geometry does show
    assert r.reason.startswith("failed: only looking")
    # After the run the robot is dead: a reference kept by the strategy moves and senses nothing.
    robot = world.robot()
    with pytest.raises(mapless.MaplessError):
        robot.position
    with pytest.raises(mapless.MaplessError):
        robot.look()


def test_the_world_keeps_no_scene_attribute():
    world = World(PEEK_SCENE)
    assert not hasattr(world, "__dict__")
    assert set(type(world).__slots__) == {"_w", "_sensor", "_seed", "_scene_name"}
    public = {n for n in dir(world._w) if not n.startswith("__")}
    assert public == {"robot", "scene_name", "finished", "finish", "adversary"}
    public = {n for n in dir(world.robot()) if not n.startswith("__")}
    assert public == {"position", "target", "target_point", "bounds", "sensor", "walked", "contacts", "motions",
                      "reached", "budget_exhausted", "distance_left", "trace", "move_to", "follow", "free_toward",
                      "into_touched", "in_contact", "touch", "look", "known", "ray_distances", "occupancy"}


# -- outcomes, budgets, parameters --------------------------------------------------------------

ROOM = {"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [10, 0]},
        "obstacles": [{"kind": "rect", "min": [4, -1], "max": [6, 2]}]}


class Quitter:
    def navigate(self, robot, rng):
        return "reached"   # a claim the world does not believe


class Unreach:
    def navigate(self, robot, rng):
        return mapless.Outcome("unreachable", "said so")


class Restless:
    """Ignores the budget answer and keeps moving."""

    def navigate(self, robot, rng):
        while True:
            robot.move_to(robot.position + rng.normal(size=2))


class Looker:
    """Never moves, never stops sensing."""

    def navigate(self, robot, rng):
        while True:
            robot.free_toward((1.0, 0.0))


class Liar:
    def navigate(self, robot, rng):
        return 42


def test_the_world_judges_the_outcome():
    assert World(ROOM).run(Quitter).reason == "failed: strategy stopped before the target"
    assert World(ROOM).run(Unreach).reason == "unreachable: said so"
    with pytest.raises(TypeError, match="navigate\\(\\) returned 42"):
        World(ROOM).run(Liar)


def test_every_python_run_ends_within_its_budget():
    r = World(ROOM, max_distance=50.0).run(Restless)
    assert not r.reached and r.reason == "budget: the strategy moved again after a motion answered budget"
    assert r.walked <= 50.0 + 1e-9
    r = World(ROOM, max_motions=10).run(Looker)
    assert r.reason.startswith("budget: more than 1000100 robot calls") and r.motions == 0


def test_rng_is_seeded_from_the_run_seed():
    class Walker:
        def navigate(self, robot, rng):
            for _ in range(5):
                robot.move_to(robot.position + rng.uniform(-1, 1, size=2))
            return "failed: random walk"

    a, b, c = (World(ROOM, seed=s).run(Walker) for s in (7, 7, 8))
    assert np.array_equal(a.trace, b.trace) and not np.array_equal(a.trace, c.trace)


def test_declared_parameters_follow_the_core_rules():
    class P:
        params = [Param.float("step", 1.0, min=0.0, max=5.0, help="h"), Param.choice("hand", ["l", "r"], "l"),
                  Param.int("k", 2, min=1), Param.bool("flag", False)]

        def __init__(self, **kw):
            self.kw = kw

        def navigate(self, robot, rng):
            return "failed: " + json.dumps(self.kw, sort_keys=True)

    r = World(ROOM).run(P, step="2.5", k=3)
    assert r.params == {"flag": False, "hand": "l", "k": 3, "step": 2.5}
    assert json.loads(r.reason[len("failed: "):]) == r.params
    for bad, msg in [({"step": 9}, "above the maximum 5"), ({"hand": "x"}, "expected one of"),
                     ({"k": 1.5}, "expected an integer"), ({"nope": 1}, 'unknown parameter "nope"')]:
        with pytest.raises(ConfigError, match=msg):
            World(ROOM).run(P, **bad)
    with pytest.raises(ConfigError, match="params\\[0\\]: default"):
        class Bad:
            params = [Param.float("x", 9.0, max=1.0)]

            def navigate(self, robot, rng):
                pass
        World(ROOM).run(Bad)


def test_a_reference_runs_through_mapless_run_and_records_itself(tmp_path):
    r = mapless.run(ROOM, BUG2, sensor="vision", seed=3, turn="right")
    assert r.reached and r.strategy == BUG2 and r.seed == 3 and r.params == {"turn": "right"}
    py = r.get("python")
    assert py["label"] == "bug2-py" and py["class"] == "Bug2" and py["version"] == "1" and len(py["source_sha256"]) == 64
    assert r.get("version") == mapless.__version__ and r.optimum is not None and r.ratio >= 1.0
    r.save(tmp_path / "r.json")
    assert mapless.RunResult.load(tmp_path / "r.json").get("python") == py
    with pytest.raises(ConfigError, match="does not support the vision sensor"):
        (tmp_path / "t.py").write_text("class T:\n    sensors = ['tactile']\n    def navigate(self, robot, rng):\n        pass\n")
        mapless.run(ROOM, f"{tmp_path / 't.py'}:T", sensor="vision")


def test_a_module_reference_imports_from_the_current_directory(tmp_path, monkeypatch):
    (tmp_path / "mystrat.py").write_text(
        "class Straight:\n    def navigate(self, robot, rng):\n        robot.move_to(robot.target_point)\n")
    monkeypatch.chdir(tmp_path)
    r = mapless.run({"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [3, 4]},
                     "obstacles": []}, "mystrat:Straight")
    assert r.reached and r.walked == 5.0


@pytest.mark.parametrize("ref,msg", [("nosuchmod_xyz:Foo", "cannot import nosuchmod_xyz"),
                                     ("examples/strategies/nope.py:Bug2", "no such file"),
                                     ("examples/strategies/bug2.py:Nope", "has no class Nope"),
                                     ("examples/strategies/bug2.py:Param", "Param")])
def test_a_bad_reference_is_one_line_exit_2(ref, msg):
    p = subprocess.run([MAPLESS, "run", os.path.join(REPO, "examples", "scenes", "room.json"), "--strategy", ref],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1 and msg in p.stderr and "Traceback" not in p.stderr


def test_cli_run_with_a_python_strategy(tmp_path):
    out = tmp_path / "run.json"
    p = subprocess.run([MAPLESS, "run", "examples/scenes/wall.json", "--strategy", "examples/strategies/bug2.py:Bug2",
                        "--param", "turn=right", "--out", str(out)], capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr
    rust = mapless.run(os.path.join(REPO, "examples/scenes/wall.json"), "bug2", turn="right")
    d = json.loads(out.read_text())
    assert d["strategy"] == "examples/strategies/bug2.py:Bug2" and d["params"] == {"turn": "right"}
    assert d["walked"] == rust.walked and d["python"]["label"] == "bug2-py"


def test_driving_the_robot_by_hand():
    world = World(ROOM, sensor="vision")
    robot = world.robot()
    stop = robot.move_to(np.array([10.0, 0.0]))
    assert stop.kind == "contact" and np.array_equal(stop.touch.point, [4.0, 0.0])
    assert np.array_equal(stop.touch.normal, [-1.0, 0.0]) and stop.touch.obstacle.id == 0
    stop = robot.follow("right", [Until.corner()])
    assert stop.kind == "met" and stop.index == 0 and stop.until == Until.corner()
    assert np.array_equal(robot.position, [4.0, 2.0])
    rays = robot.ray_distances(8, 100.0)   # on the corner: rays along or away from the rect read past it
    assert rays.shape == (8,) and rays[7] == 0.0 and (rays[:7] == 100.0).all()
    r = world.finish("by-hand", "failed: by hand")
    assert r.reason == "failed: by hand" and r.trace.shape == (3, 2) and world.finished
    with pytest.raises(mapless.MaplessError):
        world.finish()


# -- everywhere a Rust strategy runs --------------------------------------------------------------

def test_a_python_strategy_in_a_bench_spec_matches_the_rust_bug2(tmp_path):
    import shutil
    import sqlite3

    shutil.copy(os.path.join(REPO, "examples", "strategies", "bug2.py"), tmp_path / "mybug2.py")
    spec = tmp_path / "spec.toml"
    spec.write_text('name = "t"\nsensors = ["tactile"]\nseeds = 2\n'
                    '[[strategies]]\nname = "bug2"\n'
                    '[[strategies]]\nname = "mybug2.py:Bug2"\nparams = { turn = ["left", "right"] }\n'
                    '[[families]]\nname = "rects-wall"\nn = [16, 32]\n')
    db = tmp_path / "r.sqlite"
    p = subprocess.run([MAPLESS, "bench", str(spec), "--db", str(db), "--jobs", "2"], capture_output=True, text=True,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    rows = sqlite3.connect(db).execute("select strategy, params, n, seed, walked, reached, reason from runs").fetchall()
    py = {(json.loads(r[1]).get("turn"), r[2], r[3]): r for r in rows if r[0] == "mybug2.py:Bug2"}
    rust = {(r[2], r[3]): r for r in rows if r[0] == "bug2"}
    assert len(py) == 8 and len(rust) == 4
    for (turn, n, seed), r in py.items():
        assert r[5] == 1, r[6]
        if turn == "left":
            assert r[4] == rust[(n, seed)][4]
    bad = tmp_path / "bad.toml"
    bad.write_text(spec.read_text().replace("mybug2.py:Bug2", "nope.py:Bug2"))
    p = subprocess.run([MAPLESS, "bench", str(bad), "--db", str(tmp_path / "b.sqlite")], capture_output=True, text=True,
                       cwd=tmp_path)
    assert p.returncode == 2 and "strategies[1].name" in p.stderr and "no such file" in p.stderr


def test_a_python_strategy_in_experiment_growth_versus(tmp_path):
    out = tmp_path / "cmp.json"
    p = subprocess.run([MAPLESS, "experiment", "growth", "--strategy", "wall-sweep", "--family", "rects-wall",
                        "--n", "16..64", "--seeds", "2", "--versus", "bug2",
                        "--versus", "examples/strategies/bug2.py:Bug2:turn=left", "--json", str(out)],
                       capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stderr + p.stdout
    d = json.loads(out.read_text())
    labels = [e["label"] for e in d["entries"]]
    assert labels == ["wall-sweep", "bug2", "examples/strategies/bug2.py:Bug2 (turn=left)"]
    assert d["walked"][1] == d["walked"][2]          # the Python Bug2 walks the Rust bug2's distances
    p = subprocess.run([MAPLESS, "experiment", "growth", "--strategy", "examples/strategies/bug2.py:Nope",
                        "--family", "rects-wall", "--n", "16..32"], capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 2 and "--strategy" in p.stderr and "has no class Nope" in p.stderr


def test_split_spec_keeps_the_reference_whole():
    from mapless.pystrategy import split_spec

    assert split_spec("wall-sweep:W=2") == ("wall-sweep", "W=2")
    assert split_spec("examples/strategies/bug2.py:Bug2") == ("examples/strategies/bug2.py:Bug2", "")
    assert split_spec("examples/strategies/bug2.py:Bug2:turn=right") == ("examples/strategies/bug2.py:Bug2", "turn=right")
    assert split_spec("pkg.mod:Cls:a=1,b=2") == ("pkg.mod:Cls", "a=1,b=2")


def test_world_run_takes_a_class_an_instance_or_a_reference_and_checks_the_sensor():
    import importlib.util

    spec = importlib.util.spec_from_file_location("bug2_example", BUG2.rsplit(":", 1)[0])
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rust = mapless.run(ROOM, "bug2", turn="right")
    by_class = World(ROOM).run(mod.Bug2, turn="right")
    by_instance = World(ROOM).run(mod.Bug2(turn="right"))
    by_ref = World(ROOM).run(BUG2, turn="right")
    for r in (by_class, by_ref, by_instance):  # an instance's parameters are read from its attributes
        assert np.array_equal(r.trace, rust.trace) and r.params == {"turn": "right"}
    assert by_class.strategy == "bug2_example:Bug2" and by_class.get("python")["label"] == "bug2-py"

    class TouchOnly:
        sensors = ["tactile"]

        def navigate(self, robot, rng):
            pass

    with pytest.raises(ConfigError, match="does not support the vision sensor"):
        World(ROOM, sensor="vision").run(TouchOnly)
    with pytest.raises(ConfigError, match="World.run takes a Python strategy"):
        World(ROOM).run("bug2")
