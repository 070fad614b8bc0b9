"""Why the expert failed where it did: every failed episode of an expert evaluation driven again and described.

For an evaluation folder made with ``--driver expert`` (``urbandrive evaluate`` or ``towns survey``), each
episode that did not succeed is driven again (the same town, route, weather and seed give the same
episode, under the evaluation's timeout cap) and one JSON line is printed for it:
- a vehicle collision: the junction the car was in or nearest to (its command, the lane's radius
  averaged over three points and at its sharpest point [m], how far past its stop line the car's centre
  was [m]), the car's speed and lateral offset, how long it stood in the 30 s before, and the vehicle it
  hit in the frame of the road the junction leads to (``exit_frame``: metres up that road from the
  junction and left of the route's line, its heading against that road's [deg], its speed);
- any failure: the seconds the car stood, per cause (``brake_causes.causes``: what, taken out of the
  world view, lets the expert go), the three junctions it stood before longest, and the times [s] at
  which it stopped waiting for SUMO's foe at an unsignalised minor link (``impatience``).

    python -m scripts.expert_failures EVALUATION_FOLDER [--routes 4,8]

Makes docs/world.md, "The expert" and the survey of generated towns (each failure's causes, replayed).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from experts import RuleBasedExpert
from experts.rule_based import junction_ahead
from scripts.brake_causes import causes
from urbandrive.benchmark.protocol import town_routes
from urbandrive.env.driving_env import STANDING, EnvConfig, UrbanDriveEnv  # STANDING [m/s]
from urbandrive.env.infractions import boxes_overlap
from urbandrive.env.route import Junction, Route
from urbandrive.env.vehicle import box_corners
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.rollouts.episode import run_episode
from urbandrive.sim.town import load_town

BEFORE = 30.0  # [s] looked back from a collision


def junction_near(route: Route, s: float) -> int:
    """Index of the junction of ``route`` whose span holds progress ``s`` [m] (3 m before its stop line
    to 5 m past its exit), else of the nearest one; -1 for a route without junctions."""
    if not route.junctions:
        return -1

    def gap(j: Junction) -> float:
        return 0.0 if j.s_enter - 3.0 <= s <= j.s_exit + 5.0 else min(abs(s - j.s_enter), abs(s - j.s_exit))
    return min(range(len(route.junctions)), key=lambda i: gap(route.junctions[i]))


def turn_radii(route: Route, j: Junction) -> tuple[float, float]:
    """[m] the junction lane's tightest radius, averaged over three points (``Route.smooth_bend``) and at
    its sharpest point; inf for a straight crossing."""
    inside = (route.s >= j.s_enter) & (route.s <= j.s_exit)
    smooth, sharp = np.abs(route.smooth_bend[inside]), np.abs(route.bend[inside])
    return tuple(1.0 / b.max() if len(b) and b.max() > 0 else math.inf for b in (smooth, sharp))


def exit_frame(route: Route, j: Junction, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(up, left) [m] of points ``xy`` (N, 2) from the junction's exit: along the road it leads to and to
    the left of the route's line there (the oncoming lane of a one-lane road is at left ~ 3.2)."""
    h = route.heading_at(j.s_exit)
    d = np.asarray(xy, dtype=np.float64) - route.point_at(j.s_exit)
    return d[:, 0] * math.cos(h) + d[:, 1] * math.sin(h), -d[:, 0] * math.sin(h) + d[:, 1] * math.cos(h)


def describe(folder: Path, routes: set[int] | None = None):
    """One dict per failed episode of the expert evaluation in ``folder`` (see the module docstring)."""
    settings = json.loads((folder / "evaluation.json").read_text())
    if settings.get("driver") != "expert":
        raise SystemExit(f"{folder} is an evaluation of {settings.get('driver')!r}; this replays the expert's")
    rows = pd.read_parquet(folder / "episodes.parquet")
    rows = rows[~rows.success & (rows.route.isin(routes) if routes else True)]
    env, expert = None, RuleBasedExpert()
    for row in rows.itertuples():
        if env is None or env.config.town != row.town:
            if env is not None:
                env.close()
            env = UrbanDriveEnv(EnvConfig(town=row.town, density=settings["density"],
                                          timeout_cap=settings.get("timeout_cap", 0.0)))
        route = town_routes(load_town(row.town), getattr(row, "route_set", "benchmark"))[row.route]  # older: benchmark
        stood, where, recent = collections.Counter(), collections.Counter(), collections.deque(maxlen=round(BEFORE / env.dt))
        gave_up: list[float] = []  # [s] each time the expert stopped waiting for SUMO's foe (impatience)
        was = [False]

        def step(obs, view, decision, info, route=route, stood=stood, where=where, recent=recent, gave_up=gave_up,
                 was=was):
            recent.append(view.ego_speed < STANDING)
            ahead = junction_ahead(view)
            now = bool(view.must_yield and ahead is not None and not expert.yields(view, ahead))
            if now and not was[0]:
                gave_up.append(round(env.t, 1))
            was[0] = now
            if view.ego_speed < STANDING:
                for cause in causes(expert, view, env.config):
                    stood[cause] += env.dt
                where[junction_near(route, view.route_s)] += env.dt

        info = run_episode(env, ExpertDriver(), seed=int(row.seed), options={"route": route, "weather": row.weather},
                           on_step=step)
        out = {"route": int(row.route), "weather": row.weather, "failure": info["failure"], "t": round(env.t, 1),
               "stood_s": {k: round(v, 1) for k, v in stood.most_common()},
               "stood_before_junction_s": {int(k): round(v, 1) for k, v in where.most_common(3)},
               "gave_up_waiting_at_s": gave_up}
        if info["failure"] == "collision_vehicle" and route.junctions:
            view = env.world_view()
            k = junction_near(route, view.route_s)
            j = route.junctions[k]
            veh = view.vehicles
            hit = boxes_overlap(env.car.corners(), box_corners(veh[:, :2], veh[:, 2], veh[:, 4], veh[:, 5]))
            up, left = exit_frame(route, j, veh[hit, :2])
            smooth, sharp = turn_radii(route, j)
            out.update(junction=k, command=j.command, radius_m=round(smooth, 1), sharpest_m=round(sharp, 1),
                       past_stop_line_m=round(view.route_s - j.s_enter, 1), speed=round(view.ego_speed, 2),
                       lateral_m=round(view.lateral_offset, 2), stood_last_30s=round(sum(recent) * env.dt, 1),
                       hit=[{"up_m": round(float(u), 1), "left_m": round(float(lt), 1),
                             "heading_deg": round(float((math.degrees(h - route.heading_at(j.s_exit)) + 180) % 360 - 180)),
                             "speed": round(float(v), 1)} for u, lt, h, v in zip(up, left, veh[hit, 2], veh[hit, 3])])
        yield out
    if env is not None:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="an evaluation folder of the expert (episodes.parquet)")
    parser.add_argument("--routes", default="", help="comma list of route indices (default: every failed one)")
    args = parser.parse_args()
    routes = {int(r) for r in args.routes.split(",") if r} or None
    for out in describe(args.folder, routes):
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
