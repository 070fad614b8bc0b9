"""Open-loop steer of trained policies on the recovery views of the episodes their training held out:
the slope of the predicted steer on the expert's label, their correlation and the mean |error|.
docs/policy.md's run EMA compares a run's averaged ``policy.pt`` with its ``raw.pt`` so.

    python -m scripts.steer_slope --data STORE[,STORE] POLICY [POLICY ...]

The held-out episodes are those of the default split (TrainConfig's val_share and split_seed), as the
study and ``urbandrive train`` hold them out. Prints one JSON line per policy.

Makes docs/policy.md, the targets' row "open-loop steer slope on held-out views", "Run EMA" and "Run
UF-EMA".
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from urbandrive.algorithms.curves import held_out_views, steer_slope
from urbandrive.data.frames import frame_table
from urbandrive.policy.config import TrainConfig


def slopes(stores: list[Path], policies: list[Path], config: TrainConfig = TrainConfig()) -> list[dict]:
    """One row per policy: its path and ``steer_slope``'s figures on the held-out views of ``stores``."""
    views = held_out_views(frame_table(stores), config)
    return [{"policy": str(p), **steer_slope(p, views)} for p in policies]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", required=True, help="store folder(s), comma-separated")
    parser.add_argument("policies", nargs="+", type=Path)
    args = parser.parse_args()
    for row in slopes([Path(s) for s in args.data.split(",")], args.policies):
        print(json.dumps(row))


if __name__ == "__main__":
    main()
