"""The drivable world as a gymnasium environment (see ``driving_env``)."""

from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv

ENV_IDS = {"UrbanDrive-Town01-v0": "town01", "UrbanDrive-Town02-v0": "town02"}


def register_envs() -> None:
    """Register the shipped towns with gymnasium (also run by gymnasium's plugin entry point)."""
    import gymnasium as gym

    for env_id, town in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(env_id, entry_point="urbandrive.env.driving_env:UrbanDriveEnv", kwargs={"town": town})


__all__ = ["ENV_IDS", "EnvConfig", "UrbanDriveEnv", "register_envs"]
