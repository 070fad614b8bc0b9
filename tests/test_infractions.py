"""Scripted infractions on real SUMO, each detected as the right type."""

from __future__ import annotations

import libsumo
import numpy as np

from urbandrive.benchmark.protocol import town_routes
from urbandrive.sim.town import load_town
from urbandrive.sim.traffic import Density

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


def test_driving_onto_the_sidewalk_is_an_other_collision(make_env):
    env = make_env(density="empty")
    env.reset(seed=0, options={"route": ROUTE})
    info, ended = drive(env, lambda e: [0.4, 0.5, 0.0])
    assert ended and info["failure"] == "collision_other"
    assert info["collision_vehicle"] == 0 and info["collision_pedestrian"] == 0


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
