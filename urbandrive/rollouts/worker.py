"""What runs inside every pool's workers, and the rules all pools share: ``LocalPool``,
``LockstepPool`` and ``RayPool`` each build on this module and on no other pool (``pool_for`` in
``urbandrive.rollouts.pool`` picks among them).

Inside a worker, ``worker_env`` and ``worker_driver`` keep one env and one driver per factory alive
between jobs, so a worker pays for SUMO start-up and model loading once; ``init_worker`` sets a worker
up (one thread, ends with its caller), ``guarded`` runs a job (a failure drops the simulation, so
the retry starts a fresh one) and ``check_retry`` decides whether a failed job is retried. A lockstep
worker's driver asks the caller's process for its policy's answers (``ask_caller``).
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
from collections.abc import Callable
from typing import Any

from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import Driver, DriverFactory

Log = Callable[[str], None]
MAX_DRIVERS = 4  # drivers (loaded policies) a worker keeps; older ones are dropped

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
