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
    obs, _ = env.reset(seed=0, options={"route": ROUTE})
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
