"""DART's noise (Laskey et al. 2017): fit the covariance to the learner's error on expert data.

Sigma = mean over held-out expert trajectories of (Delta^T Delta) / T, Delta = expert - learner actions
(T x 3 per trajectory), as BerkeleyAutomation/DART's noise.py. DART's prior can rescale Sigma to an
expected error; ``scale_to`` does that by matching the trace (our choice: the exact formula of the
paper's prior is not verified).
"""

from __future__ import annotations

import numpy as np

from urbandrive.errors import UrbanDriveError


def fit_covariance(deltas: list[np.ndarray], scale_to: float | None = None) -> np.ndarray:
    """3x3 covariance from per-trajectory action differences (each T x 3)."""
    mats = [d.T @ d / len(d) for d in (np.asarray(d, dtype=np.float64) for d in deltas) if len(d)]
    if not mats:
        raise UrbanDriveError("DART needs at least one held-out expert trajectory to fit its noise")
    sigma = np.mean(mats, axis=0)
    if scale_to is not None:
        trace = np.trace(sigma)
        if trace <= 0:
            raise UrbanDriveError("cannot rescale a zero covariance")
        sigma = sigma * (scale_to / trace)
    return sigma
