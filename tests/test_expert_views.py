"""The expert's rules, table-driven, on crafted world views of a straight road (no SUMO): who it brakes
for, who it ignores, and which way it steers back to its line."""

from __future__ import annotations

import numpy as np
import pytest

from experts import RuleBasedExpert
from urbandrive.env.camera import MAP_RES, ROAD, TownMap
from urbandrive.env.route import LaneChange, Route
from urbandrive.env.world import Signal, WorldView

LANE = 1.75  # [m] the route's centre-line lies this far right of the road's axis (y = 0)


CHANGE = LaneChange(s_begin=55.0, s_end=80.0, lateral=3.2, lane_from="e_1", lane_to="e_2")


def straight_view(*, speed: float = 7.0, lateral: float = 0.0, signal: Signal | None = None,
                  vehicles: list[tuple] = (), pedestrians: list[tuple] = (), change: bool = False,
                  heading: float = 0.0) -> WorldView:
    """The ego at x = 50 m on a 300 m straight road along +x (right-hand traffic: its lane is y = -LANE),
    ``lateral`` [m] left of its line, with the given agents (VEHICLE_COLUMNS / PEDESTRIAN_COLUMNS);
    with ``change`` the route moves one lane (3.2 m) to the left over x = 55-80 m (``CHANGE``);
    ``heading`` [rad] turns the car away from its line."""
    x = np.arange(0.0, 300.5, 0.5)
    u = np.clip((x - CHANGE.s_begin) / (CHANGE.s_end - CHANGE.s_begin), 0.0, 1.0) if change else 0.0 * x
    points = np.stack([x, -LANE + CHANGE.lateral * u * u * (3.0 - 2.0 * u)], axis=1)
    route = Route(edges=("e",), points=points, s=x.copy(), junctions=(), start_s=5.0, goal_s=295.0,
                  bend=np.zeros_like(x), lane_changes=(CHANGE,) if change else ())
    road = np.full((int(20 / MAP_RES), int(300 / MAP_RES)), ROAD, np.uint8)  # 20 m wide, all road
    return WorldView(ego_position=np.array([50.0, -LANE + lateral]), ego_heading=heading, ego_speed=speed,
                     ego_length=4.5, ego_width=1.8, max_steer=0.8, friction=1.0, route=route, route_s=50.0,
                     lateral_offset=lateral, lane="e_1", lane_index=0, vehicles=np.array(vehicles, float).reshape(-1, 6),
                     pedestrians=np.array(pedestrians, float).reshape(-1, 4), signal=signal, must_yield=False,
                     yield_wait=0.0,
                     dt=0.1, town_map=TownMap(road, x0=0.0, y1=10.0))


# (case, view, expected: "go" = throttle and no brake, "brake" = brake and no throttle)
CASES = [
    ("clear road from standstill", dict(speed=0.0), "go"),
    ("clear road at cruise", dict(speed=5.0), "go"),
    ("red light 8 m ahead", dict(signal=Signal("r", 8.0)), "brake"),
    ("yellow light 8 m ahead", dict(signal=Signal("y", 8.0)), "brake"),
    ("green light 8 m ahead", dict(signal=Signal("g", 8.0)), "go"),
    ("red light far ahead, standing", dict(speed=0.0, signal=Signal("r", 60.0)), "go"),
    ("a stopped car 10 m ahead in its lane", dict(vehicles=[(60.0, -LANE, 0.0, 0.0, 4.5, 1.8)]), "brake"),
    ("an oncoming car in the other lane", dict(vehicles=[(60.0, LANE, np.pi, 7.0, 4.5, 1.8)]), "go"),
    ("a car 10 m behind", dict(vehicles=[(40.0, -LANE, 0.0, 0.0, 4.5, 1.8)]), "go"),
    ("a car closing in from 6 m behind in its lane", dict(speed=5.0, vehicles=[(44.0, -LANE, 0.0, 7.0, 4.5, 1.8)]),
     "go"),
    ("a car crossing its path from the right", dict(vehicles=[(62.0, -12.0, np.pi / 2, 7.0, 4.5, 1.8)]), "brake"),
    ("a walker standing in its lane 8 m ahead", dict(pedestrians=[(58.0, -LANE, 0.0, 0.0)]), "brake"),
    ("a walker crossing into its lane 7 m ahead", dict(pedestrians=[(57.0, 1.0, 0.0, -1.4)]), "brake"),
    ("a walker on the far side walking along", dict(pedestrians=[(58.0, 8.0, 1.4, 0.0)]), "go"),
]


@pytest.mark.parametrize("case, view, expected", CASES, ids=[c[0] for c in CASES])
def test_the_expert_brakes_for_what_is_in_its_way_and_only_for_that(case, view, expected):
    steer, throttle, brake = RuleBasedExpert().act(straight_view(**view))
    if expected == "go":
        assert throttle > 0.0 and brake == 0.0, (case, throttle, brake)
    else:
        assert brake > 0.0 and throttle == 0.0, (case, throttle, brake)
    assert -1.0 <= steer <= 1.0


TARGET = -LANE + CHANGE.lateral  # [m] y of the target lane's centre
LANE_CHANGE_CASES = [
    ("target lane clear", [], "go"),
    ("a car closing in from 10 m behind in the target lane", [(40.0, TARGET, 0.0, 8.0, 4.5, 1.8)], "brake"),
    ("a car beside it in the target lane", [(50.0, TARGET, 0.0, 7.0, 4.5, 1.8)], "brake"),
    ("a car 40 m behind in the target lane", [(10.0, TARGET, 0.0, 7.0, 4.5, 1.8)], "go"),
    ("a car standing 6 m behind in its own lane", [(44.0, -LANE, 0.0, 0.0, 4.5, 1.8)], "go"),
    ("an oncoming car beside it", [(50.0, LANE, np.pi, 7.0, 4.5, 1.8)], "go"),
]


@pytest.mark.parametrize("case, vehicles, expected", LANE_CHANGE_CASES, ids=[c[0] for c in LANE_CHANGE_CASES])
def test_before_a_lane_change_it_waits_for_a_gap_in_the_target_lane(case, vehicles, expected):
    """5 m before the route moves to the left lane, at 7 m/s: a vehicle there beside the car or
    closing in from behind makes it brake to wait at the change's start; anything else does not."""
    _, throttle, brake = RuleBasedExpert().act(straight_view(vehicles=vehicles, change=True))
    assert (throttle > 0.0 and brake == 0.0) if expected == "go" else (brake > 0.0 and throttle == 0.0), case


@pytest.mark.parametrize("lateral, sign", [(0.6, 1.0), (-0.6, -1.0)])
def test_off_its_line_it_steers_back(lateral, sign):
    """Left of the line (lateral > 0) it steers right (steer > 0 is right), and the other way round."""
    steer, *_ = RuleBasedExpert().act(straight_view(lateral=lateral))
    assert np.sign(steer) == sign and abs(steer) > 0.02
    centred, *_ = RuleBasedExpert().act(straight_view())
    assert abs(centred) < 1e-6


def test_it_is_stateless_the_same_view_gives_the_same_action():
    expert = RuleBasedExpert()
    view = straight_view(vehicles=[(62.0, -LANE, 0.0, 2.0, 4.5, 1.8)])
    first = expert.act(view)
    expert.act(straight_view(speed=0.0))
    assert np.array_equal(first, expert.act(view))


def test_the_world_view_puts_points_in_the_ego_frame_ahead_and_left():
    view = straight_view(heading=np.pi / 2)  # the car at (50, -LANE) facing +y
    ahead, left = view.ego_frame(np.array([[50.0, 3.0 - LANE], [48.0, -LANE], [51.0, -1.0 - LANE]]))
    np.testing.assert_allclose(ahead, [3.0, 0.0, -1.0], atol=1e-12)
    np.testing.assert_allclose(left, [0.0, 2.0, -1.0], atol=1e-12)
