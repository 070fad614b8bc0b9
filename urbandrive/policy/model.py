"""The CILRS-style conditional policy (Codevilla et al. 2019; sizes in FACTS.md).

image -> torchvision ResNet (fc removed; F = 512 features from the global average pool, or the last
feature map flattened, see ``PolicyConfig.pool``); speed / 12 m/s (or 0, see
``PolicyConfig.speed_input``) -> 1-128-128 MLP; concat (F + 128) -> 512 (the join); four command branches
512-256-256-3 (steer, throttle, brake) with dropout on their hidden layers; a speed branch
F-256-256-1 from the F image features. Pixels are scaled to [0, 1], no mean/std (as CILRS). ``heads``
takes the join, so test-time dropout runs the backbone once and only the heads K times.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path

import torch
import torchvision
from torch import nn

from urbandrive.errors import UrbanDriveError

BACKBONES = ("resnet18", "resnet34")
POOLS = ("avg", "flatten")
COMMANDS = 4
SPEED_NORM = 12.0  # [m/s] CILRS


@dataclass(frozen=True)
class PolicyConfig:
    backbone: str = "resnet18"  # resnet18 / resnet34
    image_size: int = 64  # [px] square input, the env's observation size
    dropout: float = 0.5  # on the branch hidden layers
    pretrained: str = ""  # path to a torchvision state dict of the backbone ("" = from scratch)
    speed_input: bool = True  # False: the measured speed is withheld (its MLP sees 0); the speed branch
    # still predicts it. An ablation of CILRS's inertia: a stopped car's speed says "stay stopped"
    pool: str = "avg"  # "avg": CILRS's global average pool (512 features); "flatten": the last feature
    # map kept whole (512 x 2 x 2 at 64 px), so the heads know where in the frame a thing is

    def __post_init__(self):
        if self.backbone not in BACKBONES:
            raise UrbanDriveError(f"unknown backbone {self.backbone!r}; choose from {', '.join(BACKBONES)}")
        if self.pool not in POOLS:
            raise UrbanDriveError(f"unknown pool {self.pool!r}; choose from {', '.join(POOLS)}")


def _mlp(sizes: list[int], dropout: float = 0.0) -> nn.Sequential:
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(itertools.pairwise(sizes)):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2:
            layers.append(nn.ReLU())
            if dropout:
                layers.append(nn.Dropout(dropout))
    return nn.Sequential(*layers)


def _feature_side(size: int) -> int:
    """Side [px] of a torchvision ResNet's last feature map for ``size`` px images: the stem's conv
    and max pool and layers 2-4 each halve it, rounding up (64 -> 2, 88 -> 3)."""
    for _ in range(5):
        size = (size - 1) // 2 + 1
    return size


class CILRS(nn.Module):
    def __init__(self, config: PolicyConfig):
        super().__init__()
        self.config = config
        resnet = getattr(torchvision.models, config.backbone)(weights=None)
        if config.pretrained:
            path = Path(config.pretrained)
            if not path.is_file():
                raise UrbanDriveError(f"--pretrained {path} does not exist")
            missing, _ = resnet.load_state_dict(torch.load(path, map_location="cpu"), strict=False)
            if [k for k in missing if not k.startswith("fc.")]:
                raise UrbanDriveError(f"{path} is not a {config.backbone} state dict (missing {missing[:3]} ...)")
        width = resnet.fc.in_features  # channels of the last feature map (512)
        resnet.fc = nn.Identity()
        if config.pool == "flatten":
            resnet.avgpool = nn.Identity()  # torchvision flattens the (512, h, w) map itself
            width *= _feature_side(config.image_size) ** 2
        self.backbone = resnet
        self.speed_in = nn.Sequential(_mlp([1, 128, 128]), nn.ReLU())
        self.join = nn.Sequential(nn.Linear(width + 128, 512), nn.ReLU())
        self.branches = nn.ModuleList(_mlp([512, 256, 256, 3], config.dropout) for _ in range(COMMANDS))
        self.speed_out = _mlp([width, 256, 256, 1], config.dropout)

    @staticmethod
    def prepare(image: torch.Tensor) -> torch.Tensor:
        """uint8 (B, H, W, 3) -> float (B, 3, H, W) in [0, 1]."""
        return image.permute(0, 3, 1, 2).float().div_(255.0)

    def encode(self, image: torch.Tensor, speed: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(join, image features) of uint8 images (B, H, W, 3) and speeds [m/s] (B,)."""
        if image.shape[1:3] != (self.config.image_size, self.config.image_size):
            raise UrbanDriveError(f"images are {tuple(image.shape[1:3])} px but the policy was made for "
                                  f"{self.config.image_size} px; use an env with image_size {self.config.image_size}")
        feats = self.backbone(self.prepare(image))
        measured = speed.float().view(-1, 1) / SPEED_NORM
        if not self.config.speed_input:
            measured = torch.zeros_like(measured)
        joint = self.join(torch.cat([feats, self.speed_in(measured)], dim=1))
        return joint, feats

    def heads(self, joint: torch.Tensor) -> torch.Tensor:
        """All branches: (B, COMMANDS, 3)."""
        return torch.stack([b(joint) for b in self.branches], dim=1)

    def forward(self, image, speed, command) -> dict:
        joint, feats = self.encode(image, speed)
        branches = self.heads(joint)
        picked = branches[torch.arange(len(command), device=branches.device), command.long()]
        return {"controls": picked, "branches": branches, "speed": self.speed_out(feats).squeeze(1) * SPEED_NORM}

    @torch.no_grad()
    def mc_dropout(self, image, speed, command, passes: int = 100) -> tuple[torch.Tensor, torch.Tensor]:
        """Test-time dropout (the paper's Unc): mean and variance per control over ``passes`` runs of
        the heads with dropout on; the backbone runs once. Returns two (B, 3) tensors."""
        was = self.training
        self.eval()
        joint, _ = self.encode(image, speed)
        for m in self.branches.modules():
            if isinstance(m, nn.Dropout):
                m.train()
        b = len(joint)
        rep = joint.repeat(passes, 1)  # (passes * B, 512)
        out = self.heads(rep).view(passes, b, COMMANDS, 3)
        out = out[:, torch.arange(b, device=out.device), command.long()]  # (passes, B, 3)
        self.train(was)
        return out.mean(0), out.var(0, unbiased=False)
