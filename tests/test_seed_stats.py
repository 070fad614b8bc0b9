"""Comparisons over training seeds (urbandrive.reports.seeds) on crafted tables, against hand-computed values."""

from __future__ import annotations

import pandas as pd
import pytest

from urbandrive.reports.seeds import SeedPair, detectable, pool, seed_pairs, seed_spread
from urbandrive.reports.tables import mcnemar_p, success_test


def drives(variant: str, outcomes: dict[int, list[int]]) -> pd.DataFrame:
    """One row per episode: ``outcomes[seed][route]`` is 1 where the policy of that seed reached the goal."""
    rows = [(variant, seed, "train", "town01", "clear_noon", route, 0, bool(ok))
            for seed, per_route in outcomes.items() for route, ok in enumerate(per_route)]
    return pd.DataFrame(rows, columns=["variant", "seed", "condition", "town", "weather", "route", "repetition",
                                       "success"])


def test_seed_pairs_count_each_seeds_discordant_episodes():
    first = drives("da-rb+", {0: [1, 1, 0, 1], 1: [0, 0, 1, 1]})
    other = drives("cilrs+", {0: [0, 1, 0, 0], 1: [1, 0, 1, 1]})
    assert seed_pairs(first, other) == [SeedPair(0, 4, 2, 0), SeedPair(1, 4, 0, 1)]
    # an episode only one side drove, or no seed column: no one-to-one pairs
    assert seed_pairs(first.iloc[1:], other) is None
    assert seed_pairs(first.drop(columns="seed"), other.drop(columns="seed")) is None


def test_random_effects_pooling_against_a_hand_computed_case():
    # seed 0: 10 pairs, 4 won, 1 lost -> d = 0.3, v = (5 - 9 / 10) / 100 = 0.041; seed 1: 2 and 2 -> d = 0,
    # v = 0.04. Weights 24.390 and 25; fixed mean 7.317 / 49.390 = 0.14815; Q = 24.390 * 0.15185^2 +
    # 25 * 0.14815^2 = 1.1111; tau^2 = (Q - 1) / (49.390 - (24.390^2 + 25^2) / 49.390) = 0.1111 / 24.691
    # = 0.0045; weights 1 / 0.0455 = 21.978 and 1 / 0.0445 = 22.472 -> pooled 6.593 / 44.450 = 0.14833,
    # se = sqrt(1 / 44.450) = 0.14999, p = 2 * (1 - Phi(0.98895)) = 0.3227
    p = pool([SeedPair(0, 10, 4, 1), SeedPair(1, 10, 2, 2)])
    assert p.tau2 == pytest.approx(0.0045, abs=1e-6)
    assert p.difference == pytest.approx(0.14833, abs=1e-5)
    assert p.se == pytest.approx(0.14999, abs=1e-5)
    assert p.p == pytest.approx(0.3227, abs=1e-4)


def test_equal_seeds_pool_to_the_fixed_effect():
    # three seeds of 15 won, 5 lost in 100: Q = 0, tau^2 = 0, v = (20 - 1) / 10^4 -> se = sqrt(19e-4 / 3)
    p = pool([SeedPair(s, 100, 15, 5) for s in range(3)])
    assert p.tau2 == 0.0
    assert p.difference == pytest.approx(0.1)
    assert p.se == pytest.approx((19e-4 / 3) ** 0.5)


def test_one_lucky_seed_makes_a_weaker_verdict_than_three_equal_gains():
    equal = pool([SeedPair(s, 100, 15, 5) for s in range(3)])  # +10 points each
    lucky = pool([SeedPair(0, 100, 32, 2), SeedPair(1, 100, 5, 5), SeedPair(2, 100, 5, 5)])  # +30, 0, 0
    # the same 30 net wins over 300 pairs; McNemar on the pooled pairs calls both real, the seeds do not
    assert mcnemar_p(45, 15) < 0.001 and mcnemar_p(42, 12) < 0.001
    assert equal.p < 0.001
    assert lucky.tau2 > 0 and lucky.p > 0.05 and lucky.se > 3 * equal.se


def test_success_test_pools_seeds_when_both_sides_have_several():
    won = [1] * 8 + [0] * 2
    lost = [1] * 4 + [0] * 6
    first = drives("da-rb+", {0: won, 1: won, 2: won})
    other = drives("cilrs+", {0: lost, 1: lost, 2: lost})
    p, test = success_test(first, other)
    expected = pool(seed_pairs(first, other))
    assert p == pytest.approx(expected.p) and test.startswith("random effects over 3 training seeds")
    # one seed: McNemar's exact test on its pairs, as before
    p1, test1 = success_test(first[first["seed"] == 0], other[other["seed"] == 0])
    assert p1 == pytest.approx(mcnemar_p(4, 0)) and test1.startswith("McNemar")


def test_detectable_difference_scales_with_the_pooled_error_and_the_tests():
    p = pool([SeedPair(s, 100, 15, 5) for s in range(3)])
    # (z_0.975 + z_0.8) * se = (1.95996 + 0.84162) * 0.025166 = 0.070506
    assert detectable(p) == pytest.approx(0.070506, abs=1e-5)
    # Holm's strictest step over 4 tests: z_(1 - 0.05 / 8) = 2.49771
    assert detectable(p, tests=4) == pytest.approx((2.49771 + 0.84162) * p.se, abs=1e-5)


def test_seed_spread_gives_the_chi_square_interval_of_the_seeds_standard_deviation():
    results = drives("dagger+", {0: [1, 1, 0, 0, 0], 1: [1, 1, 1, 0, 0], 2: [1, 1, 1, 1, 0]}).assign(iteration=1)
    t = seed_spread(results, ["variant", "iteration"]).iloc[0]
    # rates 0.4, 0.6, 0.8: sd 0.2; chi^2_2 quantiles 7.3778 and 0.050636 -> 0.2 * sqrt(2 / q)
    assert (t["seeds"], t["per_seed"]) == (3, "40 60 80")
    assert t["mean"] == pytest.approx(0.6) and t["std"] == pytest.approx(0.2)
    assert t["std_low"] == pytest.approx(0.2 * (2 / 7.3778) ** 0.5, abs=1e-4)
    assert t["std_high"] == pytest.approx(0.2 * (2 / 0.050636) ** 0.5, abs=1e-3)


def test_the_report_states_the_pooled_detectable_difference_of_its_main_comparison():
    from urbandrive.reports.report import pooled_detectable

    won, lost = [1] * 8 + [0] * 2, [1] * 4 + [0] * 6
    final = pd.concat([drives("da-rb+", {0: won, 1: won}), drives("cilrs+", {0: lost, 1: lost})])
    expected = detectable(pool(seed_pairs(*(final[final["variant"] == v] for v in ("da-rb+", "cilrs+")))), 30)
    assert pooled_detectable(final, "da-rb+", "cilrs+", 30) == pytest.approx(expected)
    assert pooled_detectable(final, "da-rb+", "dagger+", 30) is None  # no such variant: no pairs
