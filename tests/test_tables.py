"""The report's numbers on crafted result tables, against hand-computed values."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import pytest

from urbandrive.env.weather import weather_names
from urbandrive.reports.report import _comparisons, _questions, decline, paper_built
from urbandrive.reports.tables import (
    cells,
    detectable_difference,
    final_iterations,
    fisher_p,
    fmt,
    holm,
    infraction_penalty,
    infractions,
    leaderboard,
    percent_of_expert,
    pivot,
    success_test,
    wilson,
)


QUICK = Path(__file__).resolve().parents[1] / "reports" / "quick"  # the committed quick study's results


def episodes(rows: list[tuple]) -> pd.DataFrame:
    """(variant, iteration, seed, condition, repetition, success, distance [m]) per episode."""
    t = pd.DataFrame(rows, columns=["variant", "iteration", "seed", "condition", "repetition", "success", "distance"])
    return t.assign(collision_vehicle=0, collision_pedestrian=0, collision_other=0, red_light=0)


def test_wilson_intervals_match_hand_computed_ones():
    # 0 of 3: (0, z^2 / (n + z^2)) = (0, 0.5615); 5 of 10: 0.5 -+ 0.2634
    assert wilson(0, 3) == pytest.approx((0.0, 0.5615), abs=1e-4)
    assert wilson(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson(3, 3) == pytest.approx((0.4385, 1.0), abs=1e-4)
    assert all(math.isnan(x) for x in wilson(0, 0))


def test_fishers_exact_test_against_hand_computed_cases():
    # 0/3 vs 3/3: the two tables as extreme as it, each 1 / C(6, 3) = 0.05 -> p = 0.10 (a z-test says 0.014)
    assert fisher_p(0, 3, 3, 3) == pytest.approx(0.1)
    # 1/4 vs 4/4: P(table) = C(4,1) C(4,4) / C(8,5) = 4 / 56; with the mirrored tables p = 2 * 5 / 70
    assert fisher_p(1, 4, 4, 4) == pytest.approx(10 / 70)
    assert fisher_p(2, 4, 2, 4) == pytest.approx(1.0)
    assert fisher_p(0, 0, 1, 2) == 1.0


def test_holms_correction_steps_down_and_stays_monotone():
    # sorted 0.01, 0.02, 0.04, 0.5 -> x4, x3, x2, x1 = 0.04, 0.06, 0.08, 0.5, in the input's order
    assert holm([0.04, 0.01, 0.5, 0.02]) == pytest.approx([0.08, 0.04, 0.5, 0.06])
    assert holm([0.3, 0.3]) == pytest.approx([0.6, 0.6]) and holm([0.9, 0.8]) == pytest.approx([1.0, 1.0])
    assert holm([]) == []


def test_the_smallest_detectable_difference_shrinks_with_the_square_root_of_the_episodes():
    # (1.960 + 0.842) * sqrt(0.5 / n): 3 episodes -> 1.14 (nothing can be told), 100 -> 0.198
    assert detectable_difference(3) == pytest.approx(1.144, abs=1e-3)
    assert detectable_difference(100) == pytest.approx(0.198, abs=1e-3)
    assert detectable_difference(400) == pytest.approx(detectable_difference(100) / 2)


def test_cells_give_the_spread_over_repetitions_and_the_interval_over_episodes():
    rows = [("a", 1, 0, "train", 0, s, 100.0) for s in (1, 1, 0, 0)]  # repetition 0: 2 of 4
    rows += [("a", 1, 0, "train", 1, s, 100.0) for s in (1, 1, 1, 1)]  # repetition 1: 4 of 4
    rows += [("a", 1, 0, "nt", 0, s, 100.0) for s in (0, 0)]
    c = cells(episodes(rows), ["variant"]).set_index("condition")
    assert c.loc["train", "mean"] == pytest.approx(0.75)
    assert c.loc["train", "std"] == pytest.approx(math.sqrt(((0.5 - 0.75) ** 2 + (1 - 0.75) ** 2) / 1))
    assert (c.loc["train", "successes"], c.loc["train", "n"]) == (6, 8)
    assert (c.loc["train", "ci_low"], c.loc["train", "ci_high"]) == pytest.approx(wilson(6, 8))
    assert fmt(c.loc["train"]) == "75 ± 35 [41, 93]"
    assert fmt(c.loc["nt"]) == "0 [0, 66]"  # one repetition: no spread to show
    table = pivot(c.reset_index(), ["variant"], ["train", "nw", "nt"])
    assert list(table.columns) == ["train", "nt"] and table.loc["a", "train"] == "75 ± 35 [41, 93]"


def test_final_iterations_keep_each_variants_last_per_seed():
    rows = [("a", 0, 0, "train", 0, 1, 1.0), ("a", 2, 0, "train", 0, 0, 1.0), ("a", 1, 1, "train", 0, 1, 1.0),
            ("b", 0, 0, "train", 0, 1, 1.0)]
    final = final_iterations(episodes(rows))
    assert sorted(zip(final["variant"], final["seed"], final["iteration"])) == [("a", 0, 2), ("a", 1, 1), ("b", 0, 0)]


def test_infractions_sum_and_per_km_and_a_missing_counter_counts_zero():
    t = episodes([("a", 1, 0, "train", 0, 1, 1500.0), ("a", 1, 0, "train", 0, 0, 500.0),
                  ("b", 1, 0, "train", 0, 0, 0.0)])
    t.loc[0, "red_light"] = 3
    t.loc[1, "collision_vehicle"] = 1
    out = infractions(t, ["variant"]).set_index("variant")  # no "sidewalk" column: older results
    assert out.loc["a", "km"] == pytest.approx(2.0) and out.loc["a", "episodes"] == 2
    assert (out.loc["a", "red_light"], out.loc["a", "red_light_per_km"]) == (3, pytest.approx(1.5))
    assert out.loc["a", "collision_vehicle_per_km"] == pytest.approx(0.5)
    assert out.loc["a", "sidewalk"] == 0
    assert math.isnan(out.loc["b", "red_light_per_km"])  # no distance driven: no rate


def test_percent_of_expert_per_condition_and_overall():
    rows = [("expert", 0, 0, "train", 0, s, 1.0) for s in (1, 1, 1, 1)]
    rows += [("expert", 0, 0, "nt", 0, s, 1.0) for s in (1, 1, 0, 0)]
    rows += [("a", 2, 0, "train", 0, s, 1.0) for s in (1, 1, 0, 0)]
    rows += [("a", 2, 0, "nt", 0, s, 1.0) for s in (1, 0, 0, 0)]
    ratio = percent_of_expert(episodes(rows))
    assert ratio.loc["a", "train"] == pytest.approx(0.5) and ratio.loc["a", "nt"] == pytest.approx(0.5)
    assert ratio.loc["a", "overall"] == pytest.approx((3 / 8) / (6 / 8))
    assert percent_of_expert(episodes(rows[8:])).empty  # no expert rows: nothing to compare with


def _train_by_iteration(goals: dict[int, list[bool]], variant: str = "dagger+") -> pd.DataFrame:
    """Train episodes of ``variant``: route r of iteration i succeeds where goals[i][r]."""
    return pd.DataFrame([{"variant": variant, "iteration": i, "seed": 0, "condition": "train", "town": "town01",
                          "weather": "clear_noon", "route": r, "repetition": 0, "success": g}
                         for i, row in goals.items() for r, g in enumerate(row)])


def test_the_decline_question_needs_iteration_3():
    # two iterations, 70 % then 30 %: the paper's question is iteration 3 against 2, so no verdict
    results = _train_by_iteration({0: [False] * 10, 1: [True] * 7 + [False] * 3, 2: [True] * 3 + [False] * 7})
    line = decline(results, "dagger+")
    assert line.endswith("Needs 3 iterations (this run's Train results have iterations 0, 1, 2).")
    assert " no" not in line.split("?")[1] and "yes" not in line


def test_the_decline_question_on_a_tie_cannot_tell():
    # iterations 2 and 3 both reach 7 of 10, on other routes (2 won, 2 lost): never "no"
    results = _train_by_iteration({1: [True] * 5 + [False] * 5, 2: [True] * 7 + [False] * 3,
                                   3: [False, False] + [True] * 7 + [False]})
    line = decline(results, "dagger+")
    assert line.endswith("iteration 3 against 2: 2 won, 2 lost (McNemar's exact test, p = 1.000) -> cannot tell.")
    assert "50 / 70 / 70 %" in line


def test_the_decline_question_with_3_iterations_is_tested_pair_by_pair():
    # iteration 3 loses 9 routes iteration 2 reached and wins none: McNemar p = 2 * 0.5 ** 9 -> yes
    drop = _train_by_iteration({2: [True] * 10 + [False] * 10, 3: [False] * 9 + [True] + [False] * 10})
    line = decline(drop, "dagger+")
    assert f"0 won, 9 lost (McNemar's exact test, p = {2 * 0.5 ** 9:.3f}) -> yes." in line
    assert decline(drop.assign(success=~drop["success"]), "dagger+").endswith("-> no, it improves.")
    small = _train_by_iteration({2: [True] * 3 + [False] * 7, 3: [False] * 10})  # 3 lost: p = 0.25
    assert decline(small, "dagger+").endswith("p = 0.250) -> cannot tell.")
    # an intermediate iteration drove fewer routes: only the episodes both drove are compared
    fewer = _train_by_iteration({2: [True] * 4, 3: [True] * 4 + [False] * 6})
    assert "on the 4 Train episodes iterations 2 and 3 both drove" in decline(fewer, "dagger+")
    (line,) = _questions(fewer, fewer, ["train"], {})
    assert line == decline(fewer, "dagger+")


def test_leaderboard_figures_by_hand():
    t = pd.DataFrame({"variant": "a", "condition": "train", "route_completion": [1.0, 0.5, 0.8, 0.2],
                      "collision_vehicle": [0, 1, 0, 0], "collision_pedestrian": [0, 0, 0, 1],
                      "collision_other": [0, 0, 0, 1], "red_light": [0, 0, 2, 1], "sidewalk": [0, 0, 5, 0]})
    penalty = [1.0, 0.6, 0.7 ** 2, 0.5 * 0.65 * 0.7]  # sidewalk incursions carry none
    assert list(infraction_penalty(t)) == pytest.approx(penalty)
    row = leaderboard(t, ["variant", "condition"]).iloc[0]
    assert row["episodes"] == 4 and row["route_completion"] == pytest.approx(100 * 2.5 / 4)
    assert row["infraction_penalty"] == pytest.approx(100 * sum(penalty) / 4)
    scores = [1.0 * 1.0, 0.5 * 0.6, 0.8 * 0.49, 0.2 * 0.2275]  # per episode, then averaged (not RC x mean penalty)
    assert row["driving_score"] == pytest.approx(100 * sum(scores) / 4)


def test_only_conditions_built_as_the_papers_go_beside_it():
    def drove(condition, town, weathers):
        return [{"variant": "expert", "condition": condition, "town": town, "weather": w} for w in weathers]
    rows = (drove("train", "town01", weather_names("train")) + drove("nw", "town01", weather_names("new"))
            + drove("nt", "town03", weather_names("train")) + drove("ntw", "town02", ["wet_sunset", "soft_rain_sunset"])
            + drove("hw", "town01", weather_names("hard")))
    built = paper_built(pd.DataFrame(rows), ["train", "nw", "nt", "ntw", "hw"])
    assert built["train"] == built["nw"] == ""
    assert built["nt"] == "drove town03, not town02"
    assert built["ntw"] == "drove 2 of the 10 weathers of its split"  # NoCrash's two-weather suite: not the paper's 10
    assert built["hw"].startswith("not a condition of the paper")
    old = paper_built(pd.DataFrame(drove("nw", "town01", ["night", "snow", "wet_cloudy_sunset"])), ["nw"])
    assert old["nw"] == "drove weathers outside CARLA 0.8.4's new split (night, snow)"  # an older study's split


def test_the_share_of_the_expert_is_printed_as_computed():
    rows = [("expert", 0, 0, "train", 0, s, 1.0) for s in [1] * 24]
    rows += [("a", 2, 0, "train", 0, s, 1.0) for s in [1] * 13 + [0] * 11]
    rows += [("expert", 0, 0, "hw", 0, 1, 1.0), ("a", 2, 0, "hw", 0, 0, 1.0)]
    ratio = percent_of_expert(episodes(rows), ("train",))
    assert ratio.loc["a", "overall"] == pytest.approx(13 / 24)  # the hard weathers left out of the pooled share
    assert (ratio * 100).round(1).loc["a", "train"] == 54.2


def test_learners_that_drove_the_same_episodes_are_compared_pair_by_pair():
    # 20 Train episodes: DA-RB+ reaches the 8 goals CILRS+ reaches and 9 more (9 won, 0 lost); the expert all 20
    def policy(variant, seed, goals):
        return pd.DataFrame({"variant": variant, "iteration": 0, "seed": seed, "condition": "train", "town": "town01",
                             "weather": "clear_noon", "route": range(20), "repetition": 0,
                             "success": [r in goals for r in range(20)]})

    cilrs, darb = policy("cilrs+", 0, range(8)), policy("da-rb+", 0, range(17))
    expert = policy("expert", -1, range(20))
    p, test = success_test(darb, cilrs)
    assert test == "McNemar's exact test on 20 paired episodes: 9 won, 0 lost" and p == pytest.approx(2 * 0.5**9)
    assert success_test(darb, cilrs)[0] < fisher_p(17, 20, 8, 20)  # pairing finds what the unpaired test blurs
    p, test = success_test(cilrs, expert)  # no episode in common (the expert's carry seed -1): Fisher's test
    assert test == "Fisher's exact test" and p == pytest.approx(fisher_p(8, 20, 20, 20))
    p, test = success_test(darb, cilrs.iloc[:10])  # only some episodes in common: unpaired
    assert test == "Fisher's exact test"
    tests = _comparisons(pd.concat([cilrs, darb, expert], ignore_index=True), ["train"])
    assert set(tests) == {("da-rb+", "cilrs+", "train"), ("cilrs+", "expert", "train"), ("da-rb+", "expert", "train")}
    raw, corrected, test = tests[("da-rb+", "cilrs+", "train")]
    assert test.startswith("McNemar") and raw == pytest.approx(2 * 0.5**9)
    assert corrected == pytest.approx(holm([v[0] for v in tests.values()])[list(tests).index(("da-rb+", "cilrs+",
                                                                                              "train"))])


def test_a_report_of_a_study_on_the_old_weather_split_says_why_nothing_is_beside_the_paper(tmp_path):
    """A study on the weather split before CARLA 0.8.4's (night, snow, fog in NW; its study.json without
    the weather keys) still makes a report, which names the drive-time rules and puts no condition beside
    the paper: ``reports/quick``'s results with NW's weathers replaced by the old split's."""
    import dataclasses
    import json
    import shutil

    from urbandrive.algorithms.preset import load_preset
    from urbandrive.reports.report import write_report

    run = tmp_path / "run"
    run.mkdir()
    results = pd.read_parquet(QUICK / "results.parquet")
    old = ["fog_morning", "hard_rain_noon", "night", "snow"]
    nw = results["condition"].isin(["nw", "ntw"])
    results.loc[nw, "weather"] = [old[r % len(old)] for r in results.loc[nw, "route"]]
    results["weather"] = results["weather"].replace({"hard_rain_noon": "cloudy_noon"}).where(~nw, results["weather"])
    results.to_parquet(run / "results.parquet", index=False)
    shutil.copy(QUICK / "iterations.parquet", run / "iterations.parquet")
    config = dataclasses.asdict(load_preset("quick"))
    for key in ("weathers", "weathers_per_route"):  # keys that study had not
        config.pop(key)
    (run / "study.json").write_text(json.dumps(config))
    text = write_report(run, tmp_path / "report").read_text()
    assert "No condition of this run is built as the paper's" in text
    assert "NW: drove weathers outside CARLA 0.8.4's new split (fog_morning, hard_rain_noon, night, snow)" in text
    assert "the network's brake x 3 (at most 1" in text and "CILRS's agent's rules" in text
    train = results[results["condition"] == "train"].groupby("variant")["success"].mean()
    assert f"| cilrs+ | {100 * train['cilrs+'] / train['expert']:.1f} |" in text  # of the expert's, as computed
    assert "Needs 3 iterations" in text and "## CARLA Leaderboard figures of the final policies" in text
    board = pd.read_csv(tmp_path / "report" / "leaderboard_final.csv")
    assert set(board.columns) >= {"route_completion", "infraction_penalty", "driving_score"}
