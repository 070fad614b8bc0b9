"""Open-loop decisions of a policy on the standing frames of a store (its own training data, typically).

Every frame below 0.1 m/s, driven or recovery view, is grouped by what the expert did there and where
the view was moved (``view_ahead``): the driven frames in which it holds the car or sets off, the views
moved more than 2 m back / forward, and those within 2 m. Per group: the expert's mean throttle and
brake, the policy's after CILRS's drive-time rules, and the share of frames in which the policy goes
(throttle > 0.3).

    python -m scripts.standing_decisions STORE POLICY

Prints one JSON object.

Makes docs/policy.md, runs SP, BAR and MIX (a policy's decisions on standing frames).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.algorithms.scoring import predict
from urbandrive.data.frames import LABELS, frame_table
from urbandrive.data.store import recovery_views
from urbandrive.policy.driver import drive_rules
from urbandrive.policy.train import BRAKING, STARTING

STANDING = 0.1  # [m/s]
MOVED = 2.0  # [m] a view moved farther than this along the heading counts as moved back / forward


def groups(frames: pd.DataFrame) -> dict[str, np.ndarray]:
    """Masks over ``frames`` (standing ones, with ``view_ahead`` and the expert's labels)."""
    views = recovery_views(frames)
    ahead = frames["view_ahead"].to_numpy()
    holds, starts = frames["expert_brake"].to_numpy() > BRAKING, frames["expert_throttle"].to_numpy() > STARTING
    return {
        "driven, the expert holds the car": ~views & holds,
        "driven, the expert sets off": ~views & starts,
        f"views moved > {MOVED:g} m back, the expert goes": views & (ahead < -MOVED) & starts,
        f"views moved > {MOVED:g} m back, the expert holds": views & (ahead < -MOVED) & holds,
        f"views moved > {MOVED:g} m forward, the expert holds": views & (ahead > MOVED) & holds,
        f"views within {MOVED:g} m, the expert goes": views & (np.abs(ahead) <= MOVED) & starts,
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("store")
    p.add_argument("policy", help="a run folder or a .pt checkpoint")
    args = p.parse_args()
    table = frame_table([Path(args.store)])
    frames = table[table["speed"] < STANDING].reset_index(drop=True)
    pred = drive_rules(predict(Path(args.policy), frames))
    label = frames[list(LABELS)].to_numpy()
    out = {}
    for name, m in groups(frames).items():
        if m.any():
            out[name] = {"frames": int(m.sum()), "label_throttle": round(float(label[m, 1].mean()), 2),
                         "label_brake": round(float(label[m, 2].mean()), 2),
                         "policy_throttle": round(float(pred[m, 1].mean()), 2),
                         "policy_brake": round(float(pred[m, 2].mean()), 2),
                         "policy_goes": round(float((pred[m, 1] > STARTING).mean()), 2)}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
