"""SMILe (Ross & Bagnell 2010): a stochastic mixture of the expert and every learner so far drives
(one member per episode); each learner trains on its own iteration's frames only, and the benchmark
drives the mixture of the learners with the expert's share removed."""

from __future__ import annotations

import pandas as pd

from urbandrive.algorithms import smile
from urbandrive.algorithms.strategies.base import Iteration, Strategy, collection
from urbandrive.policy.driver import PolicyFactory


class SMILe(Strategy):
    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        expert_w, weights = smile.mixture_weights(len(it.learners), self.config.smile_rate)
        factory = self.factory(tuple((str(p),) for p in it.learners), tuple(map(float, weights)), float(expert_w),
                               per="episode", label=True)
        frames = study.rollouts(f"{self.variant.name}-s{it.seed}-i{it.i}-mixture", factory,
                                self.config.onpolicy_frames, keep_failed=True)
        return frames, {**collection(frames), "expert_weight": float(expert_w)}

    def update(self, study, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        return new.assign(source=tag)

    def driver(self, trained: list[dict], record: dict) -> PolicyFactory:
        if record["iteration"] == 0:
            return super().driver(trained, record)
        members = [t["policy"] for t in trained if t["iteration"] <= record["iteration"]]
        weights = smile.final_weights(len(members), self.config.smile_rate)
        return self.factory(tuple((p,) for p in members), tuple(map(float, weights)))
