"""The Gymnasium environment mapless/Navigate-v0 (mapless.gym)."""

import math
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import mapless  # noqa: E402
import mapless.gym  # noqa: E402,F401

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EMPTY = {"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [10, 0]}, "obstacles": []}
BLOCK = {"format": "mapless/scene@1", "start": [0, 0], "target": {"kind": "point", "at": [10, 0]},
         "obstacles": [{"kind": "rect", "min": [4, -1], "max": [6, 2]},
                       {"kind": "rect", "min": [-3, 20], "max": [3, 21]}]}


@pytest.mark.parametrize("sensor", ["tactile", "vision"])
@pytest.mark.parametrize("action", ["continuous", "discrete"])
@pytest.mark.parametrize("render_mode", [None, "rgb_array"])
def test_check_env_passes(sensor, action, render_mode):
    env = gymnasium.make("mapless/Navigate-v0", sensor=sensor, action=action, render_mode=render_mode,
                         patch=5 if render_mode else 0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # unbounded position boxes, a heading in radians: advice only
        check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("sensor", ["tactile", "vision"])
def test_observations_have_the_documented_fixed_shapes(sensor):
    env = mapless.gym.NavigateEnv(sensor=sensor, n=[16, 32], n_rays=12, patch=7)
    keys = {"position", "target", "contact", "contact_point", "normal"} | ({"rays", "patch"} if sensor == "vision" else set())
    assert set(env.observation_space.spaces) == keys
    for seed in range(3):
        obs, info = env.reset(seed=seed)
        for _ in range(20):
            for k, v in obs.items():
                assert v.dtype == np.float64 and v.shape == env.observation_space[k].shape, k
                assert env.observation_space[k].contains(v), k
            obs, _, term, trunc, _ = env.step(env.action_space.sample())
            if term or trunc:
                break


def test_reaching_rewards_and_reports_spl():
    env = mapless.gym.NavigateEnv(scene=EMPTY, max_step=20.0)
    obs, _ = env.reset(seed=0)
    assert obs["position"].tolist() == [0.0, 0.0] and obs["target"].tolist() == [10.0, 0.0]
    obs, reward, term, trunc, info = env.step(np.array([0.0, 10.0]))
    assert term and not trunc and reward == pytest.approx(-10.0 + 100.0)
    assert info["reason"] == "reached" and info["optimum"] == 10.0 and info["ratio"] == 1.0 and info["spl"] == 1.0
    with pytest.raises(RuntimeError):
        env.step(np.array([0.0, 1.0]))


def test_contact_observation_and_a_blocked_step():
    env = mapless.gym.NavigateEnv(scene=BLOCK, max_step=8.0, sensor="vision", n_rays=4, max_range=50.0)
    obs, _ = env.reset(seed=0)
    # Vision sees the rect ahead from the start (x = 4) and the far rect is out of every ray.
    assert obs["rays"].tolist() == [4.0, 20.0, 50.0, 50.0] and obs["contact"][0] == 0.0
    obs, reward, term, trunc, info = env.step(np.array([0.0, 8.0]))
    assert info["stop"] == "contact" and reward == -4.0 and not (term or trunc)
    assert obs["contact"][0] == 1.0 and obs["contact_point"].tolist() == [4.0, 0.0] and obs["normal"].tolist() == [-1.0, 0.0]


def test_the_vision_patch_shows_the_known_rect_only():
    env = mapless.gym.NavigateEnv(scene=BLOCK, sensor="vision", patch=5, patch_cell=2.0)
    obs, _ = env.reset(seed=0)
    # Cells of 2 centred at x, y in {-4, -2, 0, 2, 4}: centre (4, 0) lies on the rect's edge, (6, ...) is
    # outside the patch; nothing is strictly inside: all free. Step next to the rect: (5, 0) is inside.
    assert obs["patch"].sum() == 0.0
    env = mapless.gym.NavigateEnv(scene=BLOCK, sensor="vision", patch=3, patch_cell=1.0, max_step=8.0)
    obs, *_ = env.reset(seed=0)
    obs, *_ = env.step(np.array([0.0, 3.0]))   # to (3, 0): the cell centred at (4, 0)... on the edge; (4, 1) too
    assert obs["position"].tolist() == [3.0, 0.0] and obs["patch"].sum() == 0.0
    obs, *_ = env.step(np.array([0.0, 0.5]))   # to (3.5, 0): centres (4.5, 0) and (4.5, 1) are inside the
    # rect; (4.5, -1) lies on its bottom edge (row 0 is the lowest)
    assert obs["patch"][:, 2].tolist() == [0.0, 1.0, 1.0] and obs["patch"][:, :2].sum() == 0.0


def test_tactile_rays_are_absent_and_nothing_unsensed_shows():
    env = mapless.gym.NavigateEnv(scene=BLOCK, sensor="tactile")
    obs, _ = env.reset(seed=0)
    assert "rays" not in obs
    flat = np.concatenate([v.ravel() for v in obs.values()])
    assert not set(flat.tolist()) & {4.0, 6.0, -1.0, 2.0, 20.0, 21.0, -3.0, 3.0}


def test_truncated_when_the_step_budget_or_the_distance_budget_runs_out():
    env = mapless.gym.NavigateEnv(scene=EMPTY, max_steps=5)
    env.reset(seed=0)
    for i in range(5):
        _, _, term, trunc, info = env.step(np.array([math.pi, 0.5]))
    assert trunc and not term and info["spl"] == 0.0 and info["reason"] == "budget: 5 steps"
    env = mapless.gym.NavigateEnv(scene=EMPTY, max_distance=3.0, max_step=2.0)
    env.reset(seed=0)
    steps = 0
    while True:
        steps += 1
        _, _, term, trunc, info = env.step(np.array([math.pi / 2, 2.0]))
        if term or trunc:
            break
    assert trunc and info["walked"] == 3.0 and info["reason"].startswith("budget") and steps <= 3


def test_reset_seed_reproduces_the_scene_and_the_discrete_variant_reaches():
    env = mapless.gym.NavigateEnv(action="discrete", n=16)
    a, _ = env.reset(seed=5)
    name = env.scene.name
    b, _ = env.reset(seed=5)
    assert env.scene.name == name and all(np.array_equal(a[k], b[k]) for k in a)
    assert env.action_space.n == 8
    env = mapless.gym.NavigateEnv(scene=EMPTY, action="discrete", max_step=3.0)
    env.reset(seed=0)
    for _ in range(2):
        _, _, term, _, info = env.step(0)   # to x = 3, 6: the step's end is 4 from the target
    assert not term
    _, _, term, _, info = env.step(0)       # would end at 9, within goal_radius 1.5: walks to 10
    assert term and info["walked"] == 10.0 and info["spl"] == 1.0


def test_rgb_render():
    env = mapless.gym.NavigateEnv(scene=BLOCK, render_mode="rgb_array")
    env.reset(seed=0)
    env.step(np.array([0.0, 3.0]))
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3 and img.std() > 0


def test_the_scripted_policy_example_prints_its_mean_spl():
    p = subprocess.run([sys.executable, os.path.join(REPO, "examples", "gym", "scripted_policy.py"), "--episodes", "5"],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "5 episodes of rects-point" in p.stdout and "mean SPL" in p.stdout
    spl = float(p.stdout.split("mean SPL")[1].split(",")[0])
    assert 0.0 < spl <= 1.0


def test_human_render_runs_headless():
    code = ("import warnings; warnings.simplefilter('ignore'); import mapless.gym\n"
            "env = mapless.gym.NavigateEnv(render_mode='human', n=16)\n"
            "env.reset(seed=0)\n"
            "for _ in range(2): env.step(env.action_space.sample())\n"
            "env.close(); print('ok')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0 and p.stdout.strip() == "ok", p.stderr
