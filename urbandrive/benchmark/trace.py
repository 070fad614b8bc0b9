"""Per-step traces of benchmark episodes: what the driver did, what the expert would have done, and
what the car saw, for reading a failure after the fact.

One row per step, taken from the observation and world view the decision was made from and the info
that followed it. A learned driver's trace also holds the expert's label of every state it visited
(the evaluation asks the policy driver to label), so "where did it stop agreeing with the expert" is
a query on the table.
"""

from __future__ import annotations

import math
from pathlib import Path

from urbandrive.benchmark.protocol import EpisodeSpec
from urbandrive.env.world import WorldView
from urbandrive.rollouts.drivers import Decision

TRACE_DIR = "traces"


def trace_path(out: Path, spec: EpisodeSpec) -> Path:
    """Where the trace of ``spec``'s episode lives inside the evaluation folder ``out``: named by its
    condition, route, repetition and weather (a route drives in several with ``weathers_per_route``),
    validation routes' with ``validation-`` before."""
    routes = "" if spec.route_set == "benchmark" else f"{spec.route_set}-"
    return (out / TRACE_DIR /
            f"{routes}{spec.condition}-route{spec.route:02d}-rep{spec.repetition}-{spec.weather}.parquet")


class Trace:
    """Collects rows through ``hook`` (a ``run_episode`` step hook)."""

    def __init__(self):
        self.rows: list[dict] = []

    def hook(self, obs: dict, view: WorldView, decision: Decision, info: dict) -> None:
        # [s] at the end of the step; the rest as the step began: [m], [m/s], [m] along / left of the route
        row = {"t": info["t"], "x": float(view.ego_position[0]), "y": float(view.ego_position[1]),
               "speed": float(obs["speed"][0]), "command": int(obs["command"]),
               "route_s": view.route_s, "lateral_offset": view.lateral_offset,
               "signal": view.signal.state if view.signal else "",
               "signal_distance": view.signal.distance if view.signal else math.nan,  # [m] to its stop line
               **decision.columns(), "failure": info["failure"]}
        self.rows.append(row)
