"""HG-DAgger (Kelly et al. 2019): the learner drives and the expert takes the wheel where the learner
departs from it (the study's ``[gate]``, ``policy.config.Gate``: steer, pedal, distance from the
centre line) until both are close again; only the frames the expert drove join the training set."""

from __future__ import annotations

import pandas as pd

from urbandrive.algorithms.layout import rollout_key
from urbandrive.algorithms.strategies.base import Iteration, Strategy, StudyContext, collection
from urbandrive.algorithms.strategies.registry import register


def expert_frames(candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
    """The frames the expert drove, with their number and share recorded in ``sel``."""
    taken = candidates["by_expert"].to_numpy(bool)
    sel.update(kept=int(taken.sum()), kept_share=float(taken.mean()) if len(taken) else 0.0)
    return candidates[taken]


@register
class HGDAgger(Strategy):
    kind = "hg"
    bases = {"hg-dagger": "the expert takes over where the learner departs from it; its frames aggregated "
                          "(HG-DAgger)"}

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        factory = self.factory(((str(it.prev),),), label=True, gate=self.config.gate)
        frames = ctx.rollouts(rollout_key(self.variant, it.seed, it.i, "hg", shared=True), factory,
                              self.config.onpolicy_frames, keep_failed=True)
        return frames, collection(frames)

    def keep(self, ctx: StudyContext, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        return expert_frames(candidates, sel)
