"""The shipped scenario data (towns, weathers, routes, presets), read through importlib.resources."""
