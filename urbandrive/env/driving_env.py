"""The gymnasium environment: an ego car in a busy SUMO town, seen through a top-down camera.

Action ``Box([-1, 0, 0], [1, 1, 1])``: steer (> 0 right), throttle, brake. Observation
``{"image": uint8 (H, W, 3), "speed": float32 (1,) [m/s], "command": int}`` (commands in
``urbandrive.env.route``). 10 Hz control. Episodes end per NoCrash: a collision fails (vehicle,
pedestrian, or other = the town's static world: the car's centre, or a corner of its footprint shrunk
by ``infractions.CURB_TOLERANCE``, beyond road and sidewalk, where the buildings stand), reaching within
2 m of the goal succeeds, and the timeout (route length at 5 km/h + 20 s) truncates. Red-light
violations and sidewalk incursions (a shrunk footprint corner on the sidewalk, counted once each time
the footprint goes from off the sidewalk onto it; a start pose already on it is not counted) are
counted, not fatal: NoCrash fails collisions, not mounting a curb. The reward is
route progress [m] per step (imitation learning does not use it). ``world_view()`` is the privileged
state for experts.
"""

from __future__ import annotations

import collections
import dataclasses
import math
from typing import ClassVar

import gymnasium as gym
import libsumo
import numpy as np
from libsumo import constants as tc

from urbandrive.config import from_dict
from urbandrive.env import infractions
from urbandrive.env.camera import Camera, signal_class, town_map
from urbandrive.env.config import EnvConfig
from urbandrive.env.route import Junction, Route, build_route, continuation, random_route
from urbandrive.env.vehicle import LENGTH, MAX_STEER, WIDTH, EgoCar, box_corners
from urbandrive.env.weather import load_weather
from urbandrive.env.world import DRIVABLE, Signal, WorldView
from urbandrive.errors import UrbanDriveError
from urbandrive.sim import sumo
from urbandrive.sim.town import load_town
from urbandrive.sim.density import density_for
from urbandrive.sim.traffic import PED_PREFIX, Traffic

EGO = "ego"
EGO_TYPE = "ego_car"
GOAL_RADIUS = 2.0  # [m] NoCrash success
TIMEOUT_SPEED = 5.0 / 3.6  # [m/s] NoCrash: route length at 5 km/h ...
TIMEOUT_EXTRA = 20.0  # [s] ... plus 20 s
ROUTE_BEYOND = 300.0  # [m] the ego's SUMO route goes on this far past its last edge (see reset)
NPC_LENGTH, NPC_WIDTH = 4.5, 1.8  # [m] matches urbandrive.sim.traffic's NPC type
# [m] centres farther apart than the two boxes' half diagonals (+ 0.1 m) cannot overlap
CONTACT = (np.hypot(LENGTH, WIDTH) + np.hypot(NPC_LENGTH, NPC_WIDTH)) / 2 + 0.1
# SUMO's walkers do not see the ego: they walk through a car that stands on a crossing. Such contacts
# are the simulator's, not the driver's, so a pedestrian collision needs the ego to be moving.
STANDING = 0.2  # [m/s]
YIELD_NEAR = 4.0  # [m] front bumper to stop line: standing closer counts as waiting at that line
# what a collision with a vehicle or a walker touched (UrbanDriveEnv._contact): info["contact"] has these
# keys after one and is empty before (NaN in it would make the infos of two equal steps differ); a table
# of episodes fills them so where nothing was touched
NO_CONTACT = {"forward": math.nan, "left": math.nan, "heading": math.nan, "speed": math.nan, "in_junction": False}
# "blocked": ended by the benchmark's agent-blocked rule (urbandrive.benchmark.blocked), never by the env
FAILURES = ("collision_vehicle", "collision_pedestrian", "collision_other", "timeout", "blocked")
INFRACTIONS = ("collision_vehicle", "collision_pedestrian", "collision_other", "red_light",  # counters in info
               "sidewalk")


class UrbanDriveEnv(gym.Env):
    """See the module docstring. One per process (libsumo)."""

    metadata: ClassVar[dict] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, config: EnvConfig | None = None, render_mode: str | None = None, **overrides):
        cfg = config or EnvConfig()
        if overrides:
            cfg = from_dict(EnvConfig, {**cfg.__dict__, **overrides}, "env config")
        if render_mode not in (None, "rgb_array"):
            raise UrbanDriveError(f"render_mode {render_mode!r} is not supported; use 'rgb_array' or None")
        self.config = cfg
        self.render_mode = render_mode
        self.town = load_town(cfg.town)
        self.density_name = cfg.density  # this episode's traffic (reset's ``density`` option)
        self.density = density_for(self.town, cfg.density)
        self.weather = load_weather(cfg.weather)
        self.camera = Camera(self.town, cfg.image_size, cfg.view_ahead, cfg.view_behind, cfg.supersample,
                             walker_size=cfg.walker_size, bar_depth=cfg.bar_depth)
        half_width = (cfg.view_ahead + cfg.view_behind) / 2  # [m] the frame is square
        self.reach = max(cfg.sense_radius, math.hypot(max(cfg.view_ahead, cfg.view_behind), half_width))  # [m]
        self._render_camera = (Camera(self.town, cfg.render_size, cfg.view_ahead, cfg.view_behind,
                                      walker_size=cfg.walker_size, bar_depth=cfg.bar_depth)
                               if render_mode else None)
        self.map = town_map(self.town)
        self.observation_space = gym.spaces.Dict({
            "image": gym.spaces.Box(0, 255, (cfg.image_size, cfg.image_size, 3), np.uint8),
            "speed": gym.spaces.Box(0.0, 100.0, (1,), np.float32),
            "command": gym.spaces.Discrete(4),
        })
        self.action_space = gym.spaces.Box(np.array([-1, 0, 0], np.float32), np.array([1, 1, 1], np.float32))
        self._bounds = (self.action_space.low.tolist(), self.action_space.high.tolist())
        self.dt = sumo.STEP_LENGTH
        # the sensed (vehicle corners, walker points) of the last trail / dt steps and this one
        self._history: collections.deque = collections.deque(maxlen=round(cfg.trail / self.dt) + 1)
        self._live = False

    # ----------------------------------------------------------------------------------- episode start
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode. ``options``: ``route`` (a Route, or a dict with ``edges`` and optional
        ``start_pos`` / ``goal_pos`` [m]), ``weather`` (name), ``density`` (name: this episode's
        traffic instead of the config's), ``start_offset`` ((lateral [m, left positive], heading [rad],
        speed [m/s]) added to the start pose: a perturbed start)."""
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"route", "weather", "density", "start_offset"}
        if unknown:
            raise UrbanDriveError(f"unknown reset option(s) {sorted(unknown)}; valid: route, weather, density, "
                                  "start_offset")
        rng = self.np_random
        self.weather = load_weather(options.get("weather", self.config.weather))
        density = options.get("density", self.config.density)
        if density != self.density_name:  # traffic.toml is read only when the density changes
            self.density, self.density_name = density_for(self.town, density), density
        seeds = rng.integers(0, 2**31 - 1, size=3)
        self._image_rng = np.random.default_rng(int(seeds[1]))
        self._render_rng = np.random.default_rng(int(seeds[2]))
        sumo.start(self, self.town.net_file, int(seeds[0]))
        self._live = True
        self.traffic = Traffic(self.town, self.density, rng, self.config.jaywalk_share)
        self.traffic.populate()
        self.route = self._route(options.get("route"), rng)
        for _ in range(round(self.config.warmup_s / self.dt)):
            libsumo.simulationStep()
            self.traffic.after_step()
        lat, dh, v0 = options.get("start_offset", (0.0, 0.0, 0.0))
        s0 = self.route.start_s
        h0 = self.route.heading_at(s0)
        p0 = self.route.point_at(s0) + lat * np.array([-np.sin(h0), np.cos(h0)])
        self.traffic.keep_clear = set(self.route.edges)
        self.traffic.remove_near(p0, 15.0, heading=h0 + dh)
        libsumo.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        libsumo.vehicletype.setLength(EGO_TYPE, LENGTH)
        libsumo.vehicletype.setWidth(EGO_TYPE, WIDTH)
        # SUMO teleports a vehicle that stood 60 s in front of a junction to the next edge of its route
        # and removes one that reaches its route's end: the ego's SUMO route goes on past the goal, so a
        # standing ego is only teleported (and placed back the next step), never removed
        libsumo.route.add("ego_route", [*self.route.edges,
                                        *continuation(self.town, self.route.edges[-1], ROUTE_BEYOND)])
        libsumo.vehicle.add(EGO, "ego_route", typeID=EGO_TYPE, departPos=str(s0), departSpeed="0")
        libsumo.vehicle.setSpeedMode(EGO, 0)
        libsumo.vehicle.setLaneChangeMode(EGO, 0)
        self.car = EgoCar(p0, h0 + dh, v0, friction=self.weather.friction)
        self._place_ego()
        r = self.reach
        libsumo.vehicle.subscribeContext(EGO, tc.CMD_GET_VEHICLE_VARIABLE, r,
                                         [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED])
        libsumo.vehicle.subscribeContext(EGO, tc.CMD_GET_PERSON_VARIABLE, r,
                                         [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED])
        libsumo.simulationStep()  # inserts the ego where it was placed and fills the subscriptions
        self.traffic.after_step(self.car.position)
        self.t = 0.0  # [s] since the ego started
        self.timeout = self.route.length / TIMEOUT_SPEED + TIMEOUT_EXTRA  # [s]
        if self.config.timeout_cap > 0:
            self.timeout = min(self.timeout, self.config.timeout_cap)
        self.s, self.lateral = self.route.project(self.car.position, s0)
        self.max_s = self.s
        self.distance = 0.0  # [m] driven
        self.counts = dict.fromkeys(INFRACTIONS, 0)
        self.clipped = 0  # steps whose action lay outside the action box and was clipped to it
        self.failure = ""
        self.success = False
        self.contact: dict = {}
        self._tls_cache: dict[str, str] = {}
        self._history.clear()
        self._route_links = {j.lane: (j.tls, j.link) for j in self.route.junctions if j.tls}
        self._sense()
        self._yield_via, self._yield_wait = "", 0.0
        self._update_yield()
        self._ego_corners = self.car.corners()
        self._on_sidewalk = infractions.footprint_contact(self.map, self._ego_corners) == infractions.ON_SIDEWALK
        self._goal = self.route.goal.tolist()
        return self._observe(), self._info()

    def _route(self, spec, rng: np.random.Generator) -> Route:
        if spec is None:
            return random_route(self.town, rng, self.config.min_route, self.config.max_route)
        if isinstance(spec, Route):
            return spec
        if isinstance(spec, dict) and "edges" in spec:
            return build_route(self.town, spec["edges"], spec.get("start_pos", 5.0), spec.get("goal_pos"))
        raise UrbanDriveError("reset option 'route' must be a Route or a dict with 'edges'")

    # ------------------------------------------------------------------------------------ stepping
    def step(self, action):
        if not self._live:
            raise UrbanDriveError("step() before reset(): call env.reset() first")
        sumo.require(self)
        steer, throttle, brake = self._check_action(action)
        self.car.apply(steer, throttle, brake, self.dt)
        self._simulate()
        self._tls_cache = {}
        self.t += self.dt
        self.distance += self.car.speed * self.dt
        prev_s = self.s
        self.s, self.lateral = self.route.project(self.car.position, self.s)
        self.max_s = max(self.max_s, self.s)
        for j in self.route.junctions:  # a red light is counted when the ego's centre crosses its stop line
            if j.tls and prev_s < j.s_enter <= self.s and self._signal_state(j.tls, j.link) == "r":
                self.counts["red_light"] += 1
        self._sense()
        self._update_yield()
        corners = self._ego_corners = self.car.corners()
        self.traffic.yield_to_ego(self._vehicle_ids, self._vehicles, corners)
        hit = ""
        contact = infractions.footprint_contact(self.map, corners)
        on_sidewalk = contact == infractions.ON_SIDEWALK
        if on_sidewalk and not self._on_sidewalk:  # once per incursion, not per step on the sidewalk
            self.counts["sidewalk"] += 1
        self._on_sidewalk = on_sidewalk
        veh, (x, y) = self._vehicles, self.car.position
        close = (veh[:, 0] - x) ** 2 + (veh[:, 1] - y) ** 2 < CONTACT ** 2  # the rest cannot touch the ego
        touching = np.flatnonzero(close)[infractions.boxes_overlap(corners, self._vehicle_corners[close])]
        if len(touching):
            hit = "collision_vehicle"
            v = veh[touching[0]]
            self.contact = self._contact(v[:2], v[2], v[3])
        elif self.car.speed > STANDING and (walkers := infractions.pedestrians_hit(
                self.car.position, self.car.heading, LENGTH, WIDTH, self._peds[:, :2])).any():
            hit = "collision_pedestrian"
            p = self._peds[np.flatnonzero(walkers)[0]]
            self.contact = self._contact(p[:2], math.atan2(p[3], p[2]), math.hypot(p[2], p[3]))
        elif contact == infractions.OFF_ROAD:  # the static world (buildings, off the map)
            hit = "collision_other"
        if hit:
            self.counts[hit] += 1
            self.failure = hit
        self.success = not hit and math.hypot(x - self._goal[0], y - self._goal[1]) <= GOAL_RADIUS
        terminated = bool(hit) or self.success
        truncated = not terminated and self.t >= self.timeout
        if truncated:
            self.failure = "timeout"
        return self._observe(), float(self.s - prev_s), terminated, truncated, self._info()

    def _simulate(self) -> None:
        """SUMO's part of a step: the ego placed where the car now is, one simulation step, the
        town's own walkers and respawns after it."""
        self._place_ego()
        libsumo.simulationStep()
        self.traffic.after_step(self.car.position)

    def _contact(self, position: np.ndarray, heading: float, speed: float) -> dict:
        """Where the vehicle or walker the ego touched was, in the ego's frame: ``forward`` / ``left``
        [m] of its centre from the ego's, its heading relative to the ego's [deg, (-180, 180], left
        positive], its speed [m/s], and whether the ego's centre was inside a junction of its route."""
        (forward,), (left,) = self.world_view().ego_frame(position[None])
        return {"forward": float(forward), "left": float(left),
                "heading": math.degrees(math.remainder(heading - self.car.heading, 2 * math.pi)),
                "speed": float(speed),
                "in_junction": any(j.s_enter <= self.s <= j.s_exit for j in self.route.junctions)}

    def _check_action(self, action) -> tuple[float, float, float]:
        if type(action) is np.ndarray and action.shape == (3,) and action.dtype.kind == "f":  # a driver's usual
            values = action.tolist()  # three plain floats: cheaper to test than a tiny array
        else:
            a = np.asarray(action, dtype=np.float64).reshape(-1)
            if a.shape != (3,):
                raise UrbanDriveError(f"action must be [steer, throttle, brake], got shape {np.shape(action)}")
            values = a.tolist()
        if not all(map(math.isfinite, values)):
            raise UrbanDriveError(f"action {values} contains NaN or inf; the driver produced invalid "
                                  "controls")
        if any(v < lo - 1e-5 or v > hi + 1e-5 for v, lo, hi in zip(values, *self._bounds, strict=True)):
            self.clipped += 1  # clipped to the action box, as highway-env does (a Gaussian policy's samples)
        steer, throttle, brake = (min(max(v, lo), hi) for v, lo, hi in zip(values, *self._bounds, strict=True))
        return steer, throttle, brake

    def _place_ego(self) -> None:
        # SUMO positions vehicles by the front bumper and measures angles in degrees clockwise from north
        h = self.car.heading
        x, y = self.car.position.tolist()
        libsumo.vehicle.moveToXY(EGO, "", -1, x + LENGTH / 2 * math.cos(h), y + LENGTH / 2 * math.sin(h),
                                 90.0 - math.degrees(h), 3)  # keepRoute 3: on the route, exact place

    def _sense(self) -> None:
        # one context subscription per domain, but libsumo returns both in the ego's result dict;
        # rows (x, y, SUMO angle [deg], speed) are gathered first and converted as arrays
        vehicles, walkers, ids = [], [], []
        removed = self.traffic.removed
        for oid, v in libsumo.vehicle.getContextSubscriptionResults(EGO).items():
            row = (*v[tc.VAR_POSITION], v[tc.VAR_ANGLE], v[tc.VAR_SPEED])
            if oid.startswith(PED_PREFIX):
                walkers.append(row)
            elif oid != EGO and oid not in removed:
                ids.append(oid)
                vehicles.append(row)
        n = len(vehicles)  # vehicles first, walkers after: one conversion for both
        raw = np.array(vehicles + walkers, dtype=np.float64).reshape(-1, 4)
        h = np.radians(90.0 - raw[:, 2])
        c, s = np.cos(h), np.sin(h)
        veh = np.empty((n, 6))
        veh[:, 0] = raw[:n, 0] - NPC_LENGTH / 2 * c[:n]  # SUMO gives the front bumper
        veh[:, 1] = raw[:n, 1] - NPC_LENGTH / 2 * s[:n]
        veh[:, 2], veh[:, 3], veh[:, 4], veh[:, 5] = h[:n], raw[:n, 3], NPC_LENGTH, NPC_WIDTH
        self._vehicles = veh
        self._vehicle_corners = box_corners(veh[:, :2], h[:n], NPC_LENGTH, NPC_WIDTH)
        self._vehicle_ids = ids
        peds = np.empty((len(raw) - n, 4))
        peds[:, :2], peds[:, 2], peds[:, 3] = raw[n:, :2], raw[n:, 3] * c[n:], raw[n:, 3] * s[n:]
        jay = self.traffic.jaywalkers
        if jay.count:
            peds = np.concatenate([peds, jay.near(self.car.position, self.reach)])
        self._peds = peds
        if self.config.trail > 0:
            self._history.append((self._vehicle_corners, peds[:, :2]))

    def _signal_state(self, tls: str, link: int) -> str:
        if tls not in self._tls_cache:
            self._tls_cache[tls] = libsumo.trafficlight.getRedYellowGreenState(tls)
        return signal_class(self._tls_cache[tls][link])

    # -------------------------------------------------------------------------------- observations
    def _next_signal(self, s: float) -> Signal | None:
        for j in self.route.junctions:
            if j.tls and j.s_enter > s:
                return Signal(self._signal_state(j.tls, j.link), j.s_enter - s)
        return None

    def _yield_junction(self) -> Junction | None:
        """The route's next junction when SUMO reports a foe at the ego's minor link into it, else None."""
        # (lane, has_priority, is_open, has_foe, via, state, direction, length), libsumo's order
        links = libsumo.vehicle.getNextLinks(EGO)
        if not links or links[0][1] or not links[0][3]:
            return None
        # SUMO places the ego by its front bumper: once the bumper is past a stop line, SUMO's next
        # link is the following junction's, which must not hold the car at this one
        ahead = next((j for j in self.route.junctions if j.s_enter > self.s), None)
        return ahead if ahead is not None and links[0][4] == ahead.via else None

    def _update_yield(self) -> None:
        # SUMO's yield flag of this step, and how long the ego has stood with it set within
        # YIELD_NEAR of the stop line of that same junction (the world view's ``yield_wait``)
        junction = self._yield_junction()
        self._yield_flag = junction is not None
        if junction is None:
            self._yield_via, self._yield_wait = "", 0.0
            return
        if junction.via != self._yield_via:
            self._yield_via, self._yield_wait = junction.via, 0.0
        if self.car.speed < STANDING and junction.s_enter - self.s - LENGTH / 2 <= YIELD_NEAR:
            self._yield_wait += self.dt

    def world_view(self) -> WorldView:
        """The privileged state of the current step (see ``urbandrive.env.world``)."""
        sumo.require(self)
        lane, lane_index = self.route.lane_at(self.s)
        return WorldView(
            ego_position=self.car.position.copy(), ego_heading=self.car.heading, ego_speed=self.car.speed,
            ego_length=LENGTH, ego_width=WIDTH, max_steer=MAX_STEER, friction=self.weather.friction,
            route=self.route, route_s=self.s, lateral_offset=self.lateral, lane=lane, lane_index=lane_index,
            vehicles=self._vehicles.copy(), pedestrians=self._peds.copy(), signal=self._next_signal(self.s),
            must_yield=self._yield_flag, yield_wait=self._yield_wait,
            dt=self.dt, town_map=self.map)

    def displaced(self, lateral: float, yaw: float, rng: np.random.Generator, view: WorldView | None = None,
                  ahead: float = 0.0) -> tuple[np.ndarray, WorldView] | None:
        """The camera image and the world view of this step as seen from the ego's pose moved
        ``lateral`` [m] to its left (negative: right) and ``ahead`` [m] forward along its heading
        (negative: back), and turned ``yaw`` [rad] counter-clockwise, at the ego's speed, the rest of the
        world as it is: the bird's-eye form of CILRS's side cameras (recovery views), and, moved ahead,
        the car closer to whoever is in front than the expert lets it come. The signal ahead is the moved
        pose's; SUMO's yield flag (``must_yield``, with ``yield_wait``) stays the step's, as SUMO knows
        only the real car.
        None where that pose is not a place the car could be: a corner off the road (sidewalk or
        beyond) or the box touching a vehicle or a pedestrian. ``rng`` draws the weather's noise;
        ``view``: this step's ``world_view()`` if the caller has it (else it is built). The simulation
        is not changed."""
        sumo.require(self)
        h = self.car.heading
        pos = self.car.position + lateral * np.array([-math.sin(h), math.cos(h)]) + ahead * np.array(
            [math.cos(h), math.sin(h)])
        heading = h + yaw
        corners = box_corners(pos, heading, LENGTH, WIDTH)
        if not self._box_free(pos, heading, corners):
            return None
        s, lat = self.route.project(pos, self.s)
        lane, lane_index = self.route.lane_at(s)
        view = dataclasses.replace(view or self.world_view(), ego_position=pos, ego_heading=heading, route_s=s,
                                   lateral_offset=lat, lane=lane, lane_index=lane_index, signal=self._next_signal(s))
        return self._frame(self.camera, rng, pos, heading, corners), view

    def in_frame(self, xy: np.ndarray, view: WorldView) -> np.ndarray:
        """(N,) bool: which points ``xy`` (N, 2) [m] the camera shows from the ego pose of ``view``."""
        return self.camera.in_frame(xy, view.ego_position, view.ego_heading)

    def pose_free(self, pos: np.ndarray, heading: float) -> bool:
        """Could the ego stand at ``pos`` [m] facing ``heading`` [rad] this step: every corner of its box
        on the road (not the sidewalk or beyond), the box touching no vehicle and no pedestrian."""
        return self._box_free(pos, heading, box_corners(pos, heading, LENGTH, WIDTH))

    def _box_free(self, pos: np.ndarray, heading: float, corners: np.ndarray) -> bool:
        """``pose_free`` for the box ``corners`` (4, 2) [m] of that pose."""
        return bool(DRIVABLE[self.map.class_at(corners)].all()
                    and not infractions.boxes_overlap(corners, self._vehicle_corners).any()
                    and not infractions.pedestrians_hit(pos, heading, LENGTH, WIDTH, self._peds[:, :2]).any())

    def _frame(self, camera: Camera, rng: np.random.Generator, pos: np.ndarray | None = None,
               heading: float | None = None, ego_corners: np.ndarray | None = None) -> np.ndarray:
        """A frame of ``camera`` from the ego's pose (or the given one)."""
        if pos is None:
            pos, heading, ego_corners = self.car.position, self.car.heading, self._ego_corners
        bars = []
        for bar in camera.bars_in_view(pos):
            tls, link = self._route_links.get(bar.lane, (bar.tls, bar.link))
            bars.append((bar, self._signal_state(tls, link)))
        return camera.render(pos=pos, heading=heading,
                             corners={"ego": ego_corners, "vehicles": self._vehicle_corners},
                             pedestrians=self._peds[:, :2], bars=bars, weather=self.weather, rng=rng,
                             ghosts=self._history[0] if self._history else None)

    def _observe(self) -> dict:
        return {"image": self._frame(self.camera, self._image_rng),
                "speed": np.array([self.car.speed], dtype=np.float32),
                "command": int(self.route.command_at(self.s))}

    def _info(self) -> dict:
        return {
            **self.counts,
            "t": self.t, "success": self.success, "failure": self.failure,
            "route_completion": min(max((self.max_s - self.route.start_s) / self.route.length, 0.0), 1.0),
            "route_length": self.route.length, "distance": self.distance, "timeout": self.timeout,
            "speed": self.car.speed, "lateral_offset": self.lateral, "clipped_actions": self.clipped,
            "contact": dict(self.contact),
            "x": float(self.car.position[0]), "y": float(self.car.position[1]),
            "town": self.town.name, "weather": self.weather.name,
        }

    def render(self):
        if self.render_mode != "rgb_array" or not self._live:
            return None
        return self._frame(self._render_camera, self._render_rng)

    def close(self):
        if self._live:
            sumo.close(self)  # only if it still owns the simulation
            self._live = False
