"""Drivers: what turns an observation (and, for experts, the privileged world view) into controls.

A driver has ``name``, ``reset(rng)`` (start of an episode, with the episode's generator) and
``act(obs, view) -> Decision``. A decision carries the executed control, the clean expert label and
the learner's prediction when a learner ran, so that any sampling rule can later be computed from the
stored frames alone. Learners ignore ``view``; experts read only ``view``.

Drivers travel to worker processes as *factories*: frozen (hashable, picklable) dataclasses whose call
builds the driver, so a worker can keep one driver per factory. ``ExpertFactory`` makes the expert
drivers named by a spec string (``expert``, ``expert+triangular``, ``expert+gaussian:COV``); the policy
layer adds learners and mixtures of them without this module knowing it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np

from experts import ExpertConfig, RuleBasedExpert
from urbandrive.env.world import WorldView
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.noise import GaussianNoise, TriangularNoise

CONTROLS = ("steer", "throttle", "brake")  # the order of every control vector


@dataclass
class Decision:
    """One step's controls, each [steer, throttle, brake]."""

    action: np.ndarray  # executed
    expert: np.ndarray | None = None  # clean expert label (None when no expert ran)
    learner: np.ndarray | None = None  # learner prediction (None when no learner ran)
    noise: bool = False  # the executed control was perturbed
    by_expert: bool = True  # the expert (possibly perturbed) chose the executed control

    def columns(self) -> dict:
        """The decision as table columns (the store's frames, the benchmark's traces): the flags, then
        the executed control, the learner's and the expert's (NaN where none ran)."""
        row = {"noise": bool(self.noise), "by_expert": bool(self.by_expert)}
        for prefix, controls in (("", self.action), ("learner_", self.learner), ("expert_", self.expert)):
            for i, name in enumerate(CONTROLS):
                row[prefix + name] = math.nan if controls is None else float(controls[i])
        return row


class Driver(Protocol):
    name: str

    def reset(self, rng: np.random.Generator) -> None:
        """Called at the start of every episode with the episode's generator."""

    def act(self, obs: dict, view: WorldView) -> Decision:
        """Controls for this step."""


DriverFactory = Callable[[], Driver]


class ExpertDriver:
    """The rule-based expert (``experts.rule_based``), optionally with noise on what it executes."""

    def __init__(self, noise: TriangularNoise | GaussianNoise | None = None, name: str = "expert",
                 config: ExpertConfig | None = None):
        self.expert = RuleBasedExpert(config)
        self.noise = noise
        self.name = name

    def reset(self, rng: np.random.Generator) -> None:
        if self.noise is not None:
            self.noise.reset(rng)

    def label(self, view: WorldView) -> np.ndarray:
        return self.expert.act(view)

    def act(self, obs: dict, view: WorldView) -> Decision:
        label = self.label(view)
        if self.noise is None:
            return Decision(label, expert=label)
        executed, noisy = self.noise.apply(label, view.ego_speed, view.dt)
        return Decision(executed, expert=label, noise=noisy)


EXPERT_KINDS = ("expert", "expert+triangular", "expert+gaussian")


def parse_covariance(arg: str) -> list:
    """``s,t,b`` (three variances) or a JSON file holding a 3x3 ``covariance`` (as DART writes)."""
    path = Path(arg)
    if path.suffix == ".json":
        if not path.is_file():
            raise UrbanDriveError(f"covariance file {path} does not exist")
        try:
            return json.loads(path.read_text())["covariance"]
        except (json.JSONDecodeError, KeyError) as exc:
            raise UrbanDriveError(f"{path} must be JSON with a 3x3 'covariance'") from exc
    try:
        values = [float(v) for v in arg.split(",")]
    except ValueError as exc:
        raise UrbanDriveError(f"covariance {arg!r}: give three variances 's,t,b' or a .json file") from exc
    if len(values) != 3:
        raise UrbanDriveError(f"covariance {arg!r}: give three variances 's,t,b' or a .json file")
    return values


@dataclass(frozen=True)
class ExpertFactory:
    """Builds an expert driver: ``kind`` in EXPERT_KINDS; ``covariance`` for the Gaussian kind."""

    kind: str = "expert"
    covariance: tuple = field(default=())

    def __post_init__(self):
        if self.kind not in EXPERT_KINDS:
            raise UrbanDriveError(f"unknown expert driver {self.kind!r}; choose from {', '.join(EXPERT_KINDS)}")
        if self.kind == "expert+gaussian":
            GaussianNoise(self.covariance)  # validate here, not in a worker

    @classmethod
    def parse(cls, spec: str) -> ExpertFactory:
        name, _, arg = spec.partition(":")
        if name not in EXPERT_KINDS:
            raise UrbanDriveError(f"unknown driver {spec!r}; expert drivers are {', '.join(EXPERT_KINDS)}")
        if name == "expert+gaussian":
            if not arg:
                raise UrbanDriveError("expert+gaussian needs a covariance: expert+gaussian:s,t,b or :FILE.json")
            cov = np.asarray(parse_covariance(arg), dtype=np.float64)
            return cls(name, tuple(map(tuple, cov)) if cov.ndim == 2 else tuple(cov))
        if arg:
            raise UrbanDriveError(f"driver {name!r} takes no argument (got {arg!r})")
        return cls(name)

    @property
    def spec(self) -> str:
        """The driver's name as results record it; the Gaussian kind carries its covariance."""
        if self.kind != "expert+gaussian":
            return self.kind
        return f"{self.kind}:{json.dumps(np.asarray(self.covariance).tolist())}"

    def __call__(self) -> ExpertDriver:
        if self.kind == "expert+triangular":
            return ExpertDriver(TriangularNoise(), name=self.kind)
        if self.kind == "expert+gaussian":
            return ExpertDriver(GaussianNoise(self.covariance), name=self.kind)
        return ExpertDriver()
