"""The drive-time rules: what the car executes of a network's controls. The network's brake times
the driver's gain (``BRAKE_GAIN`` by default), then CILRS's agent's rules: brake < 0.05 -> 0; if
throttle > brake, brake = 0. No torch: the critical-state criteria score with them too."""

from __future__ import annotations

import numpy as np

from urbandrive.policy.config import BRAKE_GAIN


def drive_rules(controls: np.ndarray, brake_gain: float = BRAKE_GAIN) -> np.ndarray:
    """Clip to the action box, multiply the brake by ``brake_gain`` (at most 1) and apply CILRS's brake
    rules (rows of [steer, throttle, brake])."""
    c = np.clip(np.asarray(controls, dtype=np.float64), [-1.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    brake = c[..., 2]
    np.minimum(brake * brake_gain, 1.0, out=brake)
    brake[brake < 0.05] = 0.0
    brake[c[..., 1] > brake] = 0.0
    return c
