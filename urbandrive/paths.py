"""Where the shipped scenario data lives (towns, weathers, routes, presets)."""

from __future__ import annotations

from pathlib import Path

#: The repository's ``scenarios/`` folder (the package is installed editable, see README).
SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
TOWNS = SCENARIOS / "towns"
ROUTES = SCENARIOS / "routes"
