"""numpy arrays and scalars are accepted wherever coordinates and numbers are, and coordinates
come back as numpy arrays (issue 15: numpy coordinates used to raise `ndarray is not JSON
serializable`)."""

import json

import numpy as np
import pytest

import mapless
from mapless import Until, World, experiment

NP_SCENE = {
    "format": "mapless/scene@1",
    "start": np.array([0.0, 0.0]),
    "target": {"kind": "point", "at": np.array([10, 0], dtype=np.int64)},
    "bounds": {"min": np.array([-20.0, -20.0]), "max": np.array([20.0, 20.0])},
    "obstacles": [
        {"kind": "rect", "min": np.array([4.0, -1.0]), "max": [np.float64(6.0), np.float32(2.0)]},
        {"kind": "polygon", "vertices": np.array([[10.0, 5.0], [14.0, 5.0], [12.0, 8.0]])},
        {"kind": "segment", "from": np.array([-5.0, -5.0]), "to": (np.int32(-5), np.int64(5))},
    ],
}
PLAIN = json.loads(json.dumps(NP_SCENE, default=lambda x: x.tolist() if hasattr(x, "tolist") else x))


def test_scenes_take_numpy_coordinates():
    s = mapless.Scene.from_dict(NP_SCENE)
    assert s == mapless.Scene.from_dict(PLAIN)
    assert json.loads(s.to_json()) == json.loads(mapless.Scene.from_dict(PLAIN).to_json())


def test_run_optimum_generate_and_adversary_take_numpy_numbers():
    a = mapless.run(NP_SCENE, "bug2", seed=np.int64(3))
    b = mapless.run(PLAIN, "bug2", seed=3)
    assert a.seed == 3 and np.array_equal(a.trace, b.trace) and isinstance(a.trace, np.ndarray)
    assert mapless.optimum(NP_SCENE)["optimum"] == mapless.optimum(PLAIN)["optimum"]
    w = mapless.run(mapless.generate("rects-wall", np.int64(32), seed=np.int64(1), density=np.float64(0.2)),
                    "wall-sweep", max_distance=np.float64(1e6), max_motions=np.int64(10**6))
    assert w.reached
    r = mapless.run_adversary("py-wall", np.int64(32), "wall-sweep", seed=np.uint8(0))
    assert r.reached
    assert mapless.run(PLAIN, "bug2", turn=np.str_("right")).params == {"turn": "right"}


def test_run_files_with_numpy_fields_write_as_json(tmp_path):
    r = mapless.run(NP_SCENE, "bug2")
    d = r.to_dict()
    d["extra"] = {"p": np.array([1.5, 2.5]), "k": np.int64(2)}
    again = mapless.RunResult.from_dict(d)
    assert json.loads(again.to_json())["extra"] == {"p": [1.5, 2.5], "k": 2}


def test_the_python_robot_takes_and_gives_numpy():
    world = World(NP_SCENE, sensor="vision", seed=np.int64(0))
    robot = world.robot()
    p = robot.position
    assert isinstance(p, np.ndarray) and p.dtype == np.float64 and p.shape == (2,)
    stop = robot.move_to(np.array([10.0, 0.0]))
    assert stop.kind == "contact" and isinstance(stop.touch.point, np.ndarray)
    assert robot.free_toward(np.array([0, 0], dtype=np.int32)) and not robot.into_touched(np.float32([0, 0]))
    stop = robot.follow("left", [Until.line(np.array([0.0, 0.0]), robot.target_point), Until.point(stop.touch.point)])
    assert stop.kind == "met"
    assert isinstance(robot.trace, np.ndarray) and robot.trace.shape[1] == 2
    assert all(isinstance(k.outline, np.ndarray) for k in robot.known())
    lo, hi = robot.bounds
    assert lo.tolist() == [-20.0, -20.0] and hi.tolist() == [20.0, 20.0]
    with pytest.raises(ValueError, match="move_to: expected two numbers"):
        robot.move_to(np.zeros(3))


def test_experiments_take_numpy_sizes_and_seeds():
    fit = experiment.growth("bug2", "rects-wall", np.array([16, 32]), seeds=np.int64(2))
    assert fit.ns == [16.0, 32.0] and all(isinstance(x, float) for x in fit.ns)
    cmp = experiment.compare([experiment.Entry("bug2"), experiment.Entry("greedy")], "rects-wall",
                             np.array([16.0, 32.0]), seeds=np.int64(1))
    assert cmp.ns == [16.0, 32.0]
