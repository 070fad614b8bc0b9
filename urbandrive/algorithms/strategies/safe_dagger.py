"""SafeDAgger (Zhang & Cho 2017): a safety head on the previous policy's features, fitted on D0's
held-out episodes (``urbandrive/policy/safety.py``) to the study's ``[gate]``, says where the policy
would depart from the expert; the expert drives there and only those frames join the training set."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from urbandrive.algorithms.layout import iteration_folder, rollout_key
from urbandrive.algorithms.strategies.base import Iteration, Strategy, StudyContext, collection
from urbandrive.algorithms.strategies.hg_dagger import expert_frames
from urbandrive.algorithms.strategies.registry import register
from urbandrive.errors import UrbanDriveError


@dataclass(frozen=True)
class SafeSettings:
    """``[safe]`` in a preset."""

    steps: int = 400  # Adam steps of the safety head on the policy's frozen features

    def __post_init__(self):
        if not 1 <= self.steps <= 10_000_000:
            raise UrbanDriveError(f"steps {self.steps}: at least 1, at most 10,000,000")


@register
class SafeDAgger(Strategy):
    kind = "safe"
    bases = {"safe-dagger": "the expert drives where a safety head says the learner would depart; its frames "
                            "aggregated (SafeDAgger)"}
    Settings = SafeSettings

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        factory = self.factory(((str(it.prev),),), label=True, safety=str(self.head(ctx, it)))
        frames = ctx.rollouts(rollout_key(self.variant, it.seed, it.i, "safe", shared=False), factory,
                              self.config.onpolicy_frames, keep_failed=True)
        return frames, collection(frames)

    def keep(self, ctx: StudyContext, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        return expert_frames(candidates, sel)

    def head(self, ctx: StudyContext, it: Iteration) -> Path:
        """The safety head of policy i-1, a stage of its own (fitted once, then read)."""
        from urbandrive.policy.safety import SAFETY_FILE, train_safety
        from urbandrive.policy.train import TrainConfig, pick_device, split_episodes

        c = self.config
        folder = iteration_folder(ctx.root, self.variant, it.seed, it.i) / "safety"

        def run() -> dict:
            held_out = it.d0[split_episodes(it.d0, TrainConfig.val_share, c.seed)]
            return train_safety(it.prev, held_out, folder / SAFETY_FILE, gate=c.gate, steps=self.settings.steps,
                                seed=ctx.seed("safety", self.variant.name, it.seed, it.i),
                                device=str(pick_device(c.train.device)), brake_gain=c.brake_gain)
        ctx.stage(folder, f"{self.variant.name} s{it.seed} safety head for iteration {it.i}", run)
        return folder / SAFETY_FILE
