"""Routes: the centre-line an episode drives from start to goal, and the high-level command planner.

A route is a list of road edges. Its centre-line chains one car lane of each edge with the internal
junction lanes SUMO connects them by, so pure pursuit and progress both use one polyline.

Roads with several lanes per direction: each edge's lane is one from which SUMO connects the edge to
the next one of the route (a left turn is often only made from the left lane). The lane the car
enters an edge on is kept where it can be; where it cannot, the centre-line changes lanes on that
edge (a ``LaneChange``: a smooth sideways blend between the two lanes' centre-lines), and the
junction's command is announced from where that change begins, so the turn explains the change.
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
# Lane changes (our choice of numbers): a change starts CHANGE_START past the edge's first point
# (clear of the junction and crossing behind), lasts CHANGE_LENGTH, and ends at least CHANGE_CLEAR
# before the edge's last point (the stop line); shorter edges get shorter changes, down to CHANGE_MIN.
CHANGE_START, CHANGE_LENGTH, CHANGE_CLEAR, CHANGE_MIN = 8.0, 25.0, 8.0, 6.0  # [m]
# [m] random routes take no right turn whose lane bends tighter than this into a road's leftmost lane
# (``tight_right_turns``). The ego's centre turns on 4.9 m at full lock (urbandrive.env.vehicle), and
# through a tight lane the expert swings up to 2 m wide (experts/rule_based.py); still, the tighter the
# lane, the farther its left side leaves the band SUMO's lane sweeps (``python -m scripts.right_turns
# TOWN``, on netgenerate's one-lane random town: median 1.2 m at 2.5-3 m radii, 0.7 m at 3-3.5 m, 0.44
# m at 3.5-4 m). From 3.5 m it stays within 0.7 m, the room a car centred in the lane beside has ((3.2
# m lane - 1.8 m car) / 2); on a one-lane road that lane is the oncoming one, where in dense traffic cars
# queue at the stop line (docs/world.md). SUMO's cars still drive such turns, and a route given by its
# edges may take one.
TIGHTEST_RIGHT_TURN = 3.5


@dataclass(frozen=True)
class Junction:
    """One junction crossing along the route, in arc length of the route's centre-line."""

    s_enter: float  # [m] stop line
    s_exit: float  # [m] first point of the next edge
    command: int  # LEFT / RIGHT / STRAIGHT
    tls: str  # traffic light id, "" if unsignalised
    link: int  # index of the route's link in that light's state string, -1 if none
    via: str  # SUMO's first internal lane of the route's connection through the junction
    lane: str  # SUMO's lane the route comes from (the lane the car waits on at the stop line)
    announce: float  # [m] where the command starts: COMMAND_AHEAD before the stop line, or earlier
    # where a lane change for this junction starts earlier


@dataclass(frozen=True)
class LaneChange:
    """A move from one lane of an edge to another of the same direction, in arc length of the route."""

    s_begin: float  # [m] the centre-line leaves the lane it came on here
    s_end: float  # [m] ... and runs on the target lane from here
    lateral: float  # [m] from the first lane's centre to the target lane's, left positive
    lane_from: str  # SUMO lane ids
    lane_to: str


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
    lane_changes: tuple[LaneChange, ...] = ()
    lane_spans: tuple[tuple[float, str, int], ...] = ()  # (s where it starts [m], SUMO lane id, index
    # among the edge's car lanes counted from the right) of every lane the centre-line runs on, in order

    @functools.cached_property
    def curvature(self) -> np.ndarray:
        """(n,) |d heading / ds| at each point [1/m] (computed once; treat as read-only)."""
        return np.abs(self.bend)

    @functools.cached_property
    def smooth_bend(self) -> np.ndarray:
        """(n,) ``bend`` averaged over three points [1/m]: a turn's curvature without one point's noise
        (computed once; treat as read-only)."""
        return np.convolve(self.bend, np.ones(3) / 3, mode="same") if len(self.s) > 2 else self.bend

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
        """The planner's command at progress ``s``: a junction's turn from COMMAND_AHEAD before it (or
        from the start of the lane change that prepares it) to COMMAND_AFTER past its exit."""
        for j in self.junctions:
            if j.announce <= s <= j.s_exit + COMMAND_AFTER:
                return j.command
        return FOLLOW

    def lane_at(self, s: float) -> tuple[str, int]:
        """(SUMO lane id, index among its edge's car lanes from the right) of the centre-line at
        ``s``; in a lane change the target lane from the change's middle on. ("", 0) for a route
        built without lanes."""
        if not self.lane_spans:
            return "", 0
        i = max(bisect.bisect_right(self._span_starts, s) - 1, 0)
        return self.lane_spans[i][1], self.lane_spans[i][2]

    @functools.cached_property
    def _span_starts(self) -> list[float]:
        return [span[0] for span in self.lane_spans]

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


def _car_lanes(edge) -> list:
    """``edge``'s lanes that cars may use, rightmost first."""
    return [ln for ln in edge.getLanes() if ln.allows(CAR)]


def polyline_at(shape: np.ndarray, arc: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Points of the polyline ``shape`` (n, 2) whose vertices lie at arc lengths ``arc`` (n,) [m], at
    the arc lengths ``at`` [m]."""
    return np.stack([np.interp(at, arc, shape[:, 0]), np.interp(at, arc, shape[:, 1])], axis=1)


def arc_lengths(shape: np.ndarray) -> np.ndarray:
    """(n,) arc length [m] at each vertex of the polyline ``shape`` (n, 2), 0 at the first."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape, axis=0), axis=1))])


def _lane_change(town: Town, eid: str, a, b, why: str) -> tuple[np.ndarray, float, float, float]:
    """The centre-line along edge ``eid`` from lane ``a`` to lane ``b`` (sumolib lanes): ``a``'s
    shape, a smoothstep blend into ``b``'s, then ``b``'s; with the blend's start and end [m along the
    returned line] and ``b``'s lateral offset from ``a`` [m, left positive]."""
    pa, pb = np.asarray(a.getShape(), np.float64), np.asarray(b.getShape(), np.float64)
    arc_a, arc_b = arc_lengths(pa), arc_lengths(pb)
    total = float(arc_a[-1])
    length = min(CHANGE_LENGTH, total - CHANGE_START - CHANGE_CLEAR)
    start = CHANGE_START
    if length < CHANGE_MIN:
        length, start = CHANGE_MIN, (total - CHANGE_MIN) / 2
        if start < 1.0:
            raise UrbanDriveError(f"route edge {eid!r} of town {town.name} is {total:.1f} m long, too short to "
                                  f"change from lane {a.getID()!r} to {b.getID()!r} ({why}); choose another route")
    t = np.unique(np.concatenate([np.arange(0.0, total, 1.0), arc_a, [start, start + length]]))
    on_a = polyline_at(pa, arc_a, t)
    on_b = polyline_at(pb, arc_b, t * (arc_b[-1] / max(total, 1e-9)))
    u = np.clip((t - start) / length, 0.0, 1.0)
    points = on_a + (u * u * (3.0 - 2.0 * u))[:, None] * (on_b - on_a)
    arc = arc_lengths(points)
    d = polyline_at(pa, arc_a, np.array([start, start + 0.5]))
    h = d[1] - d[0]
    k = np.searchsorted(t, start)
    off = on_b[k] - on_a[k]
    lateral = float((-h[1] * off[0] + h[0] * off[1]) / (np.hypot(*h) + 1e-12))
    return points, float(np.interp(start, t, arc)), float(np.interp(start + length, t, arc)), lateral


def _plan_lanes(town: Town, edges) -> list[tuple[object, object, object]]:
    """Per route edge (lane the car enters it on, lane it leaves it from, SUMO connection to the next
    edge or None): each leaving lane one SUMO connects to the next edge, the entering lane kept where
    it is one, else the nearest such lane; the connection whose arrival lane is nearest to the lanes
    the next edge needs, the rightmost on ties."""
    net = town.net
    conns, needed = [], []
    for i, eid in enumerate(edges):
        edge = net.getEdge(eid)
        if i == len(edges) - 1:
            conns.append([])
            needed.append(_car_lanes(edge))
            continue
        ok = [c for c in edge.getOutgoing().get(net.getEdge(edges[i + 1]), [])
              if c.getFromLane().allows(CAR) and c.getToLane().allows(CAR)]
        if not ok:
            raise UrbanDriveError(f"route edges {eid!r} -> {edges[i + 1]!r} are not connected for cars "
                                  f"in town {town.name}")
        conns.append(ok)
        needed.append(sorted({c.getFromLane() for c in ok}, key=lambda ln: ln.getIndex()))

    def nearest(lanes, lane):
        return min(lanes, key=lambda ln: (abs(ln.getIndex() - lane.getIndex()), ln.getIndex()))

    plan = []
    entering = needed[0][0]
    for i in range(len(edges)):
        leaving = entering if entering in needed[i] else nearest(needed[i], entering)
        conn = None
        if conns[i]:
            from_here = [c for c in conns[i] if c.getFromLane() == leaving]
            conn = min(from_here, key=lambda c: (min(abs(c.getToLane().getIndex() - ln.getIndex())
                                                     for ln in needed[i + 1]), c.getToLane().getIndex()))
        plan.append((entering, leaving, conn))
        if conn is not None:
            entering = conn.getToLane()
    return plan


def build_route(town: Town, edges: list[str] | tuple[str, ...], start_pos: float = 5.0,
                goal_pos: float | None = None) -> Route:
    """The route along ``edges`` starting ``start_pos`` [m] into the first edge and ending
    ``goal_pos`` [m] into the last (default: its middle)."""
    if not edges:
        raise UrbanDriveError("a route needs at least one edge")
    for eid in edges:
        if eid not in town.road_edges:
            raise UrbanDriveError(f"route edge {eid!r} is not a road of town {town.name}")
    net = town.net
    pieces: list[np.ndarray] = []
    junctions: list[Junction] = []
    changes: list[LaneChange] = []
    spans: list[tuple[float, str, int]] = []
    length = 0.0
    start_s = goal_s = 0.0

    def add(shape, lane) -> float:
        nonlocal length
        spans.append((length, lane.getID(), _car_lanes(lane.getEdge()).index(lane)))
        pts = np.asarray(shape, dtype=np.float64)
        if pieces and np.allclose(pieces[-1][-1], pts[0]):
            pts = pts[1:]
        seg = np.concatenate([pieces[-1][-1:], pts]) if pieces else pts
        length += float(np.sum(np.linalg.norm(np.diff(seg, axis=0), axis=1)))
        pieces.append(pts)
        return length

    for i, (eid, (entering, leaving, conn)) in enumerate(zip(edges, _plan_lanes(town, edges), strict=True)):
        begin = length
        change_begin = math.inf
        if entering == leaving:
            add(entering.getShape(), entering)
        else:
            why = f"needed for the connection to {edges[i + 1]!r}"
            shape, a, b, lateral = _lane_change(town, eid, entering, leaving, why)
            add(shape, entering)
            spans.append((begin + (a + b) / 2, leaving.getID(), _car_lanes(leaving.getEdge()).index(leaving)))
            changes.append(LaneChange(begin + a, begin + b, lateral, entering.getID(), leaving.getID()))
            change_begin = begin + a
        if i == 0:
            start_s = begin + min(start_pos, leaving.getLength() - 1.0)
        if conn is None:
            goal_s = begin + (leaving.getLength() / 2 if goal_pos is None else min(goal_pos, leaving.getLength()))
            break
        s_enter = length
        via = conn.getViaLaneID()
        while via:  # a left turn may pass through an internal junction: follow the chain
            via_lane = net.getLane(via)
            add(via_lane.getShape(), via_lane)
            nxt = via_lane.getOutgoing()
            via = nxt[0].getViaLaneID() if nxt else ""
        junctions.append(Junction(s_enter, length, _DIRECTION.get(conn.getDirection(), STRAIGHT),
                                  conn.getTLSID() or "", conn.getTLLinkIndex() if conn.getTLSID() else -1,
                                  conn.getViaLaneID() or "", leaving.getID(),
                                  min(change_begin, s_enter - COMMAND_AHEAD)))
    points = _densify(np.concatenate(pieces))
    s = arc_lengths(points)
    scale = length / s[-1] if s[-1] > 0 else 1.0  # densifying keeps vertices, so lengths agree
    s = s * scale
    seg = np.diff(points, axis=0)
    heading = np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))
    turn = np.gradient(np.concatenate([heading, heading[-1:]])) if len(heading) > 1 else np.zeros(len(s))
    ds = np.maximum(np.gradient(s), 1e-6) if len(s) > 1 else np.ones(len(s))
    return Route(tuple(edges), points, s, tuple(junctions), start_s, goal_s, turn / ds, tuple(changes),
                 tuple(spans))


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


def tight_right_turns(town: Town, route: Route, radius: float = TIGHTEST_RIGHT_TURN) -> list[Junction]:
    """The junctions of ``route`` that turn right through a lane bending tighter than ``radius`` [m]
    (``smooth_bend``) into the leftmost lane of a road, whose left neighbour is the oncoming traffic
    (on a road with more lanes a wide turn swings into a lane going its own way)."""
    out = []
    for j in route.junctions:
        inside = route.smooth_bend[(route.s >= j.s_enter) & (route.s <= j.s_exit)]
        if not len(inside) or float(inside.min()) >= -1.0 / radius:
            continue
        lane, index = route.lane_at(j.s_exit + 0.1)
        if index == len(_car_lanes(town.net.getLane(lane).getEdge())) - 1:
            out.append(j)
    return out


def random_route(town: Town, rng: np.random.Generator, min_length: float, max_length: float,
                 tries: int = 500) -> Route:
    """A random start -> goal route of ``min_length``..``max_length`` [m] with at least one junction
    and no right turn that ``tight_right_turns`` names (a drawn route with one is drawn again)."""
    edges = town.road_edges
    last = ""
    for _ in range(tries):
        a = town.net.getEdge(edges[rng.integers(len(edges))])
        b = town.net.getEdge(edges[rng.integers(len(edges))])
        path, _ = town.net.getShortestPath(a, b, vClass="passenger")
        if not path or len(path) < 2:
            continue
        try:
            route = build_route(town, [e.getID() for e in path])
        except UrbanDriveError as exc:  # e.g. a lane change on an edge too short for it: draw another
            last = f"; the last route tried: {exc}"
            continue
        if not min_length <= route.length <= max_length:
            continue
        tight = tight_right_turns(town, route)
        if not tight:
            return route
        last = (f"; the last route tried turns right through SUMO's lane {tight[0].via!r}, which bends "
                f"tighter than {TIGHTEST_RIGHT_TURN:g} m (too tight for the car)")
    raise UrbanDriveError(f"town {town.name}: no route of {min_length:.0f}-{max_length:.0f} m found in "
                          f"{tries} tries; the network may be too small or not connected{last}")
