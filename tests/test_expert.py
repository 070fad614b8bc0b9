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


@pytest.mark.slow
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


@pytest.mark.parametrize(("route_index", "seed"), [(0, 0), (2, 1)])
def test_a_red_light_at_the_next_junction_does_not_hold_the_car_at_this_one(make_env, expert, route_index,
                                                                          seed):
    """SUMO places the ego by its front bumper, so once the bumper is past a stop line SUMO reports the
    following junction's link. A red one there, with cross traffic coming, used to raise must_yield
    and keep the car at a green light. The car starts at a stop line whose light is green for it
    alone; the next junction is red for it and green for the cross traffic."""
    env = make_env(density="dense")
    route = [r for r in town_routes(load_town("town01"))
             if sum(bool(j.tls) for j in r.junctions[:2]) == 2][route_index]
    first, second = route.junctions[:2]
    env.reset(seed=seed, options={"route": {"edges": route.edges, "start_pos": first.s_enter - 2.1}})

    def hold(tls: str, link: int, ours: str, others: str) -> None:
        n = len(libsumo.trafficlight.getRedYellowGreenState(tls))
        libsumo.trafficlight.setRedYellowGreenState(tls, "".join(ours if i == link else others for i in range(n)))

    hold(first.tls, first.link, "G", "r")
    hold(second.tls, second.link, "r", "G")
    for _ in range(150):  # 15 s
        view = env.world_view()
        if view.route_s > first.s_exit:
            break
        if view.route_s < first.s_enter:  # not yet in the first junction: nothing to yield to there
            assert not view.must_yield
        _, _, term, _trunc, info = env.step(expert.act(view))
        assert not term, info
    assert env.world_view().route_s > first.s_exit, "the car did not get through a green light in 15 s"
