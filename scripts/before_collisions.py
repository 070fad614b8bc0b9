"""What the expert asked for, and what the learner did, in the seconds before each collision of
learner-driven episodes.

The episodes come from a store of on-policy episodes recorded with the expert's labels alongside (a
study's ``rollouts/<policy>-onpolicy`` store, every step) or from an evaluation folder written with
``urbandrive evaluate --trace`` (its ``traces/``, which hold the same columns). For every episode that ends in a collision with a
vehicle or a pedestrian, over its last ``--window`` seconds: the speed, the mean expert brake label and
the share of frames in which it brakes hard (> 0.5), the learner's mean throttle and brake (its own
prediction, before the drive-time rules), and how long before the end the expert's hard braking began
(its last unbroken run of hard-brake labels). Recovery views, if any, are left out.

    python -m scripts.before_collisions STORE [--window 2.0]
    python -m scripts.before_collisions EVALUATION --traces [--window 2.0]

Prints one JSON object.

Makes docs/policy.md, "A brake gain at drive time" (the expert's hard braking before a learner's collisions)
and "Before each collision the expert would brake hard; the learner does not"; docs/study.md, the `quick`
study's collisions.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.benchmark.trace import TRACE_DIR
from urbandrive.data.frames import frame_table
from urbandrive.data.store import FPS, recovery_views
from urbandrive.policy.train import HARD_BRAKING

COLLISIONS = ("collision_vehicle", "collision_pedestrian")


def before_collisions(table: pd.DataFrame, window: float) -> list[dict]:
    """One row per episode that ends in a collision: its last ``window`` seconds [s] of frames."""
    n = max(1, round(window * FPS))
    rows = []
    for episode, g in table.groupby("episode"):
        if g["failure"].iloc[0] not in COLLISIONS:
            continue
        g = g.sort_values("step")
        last = g.tail(n)
        hard = (g["expert_brake"].to_numpy() > HARD_BRAKING)[::-1]
        run = int(np.argmin(hard)) if not hard.all() else len(hard)  # frames of hard braking at the end
        rows.append({"episode": episode, "failure": g["failure"].iloc[0],
                     "speed_at_end": round(float(g["speed"].iloc[-1]), 2),
                     "speed_mean": round(float(last["speed"].mean()), 2),
                     "expert_brake": round(float(last["expert_brake"].mean()), 2),
                     "expert_hard_share": round(float((last["expert_brake"] > HARD_BRAKING).mean()), 2),
                     "learner_throttle": round(float(last["learner_throttle"].mean()), 2),
                     "learner_brake": round(float(last["learner_brake"].mean()), 2),
                     "expert_hard_for_s": round(run / FPS, 1)})
    return rows


def trace_table(evaluation: Path) -> pd.DataFrame:
    """The traces of an evaluation folder as one table in the store's layout: an episode per trace file,
    its steps numbered, and each row carrying the failure its episode ended with."""
    files = sorted((evaluation / TRACE_DIR).glob("*.parquet"))
    if not files:
        raise SystemExit(f"{evaluation / TRACE_DIR} holds no trace; run `urbandrive evaluate ... --trace --out {evaluation}`")
    parts = []
    for f in files:
        g = pd.read_parquet(f)
        parts.append(g.assign(episode=f.stem, step=np.arange(len(g)), failure=g["failure"].iloc[-1]))
    return pd.concat(parts, ignore_index=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("store", help="a store of on-policy episodes, or with --traces an evaluation folder")
    p.add_argument("--traces", action="store_true", help="read the evaluation folder's traces/")
    p.add_argument("--window", type=float, default=2.0, help="[s] before the end of each episode")
    args = p.parse_args()
    if args.traces:
        table = trace_table(Path(args.store))
    else:
        table = frame_table([Path(args.store)])
        table = table[~recovery_views(table)]
    rows = before_collisions(table, args.window)
    keys = ("speed_mean", "expert_brake", "expert_hard_share", "learner_throttle", "learner_brake", "expert_hard_for_s")
    summary = {k: round(float(np.mean([r[k] for r in rows])), 2) for k in keys} if rows else {}
    print(json.dumps({"store": args.store, "window_s": args.window, "episodes": int(table["episode"].nunique()),
                      "collisions": len(rows), "mean": summary, "per_episode": rows}, indent=1))


if __name__ == "__main__":
    main()
