"""Roads with two lanes per direction (netgenerate's grid): the route's lane for each turn, the lane
change to it, the camera's dashed dividers, and the expert in the left lane before a left turn."""

from __future__ import annotations

import libsumo
import numpy as np
import pytest

from experts import RuleBasedExpert
from urbandrive.benchmark.protocol import make_routes
from urbandrive.env.camera import MARKING, offset_polyline, town_map
from urbandrive.env.route import CHANGE_CLEAR, COMMAND_AHEAD, FOLLOW, LEFT
from urbandrive.sim.generate import TownSpec, generate_town
from urbandrive.sim.town import load_town


@pytest.fixture(scope="module")
def two_lane_grid(tmp_path_factory) -> str:
    return str(generate_town(TownSpec("grid", "traffic_light", lanes=2), tmp_path_factory.mktemp("towns")))


def _left_turn_after_a_change(town):
    """The first benchmark route whose lane change prepares a left turn, with that change and turn."""
    for route in make_routes(town):
        for change in route.lane_changes:
            turn = next(j for j in route.junctions if j.s_enter > change.s_end)
            if turn.command == LEFT:
                return route, change, turn
    raise AssertionError("no route of the two-lane grid changes lanes for a left turn")


def test_a_route_changes_to_the_lane_its_turn_is_made_from_and_announces_the_turn_there(two_lane_grid):
    town = load_town(two_lane_grid)
    route, change, turn = _left_turn_after_a_change(town)
    net = town.net
    # netgenerate's two-lane roads: left turns from the left lane only, right turns from the right
    assert net.getLane(turn.lane).getIndex() == 2 and route.lane_at(turn.s_enter - 1.0) == (turn.lane, 1)
    assert change.lane_to == turn.lane and net.getLane(change.lane_from).getIndex() == 1
    assert change.lane_from.rsplit("_", 1)[0] == change.lane_to.rsplit("_", 1)[0]  # on one edge
    assert change.lateral == pytest.approx(3.2, abs=0.05)  # one lane width to the left
    assert turn.s_enter - change.s_end >= CHANGE_CLEAR - 1e-6
    # the centre-line runs on the first lane before the change and on the target lane after it
    h = route.heading_at(change.s_begin - 2.0)
    left = np.array([-np.sin(h), np.cos(h)])
    before, after = route.point_at(change.s_begin - 2.0), route.point_at(change.s_end + 0.5)
    assert abs(float(left @ (after - before))) == pytest.approx(3.2, abs=0.1)
    # the turn is announced from where the change begins, not only COMMAND_AHEAD before the line
    assert change.s_begin < turn.s_enter - COMMAND_AHEAD
    assert route.command_at(change.s_begin + 0.1) == LEFT and route.command_at(change.s_begin - 0.5) == FOLLOW
    # a one-lane town's routes never change lanes and run on lane index 0
    one = load_town("town01")
    routes = make_routes(one, n=5)
    assert all(not r.lane_changes and {i for _, _, i in r.lane_spans} == {0} for r in routes)


def test_the_camera_draws_dashed_dividers_between_lanes_of_one_direction(two_lane_grid):
    town = load_town(two_lane_grid)
    tmap = town_map(town)
    lane = next(ln for ln in town.lanes if ln.divider)
    line = offset_polyline(lane.shape, lane.width / 2)
    t = np.linspace(0.0, 1.0, 400)[:, None]
    on = tmap.class_at(line[0] + (line[-1] - line[0]) * t) == MARKING
    assert 0.3 < on.mean() < 0.9  # paint and gaps: dashed
    assert np.count_nonzero(np.diff(on.astype(int)) == 1) >= 5  # several separate dashes
    assert not any(ln.divider for ln in load_town("town01").lanes)  # one lane per direction: none


def test_on_a_two_lane_road_the_expert_is_in_the_left_lane_before_a_left_turn(two_lane_grid, make_env):
    town = load_town(two_lane_grid)
    route, change, turn = _left_turn_after_a_change(town)
    env = make_env(town=two_lane_grid, density="regular")
    expert = RuleBasedExpert()
    env.reset(seed=0, options={"route": route})
    at_line = None
    for _ in range(4000):
        view = env.world_view()
        if at_line is None and turn.s_enter - 5.0 < env.s < turn.s_enter - 3.0:  # front bumper before the line
            at_line = (libsumo.vehicle.getLaneID("ego"), view.lane, view.lane_index, view.lateral_offset)
        _, _, term, trunc, info = env.step(expert.act(view))
        if term or trunc:
            break
    assert info["success"], info
    assert at_line is not None and at_line[:3] == (turn.lane, turn.lane, 1), at_line
    assert abs(at_line[3]) < 0.5, at_line  # on the left lane's centre, not straddling the divider
