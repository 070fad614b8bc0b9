"""Driving several envs with one batched policy: the envs step in their own processes (libsumo allows one
simulation per process), the policy runs here once per step for all of them.

A single-image ResNet forward pass wastes most of a CPU core's time; batching the envs' images makes
the policy's cost per step fall with the number of envs, so throughput grows with them
(``urbandrive bench drive``). Used by ``evaluate`` for learned drivers without expert mixing.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from urbandrive.env.driving_env import EnvConfig
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.driver import Ensemble, drive_rules
from urbandrive.rollouts.pool import init_worker, reset_worker, worker_env


@dataclass(frozen=True)
class VectorJob:
    """One episode: the env config, its seed and reset options (a dict, or a picklable callable that
    makes them in the env process, for options such as routes that are cheaper to build there)."""

    env: EnvConfig
    seed: int
    options: dict | Callable[[], dict] | None
    tag: object = None  # handed back with the result


def _serve(conn) -> None:
    """An env process: reset / step on request, until told to close."""
    init_worker()
    try:
        while True:
            cmd, arg = conn.recv()
            if cmd == "reset":
                config, seed, options = arg
                options = options() if callable(options) else options
                obs, info = worker_env(config).reset(seed=seed, options=options)
                conn.send(("ok", (obs, info)))
            elif cmd == "step":
                config, action = arg
                obs, _, terminated, truncated, info = worker_env(config).step(action)
                conn.send(("ok", (obs, terminated or truncated, info)))
            else:
                break
    except Exception as exc:  # sent back so the driving process names it
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
    finally:
        reset_worker()
        conn.close()


class VectorDriving:
    """``envs`` env processes driven in lockstep by ``ensemble`` (see the module docstring)."""

    def __init__(self, ensemble: Ensemble, envs: int):
        if envs < 1:
            raise UrbanDriveError(f"need at least 1 env, got {envs}")
        ctx = multiprocessing.get_context("spawn")
        self.ensemble = ensemble
        self.conns, self.procs = [], []
        for _ in range(envs):
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_serve, args=(child,), daemon=True)
            proc.start()
            child.close()
            self.conns.append(parent)
            self.procs.append(proc)

    def _recv(self, i: int):
        status, payload = self.conns[i].recv()
        if status != "ok":
            raise UrbanDriveError(f"env process {i} failed: {payload}")
        return payload

    def run(self, jobs: Iterable[VectorJob], on_step: Callable[[int], None] | None = None
            ) -> Iterator[tuple[VectorJob, dict]]:
        """Drive every job; yields ``(job, final info)`` as episodes end."""
        todo = iter(jobs)
        active: dict[int, tuple[VectorJob, dict]] = {}  # env index -> (job, last obs)

        def start(i: int) -> None:
            job = next(todo, None)
            if job is None:
                return
            self.conns[i].send(("reset", (job.env, job.seed, job.options)))
            obs, _ = self._recv(i)
            active[i] = (job, obs)

        for i in range(len(self.conns)):
            start(i)
        while active:
            order = sorted(active)
            obs = [active[i][1] for i in order]
            controls = drive_rules(self.ensemble.predict(np.stack([o["image"] for o in obs]),
                                                         np.array([o["speed"][0] for o in obs]),
                                                         np.array([o["command"] for o in obs])))
            for i, action in zip(order, controls):
                self.conns[i].send(("step", (active[i][0].env, action)))
            finished = []
            for i in order:
                new_obs, done, info = self._recv(i)
                if done:
                    finished.append((i, active[i][0], info))
                else:
                    active[i] = (active[i][0], new_obs)
            if on_step is not None:
                on_step(len(order))
            for i, job, info in finished:
                del active[i]
                yield job, info
                start(i)

    def close(self) -> None:
        for conn, proc in zip(self.conns, self.procs):
            try:
                conn.send(("close", None))
            except (BrokenPipeError, OSError):
                pass
            proc.join(timeout=10)
            if proc.is_alive():
                proc.terminate()
        self.conns, self.procs = [], []
