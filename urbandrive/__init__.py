"""urbandrive: data aggregation for vision-based urban driving on SUMO.

Importing the package registers its gymnasium environments (as ``import highway_env`` does), so
``gym.make("UrbanDrive-Town01-v0")`` works after ``import urbandrive``. The entry point is a string:
the simulator is loaded only when an environment is made.
"""

ENV_IDS = {"UrbanDrive-Town01-v0": "town01", "UrbanDrive-Town02-v0": "town02", "UrbanDrive-Town03-v0": "town03"}


def register_envs() -> None:
    """Register every shipped town with gymnasium (idempotent; run on import)."""
    import gymnasium as gym

    for env_id, town in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(env_id, entry_point="urbandrive.env.driving_env:UrbanDriveEnv", kwargs={"town": town})


register_envs()
