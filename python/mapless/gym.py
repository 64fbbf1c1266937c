"""A Gymnasium environment: ``mapless/Navigate-v0`` (``pip install mapless[gym]``).

    import gymnasium, mapless.gym
    env = gymnasium.make("mapless/Navigate-v0", family="rects-point", n=32, sensor="tactile")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Each episode is one run of the core world: :meth:`NavigateEnv.reset` draws a scene from a
family (``family``, ``n``, ``family_params``; the scene's seed is drawn from the env's seeded
generator) or takes one (``scene=`` or ``options={"scene": ...}``), and the agent drives the
same robot a strategy gets, one straight motion per step.

**Actions.** ``action="continuous"``: ``Box([-pi, 0], [pi, max_step])``, a heading (radians,
from +x) and a step length; the robot moves straight that far or until it touches something.
``action="discrete"``: ``Discrete(n_headings)``, heading ``2*pi*i/n_headings`` with step
``max_step``. ``max_step`` defaults to n/8 (a family) or the start-target distance / 8.
A point target is hit exactly or not at all, so a step that would end within ``goal_radius``
(default ``max_step / 2``) of the target point, or pass within a relative 1e-9 of it, is sent
straight to the target instead, unless the robot touches a boundary that blocks that way (the robot still walks there and the world may still block it:
Habitat's success radius, but walked). Wall targets need no radius: crossing the wall reaches it.

**Observations** (a ``Dict`` of float64 arrays of fixed shape; positions in scene coordinates):

- ``position`` (2,): where the robot stands;
- ``target`` (2,): the target point, or for a wall target the foot of the perpendicular from the
  robot on the wall (where it would head);
- ``contact`` (1,): 1.0 when the robot touches a boundary, else 0.0;
- ``contact_point`` (2,): the touch point (the position when not touching);
- ``normal`` (2,): the unit outward normal of the boundary touched (away from the obstacle;
  zeros when not touching);
- vision only, ``rays`` (n_rays,): the distance along n_rays rays (angle 2*pi*i/n_rays from +x)
  to the nearest boundary the robot *knows* (obstacles its vision revealed and the room's
  walls), capped at ``max_range`` (default 4·max_step), computed in the Rust core from the known
  obstacles only (``Robot.ray_distances``). A tactile robot gets no rays: it knows no outlines;
- vision with ``patch`` = P > 0, also ``patch`` (P, P): a local occupancy patch of cells of side
  ``patch_cell`` (default max_step / 4) centred on the robot, row 0 lowest; 1.0 where the robot
  knows solid (a revealed obstacle, beyond the room's walls), else 0.0 (``Robot.occupancy``).

**Reward**: minus the distance walked in the step, plus ``reach_bonus`` (default 100) on the
step that reaches the target. **terminated**: the world says the target is reached.
**truncated**: a budget ran out: the core's distance or motion budget (the scene's default,
or ``max_distance``), or ``max_steps`` steps (default 1000).

**info**: every step ``stop`` (how the motion ended: ``arrived``, ``contact``, ``target``,
``budget``) and ``walked``; at the end of an episode also ``reason`` (the run's), ``optimum``
(d(S), the exact offline optimum), ``ratio`` (walked / d(S) when reached) and ``spl``
(d(S) / max(d(S), walked) when reached, else 0) — the world's judgement, as in run files.

``render_mode="rgb_array"`` returns an RGB image of the scene with the path so far;
``"human"`` shows it in a matplotlib window. The renderer draws the whole scene (it is for
people); the observation holds only what the sensor revealed.
"""

from __future__ import annotations

import math
from typing import Any, Dict, Optional, Sequence, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from . import _core
from .api import as_scene, generate
from .scene import Scene
from .world import goal_point

__all__ = ["NavigateEnv", "ENV_ID"]

ENV_ID = "mapless/Navigate-v0"


class NavigateEnv(gymnasium.Env):
    """Navigate an unknown scene with a tactile or vision robot (see the module's doc)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 8}

    def __init__(
        self,
        family: str = "rects-point",
        n: Union[float, Sequence[float]] = 32,
        family_params: Optional[Dict[str, Any]] = None,
        scene: Any = None,
        sensor: str = "tactile",
        action: str = "continuous",
        max_step: Optional[float] = None,
        n_headings: int = 8,
        n_rays: int = 16,
        patch: int = 0,
        patch_cell: Optional[float] = None,
        max_range: Optional[float] = None,
        max_steps: int = 1000,
        goal_radius: Optional[float] = None,
        max_distance: Optional[float] = None,
        reach_bonus: float = 100.0,
        render_mode: Optional[str] = None,
    ) -> None:
        if sensor not in ("tactile", "vision"):
            raise ValueError(f"sensor: expected tactile or vision, got {sensor!r}")
        if action not in ("continuous", "discrete"):
            raise ValueError(f"action: expected continuous or discrete, got {action!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.family, self.family_params = family, dict(family_params or {})
        self.ns = [float(x) for x in (n if isinstance(n, (list, tuple)) else [n])]
        self.fixed = as_scene(scene) if scene is not None else None
        if self.fixed is not None:
            (sx, sy), t = self.fixed.start[:2], self.fixed.target
            g = goal_point(t, (sx, sy))
            scale = max(1.0, math.hypot(g[0] - sx, g[1] - sy))
        else:
            scale = max(self.ns)
        self.sensor, self.action = sensor, action
        self.max_step = float(max_step) if max_step else scale / 8.0
        self.n_headings, self.n_rays = int(n_headings), int(n_rays)
        self.max_range = float(max_range) if max_range else 4.0 * self.max_step
        self.goal_radius = float(goal_radius) if goal_radius is not None else self.max_step / 2.0
        self.patch = int(patch)
        self.patch_cell = float(patch_cell) if patch_cell else self.max_step / 4.0
        self.max_steps, self.max_distance, self.reach_bonus = int(max_steps), max_distance, float(reach_bonus)
        self.render_mode = render_mode

        if action == "continuous":
            self.action_space = spaces.Box(np.array([-math.pi, 0.0]), np.array([math.pi, self.max_step]), dtype=np.float64)
        else:
            self.action_space = spaces.Discrete(self.n_headings)
        inf = np.inf
        obs = {
            "position": spaces.Box(-inf, inf, (2,), np.float64),
            "target": spaces.Box(-inf, inf, (2,), np.float64),
            "contact": spaces.Box(0.0, 1.0, (1,), np.float64),
            "contact_point": spaces.Box(-inf, inf, (2,), np.float64),
            "normal": spaces.Box(-1.0, 1.0, (2,), np.float64),
        }
        if sensor == "vision":
            obs["rays"] = spaces.Box(0.0, self.max_range, (self.n_rays,), np.float64)
            if self.patch > 0:
                obs["patch"] = spaces.Box(0.0, 1.0, (self.patch, self.patch), np.float64)
        self.observation_space = spaces.Dict(obs)

        self.scene: Optional[Scene] = None
        self._world = None
        self._robot = None
        self._steps = 0
        self._done_info: Optional[Dict[str, Any]] = None
        self._fig = None

    # -- episode --------------------------------------------------------------------------------
    def reset(self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None):
        super().reset(seed=seed)
        options = options or {}
        scene_seed = int(self.np_random.integers(0, 2**31 - 1))
        if options.get("scene") is not None:
            self.scene = as_scene(options["scene"])
        elif self.fixed is not None:
            self.scene = self.fixed
        else:
            n = self.ns[int(self.np_random.integers(0, len(self.ns)))]
            self.scene = generate(self.family, n, seed=scene_seed, **self.family_params)
        self._world = _core.World(self.scene.handle, self.sensor, scene_seed, self.max_distance, None)
        self._robot = self._world.robot()
        self._steps = 0
        self._done_info = None
        if self.render_mode == "human":
            self.render()
        return self._obs(), {"scene": self.scene.name, "scene_seed": scene_seed}

    def step(self, action):
        if self._robot is None:
            raise RuntimeError("call reset() before step()")
        if self._done_info is not None:
            raise RuntimeError("the episode is over: call reset()")
        if self.action == "continuous":
            a = np.clip(np.asarray(action, dtype=np.float64).reshape(2), self.action_space.low, self.action_space.high)
            heading, length = float(a[0]), float(a[1])
        else:
            heading, length = 2.0 * math.pi * int(action) / self.n_headings, self.max_step
        r = self._robot
        before = r.walked
        p = r.position
        q = np.array([p[0] + length * math.cos(heading), p[1] + length * math.sin(heading)])
        t = r.target_point
        near = t is not None and (float(np.hypot(*(q - t))) <= self.goal_radius
                                   or _dist_to_segment(t, p, q) <= 1e-9 * max(1.0, *np.abs(t)))
        if near and (not r.in_contact or r.free_toward(t)):
            q = t
        stop = r.move_to(q)
        self._steps += 1
        walked = r.walked - before
        terminated = bool(r.reached)
        truncated = not terminated and (stop.kind == "budget" or r.budget_exhausted or self._steps >= self.max_steps)
        reward = -walked + (self.reach_bonus if terminated else 0.0)
        info: Dict[str, Any] = {"stop": stop.kind, "walked": r.walked}
        obs = self._obs()
        if terminated or truncated:
            info.update(self._finish(terminated))
        if self.render_mode == "human":
            self.render()
        return obs, float(reward), terminated, truncated, info

    def _finish(self, terminated: bool) -> Dict[str, Any]:
        why = "" if terminated else (f"{self.max_steps} steps" if self._steps >= self.max_steps else "budget")
        d = self._world.finish("gym", "{}", "reached" if terminated else "budget", why, True)
        self._done_info = {
            "reason": d["reason"], "walked": d["walked"], "optimum": d.get("optimum"),
            "optimum_kind": d.get("optimum_kind"), "ratio": d.get("ratio"), "spl": d.get("spl", 0.0),
            "trace": d["trace"],
        }
        return self._done_info

    def _obs(self) -> Dict[str, np.ndarray]:
        r = self._robot
        if self._done_info is not None or self._world.finished:
            # After the run the robot no longer senses: the last observation stands.
            return self._last_obs
        p = r.position
        t = r.touch()
        obs = {
            "position": np.asarray(p, dtype=np.float64),
            "target": goal_point(r.target, p).astype(np.float64),
            "contact": np.array([1.0 if t is not None else 0.0]),
            "contact_point": np.asarray(t.point if t is not None else p, dtype=np.float64),
            "normal": np.asarray(t.normal if t is not None else (0.0, 0.0), dtype=np.float64),
        }
        if self.sensor == "vision":
            obs["rays"] = r.ray_distances(self.n_rays, self.max_range)
            if self.patch > 0:
                obs["patch"] = r.occupancy(self.patch, self.patch_cell)
        self._last_obs = obs
        return obs

    # -- rendering ----------------------------------------------------------------------------
    def render(self):
        if self.render_mode is None or self.scene is None:
            return None
        if self.render_mode == "rgb_array":
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure

            fig = Figure(figsize=(4, 4), dpi=80)
            FigureCanvasAgg(fig)
        else:
            import matplotlib.pyplot as plt

            if self._fig is None:
                plt.ion()
                self._fig = plt.figure(figsize=(5, 5))
            fig = self._fig
            fig.clf()
        from .plot import plot_scene

        ax = fig.add_subplot(1, 1, 1)
        plot_scene(self.scene, ax=ax)
        tr = self._done_info["trace"] if self._done_info is not None else self._robot.trace
        ax.plot(tr[:, 0], tr[:, 1], color="#1f77b4", lw=1.5, zorder=4)
        ax.plot([tr[-1, 0]], [tr[-1, 1]], "o", color="#d62728", zorder=5)
        fig.canvas.draw()
        if self.render_mode == "rgb_array":
            return np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()
        import matplotlib.pyplot as plt

        plt.pause(1.0 / self.metadata["render_fps"])
        return None

    def close(self):
        if self._fig is not None:
            import matplotlib.pyplot as plt

            plt.close(self._fig)
            self._fig = None


def _dist_to_segment(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    L2 = float(ab @ ab)
    u = 0.0 if L2 == 0.0 else min(1.0, max(0.0, float((c - a) @ ab) / L2))
    return float(np.hypot(*(a + u * ab - c)))


def _register() -> None:
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="mapless.gym:NavigateEnv")


_register()
