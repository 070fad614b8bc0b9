"""DART (Laskey et al. 2017): the expert drives with Gaussian noise whose covariance is fitted to the
previous policy's error on D0's held-out episodes; those frames are aggregated."""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from urbandrive.algorithms import dart
from urbandrive.algorithms.layout import rollout_key
from urbandrive.algorithms.strategies.base import Cost, Iteration, Strategy, StudyContext
from urbandrive.algorithms.strategies.registry import register
from urbandrive.errors import UrbanDriveError


@dataclass(frozen=True)
class DartSettings:
    """``[dart]`` in a preset."""

    trace: float = 0.0  # > 0: rescale the fitted covariance to this trace (our stand-in for DART's prior); 0: as fitted

    def __post_init__(self):
        if not 0.0 <= self.trace <= 1e6:
            raise UrbanDriveError(f"trace {self.trace}: a trace in [0, 1e+06] (0: as fitted)")


@register
class DART(Strategy):
    kind = "dart"
    bases = {"dart": "expert data with Gaussian noise fitted to the learner's error, aggregated (DART)"}
    cost = Cost(expert_drives=True)
    Settings = DartSettings

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        from urbandrive.algorithms import scoring
        from urbandrive.policy.train import TrainConfig, split_episodes
        from urbandrive.rollouts.drivers import ExpertFactory

        c = self.config
        val = it.d0[split_episodes(it.d0, TrainConfig.val_share, c.seed)]  # D0's held-out episodes
        pred = scoring.predict(it.prev, val, "cpu")
        labels = val[["expert_steer", "expert_throttle", "expert_brake"]].to_numpy()
        deltas = [labels[m] - pred[m] for m in (val["episode"] == e for e in val["episode"].unique())]
        cov = dart.fit_covariance(deltas, self.settings.trace or None)
        factory = ExpertFactory("expert+gaussian", tuple(map(tuple, cov)))
        frames = ctx.rollouts(rollout_key(self.variant, it.seed, it.i, "dart", shared=False), factory,
                              c.onpolicy_frames, keep_failed=False)
        return frames, {"covariance": cov.tolist()}
