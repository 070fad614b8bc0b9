"""Benchmark evaluations side by side (``urbandrive compare``): success, failures by kind, collisions
per km, red lights run, Fisher's exact p of each success rate against the first arm's, and the
episodes paired with the first arm's (the same condition, town, weather, route, repetition and seed):
how many of them only this arm reaches the goal in (wins), only the first (losses), and McNemar's
exact p of those.

An arm is an ``urbandrive evaluate --out`` folder (its episodes.parquet), or folders joined by commas
(``A1,A2,A3``: say, one recipe at three training seeds), which count as one; two arms of as many
members are paired member by member (A1 with B1, A2 with B2, ...), so a recipe's seeds are weighed
against another's on the same episodes. docs/policy.md's tables of 100 dense Train episodes per policy
(``--routes 25 --repetitions 4``) come from it.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from urbandrive.env.driving_env import FAILURES
from urbandrive.errors import UrbanDriveError
from urbandrive.files import read_parquet
from urbandrive.reports.pairs import EPISODE, paired
from urbandrive.reports.tables import fisher_p, infractions, mcnemar_p

COLLISIONS = ("collision_vehicle", "collision_pedestrian", "collision_other")


def _episodes(folder: Path) -> pd.DataFrame:
    path = Path(folder) / "episodes.parquet"
    if not path.is_file():
        raise UrbanDriveError(f"{path} is missing: give folders written by `urbandrive evaluate --out`")
    return read_parquet(path, "the evaluation's episode table", f"run the evaluation of {folder} again")


def _paired(first: list[pd.DataFrame], other: list[pd.DataFrame]) -> tuple[int, int, int]:
    """``paired`` summed over the members of two arms, member i with member i; (0, 0, 0) for arms of
    different sizes."""
    if len(first) != len(other):
        return 0, 0, 0
    pairs = [paired(a, b) for a, b in zip(first, other)]
    if None in pairs:
        raise UrbanDriveError(f"episodes repeat the same {', '.join(EPISODE)}: they cannot be paired")
    return tuple(int(sum(column)) for column in zip(*pairs))


def compare(arms: list[Path | str]) -> pd.DataFrame:
    """One row per arm, in the order given; an arm is an evaluation folder or folders joined by commas."""
    members = [[_episodes(Path(folder)) for folder in str(arm).split(",")] for arm in arms]
    tables = [pd.concat(m, ignore_index=True).assign(evaluation=str(arm)) for arm, m in zip(arms, members)]
    episodes = pd.concat(tables, ignore_index=True)
    g = episodes.groupby("evaluation", sort=False)
    counted = infractions(episodes, ["evaluation"]).set_index("evaluation")  # km and per-km counters
    table = pd.DataFrame({"episodes": g.size(), "goals": g["success"].sum().astype(int),
                          "success": g["success"].mean(), "route_completion": g["route_completion"].mean(),
                          "km": counted["km"]})
    for f in FAILURES:
        table[f] = g["failure"].apply(lambda x, f=f: int((x == f).sum()))
    table["collisions_per_km"] = counted[list(COLLISIONS)].sum(axis=1) / counted["km"].where(counted["km"] > 0)
    table["red_light"] = counted["red_light"]
    first = table.iloc[0]
    table["fisher_p"] = [fisher_p(int(r.goals), int(r.episodes), int(first.goals), int(first.episodes))
                         for r in table.itertuples()]
    pairs = [_paired(members[0], m) for m in members]
    table["paired"], table["wins"], table["losses"] = zip(*pairs)
    table["mcnemar_p"] = [mcnemar_p(wins, losses) for _, wins, losses in pairs]
    return table.reset_index()


def markdown(table: pd.DataFrame) -> str:
    """``table`` as a markdown table, numbers to 3 significant digits."""
    cells = [[f"{v:.3g}" if isinstance(v, float) else str(v) for v in row] for row in table.itertuples(index=False)]
    lines = ["| " + " | ".join(table.columns) + " |", "|" + "---|" * len(table.columns)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in cells])
