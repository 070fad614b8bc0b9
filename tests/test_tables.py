"""The report's numbers on crafted result tables, against hand-computed values."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from urbandrive.reports.report import _comparisons, _questions
from urbandrive.reports.tables import (
    cells,
    detectable_difference,
    final_iterations,
    fisher_p,
    fmt,
    holm,
    infractions,
    percent_of_expert,
    pivot,
    success_test,
    wilson,
)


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


def test_the_decline_question_compares_iterations_on_the_routes_all_of_them_drove():
    # the intermediate iteration drove routes 0-1 only; iteration 2 loses the two routes it did not drive
    rows = [(0, r, False) for r in range(4)] + [(1, 0, True), (1, 1, True)] + [(2, r, r < 2) for r in range(4)]
    results = pd.DataFrame([("dagger+", i, "train", r, s) for i, r, s in rows],
                           columns=["variant", "iteration", "condition", "route", "success"])
    (line,) = _questions(results, results, ["train"], {})
    assert line.endswith("on the 2 routes every iteration drove: 0 / 100 / 100 -> no.")  # all routes: 0 / 100 / 50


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
