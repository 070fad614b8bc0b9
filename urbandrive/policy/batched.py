"""Learned drivers in many simulations at once, with one batched policy in this process.

A single-image ResNet pass wastes most of a CPU core and nearly all of a GPU. The workers of a
``LockstepPool`` (``urbandrive/rollouts/lockstep.py``) drive with ``PolicyFactory`` drivers as usual -
benchmark episodes, on-policy rollouts with expert labels, mixtures - while their networks'
predictions come from ``InferenceServer`` here: every step, the questions of all workers become one
forward pass per ensemble on ``device`` (the GPU when there is one). ``pool_for``
(``urbandrive/rollouts/pool.py``) gives every learned driver such a pool, on either backend.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
import torch

from urbandrive.policy.ensemble import Ensemble, load_ensemble
from urbandrive.policy.train import pick_device
from urbandrive.rollouts.worker import MAX_DRIVERS


class InferenceServer:
    """Answers workers' ``("predict", runs, images, speeds, commands)`` questions (an ensemble's
    controls) and ``("unsafe", (safety.pt,), ...)`` ones (a SafeDAgger head's verdict), batched per
    ensemble or head."""

    def __init__(self, device: str | torch.device = "auto", threads: int | None = None):
        self.device = pick_device(device) if isinstance(device, str) else device
        self.models: OrderedDict[tuple, object] = OrderedDict()  # (kind, runs) -> Ensemble / SafetyNet
        self.images = 0  # images answered (`bench drive` counts steps with it)
        # CPU threads of a forward pass (None: torch's own). Local workers keep every core busy while
        # this process answers: a second thread there gains nothing and its OpenMP spin-waits take
        # CPU from the simulations (urbandrive bench eval measures it); the results do not change
        self.threads = threads if self.device.type == "cpu" else None

    def model(self, kind: str, runs: tuple):
        key = (kind, runs)
        if key not in self.models:
            while len(self.models) >= MAX_DRIVERS:  # a study brings a new policy every iteration
                self.models.popitem(last=False)
            if kind == "unsafe":
                from urbandrive.policy.safety import SafetyNet

                self.models[key] = SafetyNet(runs[0], self.device)
            else:
                self.models[key] = load_ensemble(runs, self.device)
        self.models.move_to_end(key)
        return self.models[key]

    def ensemble(self, runs: tuple) -> Ensemble:
        return self.model("predict", runs)

    def __call__(self, questions: list) -> list:
        if self.threads is None:
            return self._answer(questions)
        before = torch.get_num_threads()
        torch.set_num_threads(self.threads)
        try:
            return self._answer(questions)
        finally:
            torch.set_num_threads(before)

    def _answer(self, questions: list) -> list:
        answers: list = [None] * len(questions)
        groups: dict[tuple, list[int]] = {}
        for k, (kind, runs, *_rest) in enumerate(questions):
            groups.setdefault((kind, runs), []).append(k)
        for (kind, runs), ks in groups.items():
            model = self.model(kind, runs)
            answer = model.unsafe if kind == "unsafe" else model.predict
            out = answer(np.concatenate([questions[k][2] for k in ks]), np.concatenate([questions[k][3] for k in ks]),
                         np.concatenate([questions[k][4] for k in ks]))
            start = 0
            for k in ks:
                n = len(questions[k][2])
                answers[k] = out[start:start + n]
                start += n
        self.images += sum(q[0] == "predict" for q in questions)
        return answers
