"""The numbers of a study report: success rates with their spread and confidence, per table of the paper.

Every cell is computed from the per-episode results of a study (``results.parquet``): the success rate
of each evaluation repetition, their mean and standard deviation (the paper's "mean and standard
deviation over 3 evaluation runs"), and a 95 % Wilson interval over all the episodes behind the cell
(routes are few, so the interval is what tells a real difference from noise). ``infractions`` counts
every infraction counter, in total and per km driven; ``leaderboard`` gives the CARLA Leaderboard's
route completion, infraction penalty and driving score.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy.stats import binomtest, fisher_exact, norm

from urbandrive.algorithms.layout import EXPERT
from urbandrive.benchmark.evaluate import with_infractions
from urbandrive.env.driving_env import INFRACTIONS
from urbandrive.env.weather import SPLITS, weather_names
from urbandrive.reports.pairs import EPISODE, paired
from urbandrive.reports.seeds import by_seed, pool

Z95 = 1.959964


def wilson(successes: int, n: int, z: float = Z95) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def fisher_p(s1: int, n1: int, s2: int, n2: int) -> float:
    """Two-sided p-value of Fisher's exact test of two success proportions (1.0 without episodes)."""
    if not n1 or not n2:
        return 1.0
    return float(fisher_exact([[s1, n1 - s1], [s2, n2 - s2]]).pvalue)


def mcnemar_p(wins: int, losses: int) -> float:
    """Two-sided p-value of McNemar's exact test on paired episodes (the same route, weather and seed
    driven by two policies): ``wins`` where only the second reaches the goal, ``losses`` where only the
    first does (1.0 without such pairs)."""
    n = wins + losses
    return float(binomtest(wins, n, 0.5).pvalue) if n else 1.0


def success_test(first: pd.DataFrame, other: pd.DataFrame) -> tuple[float, str]:
    """Two-sided p-value of ``first``'s success rate against ``other``'s, and the test's name: where the
    two drove exactly the same episodes (the design every study benchmark has, and the more powerful test
    for it), McNemar's exact test for one training seed and a random-effects pooling of each seed's
    paired difference for several (``seeds.pool``); Fisher's exact test otherwise."""
    pairs = paired(other, first)
    if pairs is not None and pairs[0] and pairs[0] == len(first) == len(other):
        seeds = by_seed(first, other) if "seed" in first and "seed" in other else []
        if len(seeds) > 1:
            pooled = pool(seeds)
            return pooled.p, pooled.describe()
        n, wins, losses = pairs
        return mcnemar_p(wins, losses), f"McNemar's exact test on {n} paired episodes: {wins} won, {losses} lost"
    s1, s2 = int(first["success"].sum()), int(other["success"].sum())
    return fisher_p(s1, len(first), s2, len(other)), "Fisher's exact test"


def holm(pvalues: list[float]) -> list[float]:
    """Holm's step-down correction of ``pvalues`` (family-wise error over all of them), in their order."""
    order = sorted(range(len(pvalues)), key=lambda i: pvalues[i])
    out, running = [0.0] * len(pvalues), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(pvalues) - rank) * pvalues[i]))
        out[i] = running
    return out


def detectable_difference(n: int, alpha: float = 0.05, power: float = 0.8) -> float:
    """The smallest difference of two success proportions (near 50 %, the hardest case) that a two-sided
    test at ``alpha`` finds with ``power`` from ``n`` episodes per side (normal approximation)."""
    if n < 1:
        return float("nan")
    return (norm.ppf(1 - alpha / 2) + norm.ppf(power)) * math.sqrt(2 * 0.25 / n)


def cells(results: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """One row per ``keys`` + condition: mean / std over repetitions (and seeds), Wilson CI, n, successes."""
    per_rep = (results.groupby([*keys, "condition", "seed", "repetition"], sort=False)["success"]
               .mean().rename("rate").reset_index())
    spread = per_rep.groupby([*keys, "condition"], sort=False)["rate"].agg(["mean", "std"]).reset_index()
    counts = (results.groupby([*keys, "condition"], sort=False)["success"].agg(["sum", "count"])
              .rename(columns={"sum": "successes", "count": "n"}).reset_index())
    out = spread.merge(counts, on=[*keys, "condition"])
    ci = [wilson(int(s), int(n)) for s, n in zip(out["successes"], out["n"])]
    out["ci_low"], out["ci_high"] = [c[0] for c in ci], [c[1] for c in ci]
    return out


def fmt(row) -> str:
    """'62 +- 3 [45, 77]' in percent; the +- part only when there is a spread to show."""
    mean = f"{100 * row['mean']:.0f}"
    std = "" if pd.isna(row["std"]) else f" ± {100 * row['std']:.0f}"
    return f"{mean}{std} [{100 * row['ci_low']:.0f}, {100 * row['ci_high']:.0f}]"


def pivot(c: pd.DataFrame, index: list[str], conditions: list[str]) -> pd.DataFrame:
    table = c.assign(cell=c.apply(fmt, axis=1)).pivot_table(index=index, columns="condition", values="cell",
                                                            aggfunc="first", sort=False)
    return table.reindex(columns=[x for x in conditions if x in table.columns])


def final_iterations(results: pd.DataFrame) -> pd.DataFrame:
    """Each variant's last benchmarked iteration (per seed)."""
    last = results.groupby(["variant", "seed"], sort=False)["iteration"].transform("max")
    return results[results["iteration"] == last]


def infractions(results: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """One row per ``keys``: episodes, km driven, and each infraction counter (INFRACTIONS) summed and per
    km driven. Collisions end an episode (one at most each); red lights and sidewalk incursions are
    counted and can repeat. A counter missing from older results (``sidewalk``) counts 0."""
    results = with_infractions(results)
    g = results.groupby(keys, sort=False)
    out = pd.DataFrame({"episodes": g.size(), "km": g["distance"].sum() / 1000})
    for k in INFRACTIONS:
        out[k] = g[k].sum().astype(int)
        out[f"{k}_per_km"] = out[k] / out["km"].where(out["km"] > 0)
    return out.reset_index()


#: CARLA Leaderboard's penalty factor per infraction (leaderboard.carla.org, "Evaluation and metrics");
#: its stop-sign factor (0.80) has no counterpart here (the towns have signals, no stop signs)
PENALTIES = {"collision_pedestrian": 0.50, "collision_vehicle": 0.60, "collision_other": 0.65, "red_light": 0.70}


def infraction_penalty(results: pd.DataFrame) -> pd.Series:
    """Per episode: the product of PENALTIES[k] ** (count of infraction k), 1.0 without infractions."""
    results = with_infractions(results)
    penalty = pd.Series(1.0, index=results.index)
    for k, factor in PENALTIES.items():
        penalty *= factor ** results[k].astype(np.float64)
    return penalty


def leaderboard(results: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    """One row per ``keys``: episodes, and the CARLA Leaderboard's figures as the mean over episodes [%]:
    route completion, infraction penalty and driving score (an episode's route completion x its
    penalty). NoCrash's episodes end at the first collision, so a collision also ends the route
    completion there (the Leaderboard drives on after one)."""
    t = results.assign(penalty=infraction_penalty(results))
    t = t.assign(score=t["route_completion"] * t["penalty"])
    g = t.groupby(keys, sort=False)
    return pd.DataFrame({"episodes": g.size(), "route_completion": 100 * g["route_completion"].mean(),
                         "infraction_penalty": 100 * g["penalty"].mean(),
                         "driving_score": 100 * g["score"].mean()}).reset_index()


def percent_of_expert(final: pd.DataFrame, pooled: tuple[str, ...] | None = None) -> pd.DataFrame:
    """Mean success of each variant divided by the expert's, per condition and overall (over the
    conditions of ``pooled``, default all)."""
    rates = final.groupby(["variant", "condition"], sort=False)["success"].mean().unstack()
    if EXPERT not in rates.index:
        return pd.DataFrame()
    ratio = rates / rates.loc[EXPERT].replace(0, np.nan)
    inside = final if pooled is None else final[final["condition"].isin(pooled)]
    overall = inside.groupby("variant", sort=False)["success"].mean().reindex(ratio.index)
    ratio["overall"] = overall / overall[EXPERT] if overall[EXPERT] > 0 else np.nan
    return ratio


def by_weather(final: pd.DataFrame) -> pd.DataFrame:
    """One row per variant and weather of the final policies' episodes: the weather's split (one of
    SPLITS, or "" for a weather not shipped), episodes, successes, success, mean route completion, km
    driven, and the static-world collisions and sidewalk incursions summed (where a new-weather gap is:
    a policy that no longer finds the road)."""
    final = with_infractions(final)
    g = final.groupby(["variant", "weather"], sort=False)
    out = pd.DataFrame({"episodes": g.size(), "successes": g["success"].sum().astype(int),
                        "success": g["success"].mean(), "route_completion": g["route_completion"].mean(),
                        "km": g["distance"].sum() / 1000, "collision_other": g["collision_other"].sum().astype(int),
                        "sidewalk": g["sidewalk"].sum().astype(int)}).reset_index()
    split_of = {w: split for split in SPLITS for w in weather_names(split)}
    out.insert(2, "split", [split_of.get(w, "") for w in out["weather"]])
    order = {split: i for i, split in enumerate((*SPLITS, ""))}  # training weathers first
    return out.sort_values(["split", "weather"], key=lambda c: c.map(order) if c.name == "split" else c,
                           kind="stable").reset_index(drop=True)
