"""Why the expert brakes hard while moving: a count of causes, each found by taking it out of the world view.

For every step of N expert episodes in which the car moves (>= 1 m/s) and the expert brakes harder
than 0.5, each cause is removed from the step's world view in turn and the expert asked again; a cause
whose removal ends the hard braking is counted. Causes: the signal, SUMO's foe at a minor link, the
followers (``experts.rule_based.followers``), the other
vehicles, the pedestrians; for the last two also whether the ones the camera shows suffice (taking out
only those in its frame ends the braking). A label BC can learn has a cause in view.

    python -m scripts.brake_causes --episodes 8 [--town town01 --density dense]

Prints one JSON object.

Makes docs/policy.md, "The expert braked for cars behind it" and docs/world.md, "The expert" (the causes of
its hard braking).
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import json

import numpy as np

from experts import RuleBasedExpert
from experts.rule_based import followers
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.env.world import WorldView
from urbandrive.policy.train import HARD_BRAKING, MOVING  # brake label, [m/s]


def causes(expert: RuleBasedExpert, view: WorldView, config: EnvConfig) -> list[str]:
    """The causes whose removal ends the expert's hard braking in ``view``."""
    def brakes(**change) -> bool:
        return bool(expert.act(dataclasses.replace(view, **change))[2] > HARD_BRAKING)

    def in_frame(xy: np.ndarray) -> np.ndarray:
        ahead, left = view.ego_frame(xy)
        return (ahead >= -config.view_behind) & (ahead <= config.view_ahead) & (np.abs(left) <= (
            config.view_ahead + config.view_behind) / 2)

    found = []
    if view.signal is not None and not brakes(signal=None):
        found.append(f"signal {view.signal.state}")
    if view.must_yield and not brakes(must_yield=False):
        found.append("foe at a minor link")
    veh = view.vehicles
    if len(veh):
        follower = followers(view)
        if follower.any() and not brakes(vehicles=veh[~follower]):
            found.append("follower")
        elif not brakes(vehicles=veh[follower]):
            shown = in_frame(veh[:, :2]) & ~follower
            found.append("vehicle in view" if not brakes(vehicles=veh[~shown]) else "vehicle out of view")
    ped = view.pedestrians
    if len(ped) and not brakes(pedestrians=ped[:0]):
        shown = in_frame(ped[:, :2])
        found.append("pedestrian in view" if not brakes(pedestrians=ped[~shown]) else "pedestrian out of view")
    return found or ["several together"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--episodes", type=int, default=8)
    p.add_argument("--town", default="town01")
    p.add_argument("--density", default="dense")
    p.add_argument("--seed", type=int, default=100, help="of the first episode (then +1 each)")
    args = p.parse_args()
    config = EnvConfig(town=args.town, density=args.density, min_route=100.0, max_route=250.0)
    env = UrbanDriveEnv(config)
    expert = RuleBasedExpert()
    counts: collections.Counter = collections.Counter()
    moving = hard = 0
    for episode in range(args.episodes):
        env.reset(seed=args.seed + episode)
        done = False
        while not done:
            view = env.world_view()
            action = expert.act(view)
            if view.ego_speed >= MOVING:
                moving += 1
                if action[2] > HARD_BRAKING:
                    hard += 1
                    counts.update([" + ".join(causes(expert, view, config))])
            _, _, terminated, truncated, _ = env.step(action)
            done = terminated or truncated
    env.close()
    print(json.dumps({"town": args.town, "density": args.density, "episodes": args.episodes,
                      "moving_frames": moving, "hard_braking_while_moving": hard,
                      "causes": dict(counts.most_common())}, indent=1))


if __name__ == "__main__":
    main()
