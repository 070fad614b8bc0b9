"""`urbandrive bench drive`: a policy driving dense town01 with 1 env and with 8 envs in one batch.

The policy is an untrained CILRS of the chosen backbone (its speed does not depend on its weights);
episodes are random routes and restart when they end. Both figures come from this call, one after the
other, counting env steps per second of wall time once the env processes are up.
"""

from __future__ import annotations

import itertools
import time

import torch

from urbandrive.env.driving_env import EnvConfig
from urbandrive.policy.driver import Ensemble
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.train import pick_device
from urbandrive.policy.vector import VectorDriving, VectorJob


class _Enough(Exception):
    """Raised from the step hook once enough steps were counted."""


def _rate(ensemble: Ensemble, envs: int, steps: int, config: EnvConfig) -> float:
    driving = VectorDriving(ensemble, envs)
    done = 0
    t0 = None

    def count(n: int) -> None:
        nonlocal done, t0
        if t0 is None:
            t0 = time.perf_counter()  # the first batched step: every env is up and reset
            return
        done += n
        if done >= steps:
            raise _Enough

    try:
        for _ in driving.run((VectorJob(config, seed, None) for seed in itertools.count()), on_step=count):
            pass
    except _Enough:
        pass
    finally:
        driving.close()
    return done / (time.perf_counter() - t0)


def bench_drive(steps: int = 1600, town: str = "town01", density: str = "dense", image_size: int = 64,
                backbone: str = "resnet18") -> dict:
    device = pick_device("auto")
    torch.manual_seed(0)
    ensemble = Ensemble([CILRS(PolicyConfig(backbone=backbone, image_size=image_size)).to(device).eval()], device)
    config = EnvConfig(town=town, density=density, image_size=image_size)
    one = _rate(ensemble, 1, steps // 4, config)
    eight = _rate(ensemble, 8, steps, config)
    return {"device": str(device), "backbone": backbone, "town": town, "density": density,
            "policy_steps_per_s_1_env": round(one, 1), "policy_steps_per_s_8_envs": round(eight, 1),
            "speedup_8_envs": round(eight / one, 2)}
