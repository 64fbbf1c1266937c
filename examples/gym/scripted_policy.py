"""A scripted policy in the Gymnasium environment mapless/Navigate-v0: head for the target; on a
contact slide along the boundary (the way that points more towards the target, kept until the
robot is free again). Prints the mean SPL (Habitat's success weighted by path length, from
`info` at the end of each episode) over the episodes.

    .venv/bin/python examples/gym/scripted_policy.py                 # 100 episodes, tactile
    .venv/bin/python examples/gym/scripted_policy.py --episodes 5 --sensor vision --action discrete
"""

import argparse
import math

import gymnasium
import numpy as np

import mapless.gym  # noqa: F401  (registers mapless/Navigate-v0)


def policy(obs, state, max_step, action_kind, n_headings):
    p, t = obs["position"], obs["target"]
    g = t - p
    dist = float(np.hypot(*g))
    heading = math.atan2(g[1], g[0])
    length = min(max_step, dist)
    if obs["contact"][0] > 0.5:
        n = obs["normal"]
        if float(np.dot(n, g)) < 0:   # the target lies behind the boundary touched: slide along it
            tangent = np.array([-n[1], n[0]])
            if state.get("side") is None:
                state["side"] = 1.0 if float(np.dot(tangent, g)) >= 0 else -1.0
            d = state["side"] * tangent + 0.05 * n  # hug the boundary, slightly away from it
            heading = math.atan2(d[1], d[0])
            length = max_step / 2
    else:
        state["side"] = None
    if action_kind == "discrete":
        return int(round(heading / (2 * math.pi / n_headings))) % n_headings
    return np.array([heading, length])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--family", default="rects-point")
    ap.add_argument("--n", type=float, default=32)
    ap.add_argument("--sensor", default="tactile", choices=["tactile", "vision"])
    ap.add_argument("--action", default="continuous", choices=["continuous", "discrete"])
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    env = gymnasium.make("mapless/Navigate-v0", family=args.family, n=args.n, sensor=args.sensor, action=args.action)
    base = env.unwrapped
    spls, reached, steps = [], 0, 0
    for ep in range(args.episodes):
        obs, info = env.reset(seed=args.seed + ep)
        state = {}
        while True:
            obs, reward, terminated, truncated, info = env.step(
                policy(obs, state, base.max_step, args.action, base.n_headings))
            steps += 1
            if terminated or truncated:
                break
        spls.append(info["spl"])
        reached += int(terminated)
    print(f"{args.episodes} episodes of {args.family} n={args.n:g} ({args.sensor}, {args.action}): "
          f"reached {reached}/{args.episodes}, mean SPL {np.mean(spls):.3f}, {steps} steps")
    return float(np.mean(spls))


if __name__ == "__main__":
    main()
