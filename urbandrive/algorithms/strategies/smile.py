"""SMILe (Ross & Bagnell 2010): a stochastic mixture of the expert and every learner so far drives
(one member per episode); each learner trains on its own iteration's frames only, and the benchmark
drives the mixture of the learners with the expert's share removed."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import pandas as pd

from urbandrive.algorithms import smile
from urbandrive.algorithms.layout import rollout_key
from urbandrive.algorithms.strategies.base import Iteration, Strategy, StudyContext, collection
from urbandrive.algorithms.strategies.registry import register
from urbandrive.errors import UrbanDriveError

if TYPE_CHECKING:
    from urbandrive.policy.driver import PolicyFactory


@dataclass(frozen=True)
class SmileSettings:
    """``[smile]`` in a preset."""

    rate: float = 0.3  # the mixing rate a (our choice; the paper does not give it)

    def __post_init__(self):
        if not 0.0 < self.rate <= 1.0:
            raise UrbanDriveError(f"rate {self.rate}: a share in (0, 1]")


@register
class SMILe(Strategy):
    kind = "smile"
    bases = {"smile": "stochastic mixture of the expert and every learner (SMILe)"}
    Settings = SmileSettings

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        expert_w, weights = smile.mixture_weights(len(it.learners), self.settings.rate)
        factory = self.factory(tuple((str(p),) for p in it.learners), tuple(map(float, weights)), float(expert_w),
                               per="episode", label=True)
        frames = ctx.rollouts(rollout_key(self.variant, it.seed, it.i, "mixture", shared=False), factory,
                              self.config.onpolicy_frames, keep_failed=True)
        return frames, {**collection(frames), "expert_weight": float(expert_w)}

    def update(self, ctx: StudyContext, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        return new.assign(source=tag)

    def driver(self, trained: list[dict], record: dict) -> PolicyFactory:
        if record["iteration"] == 0:
            return super().driver(trained, record)
        members = [t["policy"] for t in trained if t["iteration"] <= record["iteration"]]
        weights = smile.final_weights(len(members), self.settings.rate)
        return self.factory(tuple((p,) for p in members), tuple(map(float, weights)))
