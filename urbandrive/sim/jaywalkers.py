"""Pedestrians who cross mid-block, away from crossings, so braking for people matters everywhere.

SUMO's walkers only cross roads at crossings, so jaywalkers are kinematic agents of our own: each waits
on a sidewalk at a random mid-block spot, crosses straight to the opposite sidewalk once no NPC car is
close (they do not wait for the ego beyond a short gap: the driver has to brake), then respawns
elsewhere. SUMO's NPC cars do not see them (a documented simplification); the ego's collision check,
the camera and the expert's world view do.
"""

from __future__ import annotations

import libsumo
import numpy as np
from sumolib.geomhelper import positionAtShapeOffset

from urbandrive.sim.sumo import STEP_LENGTH as STEP
from urbandrive.sim.town import CAR, WALKER, Town

EDGE_MARGIN = 15.0  # [m] no jaywalking this close to a junction
NPC_GAP = 20.0  # [m] a jaywalker waits while an NPC car is this close to its path
EGO_GAP = 12.0  # [m] ... and while the ego is this close (roughly a braking distance at 30 km/h)
WAIT_S = (1.0, 8.0)  # [s] time on the sidewalk before looking for a gap
SPEED = (1.0, 1.6)  # [m/s] walking speed across the road


class Jaywalkers:
    """``count`` mid-block crossers, state in arrays: position, goal, speed, phase, timer."""

    def __init__(self, town: Town, count: int, rng: np.random.Generator):
        self.count = count
        self.rng = rng
        self._net = town.net
        self.sites = self._sites(town)
        # rows (x, y, vx, vy) [m, m/s]: position and velocity side by side, so ``near`` is one gather
        self._rows = np.zeros((count, 4))
        self.pos = self._rows[:, :2]  # [m] (views into _rows)
        self.vel = self._rows[:, 2:]  # [m/s] towards the goal while crossing, zero while waiting
        self.goal = np.zeros((count, 2))  # [m]
        self.speed = np.zeros(count)  # [m/s]
        self.crossing = np.zeros(count, dtype=bool)
        self.timer = np.zeros(count)  # [s] left to wait on the sidewalk
        self.edges: list[tuple[str, ...]] = [()] * count
        for i in range(count):
            self._respawn(i)

    @staticmethod
    def _sites(town: Town) -> list[tuple[str, ...]]:
        """Road edges long enough to cross mid-block, with the edges whose cars a crosser must watch."""
        sites = []
        for eid in town.road_edges:
            edge = town.net.getEdge(eid)
            lanes = edge.getLanes()
            if edge.getLength() < 2 * EDGE_MARGIN + 5 or not lanes[0].allows(WALKER) or lanes[0].allows(CAR):
                continue
            reverse = [e.getID() for e in edge.getToNode().getOutgoing() if e.getToNode() == edge.getFromNode()]
            sites.append((eid, *reverse))
        return sites

    def _respawn(self, i: int) -> None:
        if not self.sites:
            self.count = 0
            return
        site = self.sites[self.rng.integers(len(self.sites))]
        self.edges[i] = site
        self.pos[i], self.goal[i] = self._crossing_points(site[0])
        self.speed[i] = self.rng.uniform(*SPEED)
        self.vel[i] = 0.0
        self.crossing[i] = False
        self.timer[i] = self.rng.uniform(*WAIT_S)

    def _crossing_points(self, edge_id: str) -> tuple[np.ndarray, np.ndarray]:
        edge = self._net.getEdge(edge_id)
        lanes = edge.getLanes()
        s = self.rng.uniform(EDGE_MARGIN, edge.getLength() - EDGE_MARGIN)
        start = np.asarray(positionAtShapeOffset(lanes[0].getShape(), s))
        left = lanes[-1]  # the lane next to the opposite direction
        centre_lane = np.asarray(positionAtShapeOffset(left.getShape(), s))
        normal = centre_lane - start
        normal /= np.linalg.norm(normal) + 1e-9
        centre = centre_lane + normal * left.getWidth() / 2  # the road's centre line
        return start, 2 * centre - start

    def step(self) -> None:
        """Advance every jaywalker by one 0.1 s step."""
        if not self.count:
            return
        delta = self.goal - self.pos
        dist = np.hypot(delta[:, 0], delta[:, 1])
        walk = self.crossing & (dist > self.speed * STEP)
        towards = delta[walk] / dist[walk, None]  # unit vectors to the goals
        self.pos[walk] += towards * (self.speed[walk, None] * STEP)
        self.vel[walk] = towards * self.speed[walk, None]
        for i in np.flatnonzero(self.crossing & ~walk):  # arrived on the far sidewalk
            self._respawn(i)
        self.timer[~self.crossing] -= STEP
        for i in np.flatnonzero(~self.crossing & (self.timer <= 0)):
            if self._gap_clear(i):
                self.crossing[i] = True
                delta = self.goal[i] - self.pos[i]
                self.vel[i] = delta / np.hypot(delta[0], delta[1]) * self.speed[i]

    def _gap_clear(self, i: int) -> bool:
        mid = (self.pos[i] + self.goal[i]) / 2
        for eid in self.edges[i]:
            for vid in libsumo.edge.getLastStepVehicleIDs(eid):
                x, y = libsumo.vehicle.getPosition(vid)
                gap = EGO_GAP if vid == "ego" else NPC_GAP
                if (x - mid[0]) ** 2 + (y - mid[1]) ** 2 < gap ** 2:
                    self.timer[i] = 0.5  # look again in half a second
                    return False
        return True

    def near(self, point: np.ndarray, radius: float) -> np.ndarray:
        """(M, 4) rows (x, y, vx, vy) [m, m/s] of the jaywalkers within ``radius`` [m] of ``point``."""
        pos = self.pos
        return self._rows[np.hypot(pos[:, 0] - point[0], pos[:, 1] - point[1]) < radius]
