"""Geometric infraction checks for the ego (SUMO does not report collisions of moved vehicles,
SUMO issues 6327 / 10952): vehicle boxes, pedestrian discs, and the town's static world.

The static world, read as NoCrash reads it (an episode fails on collisions with vehicles, pedestrians
and static objects, not on mounting a curb). ``footprint_contact`` classes the ego's pose by the town
map (``urbandrive.env.camera``: OFFROAD / ROAD / SIDEWALK / CROSSING / MARKING), with the footprint's
four corners first moved CURB_TOLERANCE towards its centre along the diagonals:

- OFF_ROAD (a collision with the static world, fatal: ``collision_other``): the car's centre is on
  OFFROAD, or any of the shrunk corners is. OFFROAD is everything beyond road and sidewalk, where a
  town's buildings, walls and poles stand (the towns have no other static obstacles) and off the map.
- ON_SIDEWALK (a sidewalk incursion, counted, not fatal): no OFFROAD as above, but a shrunk corner on
  SIDEWALK (walking areas at the corners of junctions are sidewalk too).
- ON_ROAD otherwise (road, crossing stripes and lane markings are all drivable).
"""

from __future__ import annotations

import math

import numpy as np

from urbandrive.env.camera import MARKING, OFFROAD, SIDEWALK, TownMap

PEDESTRIAN_RADIUS = 0.3  # [m]
CURB_TOLERANCE = 0.25  # [m] the ego's footprint corners move this far towards its centre before the map test
ON_ROAD, ON_SIDEWALK, OFF_ROAD = 0, 1, 2  # what footprint_contact returns, in order of severity
_CONTACT = [ON_ROAD] * (MARKING + 1)  # indexed by map class
_CONTACT[OFFROAD], _CONTACT[SIDEWALK] = OFF_ROAD, ON_SIDEWALK


def boxes_overlap(ego: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Separating-axis test of one (4, 2) box against (N, 4, 2) boxes -> (N,) bool."""
    if not len(others):
        return np.zeros(0, dtype=bool)
    e_axes = np.stack([ego[1] - ego[0], ego[3] - ego[0]])  # (2, 2)
    o_axes = np.stack([others[:, 1] - others[:, 0], others[:, 3] - others[:, 0]], axis=1)  # (N, 2, 2)
    axes = np.concatenate([np.broadcast_to(e_axes, o_axes.shape), o_axes], axis=1)  # (N, 4, 2)
    pe = np.einsum("nad,kd->nak", axes, ego)  # (N, 4 axes, 4 corners)
    po = np.einsum("nad,nkd->nak", axes, others)
    separated = (pe.max(-1) < po.min(-1)) | (po.max(-1) < pe.min(-1))
    return ~separated.any(axis=1)


def pedestrians_hit(ego_pos: np.ndarray, heading: float, length: float, width: float,
                    pedestrians: np.ndarray) -> np.ndarray:
    """Which pedestrian discs (centres (M, 2) [m]) touch the ego's box -> (M,) bool."""
    if not len(pedestrians):
        return np.zeros(0, dtype=bool)
    c, s = math.cos(heading), math.sin(heading)
    d = pedestrians - ego_pos
    fwd = np.abs(d[:, 0] * c + d[:, 1] * s) - length / 2
    lat = np.abs(-d[:, 0] * s + d[:, 1] * c) - width / 2
    gap = np.hypot(np.maximum(fwd, 0), np.maximum(lat, 0))
    return gap < PEDESTRIAN_RADIUS


def footprint_contact(tmap: TownMap, corners: np.ndarray) -> int:
    """ON_ROAD, ON_SIDEWALK or OFF_ROAD for the ego footprint ``corners`` (4, 2) [m] (module docstring)."""
    pts = corners.tolist()  # four corners: plain floats beat tiny arrays
    mx = (pts[0][0] + pts[1][0] + pts[2][0] + pts[3][0]) / 4
    my = (pts[0][1] + pts[1][1] + pts[2][1] + pts[3][1]) / 4
    if tmap.class_of(mx, my) == OFFROAD:
        return OFF_ROAD
    worst = ON_ROAD
    for x, y in pts:
        dx, dy = x - mx, y - my
        n = math.sqrt(dx * dx + dy * dy) + 1e-9
        contact = _CONTACT[tmap.class_of(x - dx / n * CURB_TOLERANCE, y - dy / n * CURB_TOLERANCE)]
        if contact == OFF_ROAD:
            return OFF_ROAD
        worst = max(worst, contact)
    return worst
