"""`urbandrive bench env`: our env against bare SUMO (the floor) and highway-env (the peer).

The three take turns in one process, episode by episode: the expert drives one env episode, then bare
SUMO runs as many steps on a freshly started and warmed-up simulation of the same traffic, then
highway-env steps a tenth as often. A slow or fast spell of a shared machine so falls on all three
alike, and the env and the floor step simulations of the same age.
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


def env_episode(env: UrbanDriveEnv, max_steps: int, seed: int) -> tuple[float, int]:
    """(seconds, steps) of env.step + expert label + image over one episode from ``reset(seed)``
    (the reset is not timed), stopped after ``max_steps`` steps."""
    driver = ExpertDriver()
    obs, _ = env.reset(seed=seed)
    busy, steps, over = 0.0, 0, False
    while not over and steps < max_steps:
        t0 = time.perf_counter()
        action = driver.act(obs, env.world_view()).action
        obs, _, term, trunc, _ = env.step(action)
        busy += time.perf_counter() - t0
        steps += 1
        over = term or trunc
    return busy, steps


def sumo_seconds(town: str, density: str, steps: int, seed: int) -> float:
    """Seconds of bare SUMO stepping the env's traffic (respawns and the env's share of jaywalkers
    included; no ego, no image) for ``steps`` steps, after the env's warm-up."""
    owner = _SimOwner()
    t = load_town(town)
    sumo.start(owner, t.net_file, seed)
    traffic = Traffic(t, density_for(t, density), np.random.default_rng(seed),
                      jaywalk_share=EnvConfig().jaywalk_share)
    traffic.populate()
    for _ in range(round(EnvConfig().warmup_s / sumo.STEP_LENGTH)):
        libsumo.simulationStep()
        traffic.after_step()
    t0 = time.perf_counter()
    for _ in range(steps):
        libsumo.simulationStep()
        traffic.after_step()
    busy = time.perf_counter() - t0
    sumo.close(owner)
    return busy


class HighwayEnv:
    """highway-env intersection-v0, grayscale image of the same size, continuous actions."""

    def __init__(self, image_size: int, seed: int = 0):
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
        import gymnasium as gym
        import highway_env  # noqa: F401  (registers its envs)

        self.env = gym.make("intersection-v0", config={
            "observation": {"type": "GrayscaleObservation", "observation_shape": (image_size, image_size),
                            "stack_size": 1, "weights": [0.2989, 0.5870, 0.1140]},
            "action": {"type": "ContinuousAction"}, "offscreen_rendering": True})
        self.env.reset(seed=seed)
        self.env.action_space.seed(seed)

    def seconds(self, steps: int) -> float:
        busy = 0.0
        for _ in range(steps):
            t0 = time.perf_counter()
            _, _, term, trunc, _ = self.env.step(self.env.action_space.sample())
            busy += time.perf_counter() - t0
            if term or trunc:
                self.env.reset()
        return busy

    def close(self) -> None:
        self.env.close()


def bench_env(town: str, density: str, steps: int, image_size: int = 64) -> dict:
    """The three figures and their ratios over ``steps`` env steps (whole episodes, the last one cut
    short), each episode followed by as many bare-SUMO steps and a tenth as many highway-env steps
    (which is much slower)."""
    env = UrbanDriveEnv(EnvConfig(town=town, density=density, image_size=image_size))
    peer = HighwayEnv(image_size)
    busy = {"env": 0.0, "sumo": 0.0, "highway_env": 0.0}
    done = peer_steps = 0
    per_episode = []  # env / bare SUMO of each episode: the spread the machine and the episodes give
    try:
        while done < steps:
            e, n = env_episode(env, steps - done, seed=len(per_episode))
            s = sumo_seconds(town, density, n, seed=len(per_episode))
            busy["env"] += e
            busy["sumo"] += s
            peer_n = max(1, n // 10)
            busy["highway_env"] += peer.seconds(peer_n)
            done += n
            peer_steps += peer_n
            per_episode.append(s / e)
    finally:
        env.close()
        peer.close()
    ours, floor, peer_rate = done / busy["env"], done / busy["sumo"], peer_steps / busy["highway_env"]
    return {"town": town, "density": density, "steps": done, "image_size": image_size,
            "episodes": len(per_episode),
            "env_steps_per_s": round(ours, 1), "sumo_steps_per_s": round(floor, 1),
            "highway_env_steps_per_s": round(peer_rate, 1),
            "env_vs_highway_env": round(ours / peer_rate, 2), "env_vs_sumo": round(ours / floor, 3),
            "env_vs_sumo_per_episode": [round(x, 3) for x in per_episode]}
