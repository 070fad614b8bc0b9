"""`urbandrive bench train`: the training loop from the episode store against the model alone.

Both figures use the same model, optimiser, batch size and device in this call, timed in turns of
``ROUND`` steps: ``model_samples_per_s`` is forward + backward + Adam step on one batch already in
memory (the limit), ``train_samples_per_s`` the real loop (frame table -> FrameDataset -> batch_loader
-> model -> optimiser, as training runs it, each step a new batch) over a store collected here.

``backbones`` times the candidate backbones (``CANDIDATES`` or ``candidates``) the same way as
``model_samples_per_s``, side by side: each whole CILRS model (its heads too) gets ``steps`` steps
(rounded up to whole rounds of ``ROUND``) on one fixed batch of the store, the candidates taking turns
round by round, so the machine's noise falls on all alike.
Per candidate: samples/s over all its rounds (and its slowest / fastest round), parameters (all, and the
backbone's) and forward multiply-adds per frame (convolutions and linear layers, FlopCounterMode / 2).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import torch

from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import FrameDataset, batch_loader, frame_table
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.train import TrainConfig, loss_fn, optimiser_for, pick_device
from urbandrive.rollouts.drivers import ExpertFactory

CANDIDATES = ("resnet18", "resnet:16:1,1,1,1", "resnet:32:1,1,1,1", "resnet:32:2,2,2,2")
ROUND = 5  # steps of one candidate before the next takes its turn


def parse_candidate(spec: str) -> dict:
    """PolicyConfig's backbone (and width / blocks) of a candidate: resnet18, resnet34 or
    resnet:WIDTH:B1,B2,B3,B4 (e.g. resnet:16:1,1,1,1)."""
    name, *size = spec.split(":")
    if name != "resnet" and not size:
        return {"backbone": name}
    try:
        if name != "resnet" or len(size) != 2:
            raise ValueError
        return {"backbone": "resnet", "width": int(size[0]), "blocks": tuple(int(b) for b in size[1].split(","))}
    except ValueError:
        raise UrbanDriveError(f"candidate {spec!r}: give resnet18, resnet34 or resnet:WIDTH:B1,B2,B3,B4 "
                              "(e.g. resnet:16:1,1,1,1)") from None


def _step(model, optimiser, batch, cfg, device) -> None:
    out = model(batch["image"], batch["speed"], batch["command"])
    loss, _ = loss_fn(out, batch, cfg, device)
    optimiser.zero_grad(set_to_none=True)
    loss.backward()
    optimiser.step()


def _sync(device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def forward_macs(model: CILRS) -> int:
    """Multiply-adds of one frame's forward pass (convolutions and linear layers)."""
    from torch.utils.flop_counter import FlopCounterMode

    size, dev, was = model.config.image_size, next(model.parameters()).device, model.training
    model.eval()
    with torch.no_grad(), FlopCounterMode(display=False) as counter:
        model(torch.zeros(1, size, size, 3, dtype=torch.uint8, device=dev), torch.zeros(1, device=dev),
              torch.zeros(1, dtype=torch.long, device=dev))
    model.train(was)
    return int(counter.get_total_flops()) // 2


def side_by_side(configs: dict, batch: dict, cfg: TrainConfig, device, steps: int) -> dict:
    """Training samples/s of each PolicyConfig in ``configs`` ({name: config}) on ``batch``, interleaved."""
    runs = {}
    for name, config in configs.items():
        torch.manual_seed(0)
        model = CILRS(config).to(device).train()
        runs[name] = {"model": model, "optimiser": optimiser_for(model, cfg.lr, device), "rates": [],
                      "time": 0.0, "figures": {"params": sum(p.numel() for p in model.parameters()),
                                               "backbone_params": sum(p.numel() for p in model.backbone.parameters()),
                                               "forward_macs_per_frame": forward_macs(model)}}
    for r in runs.values():  # warm-up
        for _ in range(2):
            _step(r["model"], r["optimiser"], batch, cfg, device)
    rounds = max(1, -(-steps // ROUND))
    n = len(batch["image"])
    for _ in range(rounds):
        for r in runs.values():
            _sync(device)
            t0 = time.perf_counter()
            for _ in range(ROUND):
                _step(r["model"], r["optimiser"], batch, cfg, device)
            _sync(device)
            dt = time.perf_counter() - t0
            r["time"] += dt
            r["rates"].append(ROUND * n / dt)
    return {name: {**r["figures"], "steps": rounds * ROUND, "samples_per_s": round(rounds * ROUND * n / r["time"], 1),
                   "slowest_round": round(min(r["rates"]), 1), "fastest_round": round(max(r["rates"]), 1)}
            for name, r in runs.items()}


def bench_train(steps: int = 30, frames: int = 3000, backbone: str = "resnet", image_size: int = 64,
                batch_size: int = 120, device: str = "auto", loader_workers: int = 0, size: dict | None = None,
                candidates: tuple = CANDIDATES) -> dict:
    """``size``: PolicyConfig's width / blocks of ``backbone`` "resnet"; ``candidates``: the backbones of
    the "backbones" block (specs of ``parse_candidate``; none: an empty block), with ``backbone`` among them."""
    if steps < 1:
        raise UrbanDriveError(f"--steps {steps}: training steps to time, >= 1 (they run in turns of {ROUND})")
    dev = pick_device(device)
    cfg = TrainConfig(batch_size=batch_size)
    policy = PolicyConfig(backbone=backbone, image_size=image_size, **(size or {}))
    others = {spec: PolicyConfig(image_size=image_size, **parse_candidate(spec)) for spec in candidates}
    if others and policy not in others.values():  # the loop's backbone is timed beside the candidates
        name = backbone if backbone != "resnet" else f"resnet:{policy.width}:{','.join(map(str, policy.blocks))}"
        others = {name: policy, **others}
    with tempfile.TemporaryDirectory(prefix="urbandrive-bench-") as tmp:
        store = Path(tmp) / "d"
        collect(CollectConfig(density="regular", frames=frames, image_size=image_size), ExpertFactory(), store,
                workers=2, progress=False, driver_spec="expert")
        ds = FrameDataset(frame_table([store]))
        model = CILRS(policy).to(dev).train()
        optimiser = optimiser_for(model, cfg.lr, dev)
        rounds = max(1, -(-steps // ROUND))
        order = torch.randint(len(ds), ((rounds * ROUND + 2) * batch_size,),
                              generator=torch.Generator().manual_seed(0))
        batches = iter(batch_loader(ds, order.numpy(), batch_size, loader_workers, drop_last=True))

        def fresh() -> dict:  # the next batch of the store, read as training reads it
            return {k: v.to(dev) for k, v in next(batches).items()}

        fixed = fresh()
        _step(model, optimiser, fixed, cfg, dev)  # warm-up of both
        _step(model, optimiser, fresh(), cfg, dev)
        times = {"model": 0.0, "train": 0.0}
        for _ in range(rounds):  # in turns, so the machine's noise falls on both alike
            for name, batch_of in (("model", lambda: fixed), ("train", fresh)):
                _sync(dev)
                t0 = time.perf_counter()
                for _ in range(ROUND):
                    _step(model, optimiser, batch_of(), cfg, dev)
                _sync(dev)
                times[name] += time.perf_counter() - t0
        model_rate, train_rate = (rounds * ROUND * batch_size / times[k] for k in ("model", "train"))
        del model, optimiser
        backbones = side_by_side(others, fixed, cfg, dev, steps)
    sized = {"width": policy.width, "blocks": list(policy.blocks)} if backbone == "resnet" else {}
    return {"device": str(dev), "backbone": backbone, **sized, "image_size": image_size, "batch_size": batch_size,
            "loader_workers": loader_workers, "steps": rounds * ROUND, "model_samples_per_s": round(model_rate, 1),
            "train_samples_per_s": round(train_rate, 1), "train_vs_model": round(train_rate / model_rate, 3),
            "backbones": backbones}
