"""A rule-based expert: pure pursuit on the route centre-line and a speed planner over constraints.

Stateless on purpose: its control is a function of the world view alone, so it can label any state a
learner drives into (off-centre, wrong heading, too fast), as DAgger needs.

Speed planner: the target speed is the least of the cruise speed, a curvature limit on the route
ahead, a limit for a large heading or lateral error, and, for every reason to stop (a red or yellow
signal, a foe SUMO reports at the ego's minor link (at an unsignalised one only until the car has
waited there ``impatience``), a vehicle or pedestrian in the path now or
predicted there soon, a walker on the road right at the car, a lane change whose target lane has a
vehicle beside the car or closing in from behind), the speed from which the car can still stop
before it. Pedals come from inverting the ego's longitudinal model.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from urbandrive.env import vehicle as ego_model
from urbandrive.env.infractions import PEDESTRIAN_RADIUS
from urbandrive.env.route import Junction, Route
from urbandrive.env.world import WorldView

_SOON = (0.0, 0.5, 1.0)  # [s] times a walker next to the car is predicted at


def junction_ahead(view: WorldView) -> Junction | None:
    """The route's next junction whose stop line the car's front bumper is not more than 0.5 m past
    (the one a minor link's wait is at), None after the last."""
    front = view.ego_length / 2
    return next((j for j in view.route.junctions if j.s_enter - front > view.route_s - 0.5), None)


def followers(view: WorldView) -> np.ndarray:
    """(N,) bool per vehicle of ``view``: a follower, its centre behind the ego's and its heading within
    60 degrees of the ego's (the expert does not stop for one: ``_vehicle_points``)."""
    veh = view.vehicles
    along, _ = view.ego_frame(veh[:, :2])
    return (along < 0.0) & (np.cos(veh[:, 2] - view.ego_heading) >= 0.5)


def _clamp(x: float, lo: float, hi: float) -> float:
    """``x`` limited to [lo, hi], as a plain float (np.clip costs microseconds on scalars)."""
    return float(min(max(x, lo), hi))


@dataclass(frozen=True)
class ExpertConfig:
    """Tuning of the rule-based expert (all distances [m], speeds [m/s], accelerations [m/s^2])."""

    cruise_speed: float = 7.0  # ~25 km/h, CARLA-expert-like urban pace
    lateral_accel: float = 1.5  # max lateral acceleration through turns
    comfort_decel: float = 3.0  # planned deceleration on dry road (scaled by friction)
    lookahead_min: float = 2.5  # pure pursuit lookahead at standstill (short: cuts turns less)
    lookahead_time: float = 0.4  # [s] ... plus speed x this
    lookahead_max: float = 8.0
    stop_margin: float = 1.0  # front bumper stops this far before a stop line
    vehicle_gap: float = 3.0  # bumper-to-bumper gap kept to a vehicle in the path
    pedestrian_gap: float = 3.5  # gap kept to a pedestrian in the path
    vehicle_margin: float = 0.6  # lateral clearance to vehicles beyond half widths
    junction_margin: float = 0.2  # ... inside a junction, where squeezing past beats a deadlock
    pedestrian_margin: float = 0.9  # lateral clearance to pedestrians beyond the ego's half width
    # at an unsignalised junction, after standing this long [s] at the line for SUMO's yield flag
    # (``yield_wait``), the car goes on its own look at the path: SUMO's queued foes can wait for it as
    # it waits for them, and SUMO itself gives up on a standing car after 60 s (its teleport)
    impatience: float = 20.0
    pedestrian_clearance: float = 0.6  # the car stays put while a walker is this close to its box
    horizon: tuple[float, ...] = (0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0)  # [s] times agents are predicted at
    reach_accel: float = 1.5  # [m/s^2] how fast the ego could close in on a predicted conflict
    scan: float = 35.0  # how far along the route obstacles are looked for
    speed_gain: float = 1.5  # [1/s] acceleration per m/s of speed error
    # wide right turns: a junction lane bent right tighter than tight_radius (netgenerate's 4 m
    # corners; the shipped towns' tightest is 5 m) is entered on the concentric arc of wide_radius,
    # the path shifted outwards (at most max_shift), the shift ramped in over shift_ramp before the
    # turn and out from its middle to its end (cars wait at the stop line of the road turned into)
    tight_radius: float = 4.5
    wide_radius: float = 5.0
    max_shift: float = 2.0
    shift_ramp: float = 8.0
    # lane changes (the route's LaneChange): within change_look of its start the car checks the
    # target lane and waits at the start while a vehicle there is less than change_ahead in front of
    # its centre or less than change_behind + its speed x change_time behind (our choice of numbers)
    change_look: float = 15.0
    change_ahead: float = 6.5
    change_behind: float = 7.5
    change_time: float = 1.5  # [s]


class RuleBasedExpert:
    """``act(view) -> [steer, throttle, brake]``."""

    def __init__(self, config: ExpertConfig | None = None):
        self.config = config or ExpertConfig()
        self._time_cache: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
        self._curves: tuple[Route, np.ndarray] | None = None
        self._shifts: tuple[Route, np.ndarray] | None = None

    def act(self, view: WorldView) -> np.ndarray:
        steer, heading_error = self._steer(view)
        target, accel_cap = self._longitudinal(view, heading_error)
        throttle, brake = self._pedals(view, target, accel_cap)
        return np.array([steer, throttle, brake], dtype=np.float32)

    # ---------------------------------------------------------------------------------- lateral
    def _steer(self, view: WorldView) -> tuple[float, float]:
        cfg = self.config
        look = _clamp(cfg.lookahead_min + cfg.lookahead_time * view.ego_speed, cfg.lookahead_min,
                      cfg.lookahead_max)
        # aim further ahead when far off the line, so the car rejoins it at a shallow angle
        route = view.route
        s_target = view.route_s + max(look, abs(self._off_line(view)))
        target = route.point_at(s_target)
        side = float(np.interp(s_target, route.s, self._shift(route)))
        if side:  # a wide turn: the target moves off the centre-line, left positive
            h = route.heading_at(s_target)
            target = target + side * np.array([-math.sin(h), math.cos(h)])
        (fwd,), (left,) = view.ego_frame(target[None])
        fwd, left = float(fwd), float(left)
        alpha = math.atan2(left, fwd)
        dist = max(math.hypot(fwd, left), 1e-3)
        # highway-env's bicycle moves its centre along heading + beta, beta = atan(tan(delta) / 2), on a
        # circle of curvature 2 sin(beta) / length. The circle leaving along heading + beta through the
        # target has curvature 2 sin(alpha - beta) / dist; equal curvatures give beta in closed form.
        length = view.ego_length
        beta = math.atan2(length * math.sin(alpha), dist + length * math.cos(alpha))
        delta = math.atan(2.0 * math.tan(beta))
        return _clamp(-delta / view.max_steer, -1.0, 1.0), alpha

    # ---------------------------------------------------------------------------- longitudinal
    def _longitudinal(self, view: WorldView, heading_error: float) -> tuple[float, float]:
        """(target speed [m/s], acceleration cap [m/s^2]) from every speed limit ahead.

        A limit is a speed v_lim to be reached by a distance d ahead (curves: v^2 kappa <=
        lateral_accel; stops: v_lim = 0). The target is the fastest speed from which all limits can
        be met with comfortable braking; the cap is the deceleration the tightest limit needs now.
        """
        cfg = self.config
        decel = cfg.comfort_decel * view.friction
        v = view.ego_speed
        target = cfg.cruise_speed
        # off the line or pointing the wrong way: slow down while correcting
        target = min(target, max(2.0, cfg.cruise_speed * (1.0 - abs(heading_error) / (np.pi / 2))))
        if abs(self._off_line(view)) > 1.5:
            target = min(target, 3.0)
        route = view.route
        lo, hi = bisect.bisect_left(route.s, view.route_s), bisect.bisect_left(route.s, view.route_s + 30.0)
        stops = self._stops(view)
        fastest, braking = [], []  # per limit group: the fastest speed now [m/s], the braking it needs [m/s^2]
        if hi > lo:  # curves ahead: v^2 kappa <= lateral_accel
            d = np.maximum(route.s[lo:hi] - view.route_s - view.ego_length / 2, 0.0)
            lim2 = self._curve_limits(route)[lo:hi]  # squared speed limits [m^2/s^2]
            fastest.append(float(np.sqrt(lim2 + 2.0 * decel * d).min()))
            braking.append(float(((v * v - lim2) / (2.0 * np.maximum(d, 0.1))).max()))
        for stop in stops:  # a stop is a limit of 0 m/s
            d = max(stop, 0.0)
            fastest.append(math.sqrt(2.0 * decel * d))
            braking.append(v * v / (2.0 * max(d, 0.1)))
        if not fastest:
            return target, np.inf
        target = min(target, min(fastest))
        if stops and min(stops) <= 0.2:
            return 0.0, -np.inf
        need = max(braking)
        return target, (-need if need > 0.5 * decel else np.inf)

    def _off_line(self, view: WorldView) -> float:
        """[m] the ego's lateral offset (left positive) from the line it drives (``_shift``)."""
        return view.lateral_offset - float(np.interp(view.route_s, view.route.s, self._shift(view.route)))

    def _shift(self, route: Route) -> np.ndarray:
        """Per route point the sideways shift [m, left positive] of the line the car drives: zero but
        around right turns tighter than ``tight_radius``, which the car's centre enters on a concentric
        arc of ``wide_radius`` so that its inner rear corner, which runs inside the centre's path,
        stays off the kerb (a left turn has the junction on its inside, no kerb). Cached for the last
        route: it is the same every step of an episode."""
        if self._shifts is not None and self._shifts[0] is route:
            return self._shifts[1]
        cfg = self.config
        shift = np.zeros(len(route.s))
        if len(route.s) > 2:
            bend = route.smooth_bend  # [1/m]
            tight = bend < -1.0 / cfg.tight_radius
            edges = np.flatnonzero(np.diff(np.concatenate([[0], tight.astype(np.int8), [0]])))
            for a, b in zip(edges[::2], edges[1::2]):  # each run of tight points: one turn
                size = min(cfg.wide_radius + 1.0 / bend[a:b].min(), cfg.max_shift)  # outwards: left
                start, mid, end = route.s[a], (route.s[a] + route.s[b - 1]) / 2, route.s[b - 1]
                ramp_in = np.clip(1.0 - (start - route.s) / cfg.shift_ramp, 0.0, 1.0)
                ramp_out = np.clip((end - route.s) / max(end - mid, 1e-6), 0.0, 1.0)
                shift = np.maximum(shift, size * np.minimum(ramp_in, ramp_out))
        self._shifts = (route, shift)
        return shift

    def _curve_limits(self, route: Route) -> np.ndarray:
        """Per route point the squared speed [m^2/s^2] that keeps the lateral acceleration within
        ``lateral_accel`` (cached for the last route: it is the same every step of an episode)."""
        if self._curves is None or self._curves[0] is not route:
            lim = np.sqrt(self.config.lateral_accel / (route.curvature + 1e-6))
            self._curves = (route, lim ** 2)
        return self._curves[1]

    def yields(self, view: WorldView, junction: Junction) -> bool:
        """Whether the car waits at ``junction``'s line for SUMO's foe (``must_yield``; SUMO's own foes
        ignore a moved ego): always at a signalised one, at another until it has waited ``impatience``."""
        return view.must_yield and bool(junction.tls or view.yield_wait < self.config.impatience)

    def _stops(self, view: WorldView) -> list[float]:
        """Distances [m] from the ego's front bumper to each point it should stop before."""
        cfg = self.config
        front = view.ego_length / 2
        v = view.ego_speed
        out = []
        sig = view.signal
        if sig is not None:
            to_line = sig.distance - front  # [m] front bumper to stop line
            hard = v * v / (2.0 * ego_model.MAX_BRAKE * view.friction)
            # red: stop (the centre has not crossed the line yet); yellow: stop if braking still can
            if sig.state == "r" or (sig.state == "y" and to_line > 1.5 * hard):
                out.append(to_line - cfg.stop_margin)
        ahead = junction_ahead(view)
        if ahead is not None and self.yields(view, ahead):  # a minor link with a foe coming: wait at the line
            out.append(ahead.s_enter - view.route_s - front - cfg.stop_margin)
        p_pts, p_times = self._pedestrian_points(view, cfg.horizon)
        # the walkers' points at the times _SOON: the first rows of p_pts when the horizon starts so
        soon = (p_pts[:len(_SOON) * len(view.pedestrians)] if cfg.horizon[:len(_SOON)] == _SOON
                else self._pedestrian_points(view, _SOON)[0])
        if self._someone_at_the_car(view, soon):
            out.append(-1.0)  # a walker next to the car (SUMO's walkers do not avoid it): stay put
        wait = self._lane_change_wait(view)
        if wait is not None:
            out.append(wait)
        path = view.route_ahead(cfg.scan, step=1.0)
        if len(path) < 2:
            return out
        shift = np.interp(view.route_s + np.arange(len(path)), view.route.s, self._shift(view.route))
        if shift.any():  # a wide turn ahead: look for obstacles on the line the car will drive
            d = np.gradient(path, axis=0)
            path = path + shift[:, None] * np.stack([-d[:, 1], d[:, 0]], axis=1) / (
                np.hypot(d[:, 0], d[:, 1])[:, None] + 1e-9)
        arcs = np.arange(len(path), dtype=np.float64)  # [m] from the ego's centre
        # inside a junction the car is committed: predictions no longer hold it back, only what is
        # in its way now (stopping there would block the junction for everyone)
        committed = any(j.s_enter - front <= view.route_s <= j.s_exit for j in view.route.junctions)
        veh_horizon = cfg.horizon[:1] if committed else cfg.horizon
        veh_margin = cfg.junction_margin if committed else cfg.vehicle_margin
        # vehicles and pedestrians are tested in one pass: per point its lateral limit (clearance +
        # the agent's half size) and its group (the gap kept differs)
        v_pts, v_times, v_extra = self._vehicle_points(view, veh_horizon)
        n_veh = len(v_pts)
        v_limit = v_extra + (view.ego_width / 2 + veh_margin)
        p_limit = PEDESTRIAN_RADIUS + view.ego_width / 2 + cfg.pedestrian_margin
        # a point farther from the path's bounding box than the widest limit cannot be in the
        # corridor: only the rest go into the (points x path) distance matrix
        reach_out = max(v_limit, p_limit)
        lo, hi = path.min(axis=0) - reach_out, path.max(axis=0) + reach_out
        pts = np.concatenate([v_pts, p_pts])
        near = ((pts[:, 0] > lo[0]) & (pts[:, 0] < hi[0]) & (pts[:, 1] > lo[1]) & (pts[:, 1] < hi[1])).nonzero()[0]
        if not len(near):
            return out
        is_ped = near >= n_veh
        if is_ped.any():  # people on the sidewalk are no obstacle, people on the road are
            keep = ~is_ped
            keep[is_ped] = view.on_road(pts[near[is_ped]])
            near, is_ped = near[keep], is_ped[keep]
        pts = pts[near]
        times = np.concatenate([v_times, p_times])[near]
        limit = np.where(is_ped, p_limit, v_limit)
        dx = pts[:, 0:1] - path[None, :, 0]
        dy = pts[:, 1:2] - path[None, :, 1]
        d2 = dx * dx + dy * dy  # (P, K)
        k = d2.argmin(axis=1)
        lat = np.sqrt(d2[np.arange(len(k)), k])
        arc = arcs[k]
        # in the corridor, ahead of the front bumper, and there by the time the ego could be
        reach = np.minimum(v * times + 0.5 * cfg.reach_accel * times ** 2, cfg.cruise_speed * times)
        hit = (lat < limit) & (arc > front - 0.5) & (arc <= front + reach + 5.0)
        hit &= k < len(path) - 1  # the nearest point is the path's end: the agent is beyond the scan
        for group, gap in ((~is_ped, cfg.vehicle_gap), (is_ped, cfg.pedestrian_gap)):
            if hit[group].any():
                out.append(float(arc[group][hit[group]].min()) - front - gap)
        return out

    def _lane_change_wait(self, view: WorldView) -> float | None:
        """[m] from the ego's centre to the start of the route's next lane change while its target
        lane is not clear beside and behind the car (vehicles there going its way, SUMO's drivers do
        not see a car that is about to move over); None once it is clear, the change has begun, or it
        is more than ``change_look`` ahead. Vehicles in front along the changing line are the path
        check's."""
        cfg = self.config
        route = view.route
        change = next((c for c in route.lane_changes if c.s_begin > view.route_s), None)
        if change is None or change.s_begin - view.route_s > cfg.change_look:
            return None
        half_lane = abs(change.lateral) / 2
        ahead, _ = view.ego_frame(view.vehicles[:, :2])  # [m] of each centre, behind negative
        for (x, y, heading, speed, _length, _width), along in zip(view.vehicles.tolist(), ahead.tolist()):
            dx, dy = x - view.ego_position[0], y - view.ego_position[1]
            if dx * dx + dy * dy > 60.0 ** 2 or math.cos(heading - view.ego_heading) < 0.5:
                continue  # far, or another direction
            if not -(cfg.change_behind + speed * cfg.change_time) < along < cfg.change_ahead:
                continue
            _, lat = route.project(np.array([x, y]), view.route_s)
            if abs(lat - change.lateral) < half_lane:
                return change.s_begin - view.route_s
        return None

    def _someone_at_the_car(self, view: WorldView, at: np.ndarray) -> bool:
        """A pedestrian on the road within ``pedestrian_clearance`` of the ego's box, now or within a
        second (people waiting on the sidewalk next to the car do not count). ``at``: every
        pedestrian at each of the times ``_SOON``."""
        if not len(at):
            return False
        room = self.config.pedestrian_clearance
        fwd, lat = view.ego_frame(at)
        close = (np.abs(fwd) < view.ego_length / 2 + room) & (np.abs(lat) < view.ego_width / 2 + room)
        return bool(close.any() and view.on_road(at[close]).any())

    def _vehicle_points(self, view: WorldView, horizon: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray, float]:
        """Centre and corner points of every vehicle but the followers at each prediction time
        (constant velocity), their times [s], and the vehicles' half width [m].

        A follower (``followers``) is left out: predicted at its speed while the ego's path stays where it is now, a car closing in from behind
        lands in front of the ego and made it brake hard for something behind it (94 % of its hard
        braking while moving on dense town01, all of it out of the camera's view; docs/policy.md).
        Keeping its distance is the follower's part, as SUMO's drivers do."""
        veh = view.vehicles
        if len(veh):
            veh = veh[~followers(view)]
        if not len(veh):
            return np.zeros((0, 2)), np.zeros(0), 0.0
        t, times = self._times(horizon, len(veh), 3)
        along = np.empty((len(veh), 2))  # (N, 2) unit heading
        along[:, 0], along[:, 1] = np.cos(veh[:, 2]), np.sin(veh[:, 2])
        centres = veh[None, :, :2] + t[:, None, None] * (along * veh[:, 3:4])[None]  # (T, N, 2)
        half_l = (veh[:, 4] / 2)[None, :, None] * along[None]
        pts = np.concatenate([centres, centres + half_l, centres - half_l]).reshape(-1, 2)
        return pts, times, float(veh[0, 5] / 2)

    def _pedestrian_points(self, view: WorldView, horizon: tuple[float, ...]) -> tuple[np.ndarray, np.ndarray]:
        """Every pedestrian at each prediction time (constant velocity) and the times [s]."""
        ped = view.pedestrians
        if not len(ped):
            return np.zeros((0, 2)), np.zeros(0)
        t, times = self._times(horizon, len(ped), 1)
        return (ped[None, :, :2] + t[:, None, None] * ped[None, :, 2:4]).reshape(-1, 2), times

    def _times(self, horizon: tuple[float, ...], n: int, copies: int) -> tuple[np.ndarray, np.ndarray]:
        """``horizon`` as an array, and per point the time of ``copies`` x (T, n) points [s] (cached:
        the same few shapes recur every step)."""
        key = (horizon, n, copies)
        if key not in self._time_cache:
            t = np.asarray(horizon)
            self._time_cache[key] = (t, np.tile(np.repeat(t, n), copies))
        return self._time_cache[key]

    def _pedals(self, view: WorldView, target: float, accel_cap: float) -> tuple[float, float]:
        v = view.ego_speed
        if target < 0.3 and v < 0.5:
            return 0.0, 1.0  # hold the car
        a = min(self.config.speed_gain * (target - v), accel_cap)
        if a >= -ego_model.ROLLING:
            room = ego_model.MAX_ACCEL * max(0.05, 1.0 - v / ego_model.TOP_SPEED)
            return _clamp((a + ego_model.ROLLING) / room, 0.0, 1.0), 0.0
        return 0.0, _clamp((-a - ego_model.ROLLING) / (ego_model.MAX_BRAKE * view.friction), 0.0, 1.0)
