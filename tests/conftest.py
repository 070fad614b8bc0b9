"""Shared fixtures: real SUMO envs at small scale, always closed (libsumo allows one per process)."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")


@pytest.fixture
def make_env():
    """Factory for UrbanDriveEnv instances that are closed after the test."""
    from urbandrive.env.driving_env import UrbanDriveEnv

    made = []

    def factory(**overrides):
        for env in made:
            env.close()
        env = UrbanDriveEnv(**overrides)
        made.append(env)
        return env

    yield factory
    for env in made:
        env.close()


@pytest.fixture
def expert():
    from experts import RuleBasedExpert

    return RuleBasedExpert()
