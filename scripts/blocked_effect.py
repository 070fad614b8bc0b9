"""What an agent-blocked limit would have changed in evaluations driven without it: per limit [s],
the successes it would have ended (outcomes changed), the failures it would have ended earlier as
``blocked`` and the simulated seconds it would have saved. Reads each evaluation's ``stalls`` column
(stretches of at least 5 s standing where the expert would drive: ``urbandrive.benchmark.blocked``),
which every evaluation records; docs/performance.md's table of the rule comes from it.

    python -m scripts.blocked_effect EVAL [EVAL ...] [--limits 20,30,60,120,180]

Prints a markdown table per evaluation and one over all of them.

Makes docs/performance.md, "The agent-blocked rule" (its table), docs/world.md, "Standing where the expert
would drive" and docs/study.md, the `blocked` key.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from urbandrive.benchmark.blocked import blocked_effect


def _episodes(folder: Path) -> pd.DataFrame:
    path = Path(folder) / "episodes.parquet"
    if not path.exists():
        raise SystemExit(f"{path} is missing: give folders written by `urbandrive evaluate --out`")
    table = pd.read_parquet(path)
    if "stalls" not in table:
        raise SystemExit(f"{path} has no stalls column: it was driven before urbandrive recorded them; "
                         "evaluate again")
    return table


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("evaluations", nargs="+", type=Path)
    p.add_argument("--limits", default="20,30,60,120,180", help="limits [s], comma list")
    args = p.parse_args()
    limits = [float(v) for v in args.limits.split(",")]
    tables = {str(f): _episodes(f) for f in args.evaluations}
    if len(tables) > 1:
        tables["all"] = pd.concat(tables.values(), ignore_index=True)
    for name, table in tables.items():
        print(f"\n{name}\n")
        effect = blocked_effect(table, limits)
        print("| " + " | ".join(effect.columns) + " |")
        print("|" + "---|" * len(effect.columns))
        for row in effect.itertuples(index=False):
            print("| " + " | ".join(str(v) for v in row) + " |")


if __name__ == "__main__":
    main()
