"""Driving one episode with a driver."""

from __future__ import annotations

from typing import Callable

import numpy as np

from urbandrive.env.driving_env import UrbanDriveEnv
from urbandrive.rollouts.drivers import Driver

StepHook = Callable[[dict, np.ndarray, dict], None]


def run_episode(env: UrbanDriveEnv, driver: Driver, *, seed: int, options: dict | None = None,
                on_step: StepHook | None = None) -> dict:
    """Drive until the episode ends; returns the final ``info``. ``on_step(obs, action, info)`` sees
    every step (the observation the action was chosen from and the info that followed)."""
    obs, info = env.reset(seed=seed, options=options)
    driver.reset()
    while True:
        action = driver.act(obs, env.world_view())
        next_obs, _, terminated, truncated, info = env.step(action)
        if on_step is not None:
            on_step(obs, action, info)
        obs = next_obs
        if terminated or truncated:
            return info
