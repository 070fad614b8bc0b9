"""Starting and stopping the one libsumo simulation this process may run.

libsumo runs ONE simulation per process and is not thread-safe (SUMO's libsumo documentation): parallel
rollouts use one process per simulation. Within a process the env that reset last owns the simulation;
an env whose simulation was taken over must reset again (``owns`` tells).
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
        # walkers blocked by a car on a crossing (the ego, waiting for them) walk on after 3 s
        "--pedestrian.striping.jamtime.crossing", "3", "--pedestrian.striping.jamtime", "20",
        "--ignore-route-errors", "true",
    ]


def start(owner: object, net_file: Path, seed: int) -> None:
    """(Re)start the process's simulation for ``owner`` (taking it over from any other owner)."""
    global _owner
    args = sumo_args(net_file, seed)
    if libsumo.simulation.isLoaded():
        libsumo.load(args[1:])
    else:
        libsumo.start(args)
    _owner = weakref.ref(owner)


def owns(owner: object) -> bool:
    """Whether ``owner`` still holds the process's simulation."""
    return _owner is not None and _owner() is owner


def require(owner: object) -> None:
    """Raise a clear error when ``owner`` lost the simulation to another env of this process."""
    if not owns(owner):
        raise UrbanDriveError("this env's simulation was taken over by another env of this process "
                              "(libsumo runs one simulation per process); reset() this env again, "
                              "or run each env in its own worker process")


def close(owner: object) -> None:
    """Stop the simulation if ``owner`` holds it."""
    global _owner
    if _owner is not None and _owner() is owner:
        if libsumo.simulation.isLoaded():
            libsumo.close()
        _owner = None
