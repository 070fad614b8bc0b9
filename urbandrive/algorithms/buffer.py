"""The aggregation rules: plain aggregation (DAgger, DA-CS, DART) and the fixed-size replay buffer (DA-RB).

A training set is a frame table (``urbandrive.data.frames``) with a ``source`` column: ``expert`` for
the frames of D0 and ``iter<i>`` for frames added in iteration i. Only references are kept.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

EXPERT_SOURCE = "expert"


def aggregate(current: pd.DataFrame, new: pd.DataFrame, source: str) -> pd.DataFrame:
    """D <- D u D' (DAgger): every new frame is added, tagged with ``source``."""
    return pd.concat([current, new.assign(source=source)], ignore_index=True)


def replay_buffer(current: pd.DataFrame, new: pd.DataFrame, source: str, capacity: int,
                  rng: np.random.Generator) -> pd.DataFrame:
    """Algorithm 1 of the paper: add the critical frames, then evict random frames of D0 only until
    the buffer is back to ``capacity`` (= |D0|). Critical frames of earlier iterations stay. When there
    are no D0 frames left to evict, the buffer stays larger than ``capacity``."""
    merged = aggregate(current, new, source)
    excess = len(merged) - capacity
    if excess <= 0:
        return merged
    expert_rows = np.flatnonzero(merged["source"].to_numpy() == EXPERT_SOURCE)
    evict = rng.choice(expert_rows, size=min(excess, len(expert_rows)), replace=False)
    return merged.drop(index=merged.index[evict]).reset_index(drop=True)
