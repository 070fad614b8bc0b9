"""The rule-based expert drives routes, recovers from bad states and labels any state sensibly."""

from __future__ import annotations

import dataclasses

import libsumo
import numpy as np
import pytest

from urbandrive.benchmark.protocol import town_routes
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.rollouts.episode import run_episode
from urbandrive.sim.town import load_town


@pytest.mark.parametrize("town", ["town01", "town02"])
def test_expert_completes_routes_in_both_towns(make_env, town):
    env = make_env(town=town, density="regular")
    routes = town_routes(load_town(town))
    infos = [run_episode(env, ExpertDriver(), seed=1, options={"route": routes[i]}) for i in range(3)]
    assert sum(i["success"] for i in infos) >= 2, infos
    assert all(i["red_light"] == 0 for i in infos)


@pytest.mark.parametrize("offset", [(1.5, 0.3, 3.0), (1.0, -0.4, 0.0)])  # [m, rad, m/s]
def test_expert_recovers_from_a_perturbed_start(make_env, offset):
    env = make_env(density="empty")
    route = {"edges": town_routes(load_town("town01"))[0].edges, "start_pos": 25.0}  # mid-block
    obs, info = env.reset(seed=0, options={"route": route, "start_offset": offset})
    assert abs(info["lateral_offset"]) > 0.5
    expert = ExpertDriver()
    for _ in range(80):
        obs, _, term, _trunc, info = env.step(expert.act(obs, env.world_view()).action)
        assert not term, info
    assert abs(info["lateral_offset"]) < 0.3  # back on the centre-line within 8 s


def test_expert_stops_at_a_red_light(make_env, expert):
    env = make_env(density="empty")
    route = town_routes(load_town("town01"))[0]
    env.reset(seed=0, options={"route": route})
    for tls in load_town("town01").tls_ids:
        libsumo.trafficlight.setRedYellowGreenState(tls, "r" * len(libsumo.trafficlight.getRedYellowGreenState(tls)))
    for _ in range(400):
        _, _, term, _trunc, info = env.step(expert.act(env.world_view()))
        assert not term
    view = env.world_view()
    assert view.ego_speed < 0.1 and info["red_light"] == 0
    assert 0.0 < view.signal.distance - view.ego_length / 2 < 3.0  # waiting just before the line


def test_expert_labels_states_a_learner_drifts_into(make_env, expert):
    env = make_env(density="dense")
    env.reset(seed=4)
    view = env.world_view()
    for heading, speed, lateral in [(np.pi, 3.0, 0.0), (0.8, 14.0, 1.5), (-0.5, 0.0, -2.0)]:
        odd = dataclasses.replace(view, ego_heading=view.ego_heading + heading, ego_speed=speed,
                                  lateral_offset=lateral)
        a = expert.act(odd)
        assert a.shape == (3,) and np.all(np.isfinite(a))
        assert -1 <= a[0] <= 1 and 0 <= a[1] <= 1 and 0 <= a[2] <= 1
        if speed > 10.0:
            assert a[2] > 0.0 and a[1] == 0.0  # far too fast: brake
    turned = dataclasses.replace(view, ego_heading=view.ego_heading + 0.6)  # pointing left of the route
    assert expert.act(turned)[0] > 0.3  # steers back right (steer > 0 is right)
