"""Where the expert waits at a green light before a left turn, can the camera show why?

Drives the expert on the first N Train routes (their weathers, a density, episodes capped) and looks at
every step in which the car stands (below 0.1 m/s) within 6 m of a green light's stop line under the
"left" command: whether the expert holds it there (brake above throttle), whether SUMO's yield flag
(a foe at the ego's permissive link) is set, and whether a vehicle moving faster than 1 m/s lies
inside the camera's frame (``rollouts.record.moving_vehicle_in_frame``) at that step.

    python -m scripts.left_turn_waits [--routes 6] [--density dense] [--cap 150]

Prints one JSON object.

Makes docs/policy.md, run D3T and "Run UF" (the expert's waits before left turns at green lights).
"""

from __future__ import annotations

import argparse
import json

from urbandrive.benchmark.evaluate import benchmark_options
from urbandrive.benchmark.protocol import episodes
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.env.route import LEFT
from urbandrive.env.world import WorldView
from urbandrive.rollouts.drivers import ExpertDriver
from urbandrive.rollouts.episode import run_episode
from urbandrive.rollouts.record import moving_vehicle_in_frame

NEAR_LINE = 6.0  # [m] of the car's centre to the stop line


def left_turn_waits(routes: int, density: str, cap: float) -> dict:
    counts = {"frames": 0, "held": 0, "held_by_yield_flag": 0, "of_those_a_moving_vehicle_in_frame": 0}

    def count(obs: dict, view: WorldView, decision, info: dict) -> None:
        if not (view.ego_speed < 0.1 and view.signal is not None and view.signal.state == "g"
                and view.signal.distance < NEAR_LINE and int(obs["command"]) == LEFT):
            return
        counts["frames"] += 1
        _, throttle, brake = decision.action
        if brake > throttle:
            counts["held"] += 1
            if view.must_yield:
                counts["held_by_yield_flag"] += 1
                counts["of_those_a_moving_vehicle_in_frame"] += moving_vehicle_in_frame(env, view)

    for spec in episodes(["train"])[:routes]:
        config = EnvConfig(town=spec.town, density=density, timeout_cap=cap)
        env = UrbanDriveEnv(config)
        try:
            run_episode(env, ExpertDriver(), seed=spec.seed, options=benchmark_options(spec), on_step=count)
        finally:
            env.close()
    by_yield = counts["held_by_yield_flag"]
    return {"routes": routes, "density": density, "cap_s": cap, **counts,
            "share_in_frame": counts["of_those_a_moving_vehicle_in_frame"] / by_yield if by_yield else float("nan")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--routes", type=int, default=6)
    parser.add_argument("--density", default="dense")
    parser.add_argument("--cap", type=float, default=150.0, help="[s] each episode ends after this long")
    args = parser.parse_args()
    print(json.dumps(left_turn_waits(args.routes, args.density, args.cap)))


if __name__ == "__main__":
    main()
