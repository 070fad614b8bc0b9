"""The rule-based expert drives routes, recovers from bad states and labels any state sensibly."""

from __future__ import annotations

import dataclasses
import subprocess

import libsumo
import numpy as np
import pytest
import sumolib

from experts.rule_based import ExpertConfig, RuleBasedExpert
from urbandrive.benchmark.protocol import town_routes
from urbandrive.env.route import RIGHT
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.rollouts.episode import run_episode
from urbandrive.sim.town import load_town


@pytest.mark.slow
@pytest.mark.parametrize("town", ["town01", "town02", "town03"])
def test_expert_completes_routes_in_every_shipped_town(make_env, town):
    env = make_env(town=town, density="regular")
    routes = town_routes(load_town(town))
    infos = [run_episode(env, ExpertDriver(), seed=1, options={"route": routes[i]}) for i in range(3)]
    assert sum(i["success"] for i in infos) >= 2, infos
    assert all(i["red_light"] == 0 for i in infos)


def test_a_right_turn_tighter_than_the_car_swings_wide_and_keeps_the_corners_off_the_kerb(make_env):
    """town03's ring meets its radial roads at 67.5 degrees: SUMO's lane through the right turn there
    bends at a 3.5 m radius, inside which the car's rear corner, running inside the centre's path,
    mounts the kerb. The expert swings wide instead, entering on a 5 m arc: no sidewalk incursion."""
    env = make_env(town="town03", density="empty")
    route = town_routes(load_town("town03"))[1]
    turn = route.junctions[0]
    assert turn.command == RIGHT
    incursions = {}
    for shift in (0.0, ExpertConfig.max_shift):  # the lane as SUMO drew it, then the wide turn
        expert = ExpertDriver(config=ExpertConfig(max_shift=shift))
        obs, info = env.reset(seed=0, options={"route": route})
        inside = 0.0  # [m] how far right of the lane's centre the car's centre came in the junction
        while env.s < turn.s_exit + 15.0:
            obs, _, term, _trunc, info = env.step(expert.act(obs, env.world_view()).action)
            assert not term, info
            if turn.s_enter <= env.s <= turn.s_exit:
                inside = min(inside, info["lateral_offset"])
        incursions[shift] = (info["sidewalk"], inside)
    assert incursions[0.0][0] >= 1 and incursions[ExpertConfig.max_shift][0] == 0, incursions
    assert incursions[ExpertConfig.max_shift][1] > incursions[0.0][1] + 0.3, incursions  # it kept wide


def test_the_shipped_lattices_have_no_turn_the_expert_widens():
    """town01 / town02's tightest junction lanes bend at 5 m: the expert drives them as SUMO drew them,
    so their expert data are what they were before wide turns existed."""
    expert = RuleBasedExpert()
    for town in ("town01", "town02"):
        assert all(not expert._shift(r).any() for r in town_routes(load_town(town)))
    assert any(expert._shift(r).any() for r in town_routes(load_town("town03")))


def _priority_t_junction(folder) -> str:
    """A T-junction without a signal: a main road W-E (priority 3) and a minor road from the south (1)."""
    (folder / "t.nod.xml").write_text('<nodes><node id="J" x="0" y="0"/><node id="W" x="-150" y="0"/>'
                                        '<node id="E" x="150" y="0"/><node id="S" x="0" y="-100"/></nodes>')
    roads = (("W", "J", 3), ("J", "W", 3), ("J", "E", 3), ("E", "J", 3), ("S", "J", 1), ("J", "S", 1))
    (folder / "t.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{u}{v}" from="{u}" to="{v}" numLanes="1" speed="11.11" priority="{p}"/>' for u, v, p in roads)
        + "</edges>")
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(folder / "t.nod.xml"),
                    "-e", str(folder / "t.edg.xml"), "--no-turnarounds", "true", "--sidewalks.guess", "true",
                    "--crossings.guess", "true", "--default-junction-type", "priority",
                    "-o", str(folder / "t.net.xml")], check=True, capture_output=True)
    return str(folder / "t.net.xml")


def test_at_an_unsignalised_junction_the_expert_yields_to_the_main_road_and_then_goes(make_env, tmp_path):
    """A priority junction, no signal: the ego comes up the minor road and turns left onto the main
    road, a car on the main road arrives at the same time. SUMO reports it as the ego's foe; the expert
    waits at the line until it has passed, then turns. Without that car it drives straight through."""
    env = make_env(town=_priority_t_junction(tmp_path), density="empty", warmup_s=0.0)
    expert = RuleBasedExpert()
    crossed = {}
    for main_road_car in (False, True):
        env.reset(seed=0, options={"route": {"edges": ["SJ", "JW"], "start_pos": 50.0, "goal_pos": 60.0}})
        line = env.route.junctions[0].s_enter
        junction_x = libsumo.junction.getPosition("J")[0]
        if main_road_car:  # 120 m from the junction at 11 m/s: there when the ego is
            libsumo.route.add("main", ["EJ", "JW"])
            libsumo.vehicle.add("npc", "main", departPos="30", departSpeed="max")
        waited = False
        for _ in range(400):
            view = env.world_view()
            _, _, term, trunc, info = env.step(expert.act(view))
            waited |= view.must_yield and env.car.speed < 0.1
            if env.s > line and main_road_car not in crossed:
                crossed[main_road_car] = env.t
                if main_road_car:  # the car on the main road is already through
                    assert libsumo.vehicle.getPosition("npc")[0] < junction_x - 5.0
            if term or trunc:
                break
        assert info["success"], info
        assert waited == main_road_car
    assert crossed[True] > crossed[False] + 2.0


def test_at_an_unsignalised_junction_the_expert_gives_up_waiting_after_impatience(make_env, tmp_path):
    """A stream of cars on the main road, one every 4 s, keeps SUMO's yield flag raised for the ego on
    the minor road. The expert waits at the line for ``impatience`` (the env counts ``yield_wait`` while
    it stands there), then turns on its own look at the path and arrives without a collision; an expert
    without impatience still stands at the line a minute later."""
    env = make_env(town=_priority_t_junction(tmp_path), density="empty", warmup_s=0.0)
    for patience in (ExpertConfig.impatience, np.inf):
        expert = RuleBasedExpert(ExpertConfig(impatience=patience))
        env.reset(seed=0, options={"route": {"edges": ["SJ", "JW"], "start_pos": 50.0, "goal_pos": 60.0}})
        line = env.route.junctions[0].s_enter
        libsumo.route.add("main", ["EJ", "JW"])
        for i in range(25):
            libsumo.vehicle.add(f"npc{i}", "main", depart=str(4.0 * i), departPos="0", departSpeed="max")
        waited, crossed_at = 0.0, None
        for _ in range(700):  # 70 s
            view = env.world_view()
            waited = max(waited, view.yield_wait)
            _, _, term, trunc, info = env.step(expert.act(view))
            if crossed_at is None and env.s > line:
                crossed_at = env.t
            if term or trunc:
                break
        if patience == np.inf:
            assert crossed_at is None and env.car.speed < 0.1 and waited > 55.0, (crossed_at, waited)
        else:
            assert info["success"] and not env.failure, info
            assert ExpertConfig.impatience <= waited < ExpertConfig.impatience + 1.0
            assert crossed_at > ExpertConfig.impatience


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
