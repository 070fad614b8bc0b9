"""`urbandrive bench eval`: the benchmark's episodes driven by the expert and by a learned policy,
side by side, with where a step's CPU time goes.

Both arms drive the same dense episodes (``routes`` routes of a condition, each in its weather) the
way ``urbandrive.benchmark.evaluate`` drives them: the expert in ``workers`` processes, the policy in
``envs`` lockstep processes answered by one batched forward pass in this process (``pool_for``), and
with ``in_worker`` in ``workers`` processes that each run the network themselves, one frame at a time.
The policy is ``policy`` (a run folder) or, by default, an untrained CILRS with the default preset's
camera riding along the expert: the expert drives (a mixture with the expert's share 1) while the
network answers every step, so both arms drive the very same trajectories and their step rates
differ only by what driving a learner costs (the network, the lockstep, the messages). A trained
policy drives episodes of its own (other lengths, other traffic), so only steps per second compare.

Where the time goes is measured with CPU clocks, not estimated: inside every worker each part of a
step (SUMO's step, rendering the image, the world view, the driver, the messages to this process) is
timed with ``time.thread_time`` by wrappers this module puts around the env's and the driver's
methods in the worker (no code of theirs changes); here, the answers' CPU (``time.process_time``:
the network's threads included) and the whole process's. What is left of ``cores x wall`` is idle:
cores that wait (for the lockstep's slowest worker, for the network, for the last episodes).
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import torch

from urbandrive.algorithms.preset import load_preset
from urbandrive.benchmark.evaluate import BenchmarkJob, drive_benchmark_episode
from urbandrive.benchmark.protocol import episodes
from urbandrive.env.driving_env import EnvConfig
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.checkpoint import CAMERA_KEYS, save_policy
from urbandrive.policy.driver import PolicyFactory, driver_factory
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.rollouts import worker
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.rollouts.forkserver import start_fork_server
from urbandrive.rollouts.pool import pool_for
from urbandrive.rollouts.worker import worker_driver, worker_env
from urbandrive.sim.sumo import STEP_LENGTH

PARTS = ("sumo", "render", "world_view", "driver", "messages", "reset", "env_other")  # a worker's step


class _Clock:
    """CPU seconds per named part; a part's time excludes the parts timed inside it."""

    def __init__(self):
        self.spent: dict[str, float] = dict.fromkeys(PARTS, 0.0)
        self._stack: list[float] = []  # the CPU time of the parts inside each open part

    def wrap(self, name: str, fn: Callable) -> Callable:
        def timed(*args, **kwargs):
            t0 = time.thread_time()
            self._stack.append(0.0)
            try:
                return fn(*args, **kwargs)
            finally:
                inner = self._stack.pop()
                total = time.thread_time() - t0
                self.spent[name] += total - inner
                if self._stack:
                    self._stack[-1] += total
        return timed


def _timed_episode(job: BenchmarkJob) -> dict:
    """``drive_benchmark_episode`` with its step's parts timed (in the worker); the row carries the
    times under ``_cpu``."""
    env, driver = worker_env(job.env), worker_driver(job.driver)
    clock, caller = _Clock(), worker._caller
    for name, part in (("step", "env_other"), ("reset", "reset"), ("world_view", "world_view"),
                       ("_observe", "render"), ("_simulate", "sumo")):
        setattr(env, name, clock.wrap(part, getattr(env, name)))
    driver.act = clock.wrap("driver", driver.act)
    if caller is not None:  # a lockstep worker: its questions to this process
        worker.set_caller(clock.wrap("messages", caller))
    t0 = time.thread_time()
    try:
        row = drive_benchmark_episode(job)
    finally:  # the env and the driver outlive the job in this worker: their own methods again
        for name in ("step", "reset", "world_view", "_observe", "_simulate"):
            del env.__dict__[name]
        del driver.__dict__["act"]
        if caller is not None:
            worker.set_caller(caller)
    row["_cpu"] = {**clock.spent, "worker_total": time.thread_time() - t0}
    return row


def _arm(factory, jobs: list[BenchmarkJob], at_once: int, groups: int = 1, inference: str = "batched") -> dict:
    """Drive ``jobs`` with ``factory`` as the benchmark does (``pool_for``); its rates and CPU parts."""
    answer_cpu = [0.0]
    pool = pool_for(factory, at_once, groups=groups, inference=inference)
    if hasattr(pool, "answer"):  # a lockstep pool: time the batched answers here
        answer = pool.answer

        def timed_answer(questions: list) -> list:
            t0 = time.process_time()
            try:
                return answer(questions)
            finally:
                answer_cpu[0] += time.process_time() - t0
        pool.answer = timed_answer
    rows = []
    main0, t0 = time.process_time(), time.perf_counter()
    try:
        for _, row in pool.map_unordered(_timed_episode, [dataclasses.replace(j, driver=factory) for j in jobs]):
            rows.append(row)
    finally:
        pool.close()
    wall, main_cpu = time.perf_counter() - t0, time.process_time() - main0
    steps = sum(round(r["duration"] / STEP_LENGTH) for r in rows)
    parts = {k: sum(r["_cpu"][k] for r in rows) for k in PARTS}
    workers_cpu = sum(r["_cpu"]["worker_total"] for r in rows)
    parts["worker_untimed"] = workers_cpu - sum(parts.values())  # job set-up, the episode loop itself
    parts["inference"] = answer_cpu[0]
    parts["main_other"] = main_cpu - answer_cpu[0]  # gathering and sending messages, logging
    cores = len(os.sched_getaffinity(0))
    parts["idle"] = max(cores * wall - workers_cpu - main_cpu, 0.0)
    return {"wall_s": round(wall, 2), "episodes": len(rows), "steps": steps,
            "steps_per_s": round(steps / wall, 1), "episodes_per_min": round(len(rows) / wall * 60, 2),
            "success": sum(bool(r["success"]) for r in rows),
            "cpu_ms_per_step": {k: round(v / max(steps, 1) * 1e3, 3) for k, v in parts.items()}}


def _shadow_policy(folder: Path) -> PolicyFactory:
    """An untrained CILRS with the default preset's camera, riding along the expert (see the module
    docstring)."""
    env = load_preset("quick").data.env()
    camera = {k: getattr(env, k) for k in CAMERA_KEYS}
    torch.manual_seed(0)
    run = save_policy(folder / "policy.pt", CILRS(PolicyConfig(image_size=env.image_size)), env=camera, train={})
    return PolicyFactory(((str(run),),), weights=(0.0,), expert_weight=1.0)


def bench_eval(routes: int = 16, policy: str | None = None, condition: str = "train", density: str = "dense",
               workers: int = 2, envs: int = 8, timeout_cap: float = 0.0, groups: tuple[int, ...] = (1,),
               in_worker: bool = False) -> dict:
    """The JSON figures of ``urbandrive bench eval`` (see the module docstring)."""
    if policy is not None and not policy.startswith("policy:"):
        raise UrbanDriveError(f"--policy {policy}: give policy:RUN (a trained run folder or checkpoint)")
    for flag, value in (("--workers", workers), ("--envs", envs)):
        if value < 1:
            raise UrbanDriveError(f"{flag} {value}: at least 1 (the expert's processes, the policy's lockstep envs)")
    start_fork_server()  # no arm pays for the server's one start
    specs = episodes([condition], routes=routes)
    with tempfile.TemporaryDirectory(prefix="urbandrive-bench-") as tmp:
        learner = driver_factory(policy) if policy else _shadow_policy(Path(tmp))
        camera = learner.camera()
        jobs = [BenchmarkJob(s, EnvConfig(town=s.town, density=density, timeout_cap=timeout_cap, **camera), learner)
                for s in specs]
        expert = _arm(ExpertFactory(), jobs, workers)
        learners = {g: _arm(learner, jobs, envs, g) for g in groups}
        own = _arm(learner, jobs, workers, inference="worker") if in_worker else None
    out = {"condition": condition, "density": density, "routes": routes, "workers": workers, "envs": envs,
           "policy": policy or "untrained CILRS, the expert at the wheel (the same trajectories)",
           "device": str(torch.device("cuda" if torch.cuda.is_available() else "cpu")), "expert": expert}
    for g, arm in learners.items():
        tag = "learner" if g == groups[0] else f"learner_groups_{g}"
        out[tag] = {"groups": g, **arm}
        out[f"{tag}_vs_expert_steps_per_s"] = round(arm["steps_per_s"] / expert["steps_per_s"], 3)
        out[f"{tag}_vs_expert_episodes_per_min"] = round(arm["episodes_per_min"] / expert["episodes_per_min"], 3)
    if own is not None:
        out["learner_in_worker"] = own
        out["learner_in_worker_vs_expert_steps_per_s"] = round(own["steps_per_s"] / expert["steps_per_s"], 3)
    return out
