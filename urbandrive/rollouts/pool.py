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

Inside a worker, ``worker_env`` and ``worker_driver`` keep one env and one driver per factory alive
between jobs, so a worker pays for SUMO start-up and model loading once.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import select
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import Driver, DriverFactory
from urbandrive.rollouts.forkserver import worker_context

Log = Callable[[str], None]


BACKENDS = ("local", "ray")
INFERENCE = ("batched", "worker")  # where a learned driver's networks run: batched in the caller, or in each worker
MAX_DRIVERS = 4  # drivers (loaded policies) a worker keeps; older ones are dropped


class WorkerPool(Protocol):
    workers: int
    shares_disk: bool

    def map_unordered(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        """``(job, fn(job))`` for every job, in the order they finish."""

    def close(self) -> None:
        """Stop the workers."""


# ------------------------------------------------------------------------------ inside a worker
_env: UrbanDriveEnv | None = None
_drivers: dict[DriverFactory, Driver] = {}


def worker_env(config: EnvConfig) -> UrbanDriveEnv:
    """This process's env for ``config`` (made on first use, replaced when the config changes)."""
    global _env
    if _env is None or _env.config != config:
        reset_worker()
        _env = UrbanDriveEnv(config)
    return _env


def worker_driver(factory: DriverFactory) -> Driver:
    """This process's driver made by ``factory`` (made once per factory)."""
    if factory not in _drivers:
        while len(_drivers) >= MAX_DRIVERS:  # a long-lived worker sees a new policy every iteration
            del _drivers[next(iter(_drivers))]
        _drivers[factory] = factory()
    return _drivers[factory]


_caller: Callable[[Any], Any] | None = None


def set_caller(ask: Callable[[Any], Any]) -> None:
    """Inside a lockstep worker (``urbandrive.rollouts.lockstep``): how to ask the caller's process."""
    global _caller
    _caller = ask


def ask_caller(question: Any) -> Any:
    """The caller's answer to ``question`` (only inside a lockstep worker)."""
    if _caller is None:
        raise UrbanDriveError("ask_caller outside a lockstep worker")
    return _caller(question)


def in_lockstep_worker() -> bool:
    return _caller is not None


def reset_worker() -> None:
    """Drop the env (its simulation is closed) so that the next job starts a fresh one."""
    global _env
    if _env is not None:
        _env.close()
        _env = None


def job_files(job: Any) -> tuple:
    """The files ``job``'s worker reads: those its driver factory names (``job.driver.files()``)."""
    files = getattr(getattr(job, "driver", None), "files", None)
    return tuple(files()) if files else ()


PR_SET_PDEATHSIG = 1  # prctl(2): the signal this process gets when its parent ends (Linux)


def die_with_caller() -> None:
    """End this local worker when the process that started it ends, however it ends (``kill -9``
    too; issue 59). Its parent is the fork server, which lives as long as any worker holds its pipe,
    so two things: the kernel kills the worker when the fork server ends (``PR_SET_PDEATHSIG``), and a
    thread waits on the caller (``multiprocessing.parent_process()``, the process that asked for the
    worker) and exits when it is gone; the fork server then ends by itself, its last client gone. A
    process that multiprocessing did not start (a Ray actor: Ray ends its own) is left alone."""
    parent = multiprocessing.parent_process()
    if parent is None:
        return
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):  # no libc prctl: the thread below still ends the worker
            pass
    try:
        handle = os.pidfd_open(parent.pid)  # readable once the caller has ended (Linux >= 5.3)
    except ProcessLookupError:  # the caller ended before this worker started
        os._exit(1)
    except (AttributeError, OSError):
        handle = None

    def watch() -> None:
        if handle is not None:
            select.select([handle], [], [])
        else:  # poll where there are no pidfds
            while os.getppid() != 1 and _alive(parent.pid):
                time.sleep(1.0)
        os._exit(1)  # no cleanup to wait for: every file a worker writes is written atomically

    threading.Thread(target=watch, name="die-with-caller", daemon=True).start()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def init_worker() -> None:
    """Set up a worker process (multiprocessing has already moved a forked one into the caller's
    working directory and ``sys.path``); it ends with its caller (``die_with_caller``)."""
    die_with_caller()
    # each worker is one of `workers` processes sharing the machine's cores: one thread each. A forked
    # worker's torch read OMP_NUM_THREADS when the server imported it, so it is told directly; a worker
    # without torch yet (a Ray actor) imports it, if ever, after this.
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = "1"
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


def check_retry(job: Any, attempt: int, retries: int, why: str, log: Log) -> None:
    """Before retrying ``job`` after its attempt ``attempt`` (0-based) failed for ``why``: raise once
    its ``retries`` are spent, else log the retry. Every pool backend retries through this."""
    if attempt >= retries:
        raise UrbanDriveError(f"job {job} failed {attempt + 1} times; last error: {why}")
    log(f"job {job} failed ({why}); retrying (attempt {attempt + 2})")


def guarded(fn: Callable[[Any], Any], job: Any) -> Any:
    try:
        return fn(job)
    except UrbanDriveError:
        raise
    except BaseException:
        reset_worker()  # the simulation may be broken: the retry starts a new one
        raise


# ------------------------------------------------------------------------------------ the pool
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


def max_local_workers() -> int:
    """The most local worker processes a pool may start: 8 per core (each holds a simulation and
    its libraries, about 1 GB; more only swap)."""
    return 8 * (os.cpu_count() or 1)


def check_local_workers(workers: int) -> None:
    """Refuse a number of local worker processes below 1 or above ``max_local_workers``."""
    if not 1 <= workers <= max_local_workers():
        raise UrbanDriveError(f"--workers {workers}: local worker processes, at least 1 and at most "
                              f"{max_local_workers()} (8 per core of this machine; --backend ray for more)")


def check_inference(inference: str, what: str = "--inference") -> str:
    """``inference`` if it is one of INFERENCE, else an error naming ``what`` (the flag or preset key)."""
    if inference not in INFERENCE:
        raise UrbanDriveError(f"{what} {inference!r}: choose from {', '.join(INFERENCE)}")
    return inference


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
        from urbandrive.rollouts.lockstep import LockstepPool  # it builds on this module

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
        from urbandrive.rollouts.ray_pool import RayPool  # Ray is an optional extra
        return RayPool(workers, address=address, log=log)
    raise UrbanDriveError(f"unknown backend {backend!r}; choose from {', '.join(BACKENDS)}")
