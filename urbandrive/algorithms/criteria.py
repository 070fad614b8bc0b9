"""Critical-state criteria and the threshold rule of Eq. 3 (Prakash et al. 2020, Section 3.3).

Every criterion scores frames of a frame table; a frame is critical when its score H(s) exceeds
alpha * max H over the candidate frames (Eq. 3). alpha is calibrated on the first iteration so that a
target share of the frames is kept, then held fixed.

- ``ae_b``: |learner brake - expert brake| on on-policy frames (the paper's best);
- ``ae_all``: mean |learner - expert| over steer, throttle, brake;
  both score the control the car executes: the learner's recorded prediction (the network's output
  clipped to the action box) through the drive-time rules (``urbandrive.policy.rules.drive_rules``:
  the brake times ``brake_gain``, then CILRS's brake rules), as the paper's learner braked with
  CILRS's rules applied - not the raw network brake, which a gain of 3 makes a third of what the car does;
- ``unc``: test-time dropout variance of the prediction (max over the controls), scored with the
  policy by ``urbandrive.algorithms.scoring``;
- ``rank``: expert-driven frames ranked by the policy's CILRS loss against the expert label (the
  training loss, so the network's own output);
- ``it``: intersections and turns, i.e. frames whose command is not follow-lane (score 1, else 0).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from urbandrive.env.route import FOLLOW
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.rules import drive_rules

CRITERIA = ("ae_b", "ae_all", "unc", "rank", "it")
CONTROL_WEIGHTS = np.array([0.5, 0.45, 0.05])  # CILRS per-control loss weights (Codevilla et al. 2019)
_LEARNER = ["learner_steer", "learner_throttle", "learner_brake"]
_EXPERT = ["expert_steer", "expert_throttle", "expert_brake"]


def check_criterion(name: str) -> str:
    if name not in CRITERIA:
        raise UrbanDriveError(f"unknown criterion {name!r}; choose from {', '.join(CRITERIA)}")
    return name


def _errors(frames: pd.DataFrame, brake_gain: float | None) -> np.ndarray:
    """|learner - expert| per control (N, 3): the learner's prediction as recorded, or with ``brake_gain``
    through the drive-time rules (what the car executes)."""
    learner, expert = frames[_LEARNER].to_numpy(np.float64), frames[_EXPERT].to_numpy(np.float64)
    if np.isnan(learner).any() or np.isnan(expert).any():
        raise UrbanDriveError("error-based criteria need frames with both the learner's prediction and the "
                              "expert's label (collect them with a labelling policy driver)")
    if brake_gain is not None:
        learner = drive_rules(learner, brake_gain)
    return np.abs(learner - expert)


def score(frames: pd.DataFrame, criterion: str, uncertainty: np.ndarray | None = None, *,
          brake_gain: float) -> np.ndarray:
    """H(s) of every frame. ``unc`` needs ``uncertainty`` (per-frame dropout variance); ``brake_gain``:
    the drive-time rules' gain the learner drove with (``ae_b`` and ``ae_all`` score executed controls)."""
    check_criterion(criterion)
    if criterion == "ae_b":
        return _errors(frames, brake_gain)[:, 2]
    if criterion == "ae_all":
        return _errors(frames, brake_gain).mean(axis=1)
    if criterion == "rank":
        return _errors(frames, None) @ CONTROL_WEIGHTS
    if criterion == "it":
        return (frames["command"].to_numpy() != FOLLOW).astype(np.float64)
    if uncertainty is None or len(uncertainty) != len(frames):
        raise UrbanDriveError("the unc criterion needs one dropout variance per frame")
    return np.asarray(uncertainty, dtype=np.float64)


def calibrate(h: np.ndarray, share: float) -> float:
    """alpha of Eq. 3 such that about ``share`` of the frames have H > alpha * max H."""
    if not 0 < share < 1:
        raise UrbanDriveError(f"the target share must be in (0, 1), got {share}")
    top = float(np.max(h)) if len(h) else 0.0
    if top <= 0:
        return 1.0  # nothing scores above zero: keep nothing
    threshold = float(np.quantile(h, 1.0 - share))
    if threshold >= top:  # ties at the top (e.g. the 0/1 IT score): keep exactly the top group
        return float(np.nextafter(threshold, -np.inf) / top) if threshold > 0 else 0.0
    return threshold / top


def critical(h: np.ndarray, alpha: float) -> np.ndarray:
    """Mask of the critical frames: H(s) > alpha * max H (Eq. 3)."""
    if not len(h):
        return np.zeros(0, bool)
    return h > alpha * float(np.max(h))
