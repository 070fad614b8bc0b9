"""SafeDAgger (Zhang & Cho 2017): a safety head on the previous policy's features, fitted on D0's
held-out episodes (``urbandrive/policy/safety.py``), says where the policy would depart from the
expert; the expert drives there and only those frames join the training set."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from urbandrive.algorithms.strategies.base import Iteration, Strategy, collection
from urbandrive.algorithms.strategies.hg_dagger import expert_frames
from urbandrive.policy.safety import SAFETY_FILE, train_safety
from urbandrive.policy.train import TrainConfig, pick_device, split_episodes


class SafeDAgger(Strategy):
    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        factory = self.factory(((str(it.prev),),), label=True, safety=str(self.head(study, it)))
        frames = study.rollouts(f"{self.variant.name}-s{it.seed}-i{it.i}-safe", factory, self.config.onpolicy_frames,
                                keep_failed=True)
        return frames, collection(frames)

    def keep(self, study, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        return expert_frames(candidates, sel)

    def head(self, study, it: Iteration) -> Path:
        """The safety head of policy i-1, a stage of its own (fitted once, then read)."""
        c = self.config
        folder = study.root / "variants" / self.variant.name / f"s{it.seed}" / f"iter{it.i}" / "safety"

        def run() -> dict:
            held_out = it.d0[split_episodes(it.d0, TrainConfig.val_share, c.seed)]
            return train_safety(it.prev, held_out, folder / SAFETY_FILE, gate=c.gate, steps=c.safety_steps,
                                seed=study.seed("safety", self.variant.name, it.seed, it.i),
                                device=str(pick_device(c.train.device)), brake_gain=c.brake_gain)
        study.stage(folder, f"{self.variant.name} s{it.seed} safety head for iteration {it.i}", run)
        return folder / SAFETY_FILE
