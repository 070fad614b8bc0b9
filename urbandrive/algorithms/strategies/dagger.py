"""DAgger (Ross et al. 2011): every on-policy frame, expert-labelled, aggregated - the defaults."""

from __future__ import annotations

from urbandrive.algorithms.strategies.base import Strategy


class DAgger(Strategy):
    pass
