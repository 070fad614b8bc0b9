"""The Ray backend of the worker pool: one Ray actor per simulation (libsumo runs one per process).

``RayPool`` keeps ``workers`` actors, each with one job in flight, and yields results as they finish,
like ``LocalPool``. An actor that dies (its node lost, the process killed) is replaced and its job
retried on the new one; a job that fails inside SUMO is retried on a fresh simulation; an
``UrbanDriveError`` (bad input) stops the run. Files a job reads (``job.driver.files()``: checkpoints)
go into Ray's object store once per version of the file and each actor fetches them once, so a new
policy is shipped once per iteration, not once per episode (learned drivers usually run in lockstep
instead, ``lockstep.py``, with the policy in the caller's process). Actors may run on other machines,
so the pool says ``shares_disk = False``: workers return what they make and the caller writes it.

Ray is an optional extra (``pip install -e .[cluster]``). Every node of a cluster needs urbandrive
installed the same way (the towns and weathers ship inside it).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

from urbandrive.errors import UrbanDriveError
from urbandrive.files import ship
from urbandrive.rollouts.worker import Log, check_retry, guarded, init_worker, job_files

INSTALL = "pip install -e '.[cluster]'"


def _ray():
    try:
        import ray
    except ImportError as exc:
        raise UrbanDriveError(f"--backend ray needs Ray, which is not installed; install the cluster extra: "
                              f"{INSTALL} (or use --backend local)") from exc
    return ray


LOCAL_CPUS = 16  # Ray's scheduling units on a local cluster: as many actors as the local backend's processes


def connect(address: str | None, workers: int):
    """Ray, joined to the cluster at ``address`` (``auto`` or HOST:PORT), or to a new local one; checks
    that the cluster can hold ``workers`` actors of one CPU each (else they would wait forever)."""
    ray = _ray()
    if not ray.is_initialized():
        try:
            if address:
                _answers(address)  # ray.init retries an address where nothing listens for ever
                ray.init(address=address, logging_level="ERROR", log_to_driver=False)
            else:  # a local cluster: the machine's cores, oversubscribed like local processes
                ray.init(num_cpus=max(os.cpu_count() or 1, LOCAL_CPUS), include_dashboard=False,
                         logging_level="ERROR", log_to_driver=False)
        except ConnectionError as exc:
            raise UrbanDriveError(f"no Ray cluster at --ray-address {address} ({exc}); start one with "
                                  "`ray start --head` or leave --ray-address out for a local one") from exc
    cpus = ray.cluster_resources().get("CPU", 0)
    if cpus < workers:
        raise UrbanDriveError(f"the Ray cluster has {cpus:g} CPUs but {workers} workers were asked for (one CPU "
                              "each); lower --workers (or the preset's workers / eval_envs) or add nodes")
    return ray


CONNECT_TIMEOUT = 5.0  # [s] a Ray address must accept a connection within this


def _answers(address: str, timeout: float = CONNECT_TIMEOUT) -> None:
    """An UrbanDriveError unless something accepts a TCP connection at the Ray ``address`` (HOST:PORT,
    ray://HOST:PORT, or auto: the cluster this machine started last) within ``timeout``."""
    import socket

    fix = "start one with `ray start --head` or leave --ray-address out for a local one"
    where = address
    if address == "auto":
        try:
            from ray._private.services import canonicalize_bootstrap_address

            where = canonicalize_bootstrap_address(address)
        except ConnectionError:
            where = None
        except Exception:  # noqa: BLE001  a private helper of Ray's: without it, ray.init decides
            return
        if not where:
            raise UrbanDriveError(f"--ray-address auto: no Ray cluster was started on this machine; {fix}")
    host, _, port = where.removeprefix("ray://").rpartition(":")
    if not host or not port.isdigit():
        raise UrbanDriveError(f"--ray-address {address}: give auto or HOST:PORT (e.g. 10.0.0.1:6379)")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout).close()
    except OSError as exc:
        raise UrbanDriveError(f"no Ray cluster answers at --ray-address {address} within {timeout:g} s "
                              f"({exc.strerror or type(exc).__name__}); {fix}") from None


class _Actor:
    """What runs inside each actor process."""

    def __init__(self):
        init_worker()
        self.files: dict[str, str] = {}  # path -> id of the object it was shipped as

    def run(self, fn: Callable[[Any], Any], job: Any, files: dict) -> Any:
        import ray
        for path, ref in files.items():
            if self.files.get(path) != ref.hex():
                ship(Path(path), ray.get(ref))
                self.files[path] = ref.hex()
        return guarded(fn, job)


class RayPool:
    """``workers`` Ray actors, one job in flight each (see the module docstring)."""

    shares_disk = False

    def __init__(self, workers: int, *, address: str | None = None, retries: int = 2, log: Log | None = None):
        if workers < 1:
            raise UrbanDriveError(f"--workers must be at least 1, got {workers}")
        ray = self.ray = connect(address, workers)
        self.workers, self.retries = workers, retries
        self.log = log or (lambda msg: None)
        self._remote = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(_Actor)
        self.actors: list = []
        self._objects: dict[tuple, Any] = {}  # (path, mtime, size) -> ObjectRef of its bytes

    def _actor(self, i: int):
        while len(self.actors) <= i:
            self.actors.append(None)
        if self.actors[i] is None:
            self.actors[i] = self._remote.remote()
        return self.actors[i]

    def _files(self, job: Any) -> dict:
        refs = {}
        for path in job_files(job):
            path = Path(path).absolute()
            stat = path.stat()
            key = (str(path), stat.st_mtime_ns, stat.st_size)
            if key not in self._objects:
                self._objects = {k: v for k, v in self._objects.items() if k[0] != key[0]}  # older versions
                self._objects[key] = self.ray.put(path.read_bytes())
            refs[str(path)] = self._objects[key]
        return refs

    def _submit(self, flight: dict, i: int, fn, job, attempt: int) -> None:
        flight[self._actor(i).run.remote(fn, job, self._files(job))] = (i, job, attempt)

    def map_unordered(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        ray = self.ray
        jobs = iter(jobs)
        flight: dict = {}  # ObjectRef -> (actor slot, job, attempt)
        free = list(range(self.workers))
        exhausted = False
        try:
            while True:
                while not exhausted and free:
                    job = next(jobs, None)
                    if job is None:
                        exhausted = True
                        break
                    self._submit(flight, free.pop(0), fn, job, 0)
                if not flight:
                    return
                done, _ = ray.wait(list(flight), num_returns=1)
                ref = done[0]
                i, job, attempt = flight.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayActorError as exc:
                    self.log(f"the actor running {job} died ({type(exc).__name__}); starting a new one")
                    self.actors[i] = None
                    self._retry(flight, i, fn, job, attempt, "its actor died")
                    continue
                except ray.exceptions.RayTaskError as exc:
                    if isinstance(exc.cause, UrbanDriveError):
                        raise UrbanDriveError(str(exc.cause)) from None
                    self._retry(flight, i, fn, job, attempt, f"{type(exc.cause).__name__}: {exc.cause}")
                    continue
                free.append(i)
                yield job, result
        finally:  # jobs still queued are dropped; a running one ends on its actor and is forgotten
            for ref in flight:
                ray.cancel(ref)

    def _retry(self, flight: dict, i: int, fn, job, attempt: int, why: str) -> None:
        check_retry(job, attempt, self.retries, why, self.log)
        self._submit(flight, i, fn, job, attempt + 1)

    def close(self) -> None:
        for actor in self.actors:
            if actor is not None:
                self.ray.kill(actor)
        self.actors = []
