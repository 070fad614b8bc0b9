"""`urbandrive bench train`: the training loop from the episode store against the model alone.

Both figures use the same model, batch size and device in this call: ``model_samples_per_s`` is
forward + backward + Adam step on batches already in memory (the limit), ``train_samples_per_s`` the
real loop (frame table -> FrameDataset -> DataLoader -> model -> optimiser) over a store collected here.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import torch
from torch.utils.data import DataLoader, RandomSampler

from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import FrameDataset, frame_table
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.train import TrainConfig, loss_fn, pick_device
from urbandrive.rollouts.drivers import ExpertFactory


def _step(model, optimiser, batch, cfg, device) -> None:
    out = model(batch["image"], batch["speed"], batch["command"])
    loss, _ = loss_fn(out, batch, cfg, device)
    optimiser.zero_grad(set_to_none=True)
    loss.backward()
    optimiser.step()


def bench_train(steps: int = 30, frames: int = 3000, backbone: str = "resnet18", image_size: int = 64,
                batch_size: int = 120, device: str = "auto", loader_workers: int = 0) -> dict:
    dev = pick_device(device)
    cfg = TrainConfig(batch_size=batch_size)
    with tempfile.TemporaryDirectory(prefix="urbandrive-bench-") as tmp:
        store = Path(tmp) / "d"
        collect(CollectConfig(density="regular", frames=frames, image_size=image_size), ExpertFactory(), store,
                workers=2, progress=False, driver_spec="expert")
        ds = FrameDataset(frame_table([store]))
        model = CILRS(PolicyConfig(backbone=backbone, image_size=image_size)).to(dev).train()
        optimiser = torch.optim.Adam(model.parameters(), lr=cfg.lr)
        loader = DataLoader(ds, batch_size=batch_size, num_workers=loader_workers, drop_last=True,
                            sampler=RandomSampler(ds, num_samples=(steps + 2) * batch_size,
                                                  generator=torch.Generator().manual_seed(0)))
        fixed = {k: v.to(dev) for k, v in next(iter(loader)).items()}
        for _ in range(2):  # warm-up
            _step(model, optimiser, fixed, cfg, dev)
        t0 = time.perf_counter()
        for _ in range(steps):
            _step(model, optimiser, fixed, cfg, dev)
        model_rate = steps * batch_size / (time.perf_counter() - t0)
        it = iter(loader)
        for _ in range(2):
            _step(model, optimiser, {k: v.to(dev) for k, v in next(it).items()}, cfg, dev)
        t0 = time.perf_counter()
        for batch in it:
            _step(model, optimiser, {k: v.to(dev) for k, v in batch.items()}, cfg, dev)
        train_rate = steps * batch_size / (time.perf_counter() - t0)
    return {"device": str(dev), "backbone": backbone, "image_size": image_size, "batch_size": batch_size,
            "loader_workers": loader_workers, "steps": steps, "model_samples_per_s": round(model_rate, 1),
            "train_samples_per_s": round(train_rate, 1), "train_vs_model": round(train_rate / model_rate, 3)}
