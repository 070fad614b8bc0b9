"""The variant kinds as strategies: one ``Strategy`` subclass per kind, each in its own module of this
package, which registers itself (``registry.register``). Every module here is imported below, so a
new variant is a new module (and its test); nothing else names it."""

from __future__ import annotations

import importlib
import pkgutil
from typing import TYPE_CHECKING

from urbandrive.algorithms.strategies.base import EnsembleOf, Iteration, Strategy, StudyContext
from urbandrive.algorithms.strategies.registry import strategy_class

if TYPE_CHECKING:
    from urbandrive.algorithms.preset import StudyConfig
    from urbandrive.algorithms.variants import Variant

for _module in pkgutil.iter_modules(__path__):
    importlib.import_module(f"{__name__}.{_module.name}")

__all__ = ["Iteration", "Strategy", "StudyContext", "strategy"]


def strategy(variant: Variant, config: StudyConfig) -> Strategy:
    """The strategy of ``variant``; an (E) variant's benchmarks the ensemble of the iterations of the
    variant it ensembles (``run_variant`` trains those under that variant's own strategy)."""
    return (EnsembleOf if variant.ensemble else strategy_class(variant.kind))(variant, config)
