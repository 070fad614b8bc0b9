"""Learning curves of BC: train on a frame table for a budget and measure the policy at checkpoints.

At every checkpoint (``TrainConfig.checkpoint_every`` steps) the policy drives the routes of one
condition (town01 in the training weathers by default) at each density of ``densities`` - the
validation routes by default, so a checkpoint or recipe chosen from the curves was not chosen on the
benchmark's test routes - and predicts the steer of the held-out recovery views (the frames displaced from the
expert's line, urbandrive.rollouts.record): their open-loop *steer slope* is the least-squares slope
of the predicted steer on the expert's label (1: the policy corrects as hard as the expert; below 1
it steers short, which drives off the road in turns). Rows go to ``OUT/curves.csv`` (one per
checkpoint and density); the training run is ``OUT/run`` and the evaluations ``OUT/evals/``. Every
part resumes where an interrupted run stopped.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from urbandrive.benchmark.evaluate import PARTIAL, evaluate
from urbandrive.benchmark.protocol import ROUTES_PER_TOWN, check_route_set, episodes
from urbandrive.data.frames import FrameDataset, batch_loader
from urbandrive.data.store import recovery_views
from urbandrive.env.config import MAX_SECONDS
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.policy.checkpoint import load_policy
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.config import BRAKE_GAIN, check_brake_gain
from urbandrive.policy.model import PolicyConfig
from urbandrive.policy.train import CHECKPOINTS, TrainConfig, split_episodes, train
from urbandrive.sim.density import DENSITIES

CURVES_FILE = "curves.csv"


@dataclass(frozen=True)
class CurvesConfig:
    densities: tuple = ("empty", "regular", "dense")
    condition: str = "train"  # benchmark condition whose town and weathers are driven
    route_set: str = "validation"  # its routes: validation (for choices) or benchmark (the test routes)
    routes: int = ROUTES_PER_TOWN  # per density
    timeout_cap: float = 0.0  # [s] > 0: shorter episodes (a stalled policy costs less; not NoCrash's rule)
    envs: int = 8  # envs driven at once by one batched policy
    seed: int = 0  # of the benchmark episodes
    brake_gain: float = BRAKE_GAIN  # the checkpoints' drive-time brake gain (1: CILRS's drive rules)

    def __post_init__(self):
        check_brake_gain(self.brake_gain)
        check_route_set(self.route_set)
        bad = [d for d in self.densities if d not in DENSITIES]
        if bad or not self.densities:
            raise UrbanDriveError(f"densities {list(self.densities)}: choose from {', '.join(DENSITIES)}")
        if not 1 <= self.routes <= ROUTES_PER_TOWN:
            raise UrbanDriveError(f"routes {self.routes}: 1..{ROUTES_PER_TOWN}")
        if not 0 <= self.timeout_cap <= MAX_SECONDS:
            raise UrbanDriveError(f"timeout_cap {self.timeout_cap}: seconds in 0..{MAX_SECONDS:g} (0: NoCrash's timeout)")
        if self.envs < 1 or self.seed < 0:
            raise UrbanDriveError(f"envs {self.envs} / seed {self.seed}: at least 1 env, a seed >= 0")


@torch.no_grad()
def steer_slope(policy: Path, table: pd.DataFrame, batch: int = 256) -> dict:
    """Open-loop steer of the policy at ``policy`` on the frames of ``table``: the slope of its
    prediction (commanded branch) on the expert's label, their correlation and the mean |error|."""
    if not len(table):
        return {"steer_slope": float("nan"), "steer_r": float("nan"), "steer_l1": float("nan"), "views": 0}
    model, _ = load_policy(policy)
    data = FrameDataset(table)
    pred = [model.controls(b["image"], b["speed"], b["command"])[:, 0].numpy()
            for b in batch_loader(data, range(len(data)), batch)]
    p, y = np.concatenate(pred), data.target[:, 0].numpy()
    var = float(np.var(y))
    slope = float(np.cov(p, y, bias=True)[0, 1] / var) if var > 0 else float("nan")
    r = float(np.corrcoef(p, y)[0, 1]) if var > 0 and np.std(p) > 0 else float("nan")
    return {"steer_slope": slope, "steer_r": r, "steer_l1": float(np.abs(p - y).mean()), "views": len(y)}


def held_out_views(table: pd.DataFrame, config: TrainConfig) -> pd.DataFrame:
    """The recovery views of ``table``'s episodes that a training with ``config`` holds out
    (its ``val_share`` and ``split_seed``): the frames ``steer_slope`` is measured on."""
    return table[split_episodes(table, config.val_share, config.split_seed) & recovery_views(table)].reset_index(
        drop=True)


def checkpoints(run: Path) -> list[tuple[int, Path]]:
    """(step, path) of the run's step checkpoints, in order."""
    return sorted((int(p.stem.removeprefix("step_")), p) for p in (run / CHECKPOINTS).glob("step_*.pt"))


def learning_curves(table: pd.DataFrame, out: Path, *, train_config: TrainConfig, policy: PolicyConfig,
                    env: dict, config: CurvesConfig = CurvesConfig(), progress: bool = True,
                    after_checkpoint: Callable[[pd.DataFrame], None] | None = None) -> pd.DataFrame:
    """Train (``train_config`` with its ``checkpoint_every``), then measure every checkpoint; returns
    and writes the curves table (see the module docstring). ``after_checkpoint(table)`` sees the table
    so far after each checkpoint (the CLI redraws the plot)."""
    if train_config.checkpoint_every <= 0:
        raise UrbanDriveError("learning curves need checkpoints: give --checkpoint-every N (optimiser steps)")
    out = Path(out)
    run = out / "run"
    train_config = dataclasses.replace(train_config, keep="last")  # no early stop: the curve is the question
    train(table, run, config=train_config, policy=policy, env=env, resume=True, progress=progress)
    views = held_out_views(table, train_config)
    specs = episodes([config.condition], routes=config.routes, seed=config.seed, route_set=config.route_set)
    rows = []
    for step, path in checkpoints(run):
        slope = steer_slope(path, views)
        for density in config.densities:
            gain = "" if config.brake_gain == BRAKE_GAIN else f"-brake{config.brake_gain:g}"
            routes = "" if config.route_set == "benchmark" else f"-{config.route_set}"
            folder = out / "evals" / f"{path.stem}-{density}{gain}{routes}"
            if (folder / "summary.json").is_file() and not (folder / PARTIAL).exists():  # finished before
                summary = json.loads((folder / "summary.json").read_text())
            else:
                driver = PolicyFactory(((str(path),),), brake_gain=config.brake_gain)
                summary = evaluate(driver, specs, density=density, out=folder, resume=True,
                                   envs=config.envs, timeout_cap=config.timeout_cap, progress=progress)
            rows.append({"step": step, "samples": step * train_config.batch_size, "density": density,
                         "success": summary["success_rate"], "route_completion": summary["route_completion"],
                         "episodes": summary["episodes"], **{f"failure_{k}": v for k, v in summary["failures"].items()},
                         "sidewalk": summary["infractions"].get("sidewalk", 0), **slope})
        table_now = pd.DataFrame(rows)
        atomic_write(out / CURVES_FILE, lambda p, t=table_now: t.to_csv(p, index=False))
        if after_checkpoint is not None:
            after_checkpoint(table_now)
    if not rows:
        raise UrbanDriveError(f"{run} has no checkpoints; --checkpoint-every must be at most the run's steps")
    return pd.DataFrame(rows)

