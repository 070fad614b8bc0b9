"""The benchmark protocol: the conditions' weathers, NoCrash's episode count, the validation routes."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import (
    CONDITIONS,
    ROUTE_SETS,
    episodes,
    make_routes,
    route_set_routes,
    routes_file,
    town_routes,
)
from urbandrive.env.weather import weather_names
from urbandrive.errors import UrbanDriveError
from urbandrive.sim.town import load_town, shipped_towns


def _route_key(route) -> tuple:
    return tuple(route.edges)


def test_new_weather_conditions_draw_only_the_ten_new_weathers_and_hard_ones_their_own():
    specs = episodes(list(CONDITIONS), routes=25, repetitions=2)
    drawn = {c: {s.weather for s in specs if s.condition == c} for c in CONDITIONS}
    assert drawn["train"] == drawn["nt"] == set(weather_names("train"))
    assert drawn["nw"] == drawn["ntw"] == set(weather_names("new")) and len(drawn["nw"]) == 10
    assert drawn["hw"] == drawn["htw"] == {"night", "snow", "fog_morning"}
    assert {s.town for s in specs if s.condition in ("hw", "htw")} == {"town01", "town02"}
    assert {s.town for s in episodes(["htw"], routes=1, new_town="town03")} == {"town03"}


def test_nocrash_two_weather_suite_is_one_setting_away():
    specs = episodes(["nw", "train"], routes=25, weathers={"nw": ["wet_sunset", "soft_rain_sunset"]})
    assert {s.weather for s in specs if s.condition == "nw"} == {"wet_sunset", "soft_rain_sunset"}
    assert {s.weather for s in specs if s.condition == "train"} == set(weather_names("train"))
    with pytest.raises(UrbanDriveError, match=r"weathers of nw: unknown weather\(s\) 'sunny'"):
        episodes(["nw"], weathers={"nw": ["sunny"]})
    with pytest.raises(UrbanDriveError, match="clear_noon not of the 'new' split"):
        episodes(["nw"], weathers={"nw": ["clear_noon"]})  # NW never drives a training weather


def test_weathers_per_route_counts_episodes_as_nocrash_and_keeps_the_one_weather_seeds():
    one = episodes(["train", "nw"], routes=25, repetitions=3, seed=4)
    # the seeds and weathers one weather per route had before the option existed
    for s in one:
        want = np.random.SeedSequence([4, list(CONDITIONS).index(s.condition), s.route, s.repetition])
        assert s.seed == int(want.generate_state(1)[0])
        names = weather_names(CONDITIONS[s.condition][1])
        assert s.weather == names[(s.route + s.repetition) % len(names)]
    every = episodes(["train", "nw"], routes=25, repetitions=3, seed=4, per_route="all")
    assert sum(s.condition == "train" for s in every) == 25 * 4 * 3  # NoCrash: 100 Train episodes a run
    assert sum(s.condition == "nw" for s in every) == 25 * 10 * 3
    for cond, n in (("train", 4), ("nw", 10)):  # each route in every weather of each run, each episode its seed
        for rep in range(3):
            for route in range(25):
                drives = [s for s in every if (s.condition, s.route, s.repetition) == (cond, route, rep)]
                assert len({s.weather for s in drives}) == n
    assert len({s.seed for s in every}) == len(every)
    assert {(s.condition, s.route, s.repetition, s.weather, s.seed) for s in one} <= {
        (s.condition, s.route, s.repetition, s.weather, s.seed) for s in every}
    two = episodes(["nw"], routes=5, per_route=2)
    assert len(two) == 10 and all(len({s.weather for s in two if s.route == r}) == 2 for r in range(5))
    assert len(episodes(["nw"], routes=5, per_route=0)) == 50


@pytest.mark.parametrize("town_name", shipped_towns())
def test_validation_routes_are_shipped_seeded_and_disjoint_from_the_benchmark(town_name):
    town = load_town(town_name)
    bench, val = town_routes(town), town_routes(town, "validation")
    assert routes_file(town_name, "validation").is_file() and len(val) == len(bench) == 25
    assert not {_route_key(r) for r in bench} & {_route_key(r) for r in val}
    assert len({_route_key(r) for r in val}) == len(val)
    assert not {(r.edges[0], r.start_s, r.edges[-1], r.goal_s) for r in bench} & {
        (r.edges[0], r.start_s, r.edges[-1], r.goal_s) for r in val}
    assert [_route_key(r) for r in val] == [_route_key(r) for r in route_set_routes(town, "validation")]
    # the benchmark routes are the ones drawn with seed 0, as before validation routes existed
    assert [_route_key(r) for r in bench] == [_route_key(r) for r in make_routes(town)]


def test_validation_episodes_have_their_own_seeds():
    bench = episodes(["train"], routes=25)
    val = episodes(["train"], routes=25, route_set="validation")
    assert {s.route_set for s in val} == {"validation"} and set(ROUTE_SETS) == {"benchmark", "validation"}
    assert not {s.seed for s in bench} & {s.seed for s in val}


@pytest.mark.slow
def test_evaluate_drives_validation_routes_and_every_weather_of_a_route(tmp_path):
    specs = episodes(["nw"], routes=1, per_route=2, route_set="validation",
                     weathers={"nw": ["wet_sunset", "soft_rain_sunset"]})
    evaluate("expert", specs, density="empty", out=tmp_path / "ev", timeout_cap=3.0, progress=False)
    rows = pd.read_parquet(tmp_path / "ev" / "episodes.parquet")
    assert list(rows["weather"]) == ["wet_sunset", "soft_rain_sunset"] and set(rows["route_set"]) == {"validation"}
    val = town_routes(load_town("town01"), "validation")[0]
    assert rows["route_length"].iloc[0] == pytest.approx(val.length, abs=1.0)
