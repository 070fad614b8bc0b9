"""The expert's waits that the store marks ``unseen_foe``: what the camera's frame does hold there.

Drives the expert on the first N Train routes (their weathers, a density, episodes capped) and, at
every step whose label ``rollouts.record.unseen_foe`` marks (the expert holds the car for SUMO's yield
flag alone, and no vehicle moving faster than 1 m/s is inside the frame), looks at the frame: is an
oncoming vehicle in it (heading more than 120 deg off the car's, standing or not), how long has the
signal ahead been green, and how far ahead is the nearest oncoming one. With ``--view-ahead`` the
camera sees that far (the frame stays square).

    python -m scripts.unseen_waits [--routes 10] [--density dense] [--cap 150] [--view-ahead 28]

Prints one JSON object.

Makes docs/policy.md, "What the car hits" (what the frame holds at the waits marked ``unseen_foe``).
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from experts import RuleBasedExpert
from urbandrive.benchmark.evaluate import benchmark_options
from urbandrive.benchmark.protocol import episodes
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.env.world import WorldView
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.rollouts.episode import run_episode
from urbandrive.rollouts.record import unseen_foe

ONCOMING = math.radians(120.0)  # heading off the car's by more than this: coming towards it
GREEN_ONSET = 2.0  # [s] a wait within this long of the light turning green


def oncoming_in_frame(env: UrbanDriveEnv, view: WorldView) -> np.ndarray:
    """Forward distances [m] of the vehicles inside the frame that face the car."""
    v = view.vehicles
    off = np.abs(np.remainder(v[:, 2] - view.ego_heading + math.pi, 2 * math.pi) - math.pi)
    ahead, _ = view.ego_frame(v[(off > ONCOMING) & env.in_frame(v[:, :2], view), :2])
    return ahead


def unseen_waits(routes: int, density: str, cap: float, view_ahead: float) -> dict:
    expert = RuleBasedExpert()
    counts = {"marked": 0, "standing": 0, "at_a_green": 0, "within_2s_of_green": 0,
              "an_oncoming_vehicle_in_frame": 0}
    ahead: list[float] = []
    green_since = {"t": math.inf, "state": ""}

    def look(obs: dict, view: WorldView, decision, info: dict) -> None:
        state = view.signal.state if view.signal else ""
        if state == "g" and green_since["state"] != "g":
            green_since["t"] = info["t"]
        green_since["state"] = state
        if not unseen_foe(env, view, decision.expert, expert):
            return
        counts["marked"] += 1
        counts["standing"] += view.ego_speed < 0.1
        counts["at_a_green"] += state == "g"
        counts["within_2s_of_green"] += state == "g" and info["t"] - green_since["t"] <= GREEN_ONSET
        oncoming = oncoming_in_frame(env, view)
        if len(oncoming):
            counts["an_oncoming_vehicle_in_frame"] += 1
            ahead.append(float(oncoming.min()))

    for spec in episodes(["train"])[:routes]:
        env = UrbanDriveEnv(EnvConfig(town=spec.town, density=density, timeout_cap=cap, view_ahead=view_ahead))
        green_since.update(t=math.inf, state="")
        try:
            run_episode(env, ExpertDriver(), seed=spec.seed, options=benchmark_options(spec), on_step=look)
        finally:
            env.close()
    return {"routes": routes, "density": density, "cap_s": cap, "view_ahead": view_ahead, **counts,
            "nearest_oncoming_ahead_m": (np.percentile(ahead, [10, 50, 90]).round(1).tolist() if ahead else [])}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--routes", type=int, default=10)
    parser.add_argument("--density", default="dense")
    parser.add_argument("--cap", type=float, default=150.0, help="[s] each episode ends after this long")
    parser.add_argument("--view-ahead", type=float, default=EnvConfig.view_ahead)
    args = parser.parse_args()
    print(json.dumps(unseen_waits(args.routes, args.density, args.cap, args.view_ahead)))


if __name__ == "__main__":
    main()
