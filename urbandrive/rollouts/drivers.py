"""Drivers: what turns an observation (and, for experts, the privileged world view) into controls.

A driver is anything with ``name``, ``reset()`` and ``act(obs, view) -> [steer, throttle, brake]``.
Learners ignore ``view``; experts read only ``view``. New kinds plug into ``DRIVERS``.
"""

from __future__ import annotations

from typing import Callable, Protocol

import numpy as np

from experts import ExpertConfig, RuleBasedExpert
from urbandrive.env.world import WorldView
from urbandrive.errors import UrbanDriveError


class Driver(Protocol):
    name: str

    def reset(self) -> None:
        """Called at the start of every episode."""

    def act(self, obs: dict, view: WorldView) -> np.ndarray:
        """Controls [steer, throttle, brake] for this step."""


class ExpertDriver:
    """The rule-based expert (``experts.rule_based``)."""

    name = "expert"

    def __init__(self, config: ExpertConfig | None = None):
        self.expert = RuleBasedExpert(config)

    def reset(self) -> None:
        pass

    def act(self, obs: dict, view: WorldView) -> np.ndarray:
        return self.expert.act(view)


#: driver spec -> factory. A spec is a name, or ``name:ARG`` for drivers that take one.
DRIVERS: dict[str, Callable[[str | None], Driver]] = {
    "expert": lambda arg: ExpertDriver(),
}


def make_driver(spec: str) -> Driver:
    """Build the driver named by ``spec`` (e.g. ``expert``)."""
    name, _, arg = spec.partition(":")
    if name not in DRIVERS:
        raise UrbanDriveError(f"unknown driver {spec!r}; available drivers: {', '.join(sorted(DRIVERS))}")
    return DRIVERS[name](arg or None)
