"""Starting and stopping the one libsumo simulation this process may run.

libsumo runs ONE simulation per process and is not thread-safe (FACTS.md, SUMO docs): parallel
rollouts use one process per simulation. A second live owner in the same process is refused.
"""

from __future__ import annotations

import weakref
from pathlib import Path

import libsumo

from urbandrive.errors import UrbanDriveError

STEP_LENGTH = 0.1  # [s] 10 Hz control, the paper's 10 fps data

_owner: weakref.ref | None = None


def sumo_args(net_file: Path, seed: int) -> list[str]:
    """Command line of a headless SUMO run of ``net_file`` with our fixed settings."""
    return [
        "sumo", "-n", str(net_file),
        "--step-length", str(STEP_LENGTH),
        "--seed", str(seed),
        "--no-step-log", "true", "--no-warnings", "true",
        # ego collisions are detected geometrically by the env (SUMO misses moved vehicles, #6327)
        "--collision.action", "none",
        "--time-to-teleport", "60",  # [s] a stuck NPC jumps ahead instead of gridlocking the town
        "--pedestrian.model", "striping",
        "--ignore-route-errors", "true",
    ]


def start(owner: object, net_file: Path, seed: int) -> None:
    """(Re)start the process's simulation for ``owner``; refuses while another owner is alive."""
    global _owner
    current = _owner() if _owner is not None else None
    if current is not None and current is not owner:
        raise UrbanDriveError("libsumo runs one simulation per process and another env still holds it; "
                              "close() that env first, or run this env in a worker process")
    args = sumo_args(net_file, seed)
    if libsumo.simulation.isLoaded():
        libsumo.load(args[1:])
    else:
        libsumo.start(args)
    _owner = weakref.ref(owner)


def close(owner: object) -> None:
    """Stop the simulation if ``owner`` holds it."""
    global _owner
    if _owner is not None and _owner() is owner:
        if libsumo.simulation.isLoaded():
            libsumo.close()
        _owner = None
