"""The probe scripts behind docs/policy.md's figures (scripts/): their attribution on crafted views."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
from test_expert_views import LANE, straight_view

import numpy as np
import pandas as pd

from experts import RuleBasedExpert
from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.env.driving_env import EnvConfig
from urbandrive.env.world import Signal
from urbandrive.sim.town import load_town

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def script(name: str):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("view, cause", [
    (dict(speed=5.0, pedestrians=[(56.5, -LANE, 0.0, 0.0)]), ["pedestrian in view"]),
    (dict(speed=5.0, vehicles=[(57.0, -LANE, 0.0, 0.0, 4.5, 1.8)]), ["vehicle in view"]),
    (dict(speed=5.0, signal=Signal("r", 3.0)), ["signal r"]),
])
def test_brake_causes_names_what_made_the_expert_brake_hard(view, cause):
    causes = script("brake_causes").causes
    crafted = straight_view(**view)
    assert RuleBasedExpert().act(crafted)[2] > 0.5  # the case is one of hard braking
    assert causes(RuleBasedExpert(), crafted, EnvConfig()) == cause


def test_standing_decisions_groups_frames_by_what_the_expert_did_and_where_the_view_was_moved():
    frames = pd.DataFrame({
        "view_lateral": [0.0, 0.0, 0.3, -0.2, 0.1, 0.4],
        "view_yaw": [0.0, 0.0, 0.05, 0.0, -0.1, 0.0],
        "view_ahead": [0.0, 0.0, -4.0, -3.0, 5.0, 1.0],
        "expert_throttle": [0.0, 1.0, 0.9, 0.0, 0.0, 0.8],
        "expert_brake": [1.0, 0.0, 0.0, 1.0, 1.0, 0.0],
    })
    masks = {name: np.flatnonzero(m).tolist() for name, m in script("standing_decisions").groups(frames).items()}
    assert list(masks.values()) == [[0], [1], [2], [3], [4], [5]]


def test_green_light_stops_where_the_car_stands_at_a_light_turned_green(make_env):
    """The expert on benchmark route 0 (empty roads) stops for a red light and waits it out: the probe
    hands back the frame of the first green step it still stands in."""
    spec = episodes(["train"])[0]
    env = make_env(density="empty", weather=spec.weather)
    obs, _ = env.reset(seed=spec.seed, options={"route": town_routes(load_town(spec.town))[0]})
    expert = RuleBasedExpert()
    obs = script("green_light").stand_until_green(env, obs, lambda _: expert.act(env.world_view()))
    assert obs is not None
    view = env.world_view()
    assert view.ego_speed < 0.05 and view.signal.state == "g" and view.signal.distance < 6.0
    assert expert.act(view)[1] > 0.3  # and the expert sets off there
