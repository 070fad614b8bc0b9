"""The rollouts' settings, apart from the simulator (presets and the CLI check them without libsumo):
recovery views (``urbandrive.rollouts.record``), and the pools' choices (``urbandrive.rollouts.pool``):
backends, where a learned driver's networks run, how many local workers."""

from __future__ import annotations

import os
from dataclasses import dataclass

from urbandrive.errors import UrbanDriveError

BACKENDS = ("local", "ray")
INFERENCE = ("batched", "worker")  # where a learned driver's networks run: batched in the caller, or in each worker


@dataclass(frozen=True)
class RecoveryConfig:
    """Recovery views per recorded step and the ranges their displacements are drawn from (uniform)."""

    views: int = 0  # displaced views tried per recorded step (0: none); a pose off the road or touching
    # someone is skipped, so fewer may be kept
    lateral: float = 1.0  # [m] displacement sideways drawn from [-lateral, lateral] (LBC: about 1 m)
    yaw: float = 0.25  # [rad] (~14 degrees) turn drawn from [-yaw, yaw]
    ahead: float = 0.0  # [m] > 0: each view also moved forward (negative: back) by a shift drawn from [-ahead, ahead]
    speed: float = 0.0  # [m/s] > 0: each view labelled at a speed drawn from [0, speed] instead of the ego's

    def __post_init__(self):
        values = (self.views, self.lateral, self.yaw, self.ahead, self.speed)
        if not all(isinstance(v, (int, float)) and 0 <= v < float("inf") for v in values):  # NaN fails too
            raise UrbanDriveError(f"recovery views {self.views}, lateral {self.lateral} m, yaw {self.yaw} rad, "
                                  f"ahead {self.ahead} m, speed {self.speed} m/s: each must be finite and >= 0")


def max_local_workers() -> int:
    """The most local worker processes a pool may start: 8 per core (each holds a simulation and
    its libraries, about 1 GB; more only swap)."""
    return 8 * (os.cpu_count() or 1)


def check_local_workers(workers: int) -> None:
    """Refuse a number of local worker processes below 1 or above ``max_local_workers``."""
    if not 1 <= workers <= max_local_workers():
        raise UrbanDriveError(f"--workers {workers}: local worker processes, at least 1 and at most "
                              f"{max_local_workers()} (8 per core of this machine; --backend ray for more)")


def check_inference(inference: str, what: str = "--inference") -> str:
    """``inference`` if it is one of INFERENCE, else an error naming ``what`` (the flag or preset key)."""
    if inference not in INFERENCE:
        raise UrbanDriveError(f"{what} {inference!r}: choose from {', '.join(INFERENCE)}")
    return inference
