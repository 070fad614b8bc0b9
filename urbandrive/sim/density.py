"""Traffic densities: how many NPCs a town holds (``scenarios/traffic.toml``). No simulator import,
so the configs that name a density check it without libsumo."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass

from urbandrive.errors import UrbanDriveError
from urbandrive.paths import SCENARIOS
from urbandrive.sim.town import Town, load_town

DENSITIES = ("empty", "regular", "dense")


@dataclass(frozen=True)
class Density:
    """How many NPCs a town holds at every moment of an episode."""

    vehicles: int
    pedestrians: int  # walkers on sidewalks and crossings plus jaywalkers


def density_for(town: Town, name: str) -> Density:
    """The preset ``name`` for ``town`` (``scenarios/traffic.toml``; other towns scale town01's)."""
    if name not in DENSITIES:
        raise UrbanDriveError(f"unknown density {name!r}; choose one of {', '.join(DENSITIES)}")
    table = tomllib.loads((SCENARIOS / "traffic.toml").read_text())
    if town.name in table:
        vehicles, walkers = table[town.name][name]
        return Density(vehicles, walkers)
    # a scaled copy of the training town's preset
    scale = town.road_length / load_town("town01").road_length
    vehicles, walkers = table["town01"][name]
    return Density(round(vehicles * scale), round(walkers * scale))
