"""The fork server local workers start from (see ``urbandrive.rollouts.pool``).

Kept apart from the pool so that a caller can launch the server before it imports anything heavy:
the server then imports the workers' libraries on another core while the caller imports its own.
"""

from __future__ import annotations

import multiprocessing
import os
from multiprocessing import forkserver

# what the fork server imports before it forks workers: the heavy libraries and the rollouts layer
# (the modules jobs come from, higher up, then import in under 0.1 s)
PRELOAD = ("torch", "torchvision", "pandas", "urbandrive.rollouts.lockstep")


def worker_context():
    """The multiprocessing context local workers start from: the fork server, preloaded. The server
    starts with the first worker (or ``launch_fork_server``) and lives as long as this process."""
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(list(PRELOAD))
    return ctx


def launch_fork_server() -> None:
    """Start the fork server without waiting for its imports (the CLI calls this first for commands
    that start local workers; the first worker then waits only for what is left of them)."""
    worker_context()
    forkserver.ensure_running()


def start_fork_server() -> None:
    """Start the fork server and wait until it has imported ``PRELOAD`` (benchmarks call this first,
    so that no timed figure pays for the server's one start)."""
    proc = worker_context().Process(target=os.getpid)
    proc.start()
    proc.join()
