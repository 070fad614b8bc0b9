"""Where the expert waits at a green light before a left turn, can the camera show why?

Drives the expert on the first N Train routes (their weathers, a density, episodes capped) and looks at
every step in which the car stands (below 0.1 m/s) within 6 m of a green light's stop line under the
"left" command: whether the expert holds it there (brake above throttle), whether SUMO's yield flag
(a foe at the ego's permissive link) is set, and whether a vehicle moving faster than 1 m/s lies
inside the camera's frame (the view's ahead / behind, as wide as it is long) at that step.

    python scripts/left_turn_waits.py [--routes 6] [--density dense] [--cap 150]

Prints one JSON object (docs/policy.md quotes it).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from experts import RuleBasedExpert
from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
from urbandrive.env.route import LEFT
from urbandrive.env.world import WorldView
from urbandrive.sim.town import load_town

MOVING = 1.0  # [m/s] a vehicle faster than this moves
NEAR_LINE = 6.0  # [m] of the car's centre to the stop line


def in_frame(view: WorldView, config: EnvConfig) -> np.ndarray:
    """Which of ``view.vehicles`` have their centre inside the camera's frame (ego-up, square)."""
    c, s = np.cos(view.ego_heading), np.sin(view.ego_heading)
    rel = view.vehicles[:, :2] - view.ego_position
    ahead, left = rel @ np.array([c, s]), rel @ np.array([-s, c])
    half = (config.view_ahead + config.view_behind) / 2
    return (ahead > -config.view_behind) & (ahead < config.view_ahead) & (np.abs(left) < half)


def left_turn_waits(routes: int, density: str, cap: float) -> dict:
    expert = RuleBasedExpert()
    frames = held = by_yield = seen = 0
    for spec in episodes(["train"])[:routes]:
        config = EnvConfig(town=spec.town, density=density, weather=spec.weather, timeout_cap=cap)
        env = UrbanDriveEnv(config)
        try:
            obs, _ = env.reset(seed=spec.seed, options={"route": town_routes(load_town(spec.town))[spec.route]})
            done = False
            while not done:
                view = env.world_view()
                action = expert.act(view)
                if (view.ego_speed < 0.1 and view.signal is not None and view.signal.state == "g"
                        and view.signal.distance < NEAR_LINE and int(obs["command"]) == LEFT):
                    frames += 1
                    if action[2] > action[1]:
                        held += 1
                        if view.must_yield:
                            by_yield += 1
                            seen += bool((in_frame(view, config) & (view.vehicles[:, 3] > MOVING)).any())
                obs, _, terminated, truncated, _ = env.step(action)
                done = terminated or truncated
        finally:
            env.close()
    return {"routes": routes, "density": density, "cap_s": cap, "frames": frames, "held": held,
            "held_by_yield_flag": by_yield, "of_those_a_moving_vehicle_in_frame": seen,
            "share_in_frame": seen / by_yield if by_yield else float("nan")}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--routes", type=int, default=6)
    parser.add_argument("--density", default="dense")
    parser.add_argument("--cap", type=float, default=150.0, help="[s] each episode ends after this long")
    args = parser.parse_args()
    print(json.dumps(left_turn_waits(args.routes, args.density, args.cap)))


if __name__ == "__main__":
    main()
