"""Learned drivers in several simulations with one batched policy: the lockstep pool and its server."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from cameras import OLD
from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import episodes
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.batched import InferenceServer
from urbandrive.policy.checkpoint import save_policy
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.ensemble import Ensemble
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.worker import ask_caller

ENV = OLD  # a camera without the keys added since (CAMERA_DEFAULTS fill them)


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> list[Path]:
    """Two untrained policies (driving speed and determinism do not depend on training)."""
    out = []
    for seed in (0, 1):
        torch.manual_seed(seed)
        out.append(save_policy(tmp_path_factory.mktemp("runs") / "policy.pt", CILRS(PolicyConfig()), env=ENV, train={}))
    return out


def test_the_server_batches_per_ensemble_and_answers_as_single_passes(runs):
    server = InferenceServer("cpu")
    rng = np.random.default_rng(0)
    questions = [("predict", (str(runs[k % 2]),), rng.integers(0, 256, (1, 64, 64, 3), dtype=np.uint8),
                  rng.uniform(0, 8, 1).astype(np.float32), np.array([k % 4])) for k in range(5)]
    answers = server(questions)
    assert len(server.models) == 2 and server.images == 5
    for (_, key, img, spd, cmd), answer in zip(questions, answers):
        alone = Ensemble([server.ensemble(key).models[0]], torch.device("cpu")).predict(img, spd, cmd)
        np.testing.assert_allclose(answer, alone, atol=1e-5)
    assert not np.allclose(answers[0], server([questions[0][:1] + ((str(runs[1]),),) + questions[0][2:]])[0])


@pytest.mark.slow
def test_lockstep_driving_is_reproducible_and_agrees_with_driving_in_process(runs, tmp_path):
    specs = episodes(["train"], routes=2, repetitions=1, seed=0)
    factory = PolicyFactory(((str(runs[0]),),))
    common = {"density": "empty", "timeout_cap": 20.0, "progress": False}
    evaluate(factory, specs, out=tmp_path / "a", envs=2, **common)
    evaluate(factory, specs, out=tmp_path / "b", envs=2, **common)
    evaluate(factory, specs, out=tmp_path / "one", envs=1, **common)  # one driver in this process
    a, b, one = (pd.read_parquet(tmp_path / d / "episodes.parquet") for d in ("a", "b", "one"))
    pd.testing.assert_frame_equal(a, b)
    assert a["failure"].tolist() == one["failure"].tolist()
    np.testing.assert_allclose(a["route_completion"], one["route_completion"], atol=1e-3)  # batched sums: ~1e-8


@pytest.mark.slow
def test_in_worker_inference_drives_as_one_driver_in_process_does_and_is_recorded(runs, tmp_path):
    specs = episodes(["train"], routes=2, repetitions=1, seed=0)
    factory = PolicyFactory(((str(runs[0]),),))
    common = {"density": "empty", "timeout_cap": 20.0, "progress": False}
    evaluate(factory, specs, out=tmp_path / "own", workers=2, inference="worker", **common)
    evaluate(factory, specs, out=tmp_path / "one", envs=1, **common)  # one driver in this process, frame by frame
    own, one = (pd.read_parquet(tmp_path / d / "episodes.parquet") for d in ("own", "one"))
    pd.testing.assert_frame_equal(own, one)  # both run the network one frame at a time on one thread
    assert json.loads((tmp_path / "own" / "evaluation.json").read_text())["inference"] == "worker"
    with pytest.raises(UrbanDriveError, match="--inference 'gpu'"):
        evaluate(factory, specs, out=tmp_path / "bad", inference="gpu", **common)


def _ask_then_die_once(marker: str) -> int:
    answer = ask_caller(3)
    if not os.path.exists(marker):
        Path(marker).write_text("died")
        os._exit(9)  # the worker dies while its job is half done
    return answer


def _ask_steps(job: tuple[int, int]) -> list:
    """A job that asks the caller ``steps`` times, as a driven episode asks once a step."""
    name, steps = job
    return [ask_caller((name, k)) for k in range(steps)]


@pytest.mark.parametrize("groups", [1, 2])
def test_lockstep_groups_take_turns_and_answer_as_all_at_once(groups):
    batches: list[list[int]] = []

    def answer(questions: list) -> list:
        batches.append([name for name, _ in questions])
        return [name * 100 + k for name, k in questions]

    pool = LockstepPool(4, answer, groups=groups)
    try:
        results = dict(pool.map_unordered(_ask_steps, [(0, 3), (1, 3), (2, 2), (3, 3), (4, 1)]))
    finally:
        pool.close()
    assert results == {(n, s): [n * 100 + k for k in range(s)] for n, s in [(0, 3), (1, 3), (2, 2), (3, 3), (4, 1)]}
    if groups == 1:
        assert batches[0] == [0, 1, 2, 3]  # one batch of every busy worker a round
    else:  # jobs 0-3 start on workers 0-3: the even workers' questions, then the odd ones', in turn
        assert batches[:2] == [[0, 2], [1, 3]] and all(len(b) <= 2 for b in batches)
    with pytest.raises(UrbanDriveError, match="lockstep groups 5"):
        LockstepPool(4, answer, groups=5)


def _fail(_job) -> None:
    raise RuntimeError("stuck")


def _refuse(_job) -> None:
    raise UrbanDriveError("no such town 'atlantis'")


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["local", "ray"])
def test_a_dead_lockstep_worker_is_replaced_and_its_job_retried(backend, tmp_path):
    if backend == "ray":
        pytest.importorskip("ray", reason="the cluster extra is not installed")
        import ray.cloudpickle
        ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # actors cannot import tests/
    log: list[str] = []
    pool = LockstepPool(2, lambda qs: [q * 2 for q in qs], backend=backend, log=log.append)
    try:
        results = dict(pool.map_unordered(_ask_then_die_once, [str(tmp_path / "m1"), str(tmp_path / "m2")]))
        assert results == {str(tmp_path / "m1"): 6, str(tmp_path / "m2"): 6}
        assert sum("died" in m for m in log) == 2
        with pytest.raises(UrbanDriveError, match="atlantis"):
            list(pool.map_unordered(_refuse, [0]))
        log.clear()
        with pytest.raises(UrbanDriveError, match="failed 3 times; last error: RuntimeError: stuck"):
            list(pool.map_unordered(_fail, [0]))
        assert sum("retrying" in m for m in log) == 2  # the default 2 retries, then the error
    finally:
        pool.close()
