"""The one exception type urbandrive raises for bad input: its message names the thing and the fix."""


class UrbanDriveError(ValueError):
    """Bad input (config key, town, weather, network, dataset, action). The CLI prints it and exits 2."""
