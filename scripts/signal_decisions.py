"""A policy's pedals on the expert's frames near traffic lights, by the light's state.

The expert drives N routes of town01 on empty roads (the training weathers in turn, the policy's
camera); every frame within 25 m of the next stop line is given to the policy, and its controls (after
the drive-time rules) are averaged per light state (r / y / g), standing (< 0.5 m/s) or moving, near
(< 8 m) or far, with the shares of frames in which it brakes (> 0.3) and goes (throttle > 0.3). A
policy that reads the lights goes on green and brakes on red at both distances.

    python -m scripts.signal_decisions POLICY [POLICY ...] --episodes 6

Prints one JSON object.

Makes docs/policy.md, runs N, O and S (a policy's pedals near lights, by the light's state).
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

import numpy as np

from experts import RuleBasedExpert
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.env.weather import weather_names
from urbandrive.policy.checkpoint import policy_camera
from urbandrive.policy.driver import drive_rules, load_ensemble

NEAR = 8.0  # [m] to the stop line
LOOK = 25.0  # [m] frames farther from the next stop line are left out


def frames(camera: dict, episodes: int) -> dict[tuple, list[dict]]:
    """The observations near a stop line, keyed by (state, standing / moving, near / far)."""
    env = UrbanDriveEnv(EnvConfig(town="town01", density="empty", min_route=150.0, max_route=300.0, **camera))
    expert = RuleBasedExpert()
    weathers = weather_names("train")
    out: dict[tuple, list[dict]] = collections.defaultdict(list)
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode, options={"weather": weathers[episode % len(weathers)]})
        done = False
        while not done:
            view = env.world_view()
            if view.signal is not None and view.signal.distance < LOOK:
                out[(view.signal.state, "standing" if view.ego_speed < 0.5 else "moving",
                     "near" if view.signal.distance < NEAR else "far")].append(obs)
            obs, _, terminated, truncated, _ = env.step(expert.act(view))
            done = terminated or truncated
    env.close()
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("policies", nargs="+", help="run folders or .pt checkpoints (one camera)")
    p.add_argument("--episodes", type=int, default=6)
    args = p.parse_args()
    seen = frames(policy_camera(args.policies), args.episodes)
    result = {"episodes": args.episodes, "policies": {}}
    for policy in args.policies:
        model = load_ensemble((policy,))
        rows = {}
        for key, obs in sorted(seen.items()):
            pred = drive_rules(model.predict(np.stack([o["image"] for o in obs]),
                                             np.concatenate([o["speed"][:1] for o in obs]),
                                             np.array([o["command"] for o in obs])))
            rows[" ".join(key)] = {"frames": len(obs), "throttle": round(float(pred[:, 1].mean()), 2),
                                   "brake": round(float(pred[:, 2].mean()), 2),
                                   "brakes": round(float(np.mean(pred[:, 2] > 0.3)), 2),
                                   "goes": round(float(np.mean(pred[:, 1] > 0.3)), 2)}
        result["policies"][policy] = rows
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
