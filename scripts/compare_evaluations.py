"""Benchmark evaluations side by side: success, failures by kind, collisions per km, red lights run, and
Fisher's exact p of each success rate against the first folder's.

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
from urbandrive.reports.tables import fisher_p

COLLISIONS = ("collision_vehicle", "collision_pedestrian", "collision_other")


def summary(episodes: pd.DataFrame) -> dict:
    """One evaluation's figures from its episode table."""
    km = float(episodes["distance"].sum()) / 1000.0  # [km] driven
    row = {"episodes": len(episodes), "goals": int(episodes["success"].sum()),
           "success": float(episodes["success"].mean()),
           "route_completion": float(episodes["route_completion"].mean()), "km": km}
    row.update({f: int((episodes["failure"] == f).sum()) for f in FAILURES})
    collisions = int(episodes[list(COLLISIONS)].sum().sum())
    row["collisions_per_km"] = collisions / km if km > 0 else float("nan")
    row["red_light"] = int(episodes["red_light"].sum())
    return row


def compare(folders: list[Path]) -> pd.DataFrame:
    rows = []
    for folder in folders:
        path = Path(folder) / "episodes.parquet"
        if not path.exists():
            raise SystemExit(f"{path} is missing: give folders written by `urbandrive evaluate --out`")
        rows.append({"evaluation": str(folder), **summary(pd.read_parquet(path))})
    table = pd.DataFrame(rows)
    first = table.iloc[0]
    table["fisher_p"] = [fisher_p(int(r.goals), int(r.episodes), int(first.goals), int(first.episodes))
                         for r in table.itertuples()]
    return table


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
