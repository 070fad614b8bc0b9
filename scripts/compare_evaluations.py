"""Benchmark evaluations side by side: success, failures by kind, collisions per km, red lights run,
Fisher's exact p of each success rate against the first folder's, and the episodes paired with the first
folder's (the same condition, town, weather, route, repetition and seed): how many of them only this
evaluation reaches the goal in (wins), only the first (losses), and McNemar's exact p of those.

Each folder is an `urbandrive evaluate --out` folder (its episodes.parquet). docs/policy.md's tables of
100 dense Train episodes per policy (`--routes 25 --repetitions 4`) come from it.

    python scripts/compare_evaluations.py EVAL [EVAL ...]

Prints a markdown table.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from urbandrive.env.driving_env import FAILURES
from urbandrive.reports.tables import EPISODE, fisher_p, infractions, mcnemar_p, paired

COLLISIONS = ("collision_vehicle", "collision_pedestrian", "collision_other")


def compare(folders: list[Path]) -> pd.DataFrame:
    """One row per evaluation folder, in the order given."""
    tables = []
    for folder in folders:
        path = Path(folder) / "episodes.parquet"
        if not path.exists():
            raise SystemExit(f"{path} is missing: give folders written by `urbandrive evaluate --out`")
        tables.append(pd.read_parquet(path).assign(evaluation=str(folder)))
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
    pairs = [paired(tables[0], t) for t in tables]
    if None in pairs:
        raise SystemExit(f"episodes repeat the same {', '.join(EPISODE)}: they cannot be paired")
    table["paired"], table["wins"], table["losses"] = zip(*pairs)
    table["mcnemar_p"] = [mcnemar_p(wins, losses) for _, wins, losses in pairs]
    return table.reset_index()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", type=Path)
    table = compare(parser.parse_args().folders)
    cells = [[f"{v:.3g}" if isinstance(v, float) else str(v) for v in row] for row in table.itertuples(index=False)]
    print("| " + " | ".join(table.columns) + " |")
    print("|" + "---|" * len(table.columns))
    for row in cells:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
