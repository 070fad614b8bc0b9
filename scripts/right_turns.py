"""How far the car's left side comes into the lane beside its own on each right turn of a town.

For every pair of roads of TOWN joined by a right turn, a route from 25 m before the junction to the end
of the road turned into is driven by the expert on empty roads (capped at 40 s: a red light may hold it
longer), and over the stretch from 3 m before the junction's stop line to 6 m past its exit the largest
distance is taken by which a left corner of the car lies left of the route's line (SUMO's lane through
the junction, then the lane turned into) beyond half that lane's width: > 0 is that far outside the band
SUMO's lane sweeps, where SUMO's cars do not expect it; past the junction, on a one-lane road, that is
the oncoming lane.
One JSON line per turn the car drove through, sorted by the turn's radius (``turn_radii``: averaged over
three points, the measure ``urbandrive.env.route.tight_right_turns`` refuses by, and at its sharpest).
The random routes' bound ``TIGHTEST_RIGHT_TURN`` was read off this table.

    python -m scripts.right_turns TOWN [--turns 60] [--tighter-than 6]

Makes docs/world.md, the random routes' bound on right turns (`TIGHTEST_RIGHT_TURN`) and the expert's wide
right turns.
"""

from __future__ import annotations

import argparse
import json

from experts import RuleBasedExpert
from scripts.expert_failures import turn_radii
from urbandrive.env.driving_env import UrbanDriveEnv
from urbandrive.env.route import RIGHT, build_route
from urbandrive.errors import UrbanDriveError

LEAD = 25.0  # [m] the route starts this far before the junction
CAP = 40.0  # [s]


def intrusions(town: str, turns: int = 60, tighter_than: float = 6.0) -> list[dict]:
    """Up to ``turns`` right turns of ``town`` whose lane bends tighter than ``tighter_than`` [m]
    (three-point average), each driven once: ``via`` (SUMO's junction lane), ``radius`` and ``sharpest``
    [m], ``intrusion`` [m] (see the module docstring), ``at`` [m] where along the route it was
    largest, from the junction's exit."""
    env = UrbanDriveEnv(town=town, density="empty", timeout_cap=CAP)
    expert, rows, seen = RuleBasedExpert(), [], set()
    try:
        for edge in env.town.net.getEdges():
            if edge.getID() not in env.town.road_edges:
                continue
            for to, conns in edge.getOutgoing().items():
                if len(rows) >= turns or to.getID() not in env.town.road_edges or not any(
                        c.getDirection() == "r" for c in conns):
                    continue
                try:
                    route = build_route(env.town, [edge.getID(), to.getID()], max(edge.getLength() - LEAD, 1.0))
                except UrbanDriveError:  # e.g. a road too short to start on
                    continue
                j = route.junctions[0]
                radius, sharpest = turn_radii(route, j)
                if j.command != RIGHT or j.via in seen or radius >= tighter_than:
                    continue
                seen.add(j.via)
                row = _drive(env, expert, route, j)
                if row is not None:
                    rows.append({"via": j.via, "radius": round(radius, 2), "sharpest": round(sharpest, 2), **row})
    finally:
        env.close()
    return sorted(rows, key=lambda r: r["radius"])


def _drive(env: UrbanDriveEnv, expert: RuleBasedExpert, route, j) -> dict | None:
    """The largest intrusion on one turn; None if the car did not get through it in time."""
    env.reset(seed=0, options={"route": route})
    half = env.town.net.getLane(route.lane_at(j.s_exit + 1.0)[0]).getWidth() / 2  # [m]
    worst, at = None, None
    while True:
        _, _, term, trunc, _ = env.step(expert.act(env.world_view()))
        if j.s_enter - 3.0 <= env.s <= j.s_exit + 6.0:
            for corner in env.car.corners()[[0, 3]]:  # front-left, rear-left
                lat = route.project(corner, env.s)[1] - half
                if worst is None or lat > worst:
                    worst, at = lat, env.s - j.s_exit
        if term or trunc or env.s > j.s_exit + 6.0:
            break
    if worst is None or env.s <= j.s_exit + 6.0:
        return None
    return {"intrusion": round(worst, 2), "at": round(at, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("town", help="a shipped town's name or a .net.xml path")
    parser.add_argument("--turns", type=int, default=60, help="at most this many turns (default 60)")
    parser.add_argument("--tighter-than", type=float, default=6.0,
                        help="only turns whose lane bends tighter than this [m] (default 6)")
    args = parser.parse_args()
    for row in intrusions(args.town, args.turns, args.tighter_than):
        print(json.dumps(row))


if __name__ == "__main__":
    main()
