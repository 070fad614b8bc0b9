"""A learned driver's member: its checkpoints loaded on one device, predicting together (in the
driver's own process, or in the one that answers lockstep workers: ``urbandrive.policy.batched``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from urbandrive.errors import UrbanDriveError
from urbandrive.policy.checkpoint import load_policy
from urbandrive.policy.model import CILRS


class Ensemble:
    """Averages the controls of several policies (one policy = that policy)."""

    def __init__(self, models: list[CILRS], device: torch.device):
        if not models:
            raise UrbanDriveError("an ensemble needs at least one policy")
        sizes = {m.config.image_size for m in models}
        if len(sizes) > 1:
            raise UrbanDriveError(f"ensemble members expect different image sizes {sorted(sizes)}")
        self.models, self.device = models, device
        self.image_size = sizes.pop()

    @torch.no_grad()
    def predict(self, images: np.ndarray, speeds: np.ndarray, commands: np.ndarray) -> np.ndarray:
        """Raw (unclipped) mean controls (B, 3) for uint8 images (B, H, W, 3), speeds [m/s], commands."""
        img = torch.from_numpy(np.ascontiguousarray(images)).to(self.device)
        spd = torch.as_tensor(speeds, dtype=torch.float32, device=self.device)
        cmd = torch.as_tensor(commands, dtype=torch.long, device=self.device)
        outs = [m.controls(img, spd, cmd) for m in self.models]
        return torch.stack(outs).mean(0).float().cpu().numpy()


def load_ensemble(runs: tuple[str, ...], device: str | torch.device = "cpu") -> Ensemble:
    return Ensemble([load_policy(Path(r), device)[0] for r in runs], torch.device(device))
