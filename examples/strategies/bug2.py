"""Bug2 written in Python: Lumelsky and Stepanov's Bug2 ([21] in the paper, §1.3), line for line
the Rust `bug2` (crates/mapless-core/src/strategies/bug2.rs), driving the same robot door.

    mapless run examples/scenes/room.json --strategy examples/strategies/bug2.py:Bug2
    mapless run examples/scenes/room.json --strategy examples/strategies/bug2.py:Bug2 --param turn=right

The robot walks the m-line from the start to the target; on a hit at H it follows the boundary
(obstacle on the `turn` hand) until it meets the m-line at a point strictly closer to the target
than H from which it can move towards the target, and leaves there. Coming back to H proves the
target unreachable. For a wall target the m-line is the perpendicular from the start to the wall.
Distances use numpy's hypot, the C library's, as the core does, so that every comparison (and so
the path) is the Rust one's (tests/python/test_pyrobot.py checks the traces agree to 1e-12).
"""

import numpy as np

from mapless import Param, Until
from mapless.world import goal_point


def dist(a, b):
    return float(np.hypot(a[0] - b[0], a[1] - b[1]))


def mag(p):
    """The core's P2::mag: the scale of a point for relative tolerances."""
    return max(1.0, abs(p[0]), abs(p[1]))


class Bug2:
    """Lumelsky-Stepanov Bug2 in Python: follow the m-line, go round obstacles, leave closer to the target."""

    name = "bug2-py"
    citation = "Lumelsky & Stepanov 1987 ([21] in the paper, §1.3)"
    sensors = ("vision", "tactile")
    version = "1"
    params = [Param.choice("turn", ["left", "right"], "left", help="which hand keeps the obstacle")]

    def __init__(self, turn="left"):
        self.turn = turn  # (kept under its declared name: a run of an instance records it)

    def navigate(self, robot, rng):
        s = robot.position
        t = goal_point(robot.target, s)   # the target, or the foot of the perpendicular on the wall
        line = Until.line(s, t)
        while True:
            if robot.reached:
                return "reached"
            stop = robot.move_to(t)
            if stop.kind == "target":
                return "reached"
            if stop.kind == "budget":
                return "budget: distance or motion budget exhausted"
            if stop.kind == "arrived":
                if robot.reached:
                    return "reached"
                return "failed: arrived at the m-line's end without reaching the target"
            if stop.kind != "contact":
                return f"failed: unexpected stop: {stop!r}"
            h = stop.touch.point
            dh = dist(h, t)
            until = [Until.point(h), line]
            while True:
                stop = robot.follow(self.turn, until)
                if stop.kind == "target":
                    return "reached"
                if stop.kind == "budget":
                    return "budget: distance or motion budget exhausted"
                if stop.kind != "met":
                    return f"failed: unexpected stop while following: {stop!r}"
                if stop.index == 0:
                    return "unreachable: went round an obstacle back to the hit point"
                x = robot.position
                # Strictly closer, or the hit point's twin on the far side of a zero-width wall.
                twin = dist(x, h) <= 1e-9 * mag(h)
                closer = dist(x, t) < dh - 1e-12 * max(dh, 1.0) or twin
                if closer and not robot.into_touched(t):
                    break
