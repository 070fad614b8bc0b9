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


def train(table: pd.DataFrame, out: Path, *, config: TrainConfig = TrainConfig(),
          policy: PolicyConfig | None = None, env: dict, init: Path | None = None, resume: bool = False,
          progress: bool = True) -> dict:
    """Train on ``table`` (a frame table); writes the run folder ``out``; returns the final metrics."""
    out = Path(out)
    device = pick_device(config.device)
    policy = policy or PolicyConfig(image_size=int(env["image_size"]))
    if policy.image_size != int(env["image_size"]):
        raise UrbanDriveError(f"the data has {env['image_size']} px images but the policy expects {policy.image_size}")
    if (out / LAST_FILE).exists() and not resume:
        raise UrbanDriveError(f"{out} holds a training run; pass --resume to continue it or choose another --out")
    if (out / DIVERGED_FILE).exists():
        if (out / LAST_FILE).exists():
            raise UrbanDriveError(f"{out} holds a run that diverged ({out / DIVERGED_FILE}); a resume would diverge "
                                  "again: train in a new --out with a lower --lr")
        (out / DIVERGED_FILE).unlink()  # it diverged in its first epoch: nothing of it is kept, start afresh
    writable_folder(out, "--out")
    if config.checkpoint_every > 0:
        (out / CHECKPOINTS).mkdir(exist_ok=True)
    verify(table)  # a swapped, damaged or orphaned shard stops here, not mid-epoch
    if not config.recovery:
        table = table[~recovery_views(table)].reset_index(drop=True)
    unseen = table["unseen_foe"].eq(True).to_numpy() if "unseen_foe" in table else np.zeros(len(table), bool)
    if config.unseen_foe_weight != 1.0 and not unseen.any():
        warnings.warn(f"unseen_foe_weight {config.unseen_foe_weight} changes nothing here: no frame of the data is "
                      "marked unseen_foe. On empty roads none is; a store collected before the column existed "
                      "reads as all unmarked - collect it again to leave its waits for unseen foes out", stacklevel=2)
    if config.unseen_foe_weight == 0.0:
        table, unseen = table[~unseen].reset_index(drop=True), unseen[~unseen]
    dataset = FrameDataset(table)
    dataset.weight = frame_weights(dataset.speed, dataset.target.numpy(), dataset.weight, config)
    dataset.weight[unseen] *= config.unseen_foe_weight
    val_mask = split_episodes(table, config.val_share, config.split_seed)
    # validation on the frames driven from only, so its loss compares with and without recovery views
    train_idx, val_idx = np.flatnonzero(~val_mask), np.flatnonzero(val_mask & ~recovery_views(table))
    workers = config.loader_workers if config.loader_workers >= 0 else (4 if device.type == "cuda" else 0)
    val_loader = batch_loader(dataset, val_idx, 256, workers, drop_last=False)

    torch.manual_seed(config.seed)
    model = CILRS(policy)
    if init is not None:
        prev, _ = load_policy(init)
        def shape(c: PolicyConfig) -> str:
            size = f" of width {c.width}, blocks {tuple(c.blocks)}" if c.backbone == "resnet" else ""
            return f"a {c.backbone}{size} for {c.image_size} px with {c.pool} pooling"

        if shape(prev.config) != shape(policy):
            raise UrbanDriveError(f"--init {init} is {shape(prev.config)}; this run trains {shape(policy)}")
        model.load_state_dict(prev.state_dict())
    model.to(device)
    averaged = weight_average(model, config.ema) if config.ema > 0 else None
    kept = averaged.module if averaged is not None else model  # the weights validated and saved as the policy
    optimiser = optimiser_for(model, config.lr, device)
    per_epoch = len(epoch_frames(train_idx, dataset.speed, config.standstill_keep, 0))  # same size every epoch
    batches = per_epoch // config.batch_size if _drop_last(per_epoch, config.batch_size) else 1
    total_steps = config.steps if config.steps > 0 else config.epochs * batches
    if config.schedule == "cosine":  # stepped after every optimiser step
        scheduler = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=total_steps)
    else:  # stepped after every epoch
        scheduler = torch.optim.lr_scheduler.ReduceLROnPlateau(optimiser, factor=config.plateau_factor,
                                                               patience=config.plateau_patience,
                                                               min_lr=config.lr * config.plateau_floor)
    amp = device.type == "cuda"
    scaler = torch.amp.GradScaler("cuda", enabled=amp)
    state = {"epoch": 0, "step": 0, "best": float("inf"), "bad_epochs": 0, "done": False, "history": []}
    meta = {"env": env, "train": {**dataclasses.asdict(config), "frames": len(table), "train_frames": len(train_idx),
                                  "val_frames": len(val_idx), "init": str(init) if init else None,
                                  "init_sha256": file_digest(init), "data": data_digest(table)},
            "policy": dataclasses.asdict(policy)}
    if resume and (out / LAST_FILE).exists():
        last = load_torch_file(out / LAST_FILE, f"{out / LAST_FILE} (the run's resume point)")
        if not isinstance(last, dict) or not {"model", "optimiser", "scheduler", "state"} <= set(last):
            raise UrbanDriveError(f"{out / LAST_FILE} is not a training run's resume point; move it away to "
                                  "start this run afresh")
        check_resume(out, meta)  # before the weights: another --width would not even load
        model.load_state_dict(last["model"])
        optimiser.load_state_dict(last["optimiser"])
        scheduler.load_state_dict(last["scheduler"])
        state = last["state"]
        if averaged is not None:
            if "averaged" not in last:
                raise UrbanDriveError(f"{out / LAST_FILE} was trained without --ema; resume it without, or start "
                                      "afresh in another --out")
            averaged.load_state_dict(last["averaged"])
    atomic_write(out / "train.json", lambda p: p.write_text(json.dumps(meta, indent=2)))
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(str(out / "tb"))
    metrics_file = out / "metrics.csv"
    max_epochs = config.epochs if config.steps <= 0 else 10**9

    def save(path: Path, raw: bool = False, **extra) -> None:
        """The policy's weights (averaged, with ``ema``) to ``path``; ``raw``: with ``ema``, the weights
        as trained to RAW_FILE too."""
        save_policy(path, kept, env=env, train=meta["train"], extra=extra)
        if raw and averaged is not None:
            save_policy(out / RAW_FILE, model, env=env, train=meta["train"], extra=extra)

    bar = tqdm(total=total_steps, initial=state["step"], unit="step", desc=f"train {out.name}",
               disable=not progress)
    while not state["done"] and state["epoch"] < max_epochs:
        epoch = state["epoch"]
        torch.manual_seed(config.seed * 100003 + epoch)  # dropout and shuffling of this epoch
        picked = epoch_frames(train_idx, dataset.speed, config.standstill_keep, config.seed * 100003 + epoch)
        if config.command_balance > 0:  # drawn in order already
            order = balanced_order(picked, dataset.command, config.command_balance, config.seed * 100003 + epoch + 2)
        else:  # RandomSampler's order
            order = picked[torch.randperm(len(picked), generator=torch.Generator().manual_seed(config.seed + epoch))]
        loader = batch_loader(dataset, order, config.batch_size, workers, pin_memory=amp,
                              drop_last=_drop_last(len(order), config.batch_size))
        model.train()
        augment = torch.Generator().manual_seed(config.seed * 100003 + epoch + 1) if config.augment else None
        t0, seen, running = time.perf_counter(), 0, 0.0
        first_bad = torch.full((), -1, dtype=torch.long, device=device)  # the first step of a non-finite loss
        step_now = torch.full((), state["step"], dtype=torch.long, device=device)

        def check_loss() -> None:  # one sync, where the epoch's results are read anyway
            bad = int(first_bad)
            if bad >= 0:
                raise _diverged("the loss is not finite", bad, out, table, config)

        for batch in loader:
            batch = _to(batch, device)
            if augment is not None:  # this epoch's draws
                batch["image"] = AUGMENT(batch["image"], augment)
            with torch.autocast(device.type, dtype=torch.float16, enabled=amp):
                result = model(batch["image"], batch["speed"], batch["command"])
                loss, _ = loss_fn(result, batch, config, device)
            step_now += 1  # on the device, like the check: no sync per step
            first_bad = torch.where((first_bad < 0) & ~torch.isfinite(loss.detach()), step_now, first_bad)
            optimiser.zero_grad(set_to_none=True)
            scaler.scale(loss).backward()
            scaler.step(optimiser)
            scaler.update()
            if averaged is not None:
                averaged.update_parameters(model)
            state["step"] += 1
            if config.schedule == "cosine":
                scheduler.step()
            seen += len(batch["command"])
            running += loss.detach() * len(batch["command"])  # summed on the device: no sync per step
            bar.update(1)
            if config.checkpoint_every > 0 and state["step"] % config.checkpoint_every == 0:
                check_loss()
                save(out / CHECKPOINTS / f"step_{state['step']:07d}.pt", epoch=epoch, step=state["step"])
            if 0 < config.steps <= state["step"]:
                state["done"] = True
                break
        running = float(running)
        check_loss()
        rate = seen / (time.perf_counter() - t0)
        val_loss, val_l1 = (_evaluate(kept, val_loader, config, device) if len(val_idx)
                            else (running / max(seen, 1), float("nan")))
        broken = nonfinite(kept)
        if broken or not np.isfinite(val_loss):
            raise _diverged(f"{len(broken)} weight tensors hold NaN or inf ({', '.join(broken[:2])}, ...)" if broken
                            else f"the validation loss is {val_loss}", state["step"], out, table, config)
        if config.schedule == "plateau":
            scheduler.step(running / max(seen, 1) if config.keep == "last" else val_loss)
        state["epoch"] = epoch + 1
        row = {"epoch": epoch + 1, "step": state["step"], "lr": optimiser.param_groups[0]["lr"],
               "train_loss": running / max(seen, 1), "val_loss": val_loss, "val_control_l1": val_l1,
               "samples_per_s": rate}
        if config.keep == "last":
            state["best"] = val_loss
            save(out / POLICY_FILE, raw=True, epoch=epoch + 1)
        elif val_loss < state["best"]:
            state["best"], state["bad_epochs"] = val_loss, 0
            save(out / POLICY_FILE, raw=True, epoch=epoch + 1)
        else:
            state["bad_epochs"] += 1
            if state["bad_epochs"] >= config.early_stop:
                state["done"] = True
        for k in METRICS[2:]:
            writer.add_scalar(k, row[k], state["step"])
        state["history"].append(row)
        atomic_write(metrics_file, lambda p: _write_csv(p, state["history"]))
        resume_point = {"model": model.state_dict(), "optimiser": optimiser.state_dict(),
                        "scheduler": scheduler.state_dict(), "state": state}
        if averaged is not None:
            resume_point["averaged"] = averaged.state_dict()
        atomic_write(out / LAST_FILE, lambda p: torch.save(resume_point, p))
        bar.set_postfix(loss=f"{row['train_loss']:.3f}", val=f"{val_loss:.3f}")
    bar.close()
    writer.close()
    if not (out / POLICY_FILE).is_file():
        raise UrbanDriveError(f"{out} finished training without saving {POLICY_FILE}; train again in a new --out")
    return {"out": str(out), **{k: v for k, v in state.items() if k != "history"}, "frames": len(table),
            "last": state["history"][-1] if state["history"] else None}

