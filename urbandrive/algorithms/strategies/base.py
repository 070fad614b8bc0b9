"""What every variant kind declares and does in an iteration, as hooks with DAgger's rules by default.

A kind is a ``Strategy`` subclass in a module of its own, decorated with ``registry.register``. It
declares its ``kind`` (also the name of its preset table), its ``bases`` (the variant names it runs,
with their descriptions), whether it is ``iterative``, the ``criteria`` it takes as ``/CRITERION``,
its ``cost`` terms and its ``Settings`` (the dataclass of its preset table ``[KIND]``, read into
``StudyConfig.kinds``).

An iteration i of a variant (``Study.run_variant``): ``collect`` drives and returns the candidate
frames, ``keep`` picks the ones that join the training set, ``update`` makes the new training set,
the study trains policy i from policy i-1 on it, and ``policies`` says which policies (and mixtures
or ensembles of them) the benchmark drives. A kind overrides only what it does differently. The hooks
get the study's shared stages as a ``StudyContext``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import pandas as pd

from urbandrive.algorithms import buffer
from urbandrive.algorithms.layout import ensemble_key, policy_key

if TYPE_CHECKING:
    from urbandrive.algorithms.preset import StudyConfig
    from urbandrive.algorithms.variants import Variant
    from urbandrive.policy.driver import PolicyFactory
    from urbandrive.rollouts.drivers import DriverFactory


@dataclass(frozen=True)
class Cost:
    """What ``urbandrive.algorithms.cost`` needs to count a kind's work (an upper bound)."""

    shares_first: bool = False  # iteration 1 drives policy 0 as it is, so every kind that does this reads one
    # collection per D0 (DAgger's on-policy rollouts)
    expert_drives: bool = False  # the expert drives its collections: their steps count as expert steps too


@dataclass(frozen=True)
class NoSettings:
    """The preset table of a kind without keys of its own."""


@dataclass(frozen=True)
class StudyContext:
    """What a hook may use of the study that runs it."""

    root: Path  # the study's folder
    rollouts: Callable[[str, DriverFactory, int, bool], pd.DataFrame]  # (key, driver, frames, keep_failed):
    # the frame table of rollouts/<key>, driven once (variants that drive the same policy alike share them)
    stage: Callable[[Path, str, Callable[[], dict]], dict]  # (folder, what, run): run's record, run once
    seed: Callable[..., int]  # a seed of its own per purpose: seed("buffer", variant, training seed, i)


@dataclass
class Iteration:
    """What iteration ``i`` of a variant (training seed ``seed``) starts from."""

    i: int
    seed: int
    prev: Path  # policy i-1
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
    """The hooks of an iteration: every collected frame is kept and aggregated (DAgger's rules)."""

    kind: ClassVar[str]  # Variant.kind and the name of the preset table of its Settings
    bases: ClassVar[dict[str, str]] = {}  # variant base -> what it does (``urbandrive study --list``)
    iterative: ClassVar[bool] = True  # False: iteration 0 (BC on D0) is the whole variant
    criteria: ClassVar[tuple[str, ...]] = ()  # the /CRITERION names it takes, the first the default
    cost: ClassVar[Cost] = Cost()
    Settings: ClassVar[type] = NoSettings  # its preset table [KIND]; its own (register: a parent's is not inherited)

    def __init__(self, variant: Variant, config: StudyConfig):
        self.variant, self.config = variant, config

    @property
    def settings(self) -> Any:
        """This kind's preset table (a ``Settings``)."""
        return self.config.table(self.kind)

    def factory(self, *members_and_weights, **options) -> PolicyFactory:
        """A PolicyFactory that drives with the study's drive-time rules (``brake_gain``)."""
        from urbandrive.policy.driver import PolicyFactory

        return PolicyFactory(*members_and_weights, brake_gain=self.config.brake_gain, **options)

    def collect(self, ctx: StudyContext, it: Iteration) -> tuple[pd.DataFrame, dict]:
        """The candidate frames of iteration ``it.i`` and what is recorded about them."""
        raise NotImplementedError(f"{type(self).__name__} is iterative: it says what it drives (collect)")

    def keep(self, ctx: StudyContext, it: Iteration, candidates: pd.DataFrame, sel: dict) -> pd.DataFrame:
        """The candidates that join the training set; may record why in ``sel`` (``kept_share``,
        ``alpha``, ``stopped``: the variant ends before this iteration)."""
        return candidates

    def update(self, ctx: StudyContext, it: Iteration, new: pd.DataFrame, tag: str) -> pd.DataFrame:
        """The training set of policy i: here D u D' (aggregation)."""
        return buffer.aggregate(it.table, new, tag)

    def driver(self, trained: list[dict], record: dict) -> PolicyFactory:
        """The driver the benchmark drives for iteration ``record`` (``trained``: every trained one)."""
        return self.factory(((record["policy"],),))

    def policies(self, records: list[dict]) -> list[tuple[int, str, PolicyFactory]]:
        """(iteration, eval key, driver) of every policy of the variant to benchmark, the final last.
        Iteration 0's key is its policy's name, so every variant of one D0 shares its benchmark."""
        trained = [r for r in records if r["policy"]]
        return [(r["iteration"], policy_key(self.variant, r["seed"], r["iteration"]), self.driver(trained, r))
                for r in trained]


class EnsembleOf(Strategy):
    """The (E) variants: the iterations of the variant they ensemble (trained under its own name)
    benchmarked as one ensemble of all of them, 0..N, whose controls are averaged."""

    def policies(self, records: list[dict]) -> list[tuple[int, str, PolicyFactory]]:
        trained = [r for r in records if r["policy"]]
        last = trained[-1]
        return [(last["iteration"], ensemble_key(self.variant, last["seed"]),
                 self.factory((tuple(r["policy"] for r in trained),)))]
