"""Rollout workers: one process per simulation (libsumo runs one per process).

The interface the algorithms use is ``WorkerPool.map_unordered(fn, jobs)``: call the picklable ``fn`` on
every job in a worker process and yield ``(job, result)`` as they finish; ``close()`` ends the
workers. ``LocalPool`` implements it with ``concurrent.futures.ProcessPoolExecutor``. Local workers are
forked from multiprocessing's fork server (``urbandrive.rollouts.forkserver``): one process per
caller that imported the workers' libraries once (torch, torchvision, the simulator stack: about 10 s
of CPU on a slow core) and never runs a simulation, so a new worker starts in a fraction of a second
and inherits no simulation (a child forked from the caller would inherit the caller's). A worker gets
the caller's working directory and ``sys.path``, but the environment variables the caller had when
the server started (with its first local worker, or at the start of a CLI command that uses them).
A job that raises anything but UrbanDriveError (a SUMO failure, say) is logged and retried on a fresh
simulation; a worker that dies is replaced (the executor is rebuilt) and its jobs retried.
``RayPool`` (``urbandrive.rollouts.ray_pool``) implements the same two methods with Ray actors;
``make_pool`` picks the backend. ``LockstepPool`` (``urbandrive.rollouts.lockstep``) is the pool
for learned drivers: its workers ask the caller's process for the policy's answers (``ask_caller``),
which batches them. ``pool_for`` is the one place that decides which of them a job gets: every
caller (collection, the benchmark, the study, the benchmarks of speed) asks it.

A pool tells its caller whether the workers write into the caller's folders (``shares_disk``): local
workers do; Ray actors may run on other machines, so they return what they made and the caller writes
it. A job's driver factory may name the files its worker reads (``job.driver.files()``, policy
checkpoints); a pool whose workers do not share the disk ships their bytes (see
``urbandrive.files.ship``).

What runs inside the workers, and the rules every pool shares, is ``urbandrive.rollouts.worker``;
the choices (backends, where inference runs, how many local workers) are ``urbandrive.rollouts.config``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.config import BACKENDS, check_inference, check_local_workers
from urbandrive.rollouts.drivers import DriverFactory
from urbandrive.rollouts.forkserver import worker_context
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.ray_pool import RayPool
from urbandrive.rollouts.worker import Log, check_retry, guarded, init_worker


class WorkerPool(Protocol):
    workers: int
    shares_disk: bool

    def map_unordered(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        """``(job, fn(job))`` for every job, in the order they finish."""

    def close(self) -> None:
        """Stop the workers."""


class LocalPool:
    """``workers`` processes on this machine, one job in flight each (the next job is drawn from the
    iterator only when a worker is free, so the caller can decide late whether more are needed)."""

    shares_disk = True

    def __init__(self, workers: int, *, retries: int = 2, log: Log | None = None):
        check_local_workers(workers)
        self.workers = workers
        self.retries = retries
        self.log = log or (lambda msg: None)
        self._executor: ProcessPoolExecutor | None = None

    def _pool(self) -> ProcessPoolExecutor:
        if self._executor is None:
            self._executor = ProcessPoolExecutor(self.workers, mp_context=worker_context(),
                                                 initializer=init_worker)
        return self._executor

    def map_unordered(self, fn, jobs):
        jobs = iter(jobs)
        flight: dict[Future, tuple[Any, int]] = {}  # future -> (job, attempt)
        exhausted = False
        try:
            while True:
                while not exhausted and len(flight) < self.workers:
                    job = next(jobs, None)
                    if job is None:
                        exhausted = True
                        break
                    flight[self._pool().submit(guarded, fn, job)] = (job, 0)
                if not flight:
                    return
                done, _ = wait(flight, return_when=FIRST_COMPLETED)
                broken = False
                for fut in done:
                    job, attempt = flight.pop(fut)
                    try:
                        result = fut.result()
                    except UrbanDriveError:
                        raise
                    except BrokenProcessPool:
                        broken = True
                        self._retry(flight, fn, job, attempt, "a worker process died", defer=True)
                        continue
                    except Exception as exc:  # noqa: BLE001  a SUMO or driver failure inside the worker
                        self._retry(flight, fn, job, attempt, f"{type(exc).__name__}: {exc}")
                        continue
                    yield job, result
                if broken:
                    self._restart(flight, fn)
        finally:
            for fut in flight:
                fut.cancel()

    def _retry(self, flight, fn, job, attempt: int, why: str, defer: bool = False) -> None:
        check_retry(job, attempt, self.retries, why, self.log)
        if defer:  # resubmitted by _restart once the broken executor is replaced
            flight[Future()] = (job, attempt + 1)
        else:
            flight[self._pool().submit(guarded, fn, job)] = (job, attempt + 1)

    def _restart(self, flight, fn) -> None:
        """Replace a broken executor and resubmit everything that was in flight on it."""
        self.log("a worker died; restarting the workers")
        self._executor.shutdown(wait=False, cancel_futures=True)
        self._executor = None
        pending = list(flight.values())
        flight.clear()
        for job, attempt in pending:
            flight[self._pool().submit(guarded, fn, job)] = (job, attempt)

    def close(self) -> None:
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None


def pool_for(factory: DriverFactory, workers: int, *, backend: str = "local", address: str | None = None,
             log: Log | None = None, device: str = "auto", inline: bool = False, groups: int = 1,
             inference: str = "batched") -> WorkerPool | None:
    """The workers that drive ``factory``'s episodes, ``workers`` simulations at once on ``backend``.
    A factory that serves its networks batched (``factory.inference_server(device, threads)``, learned drivers)
    gets a ``LockstepPool`` whose workers' questions become one forward pass here; any other a
    ``make_pool`` pool. ``inline``: None for one local worker, the caller then drives in its own
    process (a benchmark of one episode at a time). ``groups``: the lockstep workers take turns in
    that many groups (``urbandrive.rollouts.lockstep``). ``inference``: ``batched`` (the lockstep pool
    above) or ``worker``: every worker runs its own copy of the networks on its CPU, one frame at a
    time, in a ``make_pool`` pool (on a few CPU cores cheaper than the lockstep's waiting)."""
    if backend == "local":
        check_local_workers(workers)  # the lockstep pool's too
    if inline and backend == "local" and not address and workers == 1:
        return None
    check_inference(inference)
    server = getattr(factory, "inference_server", None)
    if server is not None and inference == "batched":
        # local workers take every core of this machine while it answers: one thread answers them
        return LockstepPool(workers, server(device, 1 if backend == "local" else None), backend=backend,
                            address=address, log=log, groups=min(groups, workers))
    return make_pool(backend, workers, address=address, log=log)


def make_pool(backend: str, workers: int, *, address: str | None = None, log: Log | None = None) -> WorkerPool:
    """A pool of ``workers`` on ``backend``: ``local`` (processes here) or ``ray`` (actors on the Ray
    cluster at ``address``: ``auto``, ``HOST:PORT``, or None to start one on this machine)."""
    if backend == "local":
        if address:
            raise UrbanDriveError("--ray-address needs --backend ray")
        return LocalPool(workers, log=log)
    if backend == "ray":
        return RayPool(workers, address=address, log=log)
    raise UrbanDriveError(f"unknown backend {backend!r}; choose from {', '.join(BACKENDS)}")
