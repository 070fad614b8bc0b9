"""Running a policy over stored frames: predictions (DART's errors) and dropout variance (Unc)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import torch

from urbandrive.data.frames import FrameDataset, batch_loader
from urbandrive.policy.checkpoint import load_policy

BATCH = 256


def _batches(table: pd.DataFrame):
    data = FrameDataset(table)
    yield from batch_loader(data, range(len(data)), BATCH)


def predict(policy: Path, table: pd.DataFrame, device: str = "cpu") -> np.ndarray:
    """The policy's controls (N, 3) on every frame of ``table`` (eval mode, no drive-time rules)."""
    model, _ = load_policy(policy, device)
    out = []
    with torch.no_grad():
        for b in _batches(table):
            out.append(model.controls(b["image"].to(device), b["speed"].to(device), b["command"].to(device)).cpu())
    return torch.cat(out).numpy().astype(np.float64)


def dropout_variance(policy: Path, table: pd.DataFrame, passes: int = 100, device: str = "cpu") -> np.ndarray:
    """Per frame: the variance of the commanded controls over ``passes`` dropout runs, max over controls."""
    model, _ = load_policy(policy, device)
    out = []
    for b in _batches(table):
        _, var = model.mc_dropout(b["image"].to(device), b["speed"].to(device), b["command"].to(device), passes)
        out.append(var.max(1).values.cpu())
    return torch.cat(out).numpy().astype(np.float64)
