"""NPC traffic: vehicles and pedestrians on random routes, counts held constant by respawning.

All randomness comes from the injected ``np.random.Generator``; SUMO's own randomness from its seed.
"""

from __future__ import annotations

import math

import libsumo
import numpy as np

from urbandrive.errors import UrbanDriveError
from urbandrive.sim.density import Density
from urbandrive.sim.jaywalkers import Jaywalkers
from urbandrive.sim.sumo import STEP_LENGTH as STEP
from urbandrive.sim.town import Town

NPC_TYPE = "npc_car"
VEH_PREFIX, PED_PREFIX = "veh", "ped"  # ids of NPC vehicles and walkers
MIN_TRIP = 150.0  # [m] shortest NPC trip
YIELD_GAP = 3.0  # [m] an NPC keeps this much room in front of the ego ...
YIELD_TIME = 1.5  # [s] ... plus its speed times this
TELEPORT_CLEAR = 15.0  # [m]
YIELD_DECEL = 6.0  # [m/s^2] how hard it brakes for the ego
NPC_DECEL = 4.5  # [m/s^2] SUMO's default deceleration of a passenger car (DEFAULT_VEHTYPE, NPC_TYPE's base)
CLOSING_MARGIN = 10.0  # [m] room an NPC behind the ego's start needs beyond its braking distance
HOLD_LIMIT = 15.0  # [s] held this long for the ego, an NPC is respawned elsewhere


def _extent(points: list, axis: tuple[float, float]) -> tuple[float, float]:
    """(min, max) of ``points`` [(x, y), ...] projected on ``axis``."""
    proj = [axis[0] * px + axis[1] * py for px, py in points]
    return min(proj), max(proj)


def _apart(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether the intervals ``a`` and ``b`` are disjoint (touching counts as apart)."""
    return a[1] <= b[0] or a[0] >= b[1]


class Traffic:
    """Spawns and respawns the NPCs of one episode inside the running libsumo simulation."""

    def __init__(self, town: Town, density: Density, rng: np.random.Generator, jaywalk_share: float):
        if not 0.0 <= jaywalk_share <= 1.0:
            raise UrbanDriveError(f"jaywalk_share must be in [0, 1], got {jaywalk_share}")
        self.town = town
        self.density = density
        self.rng = rng
        n_jay = round(density.pedestrians * jaywalk_share)
        self.n_walkers = density.pedestrians - n_jay
        self.jaywalkers = Jaywalkers(town, n_jay, rng)
        self._next_id = 0
        self._vehicles: set[str] = set()
        self._walkers: set[str] = set()
        self._braking: set[str] = set()
        self.removed: set[str] = set()
        self._held: dict[str, float] = {}  # [s] each braking NPC has been held for the ego
        #: edges respawned NPCs must not start on: SUMO's insertion does not see a moved ego and
        #: may drop a car onto it, so the env puts the ego's route here
        self.keep_clear: set[str] = set()

    def _new_id(self, prefix: str) -> str:
        self._next_id += 1
        return f"{prefix}{self._next_id}"

    def _spawn_vehicle(self, depart_pos: str) -> None:
        edges = self.town.road_edges
        for _ in range(50):
            a, b = edges[self.rng.integers(len(edges))], edges[self.rng.integers(len(edges))]
            if a in self.keep_clear:
                continue
            route = libsumo.simulation.findRoute(a, b)
            if route.edges and route.length >= MIN_TRIP:
                break
        else:
            raise UrbanDriveError(f"town {self.town.name}: no car route of {MIN_TRIP} m found; "
                                  "is the road network connected?")
        vid = self._new_id(VEH_PREFIX)
        libsumo.route.add(vid, route.edges)
        libsumo.vehicle.add(vid, vid, typeID=NPC_TYPE, departPos=depart_pos, departLane="best",
                            departSpeed="0")
        self._vehicles.add(vid)

    def _spawn_walker(self) -> None:
        edges = self.town.walk_edges
        for _ in range(50):
            a, b = edges[self.rng.integers(len(edges))], edges[self.rng.integers(len(edges))]
            stages = libsumo.simulation.findIntermodalRoute(a, b, modes="")
            if stages and sum(s.length for s in stages) >= 50.0:
                break
        else:
            return  # a town whose sidewalks do not connect gets fewer walkers, not an endless loop
        pid = self._new_id(PED_PREFIX)
        pos = float(self.rng.uniform(0.0, self.town.net.getEdge(a).getLength()))
        libsumo.person.add(pid, a, pos)
        for stage in stages:
            libsumo.person.appendStage(pid, stage)
        self._walkers.add(pid)

    def populate(self) -> None:
        """Add every NPC of the preset at random places (called right after SUMO starts)."""
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", NPC_TYPE)
        libsumo.vehicletype.setLength(NPC_TYPE, 4.5)  # [m]
        libsumo.vehicletype.setWidth(NPC_TYPE, 1.8)  # [m]
        libsumo.vehicletype.setImperfection(NPC_TYPE, 0.3)
        for _ in range(self.density.vehicles):
            self._spawn_vehicle("random_free")
        for _ in range(self.n_walkers):
            self._spawn_walker()

    def after_step(self, ego_xy: np.ndarray | None = None) -> None:
        """Respawn the NPCs that arrived during the last SUMO step; move the jaywalkers.

        SUMO teleports a car out of a jam onto the next free spot of its route, and its insertion does
        not see the moved ego: a car that lands within TELEPORT_CLEAR of ``ego_xy`` [m] is taken out
        and respawned elsewhere.
        """
        self.removed = set()  # taken out during this step: still in this step's subscriptions
        if ego_xy is not None:
            for vid in libsumo.simulation.getEndingTeleportIDList():
                x, y = libsumo.vehicle.getPosition(vid)
                if vid in self._vehicles and (x - ego_xy[0]) ** 2 + (y - ego_xy[1]) ** 2 < TELEPORT_CLEAR ** 2:
                    self._replace(vid)
        for vid in libsumo.simulation.getArrivedIDList():
            if vid in self._vehicles:
                self._vehicles.discard(vid)
                self._spawn_vehicle("random_free")
        for pid in libsumo.simulation.getArrivedPersonIDList():
            if pid in self._walkers:
                self._walkers.discard(pid)
                self._spawn_walker()
        self.jaywalkers.step()

    def yield_to_ego(self, ids: list[str], vehicles: np.ndarray, ego: np.ndarray) -> None:
        """Make NPCs about to drive into the ego's box brake (SUMO does not see a moved vehicle as a
        foe inside junctions). ``vehicles`` (N, 6) rows of urbandrive.env.world.VEHICLE_COLUMNS for
        ``ids``; ``ego`` its (4, 2) corners [m]. An NPC's way is the band from its centre to ``reach``
        ahead, its width + 0.6 m wide; it brakes when the ego's box overlaps that band. Braking NPCs
        are released once their way is clear. An NPC held longer than HOLD_LIMIT is in a deadlock
        with the ego (each waits for the other inside a junction): it is taken out and respawned, as
        SUMO teleports its own stuck cars."""
        braking = set()
        corners = ego.tolist()
        # separating-axis test of the ego's box against each NPC's band, in plain floats (a few
        # vehicles and four corners: cheaper than numpy's calls on tiny arrays; the sim layer cannot
        # use the env's boxes_overlap). The ego's own two axes and its extent along them first:
        (x0, y0), (x1, y1), _, (x3, y3) = corners
        axes = ((x1 - x0, y1 - y0), (x3 - x0, y3 - y0))
        extents = [_extent(corners, axis) for axis in axes]
        for vid, (x, y, heading, speed, length, width) in zip(ids, vehicles.tolist(), strict=True):
            c, s = math.cos(heading), math.sin(heading)
            reach = length / 2 + YIELD_GAP + speed * YIELD_TIME  # [m] ahead of its centre
            half = width / 2 + 0.3
            # the NPC's two axes: the ego's corners in its frame against the band [0, reach] x [-half, half]
            fwd = [(ex - x) * c + (ey - y) * s for ex, ey in corners]
            if _apart((min(fwd), max(fwd)), (0.0, reach)):
                continue
            lat = [-(ex - x) * s + (ey - y) * c for ex, ey in corners]
            if _apart((min(lat), max(lat)), (-half, half)):
                continue
            band = [(x + a * c - b * s, y + a * s + b * c) for a in (0.0, reach) for b in (-half, half)]
            if any(_apart(_extent(band, axis), extent) for axis, extent in zip(axes, extents, strict=True)):
                continue
            if vid not in self._vehicles:
                continue  # not one of ours (a test's obstacle) or just taken out
            self._held[vid] = self._held.get(vid, 0.0) + STEP
            if self._held[vid] > HOLD_LIMIT:
                self._replace(vid)
                continue
            braking.add(vid)
            libsumo.vehicle.setSpeed(vid, max(0.0, speed - YIELD_DECEL * STEP))
        for vid in self._braking - braking:
            self._held.pop(vid, None)
            if vid in self._vehicles:
                libsumo.vehicle.setSpeed(vid, -1)  # back to SUMO's own car-following
        self._braking = braking

    def _replace(self, vid: str) -> None:
        """Take NPC ``vid`` out of the simulation and spawn a new one elsewhere."""
        libsumo.vehicle.remove(vid)
        self._vehicles.discard(vid)
        self._held.pop(vid, None)
        self.removed.add(vid)
        self._spawn_vehicle("random_free")

    def remove_near(self, point: np.ndarray, radius: float, heading: float | None = None) -> int:
        """Take out (and respawn elsewhere) NPC vehicles within ``radius`` [m] of ``point``: clears the
        ego's start. With ``heading`` [rad] also those behind ``point`` going that way (within 30
        degrees) that could not stop for a car standing there: closer than their braking distance at
        NPC_DECEL plus CLOSING_MARGIN and within 2 m of its line sideways (a car appearing in front of
        one at speed is not a fair start)."""
        near = []
        for vid in sorted(self._vehicles):
            try:
                x, y = libsumo.vehicle.getPosition(vid)
            except libsumo.TraCIException:
                continue  # not yet inserted
            dx, dy = point[0] - x, point[1] - y
            if dx * dx + dy * dy < radius ** 2:
                near.append(vid)
            elif heading is not None:
                h = math.radians(90.0 - libsumo.vehicle.getAngle(vid))  # SUMO: degrees clockwise from north
                ahead = dx * math.cos(h) + dy * math.sin(h)  # [m] from the NPC's front bumper to the point
                v = libsumo.vehicle.getSpeed(vid)
                if (math.cos(h - heading) > math.cos(math.radians(30.0))
                        and 0.0 < ahead < v * v / (2.0 * NPC_DECEL) + CLOSING_MARGIN
                        and abs(-dx * math.sin(h) + dy * math.cos(h)) < 2.0):
                    near.append(vid)
        for vid in near:
            self._replace(vid)
        return len(near)

    def vehicle_count(self) -> int:
        """NPC vehicles in the episode, inserted or waiting for a free spot."""
        return len(self._vehicles)

    def walker_count(self) -> int:
        """Pedestrians in the episode (SUMO walkers plus jaywalkers)."""
        return len(self._walkers) + self.jaywalkers.count
