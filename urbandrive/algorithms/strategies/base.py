"""What every variant kind does in an iteration, as hooks with DAgger's behaviour by default.

An iteration i of a variant (``Study.run_variant``): ``collect`` drives and returns the candidate
frames, ``keep`` picks the ones that join the training set, ``update`` makes the new training set,
the study trains policy i from policy i-1 on it, and ``policies`` says which policies (and mixtures
or ensembles of them) the benchmark drives. A kind overrides only what it does differently. The
``study`` argument gives a hook the shared stages: ``rollouts`` (cached by key, so variants that
drive the same policy the same way share them), ``stage`` (a cached step of the study's own), ``root``
and ``seed``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from urbandrive.algorithms import buffer
from urbandrive.algorithms.preset import StudyConfig
from urbandrive.algorithms.variants import Variant
from urbandrive.policy.driver import PolicyFactory


@dataclass
class Iteration:
    """What iteration ``i`` of a variant (training seed ``seed``) starts from."""

    i: int
    seed: int
    prev: Path  # policy i-1
    prev_key: str  # its name in the study's rollouts/ and evals/
    table: pd.DataFrame  # the training set of policy i-1
    d0: pd.DataFrame  # the expert data every variant of this D0 starts from
    learners: list[Path]  # policies 0 .. i-1
    alpha: float | None  # a critical-state threshold fixed in iteration 1 (None before)


def collection(frames: pd.DataFrame) -> dict:
    """What on-policy collection cost: its episodes, those that ended in a collision, and the share
    of frames the expert drove (DAgger's beta, HG-DAgger's takeovers, SafeDAgger's unsafe frames)."""
    ends = frames.groupby(["root", "episode"])["failure"].first()
    return {"collection_episodes": int(len(ends)),
            "collection_crashes": int(ends.fillna("").astype(str).str.startswith("collision").sum()),
            "expert_share": float(frames["by_expert"].mean()) if len(frames) else 0.0}


class Strategy:
    """DAgger (Ross et al. 2011): the learner drives (the expert with share ``beta`` per step), the
    expert labels every frame, and every frame is aggregated."""

    iterative = True  # False: iteration 0 (BC on D0) is the whole variant

    def __init__(self, variant: Variant, config: StudyConfig):
        self.variant, self.config = variant, config

    def factory(self, *members_and_weights, **options) -> PolicyFactory:
        """A PolicyFactory that drives with the study's drive-time rules (``brake_gain``)."""
        return PolicyFactory(*members_and_weights, brake_gain=self.config.brake_gain, **options)

    def collect(self, study, it: Iteration) -> tuple[pd.DataFrame, dict]:
        """The candidate frames of iteration ``it.i`` and what is recorded about them."""
        beta = self.config.beta
        factory = self.factory(((str(it.prev),),), expert_weight=beta, per="step", label=True)
        frames = study.rollouts(f"{it.prev_key}-onpolicy" + (f"-beta{beta}" if beta else ""), factory,
                                self.config.onpolicy_frames, keep_failed=True)
        return frames, collection(frames)

    def keep(self, study, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        """The candidates that join the training set; may record why in ``sel`` (``kept_share``,
        ``alpha``, ``stopped``: the variant ends before this iteration)."""
        return candidates

    def update(self, study, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        """The training set of policy i: here D u D' (aggregation)."""
        return buffer.aggregate(it.table, new, tag)

    def driver(self, trained: list[dict], record: dict) -> PolicyFactory:
        """The driver the benchmark drives for iteration ``record`` (``trained``: every trained one)."""
        return self.factory(((record["policy"],),))

    def policies(self, records: list[dict]) -> list[tuple[int, str, PolicyFactory]]:
        """(iteration, eval key, driver) of every policy of the variant to benchmark, the final last.
        Iteration 0's key is its policy's name, so every variant of one D0 shares its benchmark."""
        trained = [r for r in records if r["policy"]]
        return [(r["iteration"], Path(r["policy"]).name if r["iteration"] == 0 else
                 f"{self.variant.name}-s{r['seed']}-i{r['iteration']}", self.driver(trained, r)) for r in trained]


class EnsembleOf(Strategy):
    """The (E) variants: the iterations of the variant they ensemble (trained under its own name)
    benchmarked as one ensemble of all of them, 0..N, whose controls are averaged."""

    def policies(self, records: list[dict]) -> list[tuple[int, str, PolicyFactory]]:
        trained = [r for r in records if r["policy"]]
        last = trained[-1]
        return [(last["iteration"], f"{self.variant.name}-s{last['seed']}",
                 self.factory((tuple(r["policy"] for r in trained),)))]
