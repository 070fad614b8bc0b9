"""`urbandrive bench env`: our env against bare SUMO (the floor) and highway-env (the peer).

libsumo runs one simulation per process, so bare SUMO runs in a second process, and the two take
turns in slices of ``SLICE`` steps: the expert drives ``SLICE`` env steps, then the floor process
steps its own simulation of the same traffic (started and warmed up with the same seed as the env's
episode) as often, and so on. A slow or fast spell of a shared machine (they last seconds) so falls
on both figures alike. highway-env steps a tenth as often after each episode.
"""

from __future__ import annotations

import multiprocessing
import os
import time

import libsumo
import numpy as np

from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.sim import sumo
from urbandrive.sim.density import density_for
from urbandrive.sim.town import load_town
from urbandrive.sim.traffic import Traffic

SLICE = 200  # env steps between turns (~0.6 s here: shorter than the machine's spells; each turn starts
# with caches the other process emptied, a cost that is smaller the longer the slice)


class _SimOwner:
    """Holds the floor process's simulation."""


def _floor(conn, town: str, density: str) -> None:
    """The floor process: on ("start", seed) a fresh warmed-up simulation of the env's traffic
    (respawns and the env's share of jaywalkers included; no ego, no image); on ("steps", n) the
    seconds n steps of it take; on ("stop",) the end."""
    owner, t = _SimOwner(), load_town(town)
    while True:
        msg = conn.recv()
        if msg[0] == "stop":
            sumo.close(owner)
            return
        if msg[0] == "start":
            sumo.start(owner, t.net_file, msg[1])
            traffic = Traffic(t, density_for(t, density), np.random.default_rng(msg[1]),
                              jaywalk_share=EnvConfig().jaywalk_share)
            traffic.populate()
            for _ in range(round(EnvConfig().warmup_s / sumo.STEP_LENGTH)):
                libsumo.simulationStep()
                traffic.after_step()
            conn.send(None)
        else:
            t0 = time.perf_counter()
            for _ in range(msg[1]):
                libsumo.simulationStep()
                traffic.after_step()
            conn.send(time.perf_counter() - t0)


def episode_in_turns(env: UrbanDriveEnv, floor, max_steps: int, seed: int) -> tuple[float, float, int]:
    """(env seconds, floor seconds, steps) of one episode from ``reset(seed)`` (not timed), stopped
    after ``max_steps``: env.step + expert label + image, and bare SUMO as many steps, in turns."""
    driver = ExpertDriver()
    obs, _ = env.reset(seed=seed)
    floor.send(("start", seed))
    floor.recv()
    busy_env = busy_floor = 0.0
    steps, over = 0, False
    while not over and steps < max_steps:
        n, t0 = 0, time.perf_counter()
        while not over and n < SLICE and steps + n < max_steps:
            action = driver.act(obs, env.world_view()).action
            obs, _, term, trunc, _ = env.step(action)
            n += 1
            over = term or trunc
        busy_env += time.perf_counter() - t0
        floor.send(("steps", n))
        busy_floor += floor.recv()
        steps += n
    return busy_env, busy_floor, steps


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
    short), the floor taking turns with the env (see the module docstring), each episode followed
    by a tenth as many highway-env steps (which is much slower)."""
    if steps < 1:
        raise UrbanDriveError(f"--steps {steps}: env steps to time, >= 1")
    env = UrbanDriveEnv(EnvConfig(town=town, density=density, image_size=image_size))
    peer = HighwayEnv(image_size)
    ctx = multiprocessing.get_context("spawn")  # a bare process: SUMO and the traffic, nothing else
    conn, child = ctx.Pipe()
    floor = ctx.Process(target=_floor, args=(child, town, density), daemon=True)
    floor.start()
    busy = {"env": 0.0, "sumo": 0.0, "highway_env": 0.0}
    done = peer_steps = 0
    per_episode = []  # env / bare SUMO of each episode: the spread the machine and the episodes give
    try:
        while done < steps:
            e, s, n = episode_in_turns(env, conn, steps - done, seed=len(per_episode))
            busy["env"] += e
            busy["sumo"] += s
            peer_n = max(1, n // 10)
            busy["highway_env"] += peer.seconds(peer_n)
            done += n
            peer_steps += peer_n
            per_episode.append(s / e)
        conn.send(("stop",))
        floor.join(timeout=30)
    finally:
        if floor.is_alive():
            floor.kill()
        env.close()
        peer.close()
    ours, floor_rate, peer_rate = done / busy["env"], done / busy["sumo"], peer_steps / busy["highway_env"]
    return {"town": town, "density": density, "steps": done, "image_size": image_size,
            "episodes": len(per_episode), "slice": SLICE,
            "env_steps_per_s": round(ours, 1), "sumo_steps_per_s": round(floor_rate, 1),
            "highway_env_steps_per_s": round(peer_rate, 1),
            "env_vs_highway_env": round(ours / peer_rate, 2), "env_vs_sumo": round(ours / floor_rate, 3),
            "env_vs_sumo_per_episode": [round(x, 3) for x in per_episode]}
