"""BC (CILRS, Codevilla et al. 2019): the policy trained on D0 is the variant; nothing is aggregated."""

from __future__ import annotations

from urbandrive.algorithms.strategies.base import Strategy
from urbandrive.algorithms.strategies.registry import register


@register
class BC(Strategy):
    kind = "bc"
    bases = {"cilrs": "behaviour cloning on the expert data (CILRS)"}
    iterative = False
