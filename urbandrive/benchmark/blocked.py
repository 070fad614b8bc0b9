"""An "agent blocked" rule for the benchmark: an episode that stands where the expert would drive.

NoCrash keeps a standing car until the timeout (route length at 5 km/h + 20 s). The CARLA
Leaderboard ends a route as a failure once the agent has not moved for 180 s (its ``ActorBlockedTest``:
speed below 0.1 m/s). Standing is not always a fault here: a car waits at red lights, behind queues
and for oncoming traffic, so a step counts towards being blocked only while the car stands
(``STANDING``) *and* the rule-based expert, asked about that very state, would drive on (throttle above
brake). The watch records every such stretch of at least ``RECORD`` seconds (``stalls``: start and
length [s]) in the episode's row, with the rule on or off, so ``blocked_effect`` can tell from any
evaluation what a limit would have changed. With a limit (``BlockedWatch(limit)``, > 0) an episode
ends as failure ``blocked`` once one stretch reaches it.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from experts import RuleBasedExpert
from urbandrive.env.world import WorldView
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import Decision

BLOCKED = "blocked"  # the failure of an episode the rule ended
STANDING = 0.1  # [m/s] below this the car stands (the CARLA Leaderboard's blocked test)
RECORD = 5.0  # [s] shorter stretches are not recorded in a row's ``stalls``


class BlockedWatch:
    """Follows one episode step by step (``step``); see the module docstring."""

    def __init__(self, limit: float = 0.0):
        if not (math.isfinite(limit) and limit >= 0.0):
            raise UrbanDriveError(f"blocked limit {limit}: seconds >= 0 (0: off, NoCrash's own rule)")
        self.limit = limit
        self._expert = RuleBasedExpert()
        self.stalls: list[list[float]] = []  # [start, length] [s] of the recorded stretches
        self._start, self._length = 0.0, 0.0  # the stretch under way [s]

    def step(self, t: float, speed: float, expert_goes: bool, dt: float) -> bool:
        """One step that began at ``t`` [s] with the car at ``speed`` [m/s] and the expert, in that
        state, driving on (``expert_goes``) or waiting; True once the episode is blocked."""
        if speed < STANDING and expert_goes:
            if self._length == 0.0:
                self._start = t
            self._length += dt
        else:
            self._close()
        return self.limit > 0.0 and self._length >= self.limit - 1e-9

    def finish(self) -> list[list[float]]:
        """The recorded stretches, the one under way at the episode's end included."""
        self._close()
        return self.stalls

    def _close(self) -> None:
        if self._length >= RECORD - 1e-9:
            self.stalls.append([round(self._start, 3), round(self._length, 3)])
        self._length = 0.0

    def hook(self, obs: dict, view: WorldView, decision: Decision, info: dict) -> str:
        """``run_episode``'s stop hook: the failure that ends the episode, or ''. The expert is asked
        only on standing steps (its label is reused where the driver already labelled the step)."""
        goes = False
        if view.ego_speed < STANDING:
            label = decision.expert if decision.expert is not None else self._expert.act(view)
            goes = bool(label[1] > label[2])
        return BLOCKED if self.step(info["t"] - view.dt, view.ego_speed, goes, view.dt) else ""


def _stretches(stalls) -> list:
    """A row's ``stalls``; none in a row logged before they were recorded (None or NaN there)."""
    return [] if stalls is None or isinstance(stalls, float) else list(stalls)


def blocked_effect(table: pd.DataFrame, limits: list[float]) -> pd.DataFrame:
    """What a limit would have changed in an evaluation driven without it (its ``episodes.parquet``,
    with the ``stalls`` column): per limit [s], the successes it would have ended (``outcomes_changed``),
    the failures it would have ended earlier as ``blocked`` and the simulated seconds it would have
    saved (each such episode ends ``limit`` seconds into its first stretch that long)."""
    rows = []
    for limit in limits:
        ends = [next((start + limit for start, length in _stretches(s) if length >= limit - 1e-9), None)
                for s in table["stalls"]]
        hit = np.array([e is not None for e in ends], dtype=bool)
        saved = sum(d - e for d, e in zip(table["duration"], ends, strict=True) if e is not None)
        rows.append({"limit_s": limit, "episodes": len(table), "outcomes_changed": int((hit & table["success"]).sum()),
                     "failures_ended_earlier": int((hit & ~table["success"].astype(bool)).sum()),
                     "sim_s_saved": round(float(saved), 1),
                     "share_saved": round(float(saved / table["duration"].sum()), 4) if len(table) else 0.0})
    return pd.DataFrame(rows)
