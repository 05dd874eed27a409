#!/usr/bin/python3
"""An episode of firetrack's environment with a hand-written policy, against the potential
field's own setpoints (docs/python.md, "An episode with a policy of your own").

The policy: each UAV flies at full speed towards the nearest boundary point its observation
holds, and away from any neighbour closer than 150 m, at constant altitude.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/episode.py
"""
import numpy as np

import firetrack


def nearest_point_policy(obs, layout, limits, keep_apart_m=150.0):
    targets = obs[:, layout["targets"]].reshape(len(obs), -1, 3)        # (N, T, [dx, dy, fim])
    neighbours = obs[:, layout["neighbours"]].reshape(len(obs), -1, 3)  # (N, K, [dx, dy, dz])
    heading = targets[:, 0, :2].copy()                                  # the nearest point first
    for k in range(neighbours.shape[1]):
        d = neighbours[:, k, :2]
        dist = np.hypot(d[:, 0], d[:, 1])
        close = (dist > 0) & (dist < keep_apart_m)
        heading[close] -= 2.0 * d[close] * (keep_apart_m / dist[close, None] - 1.0)
    norm = np.hypot(heading[:, 0], heading[:, 1])
    speed = np.where(norm > 0, limits["max_speed_mps"] / np.maximum(norm, 1e-12), 0.0)
    action = np.zeros((len(obs), 3))
    action[:, :2] = heading * speed[:, None]
    return action  # step() saturates it as the field's own setpoints are


def episode(env, policy):
    obs, info = env.reset(seed=0)
    total = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += reward
        if terminated or truncated:
            return total, env.metrics()


if __name__ == "__main__":
    env = firetrack.Env("test-2", uavs=8, steps=3000, gains="hand-tuned", energy_weight=1.0)
    layout, limits = env.observation_layout, env.limits
    print(f"observation {env.observation_space.shape}, action {env.action_space.shape}; "
          f"row layout: targets {layout['targets']}, neighbours {layout['neighbours']}")
    for name, policy in [("potential field (hand-tuned)", lambda obs: env.field_action()),
                         ("nearest point, keep 150 m apart", lambda obs: nearest_point_policy(obs, layout, limits))]:
        total, m = episode(env, policy)
        print(f"{name:34s} return {total:8.2f}  coverage_mean {m['coverage_mean']:.3f}  "
              f"energy_remaining {m['energy_remaining']:.3f}  distance {m['distance_flown_m'] / 1e3:6.1f} km  "
              f"collisions {m['collisions']}")
