"""SafeDAgger's safety head (Zhang & Cho 2017): a small classifier on a trained policy's features that
says where the policy would depart from the expert, so that the expert drives there instead.

The head sees what the policy's command branches see - the join of its frozen backbone and speed
features - and the command, and gives the probability that the policy's controls, after the
drive-time rules, depart from the expert's label by a ``Gate``'s steer or pedal threshold (the rule
HG-DAgger's takeovers use, less the pose, which no image shows). It is trained on frames the caller
chooses (they should be frames the policy was not fitted to: the study gives D0's held-out episodes
with their recovery views), with the classes weighted to balance, and saved as ``safety.pt`` with the
path of its policy.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from torch import nn

from urbandrive.data.frames import FrameDataset, batch_loader
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.policy.checkpoint import checkpoint_file, load_policy
from urbandrive.policy.config import BRAKE_GAIN, Gate
from urbandrive.policy.model import CILRS, COMMANDS, load_torch_file
from urbandrive.policy.rules import drive_rules

FORMAT = "urbandrive-safety"
SAFETY_FILE = "safety.pt"
HIDDEN = 64  # units of the head's one hidden layer
LABELS = ["expert_steer", "expert_throttle", "expert_brake"]


class SafetyHead(nn.Module):
    """(policy join features, command) -> logit of "the policy departs from the expert here"."""

    def __init__(self, features: int):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(features + COMMANDS, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, 1))

    def forward(self, joint: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        onehot = nn.functional.one_hot(command.long(), COMMANDS).float()
        return self.net(torch.cat([joint, onehot], dim=1)).squeeze(1)


@torch.no_grad()
def policy_features(model: CILRS, images: torch.Tensor, speeds: torch.Tensor,
                    commands: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """The policy's join features (B, F) and commanded controls (B, 3), raw, of one batch."""
    joint, _ = model.encode(images, speeds)
    branches = model.heads(joint)
    return joint, branches[torch.arange(len(commands), device=branches.device), commands.long()]


def departures(controls: np.ndarray, labels: np.ndarray, gate: Gate, brake_gain: float = BRAKE_GAIN) -> np.ndarray:
    """Per frame, whether ``controls`` (raw policy outputs, (N, 3)) depart from ``labels`` by the gate,
    once the drive-time rules (with ``brake_gain``) have made them what the car would execute."""
    own = drive_rules(controls, brake_gain)
    return np.array([gate.departs(a, b, 0.0) for a, b in zip(own, labels, strict=True)], bool)


def train_safety(policy: Path, table: pd.DataFrame, out: Path, *, gate: Gate | None = None, steps: int = 400,
                 batch_size: int = 256, lr: float = 1e-3, seed: int = 0, device: str = "cpu",
                 brake_gain: float = BRAKE_GAIN) -> dict:
    """Fit a safety head for ``policy`` on the expert-labelled frames of ``table``; write ``out``
    (a ``safety.pt``) and return its summary: frames, share that depart, balanced accuracy on them.
    ``gate``: when the policy departs (default ``Gate()``); ``brake_gain``: the drive-time rules' one."""
    gate = gate or Gate()
    if table[LABELS].isna().any().any() or not len(table):
        raise UrbanDriveError("the safety head needs frames with expert labels (expert_* columns), and some")
    model, _ = load_policy(policy, device)
    joints, controls = [], []
    data = FrameDataset(table)
    for b in batch_loader(data, range(len(data)), 256):
        j, c = policy_features(model, b["image"].to(device), b["speed"].to(device), b["command"].to(device))
        joints.append(j.cpu())
        controls.append(c.cpu())
    joint, raw = torch.cat(joints), torch.cat(controls).numpy().astype(np.float64)
    target = torch.from_numpy(departures(raw, table[LABELS].to_numpy(), gate, brake_gain)).float()
    commands = torch.as_tensor(table["command"].to_numpy(copy=True))
    torch.manual_seed(seed)
    head = SafetyHead(joint.shape[1])
    positives = float(target.mean())
    weight = torch.tensor((1 - positives) / positives if 0 < positives < 1 else 1.0)
    loss_fn = nn.BCEWithLogitsLoss(pos_weight=weight)
    opt = torch.optim.Adam(head.parameters(), lr=lr)
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        idx = torch.from_numpy(rng.integers(0, len(target), batch_size))
        loss = loss_fn(head(joint[idx], commands[idx]), target[idx])
        opt.zero_grad()
        loss.backward()
        opt.step()
    with torch.no_grad():
        said = head(joint, commands) > 0
    hit = [float((said[target == k] == bool(k)).float().mean()) for k in (0, 1) if (target == k).any()]
    summary = {"frames": len(target), "departs_share": positives, "balanced_accuracy": float(np.mean(hit)),
               "unsafe_share": float(said.float().mean())}
    payload = {"format": FORMAT, "policy": str(checkpoint_file(Path(policy))), "features": joint.shape[1],
               "gate": dataclasses.asdict(gate), "state_dict": head.state_dict(), **summary}
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    atomic_write(Path(out), lambda p: torch.save(payload, p))
    return summary


class SafetyNet:
    """A policy with its safety head: ``unsafe`` says, per frame, whether the expert should drive."""

    def __init__(self, path: Path, device: str | torch.device = "cpu"):
        payload = load_torch_file(Path(path), f"safety head {path}")
        if not isinstance(payload, dict) or payload.get("format") != FORMAT:
            raise UrbanDriveError(f"{path} is not an urbandrive safety head (train one with train_safety)")
        self.device = torch.device(device)
        self.policy, _ = load_policy(Path(payload["policy"]), self.device)
        self.head = SafetyHead(payload["features"]).to(self.device).eval()
        self.head.load_state_dict(payload["state_dict"])

    @torch.no_grad()
    def unsafe(self, images: np.ndarray, speeds: np.ndarray, commands: np.ndarray) -> np.ndarray:
        """bool (B,) for uint8 images (B, H, W, 3), speeds [m/s] and commands."""
        img = torch.from_numpy(np.ascontiguousarray(images)).to(self.device)
        cmd = torch.as_tensor(np.array(commands, dtype=np.int64), device=self.device)
        spd = torch.as_tensor(np.array(speeds, dtype=np.float32), device=self.device)
        joint, _ = policy_features(self.policy, img, spd, cmd)
        return (self.head(joint, cmd) > 0).cpu().numpy()
