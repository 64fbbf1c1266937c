"""Time per step of the Gymnasium environment (mapless/Navigate-v0) next to the time per motion
of the same robot driven by a Rust strategy and by a Python strategy (Bug2 in Python).

    .venv/bin/python bench/gym/step_time.py [--family staircase] [--n 256] [--scenes 20]
    .venv/bin/python bench/gym/step_time.py --n 2048 --scenes 5 --repeat 5    # BENCHMARKS.md

Every figure is wall-clock time on this process, divided by the motions made (a gym step is one
straight motion): for Rust, `mapless.run(..., optimum=False)` (one call per run, the strategy
and the world in Rust); for Python, the same through `examples/strategies/bug2.py:Bug2` (every
motion a call from Python into the core). From both, the time of the same runs with a budget of
zero motions (parsing the scene, building the world, the record: all but the motions) is
subtracted, so what is left is the strategy's motions. For the env, `env.step` with the scripted policy of
examples/gym/scripted_policy.py, episode-ending steps excluded (they compute d(S) for `info`),
and separately `env.reset` (draws a scene and builds its world). Prints a Markdown table (the
one in BENCHMARKS.md).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

import numpy as np

import mapless
import mapless.gym

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "examples", "gym"))
from scripted_policy import policy  # noqa: E402

BUG2 = os.path.join(REPO, "examples", "strategies", "bug2.py") + ":Bug2"


def timed(scenes, strategy, sensor, repeat, max_motions=None):
    """Best-of-repeat seconds for one run per scene, and the motions made."""
    best, motions = None, 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        motions = 0
        for s in scenes:
            motions += mapless.run(s, strategy, sensor=sensor, optimum=False, max_motions=max_motions).motions
        dt = time.perf_counter() - t0
        best = dt if best is None else min(best, dt)
    return best, motions


def per_motion(scenes, strategy, sensor, repeat):
    """µs per motion: (time of the runs - time of the same runs with a budget of 0 motions) /
    motions. The zero-motion runs pay everything a run pays but the motions: parsing the
    scene, building the world, loading the strategy, the record."""
    full, motions = timed(scenes, strategy, sensor, repeat)
    zero, _ = timed(scenes, strategy, sensor, repeat, max_motions=0)
    return max(0.0, full - zero) / motions * 1e6, motions, zero / len(scenes) * 1e6


def env_steps(family, n, sensor, episodes, action="continuous"):
    env = mapless.gym.NavigateEnv(family=family, n=n, sensor=sensor, action=action)
    step_times, reset_times = [], []
    for ep in range(episodes):
        t0 = time.perf_counter()
        obs, _ = env.reset(seed=ep)
        reset_times.append(time.perf_counter() - t0)
        state = {}
        while True:
            a = policy(obs, state, env.max_step, action, env.n_headings)
            t0 = time.perf_counter()
            obs, _, term, trunc, _ = env.step(a)
            dt = time.perf_counter() - t0
            if term or trunc:
                break
            step_times.append(dt)
    return statistics.mean(step_times) * 1e6, statistics.median(step_times) * 1e6, len(step_times), \
        statistics.mean(reset_times) * 1e3


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", default="staircase")
    ap.add_argument("--n", type=float, default=256)
    ap.add_argument("--scenes", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    scenes = [mapless.generate(args.family, args.n, seed=k) for k in range(args.scenes)]
    print(f"{args.family}, n = {args.n:g}, {args.scenes} scenes (seeds 0..{args.scenes - 1}); "
          f"best of {args.repeat} for the strategies\n")
    print("| sensor | what | µs per motion or step | motions or steps timed |")
    print("|---|---|---:|---:|")
    for sensor in ("tactile", "vision"):
        for label, strat in (("Rust bug2 (`mapless.run`)", "bug2"), ("Rust greedy (`mapless.run`)", "greedy"),
                             ("Bug2 in Python (`examples/strategies/bug2.py`)", BUG2)):
            us, m, fixed = per_motion(scenes, strat, sensor, args.repeat)
            print(f"| {sensor} | {label} (a run's fixed cost, subtracted: {fixed:.0f} µs) | {us:.1f} | {m} |")
        mean, med, k, reset_ms = env_steps(args.family, args.n, sensor, args.scenes)
        print(f"| {sensor} | `env.step`, scripted policy (mean; median {med:.1f}) | {mean:.1f} | {k} |")
        print(f"| {sensor} | `env.reset` (ms per reset, not µs) | {reset_ms:.1f} | {args.scenes} |")


if __name__ == "__main__":
    main()
