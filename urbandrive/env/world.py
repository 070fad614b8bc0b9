"""The privileged, read-only world view an expert reads (never the learner).

Built by the env after every step from SUMO's context subscriptions and the ego's own state. Arrays
are copies: changing them changes nothing in the simulation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from urbandrive.env.camera import CROSSING, MARKING, ROAD, TownMap
from urbandrive.env.route import Route

DRIVABLE = np.isin(np.arange(MARKING + 1), [ROAD, CROSSING, MARKING])  # where cars drive, indexed by map class

#: Columns of ``WorldView.vehicles``.
VEHICLE_COLUMNS = ("x", "y", "heading", "speed", "length", "width")  # [m, m, rad, m/s, m, m]
#: Columns of ``WorldView.pedestrians``.
PEDESTRIAN_COLUMNS = ("x", "y", "vx", "vy")  # [m, m, m/s, m/s]


@dataclass(frozen=True)
class Signal:
    """The next traffic light on the ego's route."""

    state: str  # "r", "y" or "g" (SUMO's "G"/"g" both map to "g")
    distance: float  # [m] along the route from the ego's centre to the stop line


@dataclass(frozen=True)
class WorldView:
    """Everything an expert may know at one step, in SUMO's x/y frame [m]."""

    ego_position: np.ndarray  # (2,) centre of the ego [m]
    ego_heading: float  # [rad], counter-clockwise from +x
    ego_speed: float  # [m/s]
    ego_length: float  # [m]
    ego_width: float  # [m]
    max_steer: float  # [rad] front-wheel angle at steer = 1
    friction: float  # the weather's road grip (scales braking)
    route: Route  # the whole start -> goal route
    route_s: float  # [m] the ego's progress along ``route.s``
    lateral_offset: float  # [m] from the route's centre-line, left positive
    lane: str  # SUMO's id of the lane the route runs on at the ego's progress (``Route.lane_at``)
    lane_index: int  # ... its place among its road's car lanes, 0 = the rightmost
    vehicles: np.ndarray  # (N, 6) nearby NPC vehicles, VEHICLE_COLUMNS, centre positions
    pedestrians: np.ndarray  # (M, 4) nearby pedestrians (walkers and jaywalkers), PEDESTRIAN_COLUMNS
    signal: Signal | None  # next traffic light on the route, None if none ahead
    must_yield: bool  # SUMO: the link of the route's next junction is not a priority one and a foe
    # is approaching it (False once SUMO counts the ego inside that junction)
    yield_wait: float  # [s] how long the ego has stood near that junction's stop line (the env's YIELD_NEAR) with
    # ``must_yield`` set (0 when it is not set)
    dt: float  # [s] control period
    town_map: TownMap  # the static layout: road, sidewalk, crossings

    def ego_frame(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(ahead, left) [m] of points ``xy`` (N, 2) in the ego's frame: from its centre, along its heading
        (behind negative) and to its left (right negative)."""
        c, s = math.cos(self.ego_heading), math.sin(self.ego_heading)
        d = xy - self.ego_position
        return d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c

    def on_road(self, xy: np.ndarray) -> np.ndarray:
        """(...,) bool: is each point of ``xy`` (..., 2) [m] where cars drive (road or crossing)."""
        return DRIVABLE[self.town_map.class_at(xy)]

    def route_ahead(self, distance: float, step: float = 1.0) -> np.ndarray:
        """(k, 2) centre-line points from the ego's progress to ``distance`` [m] ahead."""
        s = np.arange(self.route_s, min(self.route_s + distance, self.route.s[-1]), step)
        out = np.empty((len(s), 2))
        x, y = self.route.xy
        out[:, 0] = np.interp(s, self.route.s, x)
        out[:, 1] = np.interp(s, self.route.s, y)
        return out
