"""`urbandrive bench drive`: a policy driving dense town01 with 1 env and with 8 envs in one batch.

The policy is an untrained CILRS of the chosen backbone (its speed does not depend on its weights),
saved to a temporary run folder; it drives through a ``LockstepPool`` (local env processes, one
batched forward pass here per step, timed). Episodes are random routes and restart when they end. Both figures come
from this call, one after the other, counting env steps per second of wall time from the first
answered step (every env process is up and reset by then).
"""

from __future__ import annotations

import itertools
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import torch

from urbandrive.env.driving_env import EnvConfig
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.batched import InferenceServer
from urbandrive.policy.checkpoint import save_policy
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.train import pick_device
from urbandrive.rollouts.episode import run_episode
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.worker import worker_driver, worker_env


class _Enough(Exception):
    """Raised from the answering side once enough steps were counted."""


@dataclass(frozen=True)
class _Drive:
    env: EnvConfig
    driver: PolicyFactory
    seed: int


def _drive(job: _Drive) -> dict:
    return run_episode(worker_env(job.env), worker_driver(job.driver), seed=job.seed)


def _rate(run: Path, envs: int, steps: int, config: EnvConfig) -> float:
    server = InferenceServer("auto")
    t0, first = None, 0  # the clock starts at the first answered step (its images are not counted)

    def answer(questions: list) -> list:
        nonlocal t0, first
        if t0 is None:
            t0, first = time.perf_counter(), len(questions)
        elif server.images - first >= steps:
            raise _Enough
        return server(questions)

    pool = LockstepPool(envs, answer)
    factory = PolicyFactory(((str(run),),))
    try:
        for _ in pool.map_unordered(_drive, (_Drive(config, factory, seed) for seed in itertools.count())):
            pass
    except _Enough:
        pass
    finally:
        pool.close()
    return (server.images - first) / (time.perf_counter() - t0)


def bench_drive(steps: int = 1600, town: str = "town01", density: str = "dense", image_size: int = 64,
                backbone: str = "resnet") -> dict:
    if steps < 4:
        raise UrbanDriveError(f"--steps {steps}: at least 4 (a quarter of them drive the one-env figure)")
    torch.manual_seed(0)
    model = CILRS(PolicyConfig(backbone=backbone, image_size=image_size))
    config = EnvConfig(town=town, density=density, image_size=image_size)
    with tempfile.TemporaryDirectory(prefix="urbandrive-bench-") as tmp:
        run = save_policy(Path(tmp) / "policy.pt", model, env={"image_size": image_size}, train={})
        one = _rate(run, 1, steps // 4, config)
        eight = _rate(run, 8, steps, config)
    return {"device": str(pick_device("auto")), "backbone": backbone, "town": town, "density": density,
            "policy_steps_per_s_1_env": round(one, 1), "policy_steps_per_s_8_envs": round(eight, 1),
            "speedup_8_envs": round(eight / one, 2)}
