"""HG-DAgger (Kelly et al. 2019): the learner drives and the expert takes the wheel where the learner
departs from it (``policy.config.Gate``: steer, pedal, distance from the centre line) until both
are close again; only the frames the expert drove join the training set."""

from __future__ import annotations

import pandas as pd

from urbandrive.algorithms.strategies.base import Iteration, Strategy, collection


def expert_frames(candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
    """The frames the expert drove, with their number and share recorded in ``sel``."""
    taken = candidates["by_expert"].to_numpy(bool)
    sel.update(kept=int(taken.sum()), kept_share=float(taken.mean()) if len(taken) else 0.0)
    return candidates[taken]


class HGDAgger(Strategy):
    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        factory = self.factory(((str(it.prev),),), label=True, gate=self.config.gate)
        frames = study.rollouts(f"{it.prev_key}-hg", factory, self.config.onpolicy_frames, keep_failed=True)
        return frames, collection(frames)

    def keep(self, study, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        return expert_frames(candidates, sel)
