"""Training the conditional policy on a frame table (CILRS's loss and optimiser, Codevilla et al. 2019).

L1 on the commanded branch (the brake's error squared with ``brake_loss`` "l2"), per-control weights
steer 0.5 / throttle 0.45 / brake 0.05, branch loss weight 0.95 and speed loss 0.05, optional
per-frame weights (and factors on frames where the expert brakes, or steers hard, while moving, sets
off, or waits for a foe the image does not show), optional command-balanced epochs
(``command_balance``), recovery views in or out (``recovery``), optional photometric augmentation, an
optional moving average of the weights (``ema``); Adam (lr 2e-4, its fused kernel) with the learning
rate x0.1 when validation stalls; validation frames are whole episodes; early stopping.
Every epoch writes ``last.pt`` (model, optimiser, scheduler, counters), so an interrupted run resumes
at the epoch it was in and, epochs being seeded by (seed, epoch), ends where the uninterrupted run
would.
"""

from __future__ import annotations

import csv
import dataclasses
import hashlib
import json
import time
import warnings
import zlib
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
import torch
from torch.optim.swa_utils import AveragedModel
from tqdm import tqdm

from urbandrive.data.frames import FrameDataset, batch_loader
from urbandrive.data.inspect import verify
from urbandrive.data.store import recovery_views, sha256
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, read_json, writable_folder
from urbandrive.policy.augment import Augment
from urbandrive.policy.checkpoint import (
    DIVERGED_FILE,
    POLICY_FILE,
    agreed_camera,
    checkpoint_file,
    load_policy,
    save_policy,
)
from urbandrive.policy.config import TrainConfig
from urbandrive.policy.model import CILRS, COMMANDS, SPEED_NORM, PolicyConfig, load_torch_file
from urbandrive.resume import refuse_without_resume

if TYPE_CHECKING:
    from torch.utils.data import DataLoader
    from torch.utils.tensorboard import SummaryWriter

LAST_FILE = "last.pt"
RAW_FILE = "raw.pt"  # with TrainConfig.ema: the weights as trained, beside the averaged policy.pt
CHECKPOINTS = "checkpoints"  # folder of the run's step checkpoints (TrainConfig.checkpoint_every)
STANDSTILL = 0.1  # [m/s] below this a frame counts as standing
MOVING, BRAKING = 1.0, 0.05  # [m/s], brake label: a frame of braking while moving (braking_weight)
HARD_BRAKING = 0.5  # brake label above which a frame counts as braking hard (the probes in scripts/)
TURNING = 0.3  # |steer label| above this while moving: a frame of a turn (turning_weight)
STARTING = 0.3  # throttle label above this below MOVING: a frame in which the expert sets off (start_weight)
AUGMENT = Augment()
METRICS = ("epoch", "step", "lr", "train_loss", "val_loss", "val_control_l1", "samples_per_s")


def camera_config(roots) -> dict:
    """The camera settings (CAMERA_KEYS) of the stores at ``roots``; they must agree (``agreed_camera``)."""
    from urbandrive.data.store import EpisodeStore

    return agreed_camera({r: EpisodeStore.open(Path(r)).meta["env"] for r in sorted(set(roots))},
                         "training stores were collected")


def pick_device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name.startswith("cuda") and not torch.cuda.is_available():
        raise UrbanDriveError("--device cuda: no CUDA device here; use --device auto or cpu")
    if name not in ("cpu",) and not name.startswith("cuda"):
        raise UrbanDriveError(f"unknown device {name!r}; use auto, cpu or cuda")
    return torch.device(name)


def split_episodes(table: pd.DataFrame, share: float, seed: int) -> np.ndarray:
    """Boolean mask of validation rows: whole episodes, chosen by a seeded hash of (store name, episode),
    so the split does not depend on where the stores are (a study run in another folder splits alike)."""
    if share <= 0:
        return np.zeros(len(table), bool)
    keys = (table["dataset"].astype(str) + "/" + table["episode"].astype(str)).to_numpy()
    uniq, inverse = np.unique(keys, return_inverse=True)
    score = np.array([zlib.crc32(f"{seed}:{k}".encode()) / 2**32 for k in uniq])
    val = score < share
    if val.all() or (not val.any() and len(uniq) > 1):
        val = np.zeros(len(uniq), bool)
        val[np.argmin(score)] = True  # at least one episode each way
    if len(uniq) == 1:
        val[:] = False
    return val[inverse]


def epoch_frames(train_idx: np.ndarray, speed: np.ndarray, keep: float, seed: int) -> np.ndarray:
    """The frames of one epoch: every moving frame of ``train_idx`` and a seeded draw of ``keep`` of
    its standing ones (a new draw each epoch, so all of them are seen over a run)."""
    if keep >= 1.0:
        return train_idx
    standing = speed[train_idx] < STANDSTILL
    still = train_idx[standing]
    drawn = np.random.default_rng(seed).choice(still, size=round(keep * len(still)), replace=False)
    return np.sort(np.concatenate([train_idx[~standing], drawn]))


def command_shares(command: np.ndarray, balance: float) -> np.ndarray:
    """(COMMANDS,) target share of each command in an epoch: the natural shares of ``command`` mixed
    with equal ones by ``balance``; a command without frames gets none."""
    counts = np.bincount(command, minlength=COMMANDS).astype(np.float64)
    present = counts > 0
    equal = present / present.sum()
    return (1 - balance) * counts / counts.sum() + balance * equal


def balanced_order(frames: np.ndarray, command: np.ndarray, balance: float, seed: int) -> np.ndarray:
    """One epoch's draw of len(``frames``) frames (with replacement) in which each command holds its
    ``command_shares`` share; ``command`` is per dataset row."""
    cmd = command[frames]
    share = command_shares(cmd, balance)
    counts = np.bincount(cmd, minlength=COMMANDS)
    p = share[cmd] / np.maximum(counts[cmd], 1)
    return np.random.default_rng(seed).choice(frames, size=len(frames), replace=True, p=p / p.sum())


def frame_weights(speed: np.ndarray, labels: np.ndarray, weight: np.ndarray, config: TrainConfig) -> np.ndarray:
    """Per-frame loss weights: ``weight`` times ``braking_weight`` where the expert brakes while moving,
    times ``turning_weight`` where it steers harder than TURNING while moving, times ``start_weight``
    where it sets off (throttle above STARTING below MOVING). ``speed`` [m/s] and ``labels`` (N, 3)
    [steer, throttle, brake] per frame."""
    moving = speed >= MOVING
    out = np.where(moving & (labels[:, 2] > BRAKING), weight * config.braking_weight, weight)
    out = np.where(moving & (np.abs(labels[:, 0]) > TURNING), out * config.turning_weight, out)
    return np.where(~moving & (labels[:, 1] > STARTING), out * config.start_weight, out)


def loss_fn(out: dict, batch: dict, cfg: TrainConfig, device) -> tuple[torch.Tensor, torch.Tensor]:
    """(weighted loss, per-frame control L1) of a batch; the brake's error squared with
    ``brake_loss`` "l2"."""
    w = torch.tensor(cfg.control_weights, device=device)
    error = out["controls"] - batch["target"]  # (B, 3), the commanded branch only
    control = error.abs()
    fitted = control if cfg.brake_loss == "l1" else torch.cat([control[:, :2], error[:, 2:].square()], dim=1)
    speed = (out["speed"] - batch["speed"]).abs() / SPEED_NORM  # in CILRS's normalised units
    per_frame = (fitted * w).sum(1) * cfg.branch_weight + cfg.speed_weight * speed
    weight = batch["weight"]
    return (per_frame * weight).sum() / weight.sum(), control.mean(1)


def weight_average(model: CILRS, decay: float) -> AveragedModel:
    """An exponential moving average of ``model``'s weights and BatchNorm statistics, updated by
    ``update_parameters(model)`` after each optimiser step. The n-th update uses the decay
    min(``decay``, (1 + n) / (10 + n)), TensorFlow's ExponentialMovingAverage ramp, so the weights a
    run starts from (random, or the previous iteration's policy) weigh next to nothing after a few
    hundred steps."""
    def update(averaged: list, current: list, n: torch.Tensor) -> None:  # one device and dtype a call
        if not averaged[0].is_floating_point():  # BatchNorm's batch counters
            torch._foreach_copy_(averaged, current)
            return
        d = torch.clamp((1.0 + n) / (10.0 + n), max=decay)  # a tensor on the model's device: no sync per step
        torch._foreach_mul_(averaged, d)  # a = d a + (1 - d) c, each a kernel over all tensors, not one each
        torch._foreach_add_(averaged, torch._foreach_mul(current, 1.0 - d))

    return AveragedModel(model, multi_avg_fn=update, use_buffers=True)


def optimiser_for(model: CILRS, lr: float, device: torch.device) -> torch.optim.Adam:
    """Adam with its fused kernel on the CPU and CUDA (one pass over every parameter instead of a
    loop of small ops: 6-8 % of a CPU step of the default model, scripts/train_step_variants.py)."""
    return torch.optim.Adam(model.parameters(), lr=lr, fused=device.type in ("cpu", "cuda"))


def _drop_last(frames: int, batch_size: int) -> bool:
    """Whether an epoch's loader drops its last, short batch: only when a full batch remains."""
    return frames > batch_size


def _to(batch: dict, device) -> dict:
    return {k: v.to(device, non_blocking=True) for k, v in batch.items()}


def _evaluate(model, loader, cfg, device) -> tuple[float, float]:
    model.eval()
    total = l1 = n = 0.0
    with torch.no_grad():
        for batch in loader:
            batch = _to(batch, device)
            out = model(batch["image"], batch["speed"], batch["command"])
            loss, control = loss_fn(out, batch, cfg, device)
            total += float(loss) * len(control)
            l1 += float(control.sum())
            n += len(control)
    model.train()
    return total / max(n, 1), l1 / max(n, 1)


def data_digest(table: pd.DataFrame) -> str:
    """A digest of which frames ``table`` holds and their weights: (store name, episode, frame, shard
    checksum, weight) per row, not where the stores lie, so a run on moved stores resumes."""
    columns = [c for c in ("dataset", "episode", "frame", "shard_sha256", "weight") if c in table]
    rows = pd.util.hash_pandas_object(table[columns], index=False).to_numpy()
    return hashlib.sha256(rows.tobytes()).hexdigest()


def file_digest(path: Path | None) -> str | None:
    """The sha256 of the checkpoint file ``path`` (a run folder's policy.pt) names, or None."""
    return None if path is None else sha256(checkpoint_file(path))


RESUMABLE = ("device", "loader_workers")  # TrainConfig fields a resume may change: where it runs, not what


def check_resume(out: Path, meta: dict) -> None:
    """A run in ``out`` continues only with what it began with (its ``train.json``): every setting of
    ``meta`` (the train, policy and env configs, the data, the --init checkpoint) but RESUMABLE; a
    change is an UrbanDriveError naming it. A key the recorded run lacks (an older urbandrive's) is
    not checked."""
    fix = "resume with the settings it began with, or train in another --out"
    have = read_json(out / "train.json", "the run's settings", f"move {out} away and train again")
    for block in ("train", "policy", "env"):
        was, now = have.get(block), json.loads(json.dumps(meta[block]))
        if not isinstance(was, dict):
            raise UrbanDriveError(f"{out / 'train.json'} lacks its {block!r} settings; {fix}")
        for key in sorted(set(was) & set(now)):
            if was[key] != now[key] and key not in RESUMABLE and key != "init":
                what = {"data": "the training data (stores, episodes or frame weights)",
                        "init_sha256": "the --init checkpoint"}.get(key, f"{block}.{key}")
                shown = "" if key in ("data", "init_sha256") else f": {was[key]!r} then, {now[key]!r} now"
                raise UrbanDriveError(f"{out} was begun with other settings ({what} differs{shown}); {fix}")


def nonfinite(model: torch.nn.Module) -> list[str]:
    """The names of ``model``'s floating-point tensors (weights, BatchNorm statistics) that hold NaN or inf."""
    return [k for k, v in model.state_dict().items() if v.is_floating_point() and not torch.isfinite(v).all()]


def _diverged(what: str, step: int, out: Path, table: pd.DataFrame, config: TrainConfig) -> UrbanDriveError:
    stores = ", ".join(sorted(map(str, table["root"].unique()))) if "root" in table else "the training table"
    weights = {k: getattr(config, k) for k in ("braking_weight", "turning_weight", "start_weight",
                                               "unseen_foe_weight") if getattr(config, k) != 1.0}
    lower = f" or the frame weights {weights}" if weights else ""
    line = (f"training diverged: {what} at step {step} of {out} (data {stores}); no policy was saved from it. Lower "
            f"--lr (now {config.lr:g}){lower}, check the data with `urbandrive data check {stores.split(', ')[0]}`, "
            "and train again in a new --out")
    # the mark that keeps an earlier epoch's policy.pt from passing for the run's (read_checkpoint)
    atomic_write(out / DIVERGED_FILE, lambda p: p.write_text(json.dumps({"step": step, "what": what, "error": line})))
    return UrbanDriveError(line)


def _write_csv(path: Path, rows: list[dict]) -> None:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=METRICS)
        w.writeheader()
        w.writerows(rows)


@dataclasses.dataclass
class TrainingData:
    """What a run trains and validates on (``training_data``)."""

    table: pd.DataFrame  # the frame table, without what the config leaves out
    dataset: FrameDataset  # with each frame's loss weight
    train_idx: np.ndarray  # dataset rows trained on
    val_idx: np.ndarray  # ... validated on: whole held-out episodes, the frames driven from only
    val_loader: DataLoader
    workers: int  # loader processes


def training_data(table: pd.DataFrame, config: TrainConfig, device: torch.device) -> TrainingData:
    """The data stage: the stores checked, recovery views and unseen-foe waits in or out as configured,
    the frame weights, and the split into training and validation frames."""
    verify(table)  # a swapped, damaged or orphaned shard stops here, not mid-epoch
    if not config.recovery:
        table = table[~recovery_views(table)].reset_index(drop=True)
    unseen = table["unseen_foe"].eq(True).to_numpy() if "unseen_foe" in table else np.zeros(len(table), bool)
    if config.unseen_foe_weight != 1.0 and not unseen.any():
        warnings.warn(f"unseen_foe_weight {config.unseen_foe_weight} changes nothing here: no frame of the data is "
                      "marked unseen_foe. On empty roads none is; a store collected before the column existed "
                      "reads as all unmarked - collect it again to leave its waits for unseen foes out", stacklevel=3)
    if config.unseen_foe_weight == 0.0:
        table, unseen = table[~unseen].reset_index(drop=True), unseen[~unseen]
    dataset = FrameDataset(table)
    dataset.weight = frame_weights(dataset.speed, dataset.target.numpy(), dataset.weight, config)
    dataset.weight[unseen] *= config.unseen_foe_weight
    val_mask = split_episodes(table, config.val_share, config.split_seed)
    # validation on the frames driven from only, so its loss compares with and without recovery views
    train_idx, val_idx = np.flatnonzero(~val_mask), np.flatnonzero(val_mask & ~recovery_views(table))
    workers = config.loader_workers if config.loader_workers >= 0 else (4 if device.type == "cuda" else 0)
    return TrainingData(table, dataset, train_idx, val_idx, batch_loader(dataset, val_idx, 256, workers), workers)


@dataclasses.dataclass
class Learner:
    """The model stage: the network, its weight average, optimiser, scheduler and loss scaler."""

    model: CILRS
    averaged: AveragedModel | None  # with TrainConfig.ema
    optimiser: torch.optim.Adam
    scheduler: torch.optim.lr_scheduler.LRScheduler | torch.optim.lr_scheduler.ReduceLROnPlateau
    scaler: torch.amp.GradScaler

    @property
    def kept(self) -> torch.nn.Module:
        """The weights validated and saved as the policy (the average, with ``ema``)."""
        return self.averaged.module if self.averaged is not None else self.model


def _shape(c: PolicyConfig) -> str:
    size = f" of width {c.width}, blocks {tuple(c.blocks)}" if c.backbone == "resnet" else ""
    return f"a {c.backbone}{size} for {c.image_size} px with {c.pool} pooling"


def learner(policy: PolicyConfig, init: Path | None, config: TrainConfig, device: torch.device,
            total_steps: int) -> Learner:
    """A new network (seeded by ``config.seed``, or ``init``'s weights) and what trains it for ``total_steps``."""
    torch.manual_seed(config.seed)
    model = CILRS(policy)
    if init is not None:
        prev, _ = load_policy(init)
        if _shape(prev.config) != _shape(policy):
            raise UrbanDriveError(f"--init {init} is {_shape(prev.config)}; this run trains {_shape(policy)}")
        model.load_state_dict(prev.state_dict())
    model.to(device)
    averaged = weight_average(model, config.ema) if config.ema > 0 else None
    optimiser = optimiser_for(model, config.lr, device)
    if config.schedule == "cosine":  # stepped after every optimiser step
        scheduler = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=total_steps)
    else:  # stepped after every epoch
        scheduler = torch.optim.lr_scheduler.ReduceLROnPlateau(optimiser, factor=config.plateau_factor,
                                                               patience=config.plateau_patience,
                                                               min_lr=config.lr * config.plateau_floor)
    return Learner(model, averaged, optimiser, scheduler, torch.amp.GradScaler("cuda", enabled=device.type == "cuda"))


def total_steps(data: TrainingData, config: TrainConfig) -> int:
    """Optimiser steps of the run: ``steps``, or ``epochs`` of full batches (an epoch's frames are as many
    every epoch)."""
    per_epoch = len(epoch_frames(data.train_idx, data.dataset.speed, config.standstill_keep, 0))
    batches = per_epoch // config.batch_size if _drop_last(per_epoch, config.batch_size) else 1
    return config.steps if config.steps > 0 else config.epochs * batches


def _check_out(out: Path, resume: bool) -> None:
    """``out`` may hold this run's resume point (with ``resume``), or a run that diverged in its first epoch."""
    if (out / LAST_FILE).exists():
        refuse_without_resume(out, "a training run", resume)
    if (out / DIVERGED_FILE).exists():
        if (out / LAST_FILE).exists():
            raise UrbanDriveError(f"{out} holds a run that diverged ({out / DIVERGED_FILE}); a resume would diverge "
                                  "again: train in a new --out with a lower --lr")
        (out / DIVERGED_FILE).unlink()  # it diverged in its first epoch: nothing of it is kept, start afresh


def resumed(out: Path, meta: dict, parts: Learner) -> dict:
    """The resume stage: the counters of the run in ``out`` (``parts`` loaded from its resume point,
    after its settings are checked against ``meta``), or a new run's when it has none."""
    state = {"epoch": 0, "step": 0, "best": float("inf"), "bad_epochs": 0, "done": False, "history": []}
    if not (out / LAST_FILE).exists():
        return state
    last = load_torch_file(out / LAST_FILE, f"{out / LAST_FILE} (the run's resume point)")
    if not isinstance(last, dict) or not {"model", "optimiser", "scheduler", "state"} <= set(last):
        raise UrbanDriveError(f"{out / LAST_FILE} is not a training run's resume point; move it away to "
                              "start this run afresh")
    check_resume(out, meta)  # before the weights: another --width would not even load
    parts.model.load_state_dict(last["model"])
    parts.optimiser.load_state_dict(last["optimiser"])
    parts.scheduler.load_state_dict(last["scheduler"])
    if parts.averaged is not None:
        if "averaged" not in last:
            raise UrbanDriveError(f"{out / LAST_FILE} was trained without --ema; resume it without, or start "
                                  "afresh in another --out")
        parts.averaged.load_state_dict(last["averaged"])
    return last["state"]


@dataclasses.dataclass
class Run:
    """A training run in ``out``: what each epoch reads and writes."""

    out: Path
    config: TrainConfig
    env: dict  # the camera the data was drawn with
    meta: dict  # train.json
    data: TrainingData
    parts: Learner
    device: torch.device
    writer: SummaryWriter
    bar: tqdm

    def save(self, path: Path, raw: bool = False, **extra) -> None:
        """The policy's weights (averaged, with ``ema``) to ``path``; ``raw``: with ``ema``, the weights
        as trained to RAW_FILE too."""
        save_policy(path, self.parts.kept, env=self.env, train=self.meta["train"], extra=extra)
        if raw and self.parts.averaged is not None:
            save_policy(self.out / RAW_FILE, self.parts.model, env=self.env, train=self.meta["train"], extra=extra)


def train(table: pd.DataFrame, out: Path, *, config: TrainConfig = TrainConfig(),
          policy: PolicyConfig | None = None, env: dict, init: Path | None = None, resume: bool = False,
          progress: bool = True) -> dict:
    """Train on ``table`` (a frame table); writes the run folder ``out``; returns the final metrics.
    Its stages: the data, the model, the resume point, the epochs."""
    out = Path(out)
    device = pick_device(config.device)
    policy = policy or PolicyConfig(image_size=int(env["image_size"]))
    if policy.image_size != int(env["image_size"]):
        raise UrbanDriveError(f"the data has {env['image_size']} px images but the policy expects {policy.image_size}")
    _check_out(out, resume)
    writable_folder(out, "--out")
    if config.checkpoint_every > 0:
        (out / CHECKPOINTS).mkdir(exist_ok=True)
    data = training_data(table, config, device)
    steps = total_steps(data, config)
    parts = learner(policy, init, config, device, steps)
    meta = {"env": env, "train": {**dataclasses.asdict(config), "frames": len(data.table),
                                  "train_frames": len(data.train_idx), "val_frames": len(data.val_idx),
                                  "init": str(init) if init else None, "init_sha256": file_digest(init),
                                  "data": data_digest(data.table)},
            "policy": dataclasses.asdict(policy)}
    state = resumed(out, meta, parts)  # without --resume, _check_out found no resume point
    atomic_write(out / "train.json", lambda p: p.write_text(json.dumps(meta, indent=2)))
    from torch.utils.tensorboard import SummaryWriter  # tensorboard's import is slow: only when training

    run = Run(out, config, env, meta, data, parts, device, SummaryWriter(str(out / "tb")),
              tqdm(total=steps, initial=state["step"], unit="step", desc=f"train {out.name}", disable=not progress))
    max_epochs = config.epochs if config.steps <= 0 else 10**9
    while not state["done"] and state["epoch"] < max_epochs:
        _end_epoch(run, state, *_epoch(run, state))
    run.bar.close()
    run.writer.close()
    if not (out / POLICY_FILE).is_file():
        raise UrbanDriveError(f"{out} finished training without saving {POLICY_FILE}; train again in a new --out")
    return {"out": str(out), **{k: v for k, v in state.items() if k != "history"}, "frames": len(data.table),
            "last": state["history"][-1] if state["history"] else None}


def _epoch(run: Run, state: dict) -> tuple[int, float, float]:
    """One epoch's optimiser steps (until ``steps``, when that ends the run first): the frames seen,
    their summed loss and the samples per second."""
    config, data, parts, device = run.config, run.data, run.parts, run.device
    epoch = state["epoch"]
    torch.manual_seed(config.seed * 100003 + epoch)  # dropout and shuffling of this epoch
    picked = epoch_frames(data.train_idx, data.dataset.speed, config.standstill_keep, config.seed * 100003 + epoch)
    if config.command_balance > 0:  # drawn in order already
        order = balanced_order(picked, data.dataset.command, config.command_balance, config.seed * 100003 + epoch + 2)
    else:  # RandomSampler's order
        order = picked[torch.randperm(len(picked), generator=torch.Generator().manual_seed(config.seed + epoch))]
    amp = device.type == "cuda"
    loader = batch_loader(data.dataset, order, config.batch_size, data.workers, pin_memory=amp,
                          drop_last=_drop_last(len(order), config.batch_size))
    parts.model.train()
    augment = torch.Generator().manual_seed(config.seed * 100003 + epoch + 1) if config.augment else None
    t0, seen, running = time.perf_counter(), 0, 0.0
    first_bad = torch.full((), -1, dtype=torch.long, device=device)  # the first step of a non-finite loss
    step_now = torch.full((), state["step"], dtype=torch.long, device=device)

    def check_loss() -> None:  # one sync, where the epoch's results are read anyway
        bad = int(first_bad)
        if bad >= 0:
            raise _diverged("the loss is not finite", bad, run.out, data.table, config)

    for batch in loader:
        batch = _to(batch, device)
        if augment is not None:  # this epoch's draws
            batch["image"] = AUGMENT(batch["image"], augment)
        with torch.autocast(device.type, dtype=torch.float16, enabled=amp):
            result = parts.model(batch["image"], batch["speed"], batch["command"])
            loss, _ = loss_fn(result, batch, config, device)
        step_now += 1  # on the device, like the check: no sync per step
        first_bad = torch.where((first_bad < 0) & ~torch.isfinite(loss.detach()), step_now, first_bad)
        parts.optimiser.zero_grad(set_to_none=True)
        parts.scaler.scale(loss).backward()
        parts.scaler.step(parts.optimiser)
        parts.scaler.update()
        if parts.averaged is not None:
            parts.averaged.update_parameters(parts.model)
        state["step"] += 1
        if config.schedule == "cosine":
            parts.scheduler.step()
        seen += len(batch["command"])
        running += loss.detach() * len(batch["command"])  # summed on the device: no sync per step
        run.bar.update(1)
        if config.checkpoint_every > 0 and state["step"] % config.checkpoint_every == 0:
            check_loss()
            run.save(run.out / CHECKPOINTS / f"step_{state['step']:07d}.pt", epoch=epoch, step=state["step"])
        if 0 < config.steps <= state["step"]:
            state["done"] = True
            break
    running = float(running)
    check_loss()
    return seen, running, seen / (time.perf_counter() - t0)


def _end_epoch(run: Run, state: dict, seen: int, running: float, rate: float) -> None:
    """Validation, the plateau schedule, the policy kept (the last epoch's or the best), early stopping,
    the metrics and the resume point of the epoch ``state["epoch"]`` that just ended."""
    config, parts, epoch = run.config, run.parts, state["epoch"]
    val_loss, val_l1 = (_evaluate(parts.kept, run.data.val_loader, config, run.device) if len(run.data.val_idx)
                        else (running / max(seen, 1), float("nan")))
    broken = nonfinite(parts.kept)
    if broken or not np.isfinite(val_loss):
        raise _diverged(f"{len(broken)} weight tensors hold NaN or inf ({', '.join(broken[:2])}, ...)" if broken
                        else f"the validation loss is {val_loss}", state["step"], run.out, run.data.table, config)
    if config.schedule == "plateau":
        parts.scheduler.step(running / max(seen, 1) if config.keep == "last" else val_loss)
    state["epoch"] = epoch + 1
    row = {"epoch": epoch + 1, "step": state["step"], "lr": parts.optimiser.param_groups[0]["lr"],
           "train_loss": running / max(seen, 1), "val_loss": val_loss, "val_control_l1": val_l1,
           "samples_per_s": rate}
    if config.keep == "last":
        state["best"] = val_loss
        run.save(run.out / POLICY_FILE, raw=True, epoch=epoch + 1)
    elif val_loss < state["best"]:
        state["best"], state["bad_epochs"] = val_loss, 0
        run.save(run.out / POLICY_FILE, raw=True, epoch=epoch + 1)
    else:
        state["bad_epochs"] += 1
        if state["bad_epochs"] >= config.early_stop:
            state["done"] = True
    for k in METRICS[2:]:
        run.writer.add_scalar(k, row[k], state["step"])
    state["history"].append(row)
    atomic_write(run.out / "metrics.csv", lambda p: _write_csv(p, state["history"]))
    resume_point = {"model": parts.model.state_dict(), "optimiser": parts.optimiser.state_dict(),
                    "scheduler": parts.scheduler.state_dict(), "state": state}
    if parts.averaged is not None:
        resume_point["averaged"] = parts.averaged.state_dict()
    atomic_write(run.out / LAST_FILE, lambda p: torch.save(resume_point, p))
    run.bar.set_postfix(loss=f"{row['train_loss']:.3f}", val=f"{val_loss:.3f}")
