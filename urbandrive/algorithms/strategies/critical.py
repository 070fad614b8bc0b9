"""DA-CS and DA-RB (Prakash et al. 2020, Algorithm 1): of the on-policy frames, the critical ones by
the variant's criterion join the training set - aggregated (DA-CS) or into the replay buffer of
|D0| frames that evicts expert frames only (DA-RB). The threshold is fixed in iteration 1 to keep
``target_share`` of the frames; the variant stops when a later iteration keeps less than
``floor_share``. The ``rank`` criterion scores expert-driven states instead of the learner's; the
others drive DAgger's on-policy rollouts (its ``[dagger]`` beta included) and share them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from urbandrive.algorithms import buffer
from urbandrive.algorithms.criteria import CRITERIA, calibrate, critical, score
from urbandrive.algorithms.layout import rollout_key
from urbandrive.algorithms.strategies.base import Cost, Iteration, StudyContext
from urbandrive.algorithms.strategies.dagger import DAgger
from urbandrive.algorithms.strategies.registry import register
from urbandrive.errors import UrbanDriveError

BUFFERED = "da-rb"  # the base whose kept frames go into the replay buffer


@dataclass(frozen=True)
class CriticalSettings:
    """``[critical]`` in a preset."""

    target_share: float = 0.13  # kept share of on-policy frames in iteration 1 (2 h of 15 h)
    floor_share: float = 0.03  # stop when the kept share falls below this (0.5 h of 15 h)
    unc_passes: int = 100  # dropout passes of the unc criterion

    def __post_init__(self):
        if not 0 < self.floor_share < self.target_share < 1:
            raise UrbanDriveError("need 0 < floor_share < target_share < 1")
        if not 1 <= self.unc_passes <= 10_000:
            raise UrbanDriveError(f"unc_passes {self.unc_passes}: at least 1, at most 10,000")


@register
class Critical(DAgger):
    kind = "critical"
    bases = {"da-cs": "critical on-policy states, aggregated (DA-CS)",
             BUFFERED: "critical on-policy states into the fixed-size replay buffer (DA-RB)"}
    criteria = CRITERIA
    cost = Cost(shares_first=True)
    Settings = CriticalSettings

    @property
    def buffer(self) -> bool:
        """DA-RB: a fixed-size buffer with expert-only eviction (DA-CS aggregates)."""
        return self.variant.base == BUFFERED

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        if self.variant.criterion != "rank":
            return super().collect(ctx, it)
        factory = self.factory(((str(it.prev),),), (0.0,), 1.0, label=True)  # the expert drives, the policy predicts
        return ctx.rollouts(rollout_key(self.variant, it.seed, it.i, "expert-states", shared=True), factory,
                            self.config.onpolicy_frames, keep_failed=False), {}

    def keep(self, ctx: StudyContext, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        s, v = self.settings, self.variant
        if v.criterion == "unc":
            from urbandrive.algorithms import scoring

            unc = scoring.dropout_variance(it.prev, candidates, s.unc_passes)
        else:
            unc = None
        h = score(candidates, v.criterion, unc, brake_gain=self.config.brake_gain)
        alpha = calibrate(h, s.target_share) if it.alpha is None else it.alpha
        mask = critical(h, alpha)
        sel.update(alpha=float(alpha), kept_share=float(mask.mean()) if len(mask) else 0.0, kept=int(mask.sum()))
        if it.i > 1 and sel["kept_share"] < s.floor_share:
            sel["stopped"] = True
        return candidates[mask]

    def update(self, ctx: StudyContext, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        if not self.buffer:
            return super().update(ctx, it, new, tag)
        rng = np.random.default_rng(ctx.seed("buffer", self.variant.name, it.seed, it.i))
        return buffer.replay_buffer(it.table, new, tag, len(it.d0), rng)  # capacity |D0|
