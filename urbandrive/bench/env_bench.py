"""`urbandrive bench env`: our env against bare SUMO (the floor) and highway-env (the peer).

All three are measured in the same process, one after the other, so their ratios are fair.
"""

from __future__ import annotations

import os
import time

import libsumo
import numpy as np

from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.sim import sumo
from urbandrive.sim.town import load_town
from urbandrive.sim.traffic import Traffic, density_for


class _SimOwner:
    """Holds the process's simulation while bare SUMO is measured."""


def env_steps_per_s(town: str, density: str, steps: int, image_size: int, seed: int = 0) -> float:
    """env.step + expert label + image, resets excluded."""
    env = UrbanDriveEnv(EnvConfig(town=town, density=density, image_size=image_size))
    driver = ExpertDriver()
    obs, _ = env.reset(seed=seed)
    busy, done = 0.0, 0
    while done < steps:
        t0 = time.perf_counter()
        action = driver.act(obs, env.world_view()).action
        obs, _, term, trunc, _ = env.step(action)
        busy += time.perf_counter() - t0
        done += 1
        if term or trunc:
            obs, _ = env.reset(seed=seed + done)
    env.close()
    return done / busy


def sumo_steps_per_s(town: str, density: str, steps: int, seed: int = 0) -> float:
    """Bare SUMO stepping the env's traffic (respawns and the env's share of jaywalkers included), no
    ego, no image."""
    owner = _SimOwner()
    t = load_town(town)
    sumo.start(owner, t.net_file, seed)
    traffic = Traffic(t, density_for(t, density), np.random.default_rng(seed),
                      jaywalk_share=EnvConfig().jaywalk_share)
    traffic.populate()
    for _ in range(200):  # warm up as the env does
        libsumo.simulationStep()
        traffic.after_step()
    t0 = time.perf_counter()
    for _ in range(steps):
        libsumo.simulationStep()
        traffic.after_step()
    rate = steps / (time.perf_counter() - t0)
    sumo.close(owner)
    return rate


def highway_env_steps_per_s(steps: int, image_size: int, seed: int = 0) -> float:
    """highway-env intersection-v0, grayscale image of the same size, continuous actions."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers its envs)

    env = gym.make("intersection-v0", config={
        "observation": {"type": "GrayscaleObservation", "observation_shape": (image_size, image_size),
                        "stack_size": 1, "weights": [0.2989, 0.5870, 0.1140]},
        "action": {"type": "ContinuousAction"}, "offscreen_rendering": True})
    env.reset(seed=seed)
    env.action_space.seed(seed)
    busy, done = 0.0, 0
    while done < steps:
        t0 = time.perf_counter()
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        busy += time.perf_counter() - t0
        done += 1
        if term or trunc:
            env.reset()
    env.close()
    return done / busy


def bench_env(town: str, density: str, steps: int, image_size: int = 64) -> dict:
    """The three figures and their ratios."""
    ours = env_steps_per_s(town, density, steps, image_size)
    floor = sumo_steps_per_s(town, density, steps)
    peer = highway_env_steps_per_s(max(steps // 10, 50), image_size)
    return {"town": town, "density": density, "steps": steps, "image_size": image_size,
            "env_steps_per_s": round(ours, 1), "sumo_steps_per_s": round(floor, 1),
            "highway_env_steps_per_s": round(peer, 1),
            "env_vs_highway_env": round(ours / peer, 2), "env_vs_sumo": round(ours / floor, 3)}
