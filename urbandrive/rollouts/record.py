"""Recording an episode frame by frame: the observation, every control of the decision, and the outcome."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from urbandrive.env.driving_env import INFRACTIONS, UrbanDriveEnv
from urbandrive.rollouts.drivers import Driver
from urbandrive.rollouts.episode import driver_rng

_NAN3 = np.full(3, np.nan)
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
    obs, info = env.reset(seed=seed, options=options)
    driver.reset(driver_rng(seed))
    while True:
        pose = (float(env.car.position[0]), float(env.car.position[1]), float(env.car.heading), float(env.s))
        d = driver.act(obs, env.world_view())
        before = [info[k] for k in INFRACTIONS]
        next_obs, _, terminated, truncated, info = env.step(d.action)
        images.append(obs["image"])
        expert = _NAN3 if d.expert is None else d.expert
        learner = _NAN3 if d.learner is None else d.learner
        rows.append((int(obs["command"]), float(obs["speed"][0]), *map(float, expert), *map(float, d.action),
                     *map(float, learner), bool(d.noise), bool(d.by_expert),
                     *(info[k] > b for k, b in zip(INFRACTIONS, before)), *pose))
        obs = next_obs
        if terminated or truncated:
            break
    frames = pd.DataFrame(rows, columns=COLUMNS)
    for name, value in (("town", env.town.name), ("weather", env.weather.name),
                        ("density", env.config.density), ("driver", driver.name)):
        frames[name] = value
    frames["success"] = bool(info["success"])
    frames["failure"] = info["failure"]
    frames["route_completion"] = float(info["route_completion"])
    return Recording(np.stack(images), frames, info)
