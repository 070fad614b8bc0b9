"""Benchmark protocol: route lists per town and the Train / NW / NT / NTW conditions (NoCrash), plus
this project's hard-weather HW / HTW.

Each town has two route sets: ``benchmark`` (the test routes, seed 0) and ``validation`` (seed 1, no
route's edge sequence that of a benchmark route), for every choice made by hand or by a search
(drive-time rules, checkpoints, thresholds, learning curves), so no knob is tuned on the test routes.
Shipped towns have them in ``scenarios/routes/<town>.toml`` and ``<town>-validation.toml`` (made by
``urbandrive routes make`` and committed, so every run drives the same ones); a town given by path gets
its routes made on the fly with the same seeded procedure.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from urbandrive.env.route import Route, build_route, random_route
from urbandrive.env.weather import check_weathers, weather_names
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.paths import ROUTES
from urbandrive.sim.town import Town, load_town

ROUTES_PER_TOWN = 25  # NoCrash
ROUTE_SEED = 0
#: route set -> its seed; a validation route repeating a benchmark route's edges is drawn again
ROUTE_SETS = {"benchmark": ROUTE_SEED, "validation": 1}
MIN_ROUTE, MAX_ROUTE = 250.0, 700.0  # [m]
DRAWS_PER_ROUTE = 50  # random draws per wanted route before a town is called too small for disjoint routes

#: condition -> (town, weather split); the new town of nt / ntw / htw can be another (``new_town``).
#: hw / htw (the hard split: night, snow, fog) are this project's own, reported in their own rows.
CONDITIONS = {"train": ("town01", "train"), "nw": ("town01", "new"),
              "nt": ("town02", "train"), "ntw": ("town02", "new"),
              "hw": ("town01", "hard"), "htw": ("town02", "hard")}
NEW_TOWN_CONDITIONS = ("nt", "ntw", "htw")
NOCRASH_CONDITIONS = ("train", "nw", "nt", "ntw")  # the paper's four (evaluate's default)


@dataclass(frozen=True)
class EpisodeSpec:
    """One benchmark episode."""

    condition: str
    town: str
    weather: str
    route: int  # index into the town's route list (of ``route_set``)
    repetition: int
    seed: int
    route_set: str = "benchmark"  # one of ROUTE_SETS


def check_route_set(name: str) -> str:
    if name not in ROUTE_SETS:
        raise UrbanDriveError(f"unknown route set {name!r}; choose from {', '.join(ROUTE_SETS)}")
    return name


def condition_weathers(conditions, overrides: dict | None = None) -> dict[str, tuple[str, ...]]:
    """The weathers of each of ``conditions``: its split's, or ``overrides[condition]`` (a list of names,
    all of that condition's split, so NW stays new weathers; NoCrash's two-weather suite is
    ``{"nw": ["wet_sunset", "soft_rain_sunset"]}``)."""
    overrides = dict(overrides or {})
    unknown = [c for c in overrides if c not in CONDITIONS]
    if unknown:
        raise UrbanDriveError(f"weathers for unknown condition(s) {unknown}; choose from {', '.join(CONDITIONS)}")
    out = {}
    for cond in conditions:
        split = CONDITIONS[cond][1]
        if cond not in overrides:
            out[cond] = tuple(weather_names(split))
            continue
        names = check_weathers(overrides[cond], f"weathers of {cond}")
        other = [n for n in names if n not in weather_names(split)]
        if other:
            raise UrbanDriveError(f"weathers of {cond}: {', '.join(other)} not of the {split!r} split, which {cond} "
                                  f"drives; choose from {', '.join(weather_names(split))}")
        out[cond] = names
    return out


def parse_condition_weathers(text: str) -> dict[str, tuple[str, ...]]:
    """``nw:wet_sunset,soft_rain_sunset;ntw:wet_sunset`` (the ``--weathers`` / ``--set weathers=`` form)
    as {condition: names}; checked by ``condition_weathers``."""
    out = {}
    for part in (p.strip() for p in text.split(";") if p.strip()):
        cond, colon, names = part.partition(":")
        if not colon or not names.strip():
            raise UrbanDriveError(f"weathers {part!r}: write CONDITION:WEATHER,WEATHER[;CONDITION:...], e.g. "
                                  "nw:wet_sunset,soft_rain_sunset")
        out[cond.strip()] = tuple(n.strip() for n in names.split(",") if n.strip())
    return out


def weathers_per_route(value: int | str) -> int:
    """How many of its condition's weathers each route is driven in: a count >= 1, or 0 / "all" for
    every one (NoCrash: each route in every weather of the condition)."""
    if value == "all":
        return 0
    if isinstance(value, str) and value.isdigit():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise UrbanDriveError(f"weathers_per_route = {value!r}: give a count of weathers >= 1, or 0 / all for every weather "
                              "of the condition")
    return value


def weathers_driven(n: int, per_route: int) -> int:
    """Weathers a route is driven in per repetition: ``per_route`` of a condition's ``n`` (0: all n)."""
    return min(per_route or n, n)


def make_routes(town: Town, n: int = ROUTES_PER_TOWN, seed: int = ROUTE_SEED,
                exclude: list[Route] = ()) -> list[Route]:
    """``n`` seeded random routes of MIN_ROUTE..MAX_ROUTE with at least one junction. With ``exclude``,
    a route with the edge sequence of one of those or of an earlier one of these is drawn again (without
    it every draw is kept: the benchmark lists as they were first made)."""
    rng = np.random.default_rng(seed)
    seen, out = {tuple(r.edges) for r in exclude}, []
    for _ in range(DRAWS_PER_ROUTE * n):
        if len(out) == n:
            break
        route = random_route(town, rng, MIN_ROUTE, MAX_ROUTE)
        if tuple(route.edges) in seen and exclude:
            continue
        seen.add(tuple(route.edges))
        out.append(route)
    if len(out) < n:
        raise UrbanDriveError(f"town {town.name}: only {len(out)} of {n} routes found whose edges no other route "
                              f"has in {DRAWS_PER_ROUTE * n} draws; the town is too small for a disjoint route set")
    return out


def route_set_routes(town: Town, route_set: str) -> list[Route]:
    """The routes of ``route_set`` made afresh (what ``urbandrive routes make`` writes)."""
    check_route_set(route_set)
    if route_set == "benchmark":
        return make_routes(town)
    return make_routes(town, seed=ROUTE_SETS[route_set], exclude=make_routes(town))


def routes_file(town_name: str, route_set: str) -> Path:
    return ROUTES / (f"{town_name}.toml" if route_set == "benchmark" else f"{town_name}-{route_set}.toml")


def write_routes(town: Town, routes: list[Route], path: Path, route_set: str = "benchmark") -> None:
    """Save a route list as TOML (atomic)."""
    what = ("Benchmark routes" if route_set == "benchmark" else
            f"{route_set.capitalize()} routes (no edge sequence of a benchmark route)")
    lines = [(f"# {what} of {town.name}: made by `urbandrive routes make {town.name}` "
             f"(seed {ROUTE_SETS[route_set]}); start / goal positions [m] along the first / last edge.\n")]
    for r in routes:
        edges = ", ".join(f'"{e}"' for e in r.edges)
        goal_pos = r.goal_s - (r.s[-1] - town.net.getEdge(r.edges[-1]).getLength())
        lines.append(f"[[route]]\nedges = [{edges}]\nstart_pos = {r.start_s:.2f}\n"
                     f"goal_pos = {goal_pos:.2f}\nlength = {r.length:.1f}\n")
    atomic_write(path, lambda p: p.write_text("\n".join(lines)))


def town_routes(town: Town, route_set: str = "benchmark") -> list[Route]:
    """The routes of ``route_set`` in ``town``: the shipped list, else made on the fly."""
    path = routes_file(town.name, check_route_set(route_set))
    if town.net_file.parent.parent.name != "towns" or not path.is_file():
        return route_set_routes(town, route_set)
    spec = tomllib.loads(path.read_text())
    return [build_route(town, r["edges"], r["start_pos"], r["goal_pos"]) for r in spec["route"]]


def episodes(conditions: list[str], *, routes: int = ROUTES_PER_TOWN, repetitions: int = 1, seed: int = 0,
             town: str | None = None, new_town: str | None = None, weathers: dict | None = None,
             per_route: int | str = 1, route_set: str = "benchmark") -> list[EpisodeSpec]:
    """The episodes of ``conditions``: in repetition r, route i drives in ``per_route`` of the
    condition's n weathers (0 or "all": every one, NoCrash's count), weathers (i + r + j) mod n for
    j < k, seeded from (seed, condition, route, repetition) - with j and the route set added where
    either is not 0, so one weather per route on the benchmark routes keeps its seeds, and its
    episodes are among those of more weathers per route. ``weathers``
    overrides a condition's weather list (``condition_weathers``). ``new_town`` replaces town02 as the
    town of nt, ntw and htw (town03 or any network), ``town`` the town of every condition (then the
    conditions only choose the weathers); ``route_set``: ``benchmark`` or ``validation``."""
    if not conditions:
        raise UrbanDriveError(f"no condition given; choose one or more of {', '.join(CONDITIONS)} (comma list)")
    unknown = [c for c in conditions if c not in CONDITIONS]
    if unknown:
        raise UrbanDriveError(f"unknown condition(s) {unknown}; choose from {', '.join(CONDITIONS)}")
    if not 1 <= routes <= ROUTES_PER_TOWN:
        raise UrbanDriveError(f"--routes must be 1..{ROUTES_PER_TOWN}, got {routes}")
    if repetitions < 1:
        raise UrbanDriveError(f"--repetitions must be >= 1, got {repetitions}")
    set_index = list(ROUTE_SETS).index(check_route_set(route_set))
    per_route = weathers_per_route(per_route)
    lists = condition_weathers(conditions, weathers)
    out = []
    for cond in conditions:
        town_name = CONDITIONS[cond][0]
        if new_town and cond in NEW_TOWN_CONDITIONS:
            town_name = new_town
        town_name = town or town_name
        load_town(town_name)  # fail early on a bad town
        names = lists[cond]
        k = weathers_driven(len(names), per_route)
        for rep in range(repetitions):
            for i in range(routes):
                for j in range(k):
                    entropy = [seed, list(CONDITIONS).index(cond), i, rep] + ([j, set_index] if j or set_index else [])
                    ep_seed = int(np.random.SeedSequence(entropy).generate_state(1)[0])
                    out.append(EpisodeSpec(cond, town_name, names[(i + rep + j) % len(names)], i, rep, ep_seed,
                                           route_set))
    return out
