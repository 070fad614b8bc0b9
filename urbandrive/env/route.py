"""Routes: the centre-line an episode drives from start to goal, and the high-level command planner.

A route is a list of road edges. Its centre-line chains the car lane of each edge with the internal
junction lanes SUMO connects them by, so pure pursuit and progress both use one polyline.
"""

from __future__ import annotations

import bisect
import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from urbandrive.errors import UrbanDriveError
from urbandrive.sim.town import CAR, Town

# High-level commands (CILRS's four branches; CARLA numbers them 2..5).
FOLLOW, LEFT, RIGHT, STRAIGHT = 0, 1, 2, 3
COMMAND_NAMES = ("follow", "left", "right", "straight")
_DIRECTION = {"s": STRAIGHT, "l": LEFT, "L": LEFT, "t": LEFT, "r": RIGHT, "R": RIGHT}
COMMAND_AHEAD = 20.0  # [m] the planner announces a junction's command this far before it
# [m] ... and holds it this far past the junction's exit, so a wide or late turn is not cut short by
# "follow lane" while the car is still turning (our choice, not a number from CARLA).
COMMAND_AFTER = 5.0


@dataclass(frozen=True)
class Junction:
    """One junction crossing along the route, in arc length of the route's centre-line."""

    s_enter: float  # [m] stop line
    s_exit: float  # [m] first point of the next edge
    command: int  # LEFT / RIGHT / STRAIGHT
    tls: str  # traffic light id, "" if unsignalised
    link: int  # index of the route's link in that light's state string, -1 if none
    via: str  # SUMO's first internal lane of the route's connection through the junction


@dataclass(frozen=True)
class Route:
    """A start -> goal drive along ``edges``; arrays are the densified centre-line."""

    edges: tuple[str, ...]
    points: np.ndarray  # (n, 2) centre-line [m]
    s: np.ndarray  # (n,) arc length at each point [m]
    junctions: tuple[Junction, ...]
    start_s: float  # [m] where the ego starts
    goal_s: float  # [m] where the goal is
    bend: np.ndarray  # (n,) d heading / ds at each point [1/m], left turns positive

    @functools.cached_property
    def curvature(self) -> np.ndarray:
        """(n,) |d heading / ds| at each point [1/m] (computed once; treat as read-only)."""
        return np.abs(self.bend)

    @property
    def length(self) -> float:
        """Distance from start to goal along the route [m]."""
        return self.goal_s - self.start_s

    @functools.cached_property
    def goal(self) -> np.ndarray:
        """Position of the goal [m] (computed once; treat as read-only)."""
        return self.point_at(self.goal_s)

    @functools.cached_property
    def xy(self) -> tuple[np.ndarray, np.ndarray]:
        """The centre-line's x and y [m] as contiguous arrays (``np.interp`` would copy the columns
        of ``points`` on every call)."""
        return np.ascontiguousarray(self.points[:, 0]), np.ascontiguousarray(self.points[:, 1])

    @functools.cached_property
    def _segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per centre-line segment its x and y extent [m] and squared length [m^2] (+ 1e-12)."""
        x, y = self.xy
        dx, dy = x[1:] - x[:-1], y[1:] - y[:-1]
        return dx, dy, dx * dx + dy * dy + 1e-12

    def point_at(self, s: float) -> np.ndarray:
        """Position on the centre-line at arc length ``s`` [m] (clamped to the route)."""
        x, y = self.xy
        return np.array([np.interp(s, self.s, x), np.interp(s, self.s, y)])

    def heading_at(self, s: float) -> float:
        """Direction of the centre-line at ``s`` [rad, counter-clockwise from +x]."""
        i = int(np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.s) - 2))
        d = self.points[i + 1] - self.points[i]
        return float(np.arctan2(d[1], d[0]))

    def command_at(self, s: float) -> int:
        """The planner's command at progress ``s``: a junction's turn from COMMAND_AHEAD before it to
        COMMAND_AFTER past its exit."""
        for j in self.junctions:
            if j.s_enter - COMMAND_AHEAD <= s <= j.s_exit + COMMAND_AFTER:
                return j.command
        return FOLLOW

    def project(self, pos: np.ndarray, s_hint: float, window: tuple[float, float] = (-15.0, 40.0)
                ) -> tuple[float, float]:
        """(arc length, signed lateral offset [m], left positive) of ``pos`` near ``s_hint``.

        Searches the centre-line within ``window`` of the hint so a route that passes the same place
        twice is not confused; falls back to the whole route when the point is far from that piece.
        """
        lo, hi = bisect.bisect_left(self.s, s_hint + window[0]), bisect.bisect_left(self.s, s_hint + window[1])
        s, lat = self._project(pos, max(lo - 1, 0), min(hi + 1, len(self.s)))
        if abs(lat) > 10.0:
            s2, lat2 = self._project(pos, 0, len(self.s))
            if abs(lat2) < abs(lat):
                return s2, lat2
        return s, lat

    def _project(self, pos: np.ndarray, lo: int, hi: int) -> tuple[float, float]:
        x, y = self.xy
        ax, ay = x[lo:hi - 1], y[lo:hi - 1]
        dx, dy, seg2 = (a[lo:hi - 1] for a in self._segments)
        px, py = pos[0] - ax, pos[1] - ay
        t = np.minimum(np.maximum((px * dx + py * dy) / seg2, 0.0), 1.0)
        ex, ey = pos[0] - (ax + dx * t), pos[1] - (ay + dy * t)  # foot of the perpendicular -> pos
        dist2 = ex * ex + ey * ey
        k = int(dist2.argmin())
        cross = dx[k] * py[k] - dy[k] * px[k]
        lat = math.sqrt(dist2[k]) * (1.0 if cross >= 0 else -1.0)
        return float(self.s[lo + k] + t[k] * math.sqrt(seg2[k])), lat


def _densify(points: np.ndarray, step: float = 1.0) -> np.ndarray:
    out = [points[:1]]
    for a, b in itertools.pairwise(points):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


def build_route(town: Town, edges: list[str] | tuple[str, ...], start_pos: float = 5.0,
                goal_pos: float | None = None) -> Route:
    """The route along ``edges`` starting ``start_pos`` [m] into the first edge and ending
    ``goal_pos`` [m] into the last (default: its middle)."""
    if not edges:
        raise UrbanDriveError("a route needs at least one edge")
    net = town.net
    pieces: list[np.ndarray] = []
    junctions: list[Junction] = []
    length = 0.0
    start_s = goal_s = 0.0

    def add(shape) -> float:
        nonlocal length
        pts = np.asarray(shape, dtype=np.float64)
        if pieces and np.allclose(pieces[-1][-1], pts[0]):
            pts = pts[1:]
        seg = np.concatenate([pieces[-1][-1:], pts]) if pieces else pts
        length += float(np.sum(np.linalg.norm(np.diff(seg, axis=0), axis=1)))
        pieces.append(pts)
        return length

    for i, eid in enumerate(edges):
        if eid not in town.road_edges:
            raise UrbanDriveError(f"route edge {eid!r} is not a road of town {town.name}")
        lane = net.getLane(town.car_lane(eid))
        begin = length
        add(lane.getShape())
        if i == 0:
            start_s = begin + min(start_pos, lane.getLength() - 1.0)
        if i == len(edges) - 1:
            goal_s = begin + (lane.getLength() / 2 if goal_pos is None else min(goal_pos, lane.getLength()))
            break
        conns = [c for c in net.getEdge(eid).getOutgoing().get(net.getEdge(edges[i + 1]), [])
                 if c.getFromLane().getID() == lane.getID()]
        if not conns:
            lanes = sum(ln.allows(CAR) for ln in net.getEdge(eid).getLanes())
            why = (f"; edge {eid!r} has {lanes} lanes for cars and urbandrive drives only the rightmost one "
                   "(roads with several lanes per direction are not supported yet)" if lanes > 1 else "")
            raise UrbanDriveError(f"route edges {eid!r} -> {edges[i + 1]!r} are not connected for cars "
                                  f"in town {town.name}{why}")
        conn = conns[0]
        s_enter = length
        via = conn.getViaLaneID()
        while via:  # a left turn may pass through an internal junction: follow the chain
            via_lane = net.getLane(via)
            add(via_lane.getShape())
            nxt = via_lane.getOutgoing()
            via = nxt[0].getViaLaneID() if nxt else ""
        junctions.append(Junction(s_enter, length, _DIRECTION.get(conn.getDirection(), STRAIGHT),
                                  conn.getTLSID() or "", conn.getTLLinkIndex() if conn.getTLSID() else -1,
                                  conn.getViaLaneID() or ""))
    points = _densify(np.concatenate(pieces))
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    scale = length / s[-1] if s[-1] > 0 else 1.0  # densifying keeps vertices, so lengths agree
    s = s * scale
    seg = np.diff(points, axis=0)
    heading = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    turn = np.gradient(np.concatenate([heading, heading[-1:]])) if len(heading) > 1 else np.zeros(len(s))
    ds = np.maximum(np.gradient(s), 1e-6) if len(s) > 1 else np.ones(len(s))
    return Route(tuple(edges), points, s, tuple(junctions), start_s, goal_s, turn / ds)


def continuation(town: Town, edge: str, length: float) -> list[str]:
    """Road edges that follow ``edge`` for at least ``length`` [m] (fewer where the network ends),
    straight on where a junction allows it, else the next edge first by id, never a U-turn."""
    roads = set(town.road_edges)
    out: list[str] = []
    current, covered = town.net.getEdge(edge), 0.0
    while covered < length and len(out) < 50:
        nexts = sorted((all(c.getDirection() != "s" for c in conns), to.getID(), to)
                       for to, conns in current.getOutgoing().items()
                       if to.getID() in roads and all(c.getDirection() != "t" for c in conns))
        if not nexts:
            break
        current = nexts[0][2]
        out.append(current.getID())
        covered += current.getLength()
    return out


def random_route(town: Town, rng: np.random.Generator, min_length: float, max_length: float,
                 tries: int = 500) -> Route:
    """A random start -> goal route of ``min_length``..``max_length`` [m] with at least one junction."""
    edges = town.road_edges
    for _ in range(tries):
        a = town.net.getEdge(edges[rng.integers(len(edges))])
        b = town.net.getEdge(edges[rng.integers(len(edges))])
        path, _ = town.net.getShortestPath(a, b, vClass="passenger")
        if not path or len(path) < 2:
            continue
        route = build_route(town, [e.getID() for e in path])
        if min_length <= route.length <= max_length:
            return route
    raise UrbanDriveError(f"town {town.name}: no route of {min_length:.0f}-{max_length:.0f} m found in "
                          f"{tries} tries; the network may be too small or not connected")
