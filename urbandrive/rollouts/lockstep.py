"""A worker pool whose workers ask this process for answers, all workers at once (lockstep).

Used for learned drivers: each worker steps its own simulation, and at every step its driver asks
(``ask_caller``) for the policy's controls; this process gathers one message from every busy worker
(a question, or the job's result), answers all questions with one call of ``answer(questions)`` - one
batched forward pass, on the GPU when there is one - and sends the answers back. With ``groups`` > 1
the workers take turns in that many groups (worker i in group i mod groups): while this process
answers one group, the others step their simulations, so the network's work overlaps theirs instead
of every core waiting for it. Which questions share a batch depends only on the jobs, the number of
workers and of groups, never on timing, so a run is reproducible: the same seed, workers and groups
give the same results on either backend.

Workers are local processes (a pipe each) or Ray actors (``backend="ray"``; each runs the job in a
thread and trades messages through two queues). Failures are handled as in ``LocalPool``: a job that
fails inside SUMO is retried on a fresh simulation, a worker that dies is replaced and its job
retried, an ``UrbanDriveError`` stops the run.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts import worker
from urbandrive.rollouts.config import BACKENDS
from urbandrive.rollouts.forkserver import worker_context
from urbandrive.rollouts.ray_pool import connect
from urbandrive.rollouts.worker import Log, check_retry, guarded, init_worker

Answer = Callable[[list], list]


def _outcome(fn: Callable[[Any], Any], job: Any) -> tuple:
    """Run the job; the message that reports how it ended."""
    try:
        return ("result", guarded(fn, job))
    except UrbanDriveError as exc:
        return ("fatal", str(exc))
    except Exception as exc:  # noqa: BLE001  a SUMO or driver failure: retried by the caller
        return ("failed", f"{type(exc).__name__}: {exc}")


# ---------------------------------------------------------------------------------- local workers
def _serve(conn) -> None:
    """A local worker: run jobs, asking the caller over the pipe, until told to close."""
    init_worker()

    def ask(question):
        conn.send(("ask", question))
        return conn.recv()

    worker.set_caller(ask)
    try:
        while True:
            msg = conn.recv()
            if msg[0] != "run":
                break
            conn.send(_outcome(msg[1], msg[2]))
    except (EOFError, OSError):
        pass  # the caller went away
    finally:
        worker.reset_worker()


class _LocalWorker:
    def __init__(self):
        ctx = worker_context()
        parent, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child,), daemon=True)
        self.proc.start()
        child.close()
        self.conn = parent

    def start(self, fn, job) -> None:
        self.conn.send(("run", fn, job))

    def reply(self, answer) -> None:
        self.conn.send(answer)

    def message(self) -> tuple:
        try:
            return self.conn.recv()
        except (EOFError, OSError):
            return ("died", f"worker process {self.proc.pid} ended")

    def kill(self) -> None:
        self.proc.terminate()
        self.proc.join(timeout=10)

    def close(self) -> None:
        try:
            self.conn.send(("close",))
        except (BrokenPipeError, OSError):
            pass
        self.proc.join(timeout=10)
        if self.proc.is_alive():
            self.proc.terminate()


# ------------------------------------------------------------------------------------ Ray workers
class _RayServer:
    """Inside a Ray actor: the job runs in a thread; questions and answers pass through two queues."""

    def __init__(self):
        init_worker()
        self.out: queue.Queue = queue.Queue()
        self.answers: queue.Queue = queue.Queue()

        def ask(question):
            self.out.put(("ask", question))
            return self.answers.get()

        worker.set_caller(ask)

    def begin(self, fn, job) -> tuple:
        threading.Thread(target=lambda: self.out.put(_outcome(fn, job)), daemon=True).start()
        return self.out.get()

    def reply(self, answer) -> tuple:
        self.answers.put(answer)
        return self.out.get()


class _RayWorker:
    def __init__(self, remote, ray):
        self.ray = ray
        self.actor = remote.remote()
        self.ref = None

    def start(self, fn, job) -> None:
        self.ref = self.actor.begin.remote(fn, job)

    def reply(self, answer) -> None:
        self.ref = self.actor.reply.remote(answer)

    def message(self) -> tuple:
        ray = self.ray
        try:
            return ray.get(self.ref)
        except ray.exceptions.RayActorError as exc:
            return ("died", type(exc).__name__)
        except ray.exceptions.RayError as exc:  # e.g. a job the actor cannot unpickle
            return ("failed", f"{type(exc).__name__}: {str(exc).splitlines()[-1]}")

    def close(self) -> None:
        self.ray.kill(self.actor)

    kill = close


# ------------------------------------------------------------------------------------- the pool
class LockstepPool:
    """``workers`` workers on ``backend`` answered together by ``answer`` (see the module docstring)."""

    def __init__(self, workers: int, answer: Answer, *, backend: str = "local", address: str | None = None,
                 retries: int = 2, log: Log | None = None, groups: int = 1):
        if workers < 1:
            raise UrbanDriveError(f"--workers must be at least 1, got {workers}")
        if not 1 <= groups <= workers:
            raise UrbanDriveError(f"lockstep groups {groups}: a whole number in 1..{workers} (the workers, which "
                                  "take turns in that many groups; 1: all at once)")
        if backend not in BACKENDS:
            raise UrbanDriveError(f"unknown backend {backend!r}; choose from {', '.join(BACKENDS)}")
        if backend == "local":
            if address:
                raise UrbanDriveError("--ray-address needs --backend ray")
            self._new = _LocalWorker
        else:
            ray = connect(address, workers)
            remote = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(_RayServer)
            self._new = lambda: _RayWorker(remote, ray)
        self.workers, self.answer, self.retries, self.groups = workers, answer, retries, groups
        self.shares_disk = backend == "local"
        self.log = log or (lambda msg: None)
        self._workers: list = []

    def _worker(self, i: int):
        while len(self._workers) <= i:
            self._workers.append(None)
        if self._workers[i] is None:
            self._workers[i] = self._new()
        return self._workers[i]

    def map_unordered(self, fn: Callable[[Any], Any], jobs: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        jobs = iter(jobs)
        busy: dict[int, tuple[Any, int]] = {}  # worker -> (job, attempt)

        def start(i: int, job=None, attempt: int = 0) -> None:
            job = next(jobs, None) if job is None else job
            if job is not None:
                self._worker(i).start(fn, job)
                busy[i] = (job, attempt)

        for i in range(self.workers):
            if len(busy) == i:
                start(i)
        try:
            yield from self._rounds(fn, busy, start)
        finally:  # left early: busy workers are mid-job, waiting for answers; they cannot be reused
            for i in busy:
                self._workers[i].kill()
                self._workers[i] = None

    def _rounds(self, fn, busy: dict, start) -> Iterator[tuple[Any, Any]]:
        turn = 0
        while busy:
            group, turn = turn, (turn + 1) % self.groups
            asking, ended = [], []
            for i in sorted(k for k in busy if k % self.groups == group):  # one message from every busy
                # worker of this turn's group, in a fixed order
                msg = self._worker(i).message()
                if msg[0] == "ask":
                    asking.append((i, msg[1]))
                else:
                    ended.append((i, msg))
            if asking:
                for (i, _), answer in zip(asking, self.answer([q for _, q in asking])):
                    self._worker(i).reply(answer)
            for i, (kind, payload) in ended:
                job, attempt = busy.pop(i)
                if kind == "result":
                    yield job, payload
                    start(i)
                    continue
                if kind == "fatal":
                    raise UrbanDriveError(payload)
                if kind == "died":
                    self.log(f"the worker running {job} died ({payload}); starting a new one")
                    self._workers[i] = None
                check_retry(job, attempt, self.retries, payload, self.log)
                start(i, job, attempt + 1)

    def close(self) -> None:
        for w in self._workers:
            if w is not None:
                w.close()
        self._workers = []
