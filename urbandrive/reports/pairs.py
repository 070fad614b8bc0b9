"""Which episodes of two evaluations are the same episode, and how the two policies fared on them."""

from __future__ import annotations

import pandas as pd

#: the columns that name one benchmark episode: the same values in two evaluations are the same episode
#: (a study's results carry the training seed in ``seed``, so there only policies of one seed pair)
EPISODE = ("condition", "town", "weather", "route", "repetition", "seed")


def paired(first: pd.DataFrame, other: pd.DataFrame) -> tuple[int, int, int] | None:
    """(episodes in both, goals only ``other`` reached, goals only ``first`` reached), episodes matched
    on the EPISODE columns both tables have; None where one table repeats an episode (no one-to-one pairs)."""
    keys = [k for k in EPISODE if k in first and k in other]
    if not keys:
        return 0, 0, 0
    a, b = (t.set_index(keys)["success"].astype(bool) for t in (first, other))
    if not (a.index.is_unique and b.index.is_unique):
        return None
    a, b = a.align(b, join="inner")
    return len(a), int((b & ~a).sum()), int((a & ~b).sum())
