"""The policy's and its training's typed configs: the one place their defaults are written (the CLI's
flags read them from here). No torch import, so a command's parser builds fast."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from urbandrive.env.config import EnvConfig
from urbandrive.errors import UrbanDriveError

BACKBONES = ("resnet18", "resnet34", "resnet")  # "resnet": sized by PolicyConfig.width / blocks
STAGES = 4  # residual stages of every backbone
POOLS = ("avg", "flatten")
BRAKE_GAIN = 3.0  # the network's brake is multiplied by this before CILRS's drive rules (1: CILRS's agent). Its
# L1-trained brake is timid where the learner drives into states the expert never enters (0.10 where the
# expert would brake 0.74); x 3 on the `quick` study's three final policies, paired on 300 dense Train
# episodes: 113 goals against 101 (50 won, 38 lost), and its CILRS+ 99 of 100 empty-road goals against 92
# (docs/policy.md, "A brake gain at drive time")


def check_brake_gain(value, what: str = "brake_gain") -> None:
    """Refuse a brake gain that is not a finite factor > 0, naming ``what`` it came from."""
    if not (isinstance(value, (int, float)) and not isinstance(value, bool) and 0.0 < value < float("inf")):
        raise UrbanDriveError(f"{what} {value!r}: a factor > 0 on the network's brake (1: CILRS's drive rules; "
                              f"default {BRAKE_GAIN:g})")


def _whole(x) -> bool:
    """An int that is not a bool."""
    return isinstance(x, int) and not isinstance(x, bool)


def _number(x) -> bool:
    """A real number that is not a bool (NaN is one: the range checks refuse it)."""
    return isinstance(x, (int, float)) and not isinstance(x, bool)


MAX_BATCH = 65_536  # frames a training batch (a batch of 64 px images this size is 800 MB)
MAX_WEIGHT = 1e6  # a frame weight factor above this drowns every other frame (and overflows float16 losses)
MAX_WIDTH = 256  # channels of the first stage (its last stage then has 2,048, as ResNet50's output)
MAX_BLOCKS = 36  # BasicBlocks in one stage (ResNet152's largest stage)


@dataclass(frozen=True)
class PolicyConfig:
    backbone: str = "resnet"  # resnet (sized by width / blocks), or torchvision's resnet18 / resnet34
    width: int = 16  # backbone "resnet": channels of the first residual stage (stages: w, 2w, 4w, 8w)
    blocks: tuple = (1, 1, 1, 1)  # backbone "resnet": BasicBlocks in each of the 4 stages (width 16,
    # blocks 1,1,1,1: 11 x ResNet18's training samples/s on 2 CPU cores, docs/policy.md). Both are
    # ignored by resnet18 / resnet34, whose sizes are fixed (64 and (2, 2, 2, 2) / (3, 4, 6, 3))
    image_size: int = EnvConfig.image_size  # [px] square input, the env's observation size
    dropout: float = 0.5  # on the branch hidden layers
    pretrained: str = ""  # path to a torchvision state dict of the backbone ("" = from scratch)
    speed_input: bool = True  # False: the measured speed is withheld (its MLP sees 0); the speed branch
    # still predicts it. An ablation of CILRS's inertia: a stopped car's speed says "stay stopped"
    pool: str = "avg"  # "avg": CILRS's global average pool (512 features; 8 x width for "resnet");
    # "flatten": the last feature map kept whole (512 x 2 x 2 at 64 px), so the heads know where in the
    # frame a thing is

    def __post_init__(self):
        if not (_number(self.dropout) and 0.0 <= self.dropout < 1.0):
            raise UrbanDriveError(f"dropout {self.dropout!r}: a share in [0, 1) of the branch layers' units")
        if not (_whole(self.image_size) and 16 <= self.image_size <= 512):
            raise UrbanDriveError(f"image_size {self.image_size!r}: a whole number of pixels in 16..512 (the data's)")
        if self.backbone not in BACKBONES:
            raise UrbanDriveError(f"unknown backbone {self.backbone!r}; choose from {', '.join(BACKBONES)}")
        if self.pool not in POOLS:
            raise UrbanDriveError(f"unknown pool {self.pool!r}; choose from {', '.join(POOLS)}")
        if not _whole(self.width) or not 4 <= self.width <= MAX_WIDTH:
            raise UrbanDriveError(f"width must be a whole number in 4..{MAX_WIDTH} (channels of the backbone's "
                                  f"first stage, e.g. 16 or 32; 64 is resnet18's), not {self.width!r}")
        if isinstance(self.blocks, list):  # TOML / JSON arrays
            object.__setattr__(self, "blocks", tuple(self.blocks))
        if (not isinstance(self.blocks, tuple) or len(self.blocks) != STAGES
                or not all(_whole(b) and 1 <= b <= MAX_BLOCKS for b in self.blocks)):
            raise UrbanDriveError(f"blocks must be {STAGES} whole numbers in 1..{MAX_BLOCKS} (BasicBlocks per "
                                  f"stage, e.g. (1, 1, 1, 1); resnet18's are (2, 2, 2, 2)), not {self.blocks!r}")


SCHEDULES = ("plateau", "cosine")
BRAKE_LOSSES = ("l1", "l2")


@dataclass(frozen=True)
class TrainConfig:
    epochs: int = 10
    steps: int = 0  # > 0: stop after this many optimiser steps (overrides epochs)
    batch_size: int = 120
    lr: float = 2e-4
    control_weights: tuple = (0.5, 0.45, 0.05)  # steer, throttle, brake
    brake_loss: str = "l1"  # the brake's error: "l1" (CILRS's: fits the median of the labels a frame could
    # have, no brake where the expert brakes hard less than half the time) or "l2" (squared: fits their mean)
    branch_weight: float = 0.95
    speed_weight: float = 0.05
    val_share: float = 0.1  # share of episodes held out
    plateau_patience: int = 1  # [epochs] without improvement before lr x plateau_factor
    plateau_factor: float = 0.1
    plateau_floor: float = 0.01  # the rate never falls below lr x this (without it, a long run with
    # keep = "last" cut 5e-4 to 5e-9 within 3,000 steps and stopped learning: docs/policy.md, run F)
    early_stop: int = 3  # [epochs] without improvement before stopping
    schedule: str = "plateau"  # the learning rate: "plateau" (lr x plateau_factor after plateau_patience epochs
    # without improvement) or "cosine" (from lr down to 0 along half a cosine over the run's steps, so the
    # last weights are not one noisy iterate of a constant rate)
    standstill_keep: float = 1.0  # share of standing frames (speed < train.STANDSTILL) drawn into each epoch:
    # most of them say "keep braking", which teaches a policy that a stopped car stays stopped
    keep: str = "best"  # policy.pt: "best" validation epoch, or "last" epoch (no early stop; lr plateau on
    # the training loss): on small data the validation loss of a few episodes says little about driving
    seed: int = 0  # initialisation, shuffling, dropout
    braking_weight: float = 1.0  # per-frame weight of frames in which the expert brakes while moving
    # (speed >= train.MOVING, brake label > train.BRAKING): few, and what BC gets most wrong (Prakash et al.)
    turning_weight: float = 1.0  # per-frame weight factor of frames in which the expert steers harder than
    # train.TURNING while moving: about 11 % of a D0, and a policy steers short of their labels
    start_weight: float = 1.0  # per-frame weight factor of frames in which the expert sets off (throttle
    # label > train.STARTING below train.MOVING): the expert waits many frames at a red light and sets off
    # in one or two, so a policy learns to wait and not to go (docs/policy.md, runs N, O, S)
    unseen_foe_weight: float = 1.0  # per-frame weight factor of frames whose expert label waits for a foe of
    # SUMO's that the image does not show (the store's ``unseen_foe``); 0 leaves them out
    ema: float = 0.0  # > 0: the saved policy holds an exponential moving average of the weights with this
    # decay per optimiser step (e.g. 0.999: about the last 1,000 steps), the decay ramped up as TensorFlow's
    # ExponentialMovingAverage ramps it with its step count, so a run's early weights soon weigh nothing;
    # the run's last weights go to raw.pt beside it. 0: the weights of the last step (or best epoch) as they are
    command_balance: float = 0.0  # 0: frames drawn as they come; 1: each command an equal share of every
    # epoch (as Learning by Cheating samples its commands); between: that mix of the two shares
    recovery: bool = True  # train on the recovery views of the data too (False: only frames driven from)
    augment: bool = False  # photometric augmentation of the training images (urbandrive/policy/augment.py)
    checkpoint_every: int = 0  # > 0: also save the policy every this many optimiser steps to
    # checkpoints/step_NNNNNNN.pt (learning curves)
    split_seed: int = 0  # which episodes are held out (a study keeps it fixed, so D0's held-out stay held out)
    loader_workers: int = -1  # -1: 0 on CPU (reads are cheap), 4 on CUDA
    device: str = "auto"  # auto / cpu / cuda

    def __post_init__(self):
        whole = {"epochs": 1, "steps": 0, "batch_size": 1, "plateau_patience": 0, "early_stop": 1, "seed": 0,
                 "split_seed": 0, "loader_workers": -1, "checkpoint_every": 0}  # the least each may be
        for name, least in whole.items():
            value = getattr(self, name)
            if not _whole(value) or value < least:
                raise UrbanDriveError(f"{name} {value!r}: a whole number >= {least}")
        if self.batch_size > MAX_BATCH:
            raise UrbanDriveError(f"batch_size {self.batch_size}: at most {MAX_BATCH:,} frames a batch")
        shares = {"val_share": (0.0, 1.0, "[0, 1): the share of episodes held out for validation"),
                  "plateau_factor": (0.0, 1.0, "(0, 1): the learning rate's cut when validation stalls"),
                  "plateau_floor": (0.0, 1.0, "[0, 1]: the least learning rate, as a share of lr")}
        for name, (low, high, what) in shares.items():
            value = getattr(self, name)
            inside = (low <= value < high if name == "val_share" else low < value < high if name == "plateau_factor"
                      else low <= value <= high) if _number(value) else False
            if not inside:
                raise UrbanDriveError(f"{name} {value!r}: a number in {what}")
        if not (_number(self.lr) and 0.0 < self.lr < float("inf")):
            raise UrbanDriveError(f"lr {self.lr!r}: a learning rate > 0, e.g. 2e-4")
        for name in ("branch_weight", "speed_weight"):
            if not (_number(getattr(self, name)) and 0.0 <= getattr(self, name) <= MAX_WEIGHT):
                raise UrbanDriveError(f"{name} {getattr(self, name)!r}: a loss weight in [0, {MAX_WEIGHT:g}]")
        if self.branch_weight + self.speed_weight <= 0:
            raise UrbanDriveError("branch_weight and speed_weight are both 0: nothing would be learned")
        if isinstance(self.control_weights, list):  # TOML / JSON arrays
            object.__setattr__(self, "control_weights", tuple(self.control_weights))
        w = self.control_weights
        if (not isinstance(w, tuple) or len(w) != 3 or not all(_number(x) and 0 <= x < float("inf") for x in w)
                or sum(w) <= 0):
            raise UrbanDriveError(f"control_weights {w!r}: 3 weights >= 0 (steer, throttle, brake), not all 0")
        for name in ("braking_weight", "turning_weight", "start_weight"):
            if not (_number(getattr(self, name)) and 0.0 < getattr(self, name) <= MAX_WEIGHT):
                raise UrbanDriveError(f"{name} {getattr(self, name)}: a weight > 0 and <= {MAX_WEIGHT:g}")
        if not (_number(self.unseen_foe_weight) and 0.0 <= self.unseen_foe_weight <= MAX_WEIGHT):
            raise UrbanDriveError(f"unseen_foe_weight {self.unseen_foe_weight}: a weight in [0, {MAX_WEIGHT:g}] "
                                  "(0: leave the frames out)")
        if not (_number(self.ema) and 0.0 <= self.ema < 1.0):
            raise UrbanDriveError(f"ema {self.ema}: a decay per step in [0, 1), e.g. 0.999 (0: no averaging)")
        if not (_number(self.standstill_keep) and 0.0 < self.standstill_keep <= 1.0):
            raise UrbanDriveError(f"standstill_keep {self.standstill_keep}: a share in (0, 1]")
        if not (_number(self.command_balance) and 0.0 <= self.command_balance <= 1.0):
            raise UrbanDriveError(f"command_balance {self.command_balance}: a share in [0, 1]")
        if self.brake_loss not in BRAKE_LOSSES:
            raise UrbanDriveError(f"brake_loss {self.brake_loss!r}: choose one of {', '.join(BRAKE_LOSSES)}")
        if self.schedule not in SCHEDULES:
            raise UrbanDriveError(f"schedule {self.schedule!r}: choose one of {', '.join(SCHEDULES)}")
        if self.keep not in ("best", "last"):
            raise UrbanDriveError(f"keep {self.keep!r}: choose best (validation) or last (final epoch)")


@dataclass(frozen=True)
class Gate:
    """HG-DAgger's takeover rule. The learner departs from the expert when its steer differs from the
    label by more than ``steer``, its pedal (throttle - brake, in [-1, 1]) by more than ``pedal`` (it
    goes where the expert brakes, or stands where the expert goes), or the car is more than ``lateral``
    [m] off the route's centre line; the expert then drives until all three are below ``back`` x their
    thresholds."""

    steer: float = 0.3
    pedal: float = 0.6
    lateral: float = 1.0  # [m]
    back: float = 0.5

    def __post_init__(self):
        if not all(_number(x) and 0 < x < float("inf") for x in (self.steer, self.pedal, self.lateral)) or not (
                _number(self.back) and 0 < self.back <= 1):
            raise UrbanDriveError(f"takeover gate {self}: thresholds must be > 0 and back in (0, 1]")

    def departs(self, learner: Sequence[float], expert: Sequence[float], lateral: float, scale: float = 1.0) -> bool:
        """Whether ``learner`` (controls after the drive-time rules) departs from ``expert`` ([steer,
        throttle, brake] each) at ``lateral`` [m] off the centre line, every threshold times ``scale``."""
        pedal = (learner[1] - learner[2]) - (expert[1] - expert[2])
        return bool(abs(learner[0] - expert[0]) > self.steer * scale or abs(pedal) > self.pedal * scale
                    or abs(lateral) > self.lateral * scale)
