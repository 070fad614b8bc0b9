"""The drivable world as a gymnasium environment (see ``driving_env``; the ids are registered by
``import urbandrive``)."""

from urbandrive import ENV_IDS, register_envs
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv

__all__ = ["ENV_IDS", "EnvConfig", "UrbanDriveEnv", "register_envs"]
