"""DART (Laskey et al. 2017): the expert drives with Gaussian noise whose covariance is fitted to the
previous policy's error on D0's held-out episodes; those frames are aggregated."""

from __future__ import annotations

import pandas as pd

from urbandrive.algorithms import dart, scoring
from urbandrive.algorithms.strategies.base import Iteration, Strategy
from urbandrive.policy.train import TrainConfig, split_episodes
from urbandrive.rollouts.drivers import ExpertFactory


class DART(Strategy):
    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        c = self.config
        val = it.d0[split_episodes(it.d0, TrainConfig.val_share, c.seed)]  # D0's held-out episodes
        pred = scoring.predict(it.prev, val, "cpu")
        labels = val[["expert_steer", "expert_throttle", "expert_brake"]].to_numpy()
        deltas = [labels[m] - pred[m] for m in (val["episode"] == e for e in val["episode"].unique())]
        cov = dart.fit_covariance(deltas, c.dart_trace or None)
        factory = ExpertFactory("expert+gaussian", tuple(map(tuple, cov)))
        frames = study.rollouts(f"{self.variant.name}-s{it.seed}-i{it.i}-dart", factory, c.onpolicy_frames,
                                keep_failed=False)
        return frames, {"covariance": cov.tolist()}
