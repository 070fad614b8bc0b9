"""The drivable world as a gymnasium environment: ``config.EnvConfig`` defines an env,
``driving_env.UrbanDriveEnv`` runs it (the ids are registered by ``import urbandrive``). Importing
this package loads no simulator."""
