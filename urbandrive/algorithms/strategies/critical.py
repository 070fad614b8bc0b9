"""DA-CS and DA-RB (Prakash et al. 2020, Algorithm 1): of the on-policy frames, the critical ones by
the variant's criterion join the training set - aggregated (DA-CS) or into the replay buffer of
|D0| frames that evicts expert frames only (DA-RB). The threshold is fixed in iteration 1 to keep
``target_share`` of the frames; the variant stops when a later iteration keeps less than
``floor_share``. The ``rank`` criterion scores expert-driven states instead of the learner's."""

from __future__ import annotations

import numpy as np
import pandas as pd

from urbandrive.algorithms import buffer, criteria, scoring
from urbandrive.algorithms.strategies.base import Iteration, Strategy


class Critical(Strategy):
    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        if self.variant.criterion != "rank":
            return super().collect(study, it)
        factory = self.factory(((str(it.prev),),), (0.0,), 1.0, label=True)  # the expert drives, the policy predicts
        return study.rollouts(f"{it.prev_key}-expert-states", factory, self.config.onpolicy_frames,
                              keep_failed=False), {}

    def keep(self, study, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        c, v = self.config, self.variant
        unc = scoring.dropout_variance(it.prev, candidates, c.unc_passes) if v.criterion == "unc" else None
        h = criteria.score(candidates, v.criterion, unc, brake_gain=c.brake_gain)
        alpha = criteria.calibrate(h, c.target_share) if it.alpha is None else it.alpha
        mask = criteria.critical(h, alpha)
        sel.update(alpha=float(alpha), kept_share=float(mask.mean()) if len(mask) else 0.0, kept=int(mask.sum()))
        if it.i > 1 and sel["kept_share"] < c.floor_share:
            sel["stopped"] = True
        return candidates[mask]

    def update(self, study, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        if not self.variant.buffer:
            return super().update(study, it, new, tag)
        rng = np.random.default_rng(study.seed("buffer", self.variant.name, it.seed, it.i))
        return buffer.replay_buffer(it.table, new, tag, len(it.d0), rng)  # capacity |D0|
