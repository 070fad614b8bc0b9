"""Scripted infractions on real SUMO, each detected as the right type."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from urbandrive.benchmark.protocol import town_routes
from urbandrive.sim.town import load_town
from urbandrive.sim.density import Density

ROUTE = town_routes(load_town("town01"))[0]  # its first edge is a straight 78 m lane


def drive(env, policy, steps=400):
    info = {}
    for _ in range(steps):
        _, _, term, trunc, info = env.step(policy(env))
        if term or trunc:
            return info, True
    return info, False


def test_driving_into_a_stopped_car_is_a_vehicle_collision(make_env):
    env = make_env(density="empty")
    env.reset(seed=0, options={"route": ROUTE})
    libsumo.vehicle.add("blocker", "ego_route", departPos=str(ROUTE.start_s + 30.0), departSpeed="0")
    libsumo.vehicle.setSpeed("blocker", 0.0)
    info, ended = drive(env, lambda e: [0.0, 0.6, 0.0])
    assert ended and info["failure"] == "collision_vehicle" and info["collision_vehicle"] == 1
    contact = info["contact"]  # the car it hit: ahead in its lane, facing the same way, standing
    assert 4.0 < contact["forward"] < 5.5 and abs(contact["left"]) < 0.5 and abs(contact["heading"]) < 5.0
    assert contact["speed"] < 0.1 and not contact["in_junction"]


def _right_of_lane(tmap, s: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """A point of the route's centre-line at ``s``, the unit vector to its right, and how far right of it
    the sidewalk and the OFFROAD beyond it begin [m], read from the town map."""
    from urbandrive.env.camera import OFFROAD, SIDEWALK

    p, h = ROUTE.point_at(s), ROUTE.heading_at(s)
    right = np.array([np.sin(h), -np.cos(h)])
    ts = np.arange(0.0, 15.0, 0.05)
    cls = np.array([tmap.class_of(*(p + t * right)) for t in ts])
    sidewalk = ts[np.argmax(cls == SIDEWALK)]
    offroad = ts[np.argmax((cls == OFFROAD) & (ts > sidewalk))]
    assert 1.0 < sidewalk < offroad - 1.0 < 10.0  # a lane, then a sidewalk, then the town's static world
    return p, right, float(sidewalk), float(offroad)


def test_a_corner_on_the_sidewalk_is_an_incursion_and_offroad_is_a_collision():
    from urbandrive.env.camera import MAP_RES, OFFROAD, ROAD, SIDEWALK, TownMap, town_map
    from urbandrive.env.infractions import OFF_ROAD, ON_ROAD, ON_SIDEWALK, footprint_contact
    from urbandrive.env.vehicle import LENGTH, WIDTH, box_corners

    tmap = town_map(load_town("town01"))
    s = ROUTE.start_s + 30.0
    p, right, sidewalk, offroad = _right_of_lane(tmap, s)
    h = ROUTE.heading_at(s)

    def contact(right_edge: float) -> tuple[int, int]:  # the car with its right side ``right_edge`` [m] right
        centre = p + (right_edge - WIDTH / 2) * right
        return footprint_contact(tmap, box_corners(centre, h, LENGTH, WIDTH)), tmap.class_of(*centre)

    assert contact(0.0 + WIDTH / 2) == (ON_ROAD, ROAD)  # in the lane
    assert contact(sidewalk) == (ON_ROAD, ROAD)  # the right side on the curb line: within the tolerance
    assert contact(sidewalk + 0.5) == (ON_SIDEWALK, ROAD)  # right corners on the sidewalk: counted, not fatal
    assert contact(offroad - 0.1) == (ON_SIDEWALK, SIDEWALK)  # the whole car on the sidewalk, short of the world
    assert contact(offroad + 0.5) == (OFF_ROAD, SIDEWALK)  # a corner into the buildings' ground
    assert contact(offroad + WIDTH / 2 + 1.0)[1] == OFFROAD  # the centre beyond road and sidewalk
    assert contact(offroad + WIDTH / 2 + 1.0)[0] == OFF_ROAD
    # the centre alone decides too: road everywhere but one OFFROAD pixel under the centre
    road = TownMap(np.full((100, 100), ROAD, np.uint8), x0=0.0, y1=0.0)
    centre = np.array([10.1, -10.1])
    box = box_corners(centre, 0.3, LENGTH, WIDTH)
    assert footprint_contact(road, box) == ON_ROAD
    hole = road.classes.copy()
    hole[int(10.1 / MAP_RES), int(10.1 / MAP_RES)] = OFFROAD
    assert footprint_contact(TownMap(hole, x0=0.0, y1=0.0), box) == OFF_ROAD
    side = road.classes.copy()
    side[int(10.1 / MAP_RES), int(10.1 / MAP_RES)] = SIDEWALK  # a sidewalk under the centre only: no corner on it
    assert footprint_contact(TownMap(side, x0=0.0, y1=0.0), box) == ON_ROAD


def test_sidewalk_incursions_are_counted_and_only_offroad_ends_the_episode(make_env):
    """A driver keeps the car on a lateral target: the lane, the sidewalk (twice), the lane between, then
    beyond the sidewalk. Each incursion counts once however long it lasts; only OFFROAD is a collision."""
    from urbandrive.env.infractions import OFF_ROAD, ON_SIDEWALK, footprint_contact

    env = make_env(density="empty")
    _obs, info = env.reset(seed=0, options={"route": ROUTE})
    _p, _right, sidewalk, _offroad = _right_of_lane(env.map, ROUTE.start_s + 30.0)
    on_kerb = -(sidewalk + 0.7 - 0.9)  # lateral offset [m, left positive]: right corners ~0.6 m onto it
    plan = [(10.0, 0.0), (25.0, on_kerb), (38.0, 0.0), (52.0, on_kerb), (1e9, -8.0)]  # (until s [m], target)

    def keep_to(e) -> list[float]:
        target = next(t for until, t in plan if e.s - ROUTE.start_s < until)
        heading_error = (e.car.heading - ROUTE.heading_at(e.s) + np.pi) % (2 * np.pi) - np.pi
        steer = np.clip(0.3 * (e.lateral - target) + 2.5 * heading_error, -0.5, 0.5)  # > 0 steers right
        return [float(steer), 0.4 if e.car.speed < 4.0 else 0.0, 0.0]

    contacts, counts = [], [info["sidewalk"]]
    for _ in range(300):
        _, _, term, trunc, info = env.step(keep_to(env))
        contacts.append(footprint_contact(env.map, env.car.corners()))
        counts.append(info["sidewalk"])
        if term or trunc:
            break
    assert term and info["failure"] == "collision_other" and info["collision_other"] == 1
    assert contacts[-1] == OFF_ROAD and OFF_ROAD not in contacts[:-1]  # it ended when, and only when, OFFROAD
    on = np.array(contacts) == ON_SIDEWALK
    entered = np.flatnonzero(on & ~np.concatenate([[False], on[:-1]]))  # steps that went onto the sidewalk
    assert len(entered) == 2 and on.sum() > 40  # two incursions, many steps on the sidewalk in all
    assert np.array_equal(np.flatnonzero(np.diff(counts)), entered) and np.diff(counts).max() == 1
    assert info["sidewalk"] == 2  # counted once per incursion, not per step
    assert info["collision_vehicle"] == 0 and info["collision_pedestrian"] == 0 and info["red_light"] == 0


def test_red_light_is_counted_not_fatal(make_env, expert):
    env = make_env(density="empty")
    _obs, _ = env.reset(seed=0, options={"route": ROUTE})
    for tls in load_town("town01").tls_ids:
        n = len(libsumo.trafficlight.getRedYellowGreenState(tls))
        libsumo.trafficlight.setRedYellowGreenState(tls, "r" * n)
    red = np.array([240, 30, 30])
    seen_red = False

    def run_the_light(e):  # the expert's steering, but no braking for the signal
        nonlocal seen_red
        seen_red |= bool((e._observe()["image"] == red).all(axis=2).any())
        steer = expert.act(e.world_view())[0]
        return [steer, 0.3, 0.0]

    for _ in range(300):
        _, _, term, trunc, info = env.step(run_the_light(env))
        if info["red_light"] or term or trunc:
            break
    assert seen_red  # the signal that governs the ego is in its image
    assert info["red_light"] == 1
    assert not term and not trunc and info["failure"] == ""  # counted, not fatal


def test_hitting_a_crossing_pedestrian_is_a_pedestrian_collision(make_env):
    env = make_env(density="regular", jaywalk_share=1.0)
    env.density = Density(vehicles=0, pedestrians=1)  # one jaywalker, nothing else
    env.reset(seed=0, options={"route": ROUTE})
    jay = env.traffic.jaywalkers
    ahead = ROUTE.point_at(ROUTE.start_s + 20.0)
    jay.pos[0] = ahead + np.array([1.5, 0.0])  # on the road, stepping across the ego's lane
    jay.goal[0] = ahead - np.array([6.0, 0.0])
    jay.speed[0] = 0.4
    jay.crossing[0] = True
    info, ended = drive(env, lambda e: [0.0, 0.7, 0.0])
    assert ended and info["failure"] == "collision_pedestrian"
    contact = info["contact"]  # the walker: in front of the car, walking west at its 0.4 m/s
    west = math.degrees(math.remainder(math.pi - ROUTE.heading_at(ROUTE.start_s + 20.0), 2 * math.pi))
    assert 0.0 < contact["forward"] < 4.0 and contact["speed"] == pytest.approx(0.4, abs=0.05)
    assert abs(math.remainder(math.radians(contact["heading"] - west), 2 * math.pi)) < 0.2


def test_the_town_map_is_offroad_outside_its_bounds_and_exact_inside():
    from urbandrive.env.camera import MAP_RES, OFFROAD, ROAD, TownMap, town_map
    from urbandrive.env.vehicle import box_corners

    tmap = town_map(load_town("town01"))
    rows, cols = np.nonzero(tmap.classes == ROAD)
    inside = np.stack([tmap.x0 + (cols[::500] + 0.5) * MAP_RES, tmap.y1 - (rows[::500] + 0.5) * MAP_RES], 1)
    assert (tmap.class_at(inside) == ROAD).all()
    # a map that is road everywhere: any index that wraps or clips into it would read road
    h, w = 10, 20
    road = TownMap(np.full((h, w), ROAD, np.uint8), x0=0.0, y1=0.0)
    x_mid, y_mid = w * MAP_RES / 2, -h * MAP_RES / 2
    outside = np.array([[-0.01, y_mid], [w * MAP_RES + 0.01, y_mid], [x_mid, 0.01], [x_mid, -h * MAP_RES - 0.01],
                        [-1e4, y_mid], [x_mid, -1e4], [1e4, 1e4]])
    assert (road.class_at(outside) == OFFROAD).all()
    assert (road.class_at(np.array([[0.01, -0.01], [w * MAP_RES - 0.01, -h * MAP_RES + 0.01]])) == ROAD).all()
    # one box and a batch of boxes give the same corners
    centres, heading = np.array([[3.0, -2.0], [10.5, 7.25]]), np.array([0.3, -2.9])
    batch = box_corners(centres, heading, np.full(2, 4.5), np.full(2, 1.8))
    for i in range(2):
        assert np.array_equal(box_corners(centres[i], float(heading[i]), 4.5, 1.8), batch[i])
