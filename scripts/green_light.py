"""A policy's decision when the light it waits at turns green: per command, and with the view moved.

Drives benchmark route ROUTE of the Train condition (town01, its weather) on empty roads with POLICY
until the car has stood at a red light and the light has turned green with the car still standing;
then asks the policy on that frame under each of the four commands, and on views of that moment moved
along the heading (``UrbanDriveEnv.displaced``). Controls are after CILRS's drive-time rules.

    python -m scripts.green_light POLICY [--route 0]

Prints one JSON object.

Makes docs/policy.md, runs SP, BAR and MIX and "Run EMPTY" (a policy at a light turned green).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.env.driving_env import UrbanDriveEnv
from urbandrive.env.route import FOLLOW, LEFT, RIGHT, STRAIGHT
from urbandrive.policy.checkpoint import policy_camera
from urbandrive.policy.driver import drive_rules, load_ensemble
from urbandrive.sim.town import load_town

STANDING = 0.05  # [m/s]
SHIFTS = (-2.0, -1.0, -0.5, 0.0, 0.3)  # [m] along the heading
NAMES = {FOLLOW: "follow", LEFT: "left", RIGHT: "right", STRAIGHT: "straight"}


def stand_until_green(env: UrbanDriveEnv, obs: dict, act, limit: int = 3000):
    """Step ``env`` (``obs`` its last observation) with ``act(obs)`` until the car stands at a green
    light it stood at while red; the observation then, or None if the episode ends (or ``limit`` steps
    pass) first."""
    seen_red = False
    for _ in range(limit):
        obs, _, term, trunc, _ = env.step(act(obs))
        view = env.world_view()
        if term or trunc:
            return None
        if view.signal is not None and view.ego_speed < STANDING:
            seen_red |= view.signal.state == "r"
            if seen_red and view.signal.state == "g":
                return obs
    return None


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("policy", help="a run folder or a .pt checkpoint")
    p.add_argument("--route", type=int, default=0)
    args = p.parse_args()
    model = load_ensemble((args.policy,))

    def ask(image, speed, command):
        return drive_rules(model.predict(image[None], np.array([speed]), np.array([command])))[0]

    spec = episodes(["train"])[args.route]
    env = UrbanDriveEnv(density="empty", weather=spec.weather, **policy_camera([args.policy]))
    obs, _ = env.reset(seed=spec.seed, options={"route": town_routes(load_town(spec.town))[spec.route]})
    obs = stand_until_green(env, obs, lambda o: ask(o["image"], float(o["speed"][0]), o["command"]))
    if obs is None:
        print(json.dumps({"route": args.route, "stood at a green light": False}))
        return
    command = int(obs["command"])
    out = {"route": args.route, "weather": spec.weather, "command": NAMES[command],
           "centre to line [m]": round(env.world_view().signal.distance, 2),
           "per command": {NAMES[c]: np.round(ask(obs["image"], 0.0, c), 2).tolist() for c in NAMES},
           "moved along the heading": {}}
    rng = np.random.default_rng(0)
    for shift in SHIFTS:
        seen = env.displaced(0.0, 0.0, rng, ahead=shift)
        if seen is not None:
            out["moved along the heading"][f"{shift:+g} m"] = np.round(ask(seen[0], 0.0, command), 2).tolist()
    env.close()
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
