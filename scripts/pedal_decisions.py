"""Open-loop stop / go decisions of a policy on the held-out driven frames of a store.

The frames (no recovery views) of the episodes a training run held out (``split_episodes`` with the
training defaults: 10 %, split seed 0) are grouped by what the expert did - braking hard (> 0.5) while
moving (>= 1 m/s), braking a little, throttling, holding the car, starting - and per group the
policy's controls after the drive-time rules are averaged, with the shares of frames in which it brakes
(brake > 0.05, the threshold that makes a label a braking one), brakes hard (> 0.5) and goes (throttle
> 0.3).

    python -m scripts.pedal_decisions STORE POLICY

Prints one JSON object.

Makes docs/policy.md, "It brakes as gently as the expert, and never hard", "A brake gain at drive time" and
"The expert braked for cars behind it"; docs/study.md, "The brake's error squared".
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
from urbandrive.policy.config import TrainConfig
from urbandrive.policy.driver import drive_rules
from urbandrive.policy.train import BRAKING, HARD_BRAKING, MOVING, STARTING, split_episodes


def decision_groups(frames: pd.DataFrame) -> dict[str, np.ndarray]:
    """Masks of the frames by what the expert did (a frame may be in none, or in a braking and a going group)."""
    label = frames[list(LABELS)].to_numpy()
    moving = frames["speed"].to_numpy() >= MOVING
    return {
        "moving, the expert brakes hard": moving & (label[:, 2] > HARD_BRAKING),
        "moving, the expert brakes a little": moving & (label[:, 2] > BRAKING) & (label[:, 2] <= HARD_BRAKING),
        "moving, the expert throttles": moving & (label[:, 1] > STARTING),
        "standing, the expert holds the car": ~moving & (label[:, 2] > BRAKING),
        "standing, the expert starts": ~moving & (label[:, 1] > STARTING),
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("store")
    p.add_argument("policy", help="a run folder or a .pt checkpoint")
    args = p.parse_args()
    table = frame_table([Path(args.store)])
    defaults = TrainConfig()
    held = split_episodes(table, defaults.val_share, defaults.split_seed) & ~recovery_views(table)
    frames = table[held].reset_index(drop=True)
    pred = drive_rules(predict(Path(args.policy), frames))
    label = frames[list(LABELS)].to_numpy()
    out = {}
    for name, m in decision_groups(frames).items():
        if m.any():
            out[name] = {"frames": int(m.sum()), "label_throttle": round(float(label[m, 1].mean()), 2),
                         "label_brake": round(float(label[m, 2].mean()), 2),
                         "throttle": round(float(pred[m, 1].mean()), 2), "brake": round(float(pred[m, 2].mean()), 2),
                         "brakes": round(float(np.mean(pred[m, 2] > BRAKING)), 2),
                         "brakes_hard": round(float(np.mean(pred[m, 2] > HARD_BRAKING)), 2),
                         "goes": round(float(np.mean(pred[m, 1] > 0.3)), 2)}
    print(json.dumps({"store": args.store, "policy": args.policy, "held_out_frames": len(frames), "groups": out},
                     indent=1))


if __name__ == "__main__":
    main()
