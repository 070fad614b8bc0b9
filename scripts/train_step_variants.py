"""Samples/s of the default policy's training step (forward, backward, Adam, weight average) as
training runs it, against the forms it had before, side by side in turns on one fixed batch.
docs/policy.md ("A faster training step") reports it.

    python -m scripts.train_step_variants [--rounds 8] [--steps 10] [--batch 120]

Variants, each a CILRS of the default PolicyConfig with the same initial weights:
- ``before``: all four command branches run on every frame and the commanded one is picked, Adam
  looping over its tensors, the weight average one lerp per tensor;
- ``fused_adam``, ``foreach_average``, ``commanded_branch``: ``before`` with one of the three changes;
- ``now``: the step as ``urbandrive.policy.train`` runs it (all three).
Prints one JSON line: samples/s per variant (the median step), and each against ``before``.

Makes docs/policy.md, "A faster training step".
"""

from __future__ import annotations

import argparse
import json
import time

import torch
from torch.optim.swa_utils import AveragedModel

from urbandrive.policy.config import PolicyConfig, TrainConfig
from urbandrive.policy.model import CILRS, SPEED_NORM
from urbandrive.policy.train import loss_fn, optimiser_for, weight_average

DECAY = 0.999  # the quick preset's ema
CHANGES = ("fused_adam", "foreach_average", "commanded_branch")


def all_branches(model: CILRS, image, speed, command) -> dict:
    """The forward before: every branch on every frame, the commanded one picked."""
    joint, feats = model.encode(image, speed)
    branches = model.heads(joint)
    picked = branches[torch.arange(len(command)), command.long()]
    return {"controls": picked, "speed": model.speed_out(feats).squeeze(1) * SPEED_NORM}


def loop_average(model: CILRS) -> AveragedModel:
    """The weight average before: one lerp (or copy) per tensor."""
    def update(averaged: list, current: list, n: torch.Tensor) -> None:
        d = torch.clamp((1.0 + n) / (10.0 + n), max=DECAY)
        for a, c in zip(averaged, current, strict=True):
            if a.is_floating_point():
                a.lerp_(c, 1.0 - d)
            else:
                a.copy_(c)

    return AveragedModel(model, multi_avg_fn=update, use_buffers=True)


def variant(changes: set, lr: float) -> dict:
    torch.manual_seed(0)
    model = CILRS(PolicyConfig()).train()
    cpu = torch.device("cpu")
    return {"model": model,
            "forward": model if "commanded_branch" in changes else lambda *a: all_branches(model, *a),
            "optimiser": (optimiser_for(model, lr, cpu) if "fused_adam" in changes
                          else torch.optim.Adam(model.parameters(), lr=lr)),
            "average": weight_average(model, DECAY) if "foreach_average" in changes else loop_average(model),
            "times": []}


def batch(size: int, image_size: int, seed: int = 0) -> dict:
    g = torch.Generator().manual_seed(seed)
    return {"image": torch.randint(0, 256, (size, image_size, image_size, 3), dtype=torch.uint8, generator=g),
            "speed": torch.rand(size, generator=g) * 10, "command": torch.randint(0, 4, (size,), generator=g),
            "target": torch.rand(size, 3, generator=g), "weight": torch.ones(size)}


def step(run: dict, data: dict, config: TrainConfig) -> None:
    out = run["forward"](data["image"], data["speed"], data["command"])
    loss, _ = loss_fn(out, data, config, "cpu")
    run["optimiser"].zero_grad(set_to_none=True)
    loss.backward()
    run["optimiser"].step()
    run["average"].update_parameters(run["model"])


def measure(rounds: int, steps: int, size: int) -> dict:
    config = TrainConfig()
    data = batch(size, PolicyConfig().image_size)
    runs = {"before": variant(set(), config.lr), **{c: variant({c}, config.lr) for c in CHANGES},
            "now": variant(set(CHANGES), config.lr)}
    for run in runs.values():  # warm-up
        for _ in range(2):
            step(run, data, config)
    for _ in range(rounds):  # in turns, so the machine's noise falls on all alike
        for run in runs.values():
            for _ in range(steps):
                t0 = time.perf_counter()
                step(run, data, config)
                run["times"].append(time.perf_counter() - t0)
    rate = {name: size / sorted(r["times"])[len(r["times"]) // 2] for name, r in runs.items()}
    return {"batch": size, "steps": rounds * steps, "threads": torch.get_num_threads(),
            "samples_per_s": {k: round(v, 1) for k, v in rate.items()},
            "vs_before": {k: round(v / rate["before"], 3) for k, v in rate.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--steps", type=int, default=10, help="steps of one variant before the next takes its turn")
    parser.add_argument("--batch", type=int, default=120)
    args = parser.parse_args()
    print(json.dumps(measure(args.rounds, args.steps, args.batch)))


if __name__ == "__main__":
    main()
