"""DAgger (Ross et al. 2011): the learner drives, the expert with share beta_i of each step, the
expert labels every frame, and every frame is aggregated. beta_i follows a schedule of the iteration,
as ``imitation``'s ``beta_schedule``: constant (the default, 0: the learner drives every step, as the
paper's code), or decaying linearly or exponentially from its iteration-1 value."""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from urbandrive.algorithms.layout import rollout_key
from urbandrive.algorithms.strategies.base import Cost, Iteration, Strategy, StudyContext, collection
from urbandrive.algorithms.strategies.registry import register
from urbandrive.errors import UrbanDriveError

SCHEDULES = ("constant", "linear", "exponential")


@dataclass(frozen=True)
class BetaSchedule:
    """DAgger's expert share of control in iteration i >= 1 (``[dagger]`` in a preset). Also the
    critical-state variants', which drive (and share) DAgger's on-policy rollouts."""

    beta: float = 0.0  # the share in iteration 1
    schedule: str = "constant"  # constant: beta in every iteration; linear: beta (1 - (i - 1) / rampdown),
    # 0 from iteration rampdown + 1 on; exponential: beta decay^(i - 1)
    rampdown: int = 3  # linear: iterations over which beta falls to 0
    decay: float = 0.5  # exponential: beta's factor per iteration

    def __post_init__(self):
        if self.schedule not in SCHEDULES:
            raise UrbanDriveError(f"schedule {self.schedule!r}: choose from {', '.join(SCHEDULES)}")
        if not 0.0 <= self.beta <= 1.0:
            raise UrbanDriveError(f"beta {self.beta}: a share in [0, 1] (the expert's of control in iteration 1)")
        if not 1 <= self.rampdown <= 100:
            raise UrbanDriveError(f"rampdown {self.rampdown}: iterations in 1..100")
        if not 0.0 <= self.decay <= 1.0:
            raise UrbanDriveError(f"decay {self.decay}: a factor in [0, 1] per iteration")

    def __call__(self, i: int) -> float:
        """beta of iteration ``i`` (1 is the first on-policy one)."""
        if i < 1:
            raise UrbanDriveError(f"iteration {i}: beta is a share of on-policy iterations, 1 and on")
        if self.schedule == "linear":
            return self.beta * max(0.0, 1.0 - (i - 1) / self.rampdown)
        if self.schedule == "exponential":
            return self.beta * self.decay ** (i - 1)
        return self.beta


@register
class DAgger(Strategy):
    kind = "dagger"
    bases = {"dagger": "every on-policy frame, expert-labelled, aggregated (DAgger)"}
    cost = Cost(shares_first=True)
    Settings = BetaSchedule

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        beta = self.config.table(DAgger.kind)(it.i)
        factory = self.factory(((str(it.prev),),), expert_weight=beta, per="step", label=True)
        how = "onpolicy" + (f"-beta{beta}" if beta else "")
        frames = ctx.rollouts(rollout_key(self.variant, it.seed, it.i, how, shared=True), factory,
                              self.config.onpolicy_frames, keep_failed=True)
        return frames, collection(frames)
