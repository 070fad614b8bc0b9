"""Benchmark protocol: route lists per town and the Train / NW / NT / NTW conditions (NoCrash).

Shipped towns have their routes in ``scenarios/routes/<town>.toml`` (made by ``urbandrive routes make``
and committed, so every run drives the same ones); a town given by path gets its routes made on the
fly with the same seeded procedure.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from urbandrive.env.route import Route, build_route, random_route
from urbandrive.env.weather import weather_names
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.paths import ROUTES
from urbandrive.sim.town import Town, load_town

ROUTES_PER_TOWN = 25  # NoCrash
ROUTE_SEED = 0
MIN_ROUTE, MAX_ROUTE = 250.0, 700.0  # [m]

#: condition -> (town, weather split); the new town of nt / ntw can be another (``new_town``)
CONDITIONS = {"train": ("town01", "train"), "nw": ("town01", "new"),
              "nt": ("town02", "train"), "ntw": ("town02", "new")}
NEW_TOWN_CONDITIONS = ("nt", "ntw")


@dataclass(frozen=True)
class EpisodeSpec:
    """One benchmark episode."""

    condition: str
    town: str
    weather: str
    route: int  # index into the town's route list
    repetition: int
    seed: int


def make_routes(town: Town, n: int = ROUTES_PER_TOWN, seed: int = ROUTE_SEED) -> list[Route]:
    """``n`` seeded random routes of MIN_ROUTE..MAX_ROUTE with at least one junction."""
    rng = np.random.default_rng(seed)
    return [random_route(town, rng, MIN_ROUTE, MAX_ROUTE) for _ in range(n)]


def write_routes(town: Town, routes: list[Route], path: Path) -> None:
    """Save a route list as TOML (atomic)."""
    lines = [(f"# Benchmark routes of {town.name}: made by `urbandrive routes make {town.name}` "
             f"(seed {ROUTE_SEED}); start / goal positions [m] along the first / last edge.\n")]
    for r in routes:
        edges = ", ".join(f'"{e}"' for e in r.edges)
        goal_pos = r.goal_s - (r.s[-1] - town.net.getEdge(r.edges[-1]).getLength())
        lines.append(f"[[route]]\nedges = [{edges}]\nstart_pos = {r.start_s:.2f}\n"
                     f"goal_pos = {goal_pos:.2f}\nlength = {r.length:.1f}\n")
    atomic_write(path, lambda p: p.write_text("\n".join(lines)))


def town_routes(town: Town) -> list[Route]:
    """The benchmark routes of ``town``: the shipped list, else made on the fly."""
    path = ROUTES / f"{town.name}.toml"
    if town.net_file.parent.parent.name != "towns" or not path.is_file():
        return make_routes(town)
    spec = tomllib.loads(path.read_text())
    return [build_route(town, r["edges"], r["start_pos"], r["goal_pos"]) for r in spec["route"]]


def episodes(conditions: list[str], *, routes: int = ROUTES_PER_TOWN, repetitions: int = 1, seed: int = 0,
             town: str | None = None, new_town: str | None = None) -> list[EpisodeSpec]:
    """The episodes of ``conditions``: route i of repetition r drives in weather (i + r) mod the
    condition's weathers, seeded from (seed, condition, route, repetition). ``new_town`` replaces
    town02 as the town of nt and ntw (town03 or any network), ``town`` the town of every condition
    (then the conditions only choose the weathers)."""
    if not conditions:
        raise UrbanDriveError(f"no condition given; choose one or more of {', '.join(CONDITIONS)} (comma list)")
    unknown = [c for c in conditions if c not in CONDITIONS]
    if unknown:
        raise UrbanDriveError(f"unknown condition(s) {unknown}; choose from {', '.join(CONDITIONS)}")
    if not 1 <= routes <= ROUTES_PER_TOWN:
        raise UrbanDriveError(f"--routes must be 1..{ROUTES_PER_TOWN}, got {routes}")
    if repetitions < 1:
        raise UrbanDriveError(f"--repetitions must be >= 1, got {repetitions}")
    out = []
    for cond in conditions:
        town_name, split = CONDITIONS[cond]
        if new_town and cond in NEW_TOWN_CONDITIONS:
            town_name = new_town
        town_name = town or town_name
        load_town(town_name)  # fail early on a bad town
        weathers = weather_names(split)
        for rep in range(repetitions):
            for i in range(routes):
                ep_seed = int(np.random.SeedSequence([seed, list(CONDITIONS).index(cond), i, rep]).generate_state(1)[0])
                out.append(EpisodeSpec(cond, town_name, weathers[(i + rep) % len(weathers)], i, rep, ep_seed))
    return out
