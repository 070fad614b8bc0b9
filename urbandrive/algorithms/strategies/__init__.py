"""The variant kinds as strategies: one class per kind, each in its own module, registered here.

A new variant is a module with a ``Strategy`` subclass (override the hooks of ``base.Strategy`` it
does differently), one line in ``KINDS`` below and one in ``urbandrive.algorithms.variants.BASES``
(its name and description).
"""

from __future__ import annotations

from urbandrive.algorithms.preset import StudyConfig
from urbandrive.algorithms.strategies.base import EnsembleOf, Iteration, Strategy
from urbandrive.algorithms.strategies.bc import BC
from urbandrive.algorithms.strategies.critical import Critical
from urbandrive.algorithms.strategies.dagger import DAgger
from urbandrive.algorithms.strategies.dart import DART
from urbandrive.algorithms.strategies.hg_dagger import HGDAgger
from urbandrive.algorithms.strategies.safe_dagger import SafeDAgger
from urbandrive.algorithms.strategies.smile import SMILe
from urbandrive.algorithms.variants import Variant

#: variant kind (``variants.BASES``) -> its strategy
KINDS: dict[str, type[Strategy]] = {"bc": BC, "dart": DART, "dagger": DAgger, "hg": HGDAgger, "safe": SafeDAgger,
                                    "smile": SMILe, "critical": Critical}

__all__ = ["KINDS", "Iteration", "Strategy", "strategy"]


def strategy(variant: Variant, config: StudyConfig) -> Strategy:
    """The strategy of ``variant``; an (E) variant's benchmarks the ensemble of the iterations of the
    variant it ensembles (``run_variant`` trains those under that variant's own strategy)."""
    return (EnsembleOf if variant.ensemble else KINDS[variant.kind])(variant, config)
