"""Camera settings for tests, built from the config (``EnvConfig``'s defaults), never copied."""

from __future__ import annotations

from urbandrive.env.config import EnvConfig
from urbandrive.policy.checkpoint import CAMERA_KEYS


def camera(*keys: str) -> dict:
    """EnvConfig's default settings of the camera ``keys`` (all of CAMERA_KEYS where none are named)."""
    defaults = EnvConfig()
    return {k: getattr(defaults, k) for k in keys or CAMERA_KEYS}


# a camera recorded before the later keys existed (supersample, trail, walker_size, bar_depth):
# readers fill those with CAMERA_DEFAULTS
OLD = camera("image_size", "view_ahead", "view_behind")
