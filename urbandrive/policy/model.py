"""The CILRS-style conditional policy (Codevilla et al. 2019; sizes as in its code, coiltraine).

image -> ResNet (fc removed): torchvision's resnet18 / resnet34, or ``backbone="resnet"``: the same
stem (7x7 conv stride 2, 3x3 max pool) and BasicBlocks with ``PolicyConfig.width`` channels in its
first stage (w, 2w, 4w, 8w; strides 1, 2, 2, 2) and ``PolicyConfig.blocks`` blocks per stage (width
64, blocks (2, 2, 2, 2) has resnet18's layers); F = 8w features from the global average pool (512 for
resnet18 / 34), or the last feature map flattened (8w x side x side, see ``PolicyConfig.pool``);
speed / 12 m/s (or 0, see ``PolicyConfig.speed_input``) -> 1-128-128 MLP; concat (F + 128) -> 512
(the join); four command branches 512-256-256-3 (steer, throttle, brake) with dropout on their
hidden layers; a speed branch F-256-256-1 from the F image features. Pixels are scaled to [0, 1], no
mean/std (as CILRS). ``heads`` takes the join, so test-time dropout runs the backbone once and only the
heads K times; ``forward`` runs only each frame's commanded branch.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import torch
import torchvision
from torch import nn

from urbandrive.errors import UrbanDriveError
from urbandrive.policy.config import PolicyConfig

COMMANDS = 4
SPEED_NORM = 12.0  # [m/s] CILRS


def load_torch_file(source, what: str, kind: str = "torch file") -> object:
    """``torch.load`` with ``weights_only=True`` (tensors, numbers, strings and containers only, so a
    file from elsewhere, or bytes shipped between machines, cannot run code), on the CPU; a damaged or
    foreign file is an UrbanDriveError naming ``what`` (not a readable ``kind``)."""
    try:
        return torch.load(source, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises several types for a damaged or foreign file
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise UrbanDriveError(f"{what} is not a readable {kind} ({first})") from exc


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
    """Side [px] of a ResNet backbone's last feature map for ``size`` px images: the stem's conv
    and max pool and layers 2-4 each halve it, rounding up (64 -> 2, 88 -> 3)."""
    for _ in range(5):
        size = (size - 1) // 2 + 1
    return size


class ResNet(nn.Module):
    """torchvision's ResNet with BasicBlocks sized by ``width`` (channels of stage 1; stages w, 2w, 4w,
    8w) and ``blocks`` (per stage), built from torchvision's own parts with its layer names and
    initialisation, so width 64, blocks (2, 2, 2, 2) is resnet18 less fc (and loads its state dict).
    ``fc`` is the identity: the output is (B, 8w) after the average pool, or the flattened map without it."""

    def __init__(self, width: int, blocks: tuple):
        super().__init__()
        from torchvision.models.resnet import BasicBlock, conv1x1

        self.conv1 = nn.Conv2d(3, width, kernel_size=7, stride=2, padding=3, bias=False)
        self.bn1 = nn.BatchNorm2d(width)
        self.relu = nn.ReLU(inplace=True)
        self.maxpool = nn.MaxPool2d(kernel_size=3, stride=2, padding=1)
        inplanes = width
        for i, n in enumerate(blocks):
            planes, stride = width * 2**i, 1 if i == 0 else 2
            down = None
            if stride != 1 or inplanes != planes:
                down = nn.Sequential(conv1x1(inplanes, planes, stride), nn.BatchNorm2d(planes))
            layer = [BasicBlock(inplanes, planes, stride, down)] + [BasicBlock(planes, planes) for _ in range(n - 1)]
            setattr(self, f"layer{i + 1}", nn.Sequential(*layer))
            inplanes = planes
        self.avgpool = nn.AdaptiveAvgPool2d((1, 1))
        self.fc = nn.Identity()
        self.out_channels = inplanes  # 8w
        for m in self.modules():  # as torchvision.models.ResNet
            if isinstance(m, nn.Conv2d):
                nn.init.kaiming_normal_(m.weight, mode="fan_out", nonlinearity="relu")
            elif isinstance(m, nn.BatchNorm2d):
                nn.init.constant_(m.weight, 1)
                nn.init.constant_(m.bias, 0)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.maxpool(self.relu(self.bn1(self.conv1(x))))
        x = self.layer4(self.layer3(self.layer2(self.layer1(x))))
        return self.fc(torch.flatten(self.avgpool(x), 1))


def _backbone(config: PolicyConfig) -> tuple[nn.Module, int]:
    """The backbone of ``config`` with fc removed (``config.pretrained`` loaded) and the channels of its
    last feature map."""
    if config.backbone == "resnet":
        net, what = ResNet(config.width, config.blocks), f"resnet of width {config.width}, blocks {config.blocks}"
    else:
        net, what = getattr(torchvision.models, config.backbone)(weights=None), config.backbone
    if config.pretrained:
        path = Path(config.pretrained)
        if not path.is_file():
            raise UrbanDriveError(f"--pretrained {path} does not exist")
        loaded = load_torch_file(path, f"--pretrained {path}", kind="torch state dict")
        if not isinstance(loaded, dict) or not all(isinstance(v, torch.Tensor) for v in loaded.values()):
            raise UrbanDriveError(f"--pretrained {path} is not a state dict of tensors (e.g. torchvision's "
                                  "resnet18 weights file)")
        state = {k: v for k, v in loaded.items() if not k.startswith("fc.")}
        try:
            missing, unexpected = net.load_state_dict(state, strict=False)
        except RuntimeError as exc:  # a tensor of another shape
            raise UrbanDriveError(f"{path} does not fit a {what}: {str(exc).splitlines()[-1].strip()}; give the "
                                  "state dict of a backbone of the same width and blocks") from None
        missing = [k for k in missing if not k.startswith("fc.")]
        if missing or unexpected:
            raise UrbanDriveError(f"{path} is not a {what} state dict (missing {missing[:3]}, unexpected "
                                  f"{unexpected[:3]} ...); give one of the same backbone, width and blocks")
    if config.backbone == "resnet":
        return net, net.out_channels
    channels = net.fc.in_features  # 512
    net.fc = nn.Identity()
    return net, channels


class CILRS(nn.Module):
    def __init__(self, config: PolicyConfig):
        super().__init__()
        self.config = config
        resnet, width = _backbone(config)  # width: channels of the last feature map (512 for resnet18 / 34)
        if config.pool == "flatten":
            resnet.avgpool = nn.Identity()  # the forward flattens the (C, h, w) map itself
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
        """``controls`` (B, 3) of each frame's commanded branch and the predicted ``speed`` [m/s] (B,)."""
        joint, feats = self.encode(image, speed)
        return {"controls": self.commanded(joint, command), "speed": self.speed_out(feats).squeeze(1) * SPEED_NORM}

    def controls(self, image, speed, command) -> torch.Tensor:
        """``forward``'s controls alone (what driving needs: the speed branch is not run)."""
        return self.commanded(self.encode(image, speed)[0], command)

    def commanded(self, joint: torch.Tensor, command: torch.Tensor) -> torch.Tensor:
        """(B, 3) controls of each frame's commanded branch. Each branch runs on its own command's
        frames only (what ``heads`` would give, picked), which cuts the heads' cost, and their dropout
        draws, by the number of branches."""
        command = command.long()
        controls = joint.new_zeros(len(command), 3)
        for k, branch in enumerate(self.branches):
            rows = torch.nonzero(command == k).squeeze(1)
            if len(rows):
                controls = controls.index_copy(0, rows, branch(joint[rows]))
        return controls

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
