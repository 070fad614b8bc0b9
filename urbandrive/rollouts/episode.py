"""Driving one episode with a driver."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from urbandrive.env.driving_env import UrbanDriveEnv
from urbandrive.env.world import WorldView
from urbandrive.rollouts.drivers import Decision, Driver

StepHook = Callable[[dict, WorldView, Decision, dict], None]
ViewHook = Callable[[dict, WorldView], None]
StopHook = Callable[[dict, WorldView, Decision, dict], str]  # a failure that ends the episode, or ''


def driver_rng(seed: int) -> np.random.Generator:
    """The driver's generator of the episode of ``seed`` (independent of the env's streams)."""
    return np.random.default_rng(np.random.SeedSequence([seed, 1]))


def run_episode(env: UrbanDriveEnv, driver: Driver, *, seed: int, options: dict | None = None,
                on_step: StepHook | None = None, on_view: ViewHook | None = None,
                stop: StopHook | None = None) -> dict:
    """Drive until the episode ends; returns the final ``info``. ``on_view(obs, view)`` sees every
    step before the driver acts (the env still in that step's state); ``on_step(obs, view, decision,
    info)`` sees it after (the observation and world view the decision was made from, and the info
    that followed). ``stop``, called like ``on_step`` after it, may end the episode early: the failure
    it returns goes into the final info (e.g. the benchmark's agent-blocked rule)."""
    obs, info = env.reset(seed=seed, options=options)
    driver.reset(driver_rng(seed))
    while True:
        view = env.world_view()
        if on_view is not None:
            on_view(obs, view)
        decision = driver.act(obs, view)
        next_obs, _, terminated, truncated, info = env.step(decision.action)
        if on_step is not None:
            on_step(obs, view, decision, info)
        if terminated or truncated:
            return info
        if stop is not None and (failure := stop(obs, view, decision, info)):
            return {**info, "success": False, "failure": failure}
        obs = next_obs
