"""Learned drivers in many simulations at once, with one batched policy in this process.

A single-image ResNet pass wastes most of a CPU core and nearly all of a GPU. ``policy_pool`` gives a
``LockstepPool`` (``urbandrive/rollouts/lockstep.py``) whose workers drive with ``PolicyFactory``
drivers as usual - benchmark episodes, on-policy rollouts with expert labels, mixtures - while their
networks' predictions come from ``InferenceServer`` here: every step, the questions of all workers
become one forward pass per ensemble on ``device`` (the GPU when there is one). Used by ``evaluate``
and the study for every learned driver, on either backend.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
import torch

from urbandrive.policy.driver import Ensemble, load_ensemble
from urbandrive.policy.train import pick_device
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.pool import MAX_DRIVERS, Log


class InferenceServer:
    """Answers workers' ``("predict", runs, images, speeds, commands)`` questions, batched per ensemble."""

    def __init__(self, device: str | torch.device = "auto"):
        self.device = pick_device(device) if isinstance(device, str) else device
        self.ensembles: OrderedDict[tuple, Ensemble] = OrderedDict()
        self.images = 0  # images answered (`bench drive` counts steps with it)

    def ensemble(self, runs: tuple) -> Ensemble:
        if runs not in self.ensembles:
            while len(self.ensembles) >= MAX_DRIVERS:  # a study brings a new policy every iteration
                self.ensembles.popitem(last=False)
            self.ensembles[runs] = load_ensemble(runs, self.device)
        self.ensembles.move_to_end(runs)
        return self.ensembles[runs]

    def __call__(self, questions: list) -> list:
        answers: list = [None] * len(questions)
        groups: dict[tuple, list[int]] = {}
        for k, (_, runs, *_rest) in enumerate(questions):
            groups.setdefault(runs, []).append(k)
        for runs, ks in groups.items():
            out = self.ensemble(runs).predict(np.concatenate([questions[k][2] for k in ks]),
                                              np.concatenate([questions[k][3] for k in ks]),
                                              np.concatenate([questions[k][4] for k in ks]))
            start = 0
            for k in ks:
                n = len(questions[k][2])
                answers[k] = out[start:start + n]
                start += n
        self.images += len(questions)
        return answers


def policy_pool(workers: int, *, backend: str = "local", address: str | None = None, log: Log | None = None,
                device: str | torch.device = "auto") -> LockstepPool:
    """``workers`` simulations driven by learned drivers whose policies run batched here."""
    return LockstepPool(workers, InferenceServer(device), backend=backend, address=address, log=log)
