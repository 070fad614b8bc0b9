"""Recording an episode frame by frame: the observation, every control of the decision, and the outcome."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from urbandrive.env.driving_env import INFRACTIONS, UrbanDriveEnv
from urbandrive.env.world import WorldView
from urbandrive.rollouts.drivers import Decision, Driver
from urbandrive.rollouts.episode import run_episode

COLUMNS = ["command", "speed", "expert_steer", "expert_throttle", "expert_brake", "steer", "throttle", "brake",
           "learner_steer", "learner_throttle", "learner_brake", "noise", "by_expert", *INFRACTIONS,
           "x", "y", "heading", "route_s"]


@dataclass
class Recording:
    images: np.ndarray  # uint8 (frames, H, W, 3): the observation each decision was made from
    frames: pd.DataFrame  # one row per frame (the store's FRAME_COLUMNS less the store's own)
    info: dict  # the final info of the episode


def record_episode(env: UrbanDriveEnv, driver: Driver, *, seed: int, options: dict | None = None) -> Recording:
    """Drive one episode with ``driver`` and keep every frame: its observation, the pose it was seen
    from, the decision made on it and the infractions the executed control led to."""
    images, rows = [], []
    before = dict.fromkeys(INFRACTIONS, 0)  # reset() starts every counter at 0

    def keep(obs: dict, view: WorldView, d: Decision, info: dict) -> None:
        images.append(obs["image"])
        rows.append({"command": int(obs["command"]), "speed": float(obs["speed"][0]), **d.columns(),
                     **{k: info[k] > before[k] for k in INFRACTIONS},
                     "x": float(view.ego_position[0]), "y": float(view.ego_position[1]),
                     "heading": float(view.ego_heading), "route_s": float(view.route_s)})
        before.update((k, info[k]) for k in INFRACTIONS)

    info = run_episode(env, driver, seed=seed, options=options, on_step=keep)
    frames = pd.DataFrame(rows, columns=COLUMNS)
    for name, value in (("town", env.town.name), ("weather", env.weather.name),
                        ("density", env.config.density), ("driver", driver.name)):
        frames[name] = value
    frames["success"] = bool(info["success"])
    frames["failure"] = info["failure"]
    frames["route_completion"] = float(info["route_completion"])
    return Recording(np.stack(images), frames, info)
