"""SMILe's stochastic mixture (Ross & Bagnell 2010, Algorithm 4.1).

pi_0 is the expert; after training pi_hat_n on data of pi_{n-1}, pi_n = (1 - a) pi_{n-1} + a pi_hat_n.
So after n learners the expert has weight (1 - a)^n and learner k (1-based) a (1 - a)^(n - k). The
policy that is evaluated drops the expert's share and renormalises the learners' weights. Here the
first learner is the study's shared iteration-0 policy (BC on D0).
"""

from __future__ import annotations

import numpy as np

from urbandrive.errors import UrbanDriveError


def mixture_weights(learners: int, a: float) -> tuple[float, np.ndarray]:
    """(expert weight, learner weights) after ``learners`` mixing steps with rate ``a``."""
    if not 0 < a <= 1:
        raise UrbanDriveError(f"SMILe's mixing rate must be in (0, 1], got {a}")
    k = np.arange(1, learners + 1)
    return (1 - a) ** learners, a * (1 - a) ** (learners - k)


def final_weights(learners: int, a: float) -> np.ndarray:
    """Learner weights with the expert removed, summing to 1."""
    _, w = mixture_weights(learners, a)
    return w / w.sum()
