"""The ego car: highway-env's kinematic bicycle model driven by steer / throttle / brake.

Pedal and steering limits (documented once, used everywhere):
- steering: steer in [-1, 1] maps to a front-wheel angle of -steer * MAX_STEER (steer > 0 turns right,
  CARLA's convention); MAX_STEER = 0.8 rad (~46 deg: highway-env's bicycle has its axles at
  +-length/2, so this lock gives a ~5 m turning radius, about a small car's).
- throttle in [0, 1]: acceleration throttle * MAX_ACCEL * (1 - v / TOP_SPEED) [m/s^2].
- brake in [0, 1]: deceleration brake * MAX_BRAKE * friction [m/s^2] (friction comes from the weather).
- ROLLING: a constant 0.3 m/s^2 of drag while moving; the car never rolls backwards.
"""

from __future__ import annotations

import math

import numpy as np
from highway_env.vehicle.kinematics import Vehicle

LENGTH = 4.5  # [m]
WIDTH = 1.8  # [m]
MAX_STEER = 0.8  # [rad]
MAX_ACCEL = 3.0  # [m/s^2]
MAX_BRAKE = 8.0  # [m/s^2] on dry asphalt
ROLLING = 0.3  # [m/s^2]
TOP_SPEED = 20.0  # [m/s]
# signs of the half length (column 0) and half width (column 1) for the corners, in box_corners' order
_SIGNS = np.array([[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]])


class _Bicycle(Vehicle):
    """highway-env's Vehicle with our car's size (its wheelbase is LENGTH / 2 from the centre)."""

    LENGTH = LENGTH
    WIDTH = WIDTH


class EgoCar:
    """Pose and speed of the ego, advanced by ``apply(action, dt)``."""

    def __init__(self, position: np.ndarray, heading: float, speed: float = 0.0, friction: float = 1.0):
        self._model = _Bicycle(None, np.asarray(position, dtype=np.float64).copy(), heading, speed)
        self.friction = friction

    @property
    def position(self) -> np.ndarray:
        """Centre of the car [m]."""
        return self._model.position

    @property
    def heading(self) -> float:
        """[rad], counter-clockwise from +x."""
        return float(self._model.heading)

    @property
    def speed(self) -> float:
        """[m/s]"""
        return float(self._model.speed)

    def acceleration(self, throttle: float, brake: float) -> float:
        """Longitudinal acceleration [m/s^2] the pedals give at the current speed."""
        v = self.speed
        a = throttle * MAX_ACCEL * max(0.0, 1.0 - v / TOP_SPEED) - brake * MAX_BRAKE * self.friction
        return a - ROLLING if v > 0 else a

    def apply(self, steer: float, throttle: float, brake: float, dt: float) -> None:
        """Advance the car by ``dt`` [s] under the given (validated) controls."""
        a = self.acceleration(throttle, brake)
        a = max(a, -self.speed / dt)  # brakes stop the car; they do not reverse it
        self._model.act({"steering": -steer * MAX_STEER, "acceleration": a})
        self._model.step(dt)
        self._model.speed = max(float(self._model.speed), 0.0)  # v + (-v / dt) dt can round to -1e-17
        h = self._model.heading
        self._model.heading = float(np.arctan2(math.sin(h), math.cos(h)))

    def corners(self) -> np.ndarray:
        """(4, 2) corners of the car's footprint [m]."""
        return box_corners(self.position, self.heading, LENGTH, WIDTH)


def box_corners(centre: np.ndarray, heading, length, width) -> np.ndarray:
    """Corners of rectangles: front-left, front-right, rear-right, rear-left [m]. One box: (4, 2);
    ``centre`` (N, 2) with (N,) heading and (N,) or scalar length / width: (N, 4, 2).

    Each corner is the centre plus (+-half-length vector +- half-width vector), the sum taken first,
    so one box and a batch give the same bits."""
    if np.ndim(heading) == 0:  # one box: plain floats, several times faster than tiny arrays
        c, s = math.cos(heading), math.sin(heading)
        fx, fy, lx, ly = c * (length / 2), s * (length / 2), -s * (width / 2), c * (width / 2)
        x, y = float(centre[0]), float(centre[1])
        return np.array([[x + (fx + lx), y + (fy + ly)], [x + (fx - lx), y + (fy - ly)],
                         [x + (-fx - lx), y + (-fy - ly)], [x + (-fx + lx), y + (-fy + ly)]])
    c, s = np.cos(heading), np.sin(heading)
    half_l = length / 2 if np.ndim(length) == 0 else np.asarray(length) / 2
    half_w = width / 2 if np.ndim(width) == 0 else np.asarray(width) / 2
    axes = np.empty((*np.shape(heading), 2, 2))  # per box: the half-length and the half-width (left) vectors
    axes[..., 0, 0], axes[..., 0, 1] = c * half_l, s * half_l
    axes[..., 1, 0], axes[..., 1, 1] = -s * half_w, c * half_w
    return centre[..., None, :] + _SIGNS @ axes
