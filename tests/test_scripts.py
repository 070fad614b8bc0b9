"""The probe scripts behind docs/policy.md's figures (scripts/): their attribution on crafted views."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
from test_expert_views import LANE, straight_view

from experts import RuleBasedExpert
from urbandrive.env.driving_env import EnvConfig
from urbandrive.env.world import Signal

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
