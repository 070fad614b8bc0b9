"""Recording an episode frame by frame: the observation, every control of the decision, and the outcome.

Recovery views (``RecoveryConfig``): on each recorded step, besides the frame the driver saw, the
camera image of up to ``views`` poses displaced sideways and in yaw from the ego's, each labelled by
the expert on the world view of that pose (``UrbanDriveEnv.displaced``; the expert is stateless, so it
can). They are the bird's-eye form of CILRS's side cameras (Codevilla et al. 2019 train on centre and
+-30 degree cameras with a corrected steer label; Learning by Cheating shifts its bird's-eye crops by
about +-1 m and +-5 degrees and moves the targets with them): frames that show the car off its line
with the label that brings it back. Each is a frame of its own, after the frame it was made from, with
``view_lateral`` / ``view_yaw`` giving its displacement (0 / 0 on the frames the driver saw, which are
identical with recovery views on or off: the views draw from generators of their own).

With ``RecoveryConfig.ahead`` > 0 each view is also moved along the ego's heading (at the ego's speed),
forward or back: forward, the car closer to the car, walker or stop line in front than the expert ever
lets it come, with the expert's label there (braking harder), the states a learner that brakes late
drives into; back, a car standing short of where the expert stops, which the expert moves up.
``view_ahead`` records that shift.

Every frame also records ``unseen_foe``: its expert label holds the car (brake above throttle) for
SUMO's yield flag alone (without it the expert would go) while no vehicle moving faster than MOVING is
inside the camera's frame, a wait for a foe the image does not show (at a permissive left-turn green,
an oncoming car still beyond the frame). Training can weight such frames down or leave them out
(``TrainConfig.unseen_foe_weight``).

With ``RecoveryConfig.speed`` > 0 each view is also labelled at a speed drawn from [0, speed] instead
of the ego's, and carries that speed as its input: the expert's action where the car, seen from the same
place, went slower or faster, so the speed input alone no longer tells the action (a standing car at a
green light, which the expert's own driving hardly shows, is labelled with setting off). ``view_dspeed``
records the view's speed minus the ego's. The image does not depend on the ego's speed (without trails).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from experts import RuleBasedExpert
from urbandrive.env.driving_env import INFRACTIONS, UrbanDriveEnv
from urbandrive.env.world import WorldView
from urbandrive.rollouts.config import RecoveryConfig
from urbandrive.rollouts.drivers import Decision, Driver
from urbandrive.rollouts.episode import run_episode

COLUMNS = ["command", "speed", "expert_steer", "expert_throttle", "expert_brake", "steer", "throttle", "brake",
           "learner_steer", "learner_throttle", "learner_brake", "noise", "by_expert", *INFRACTIONS,
           "x", "y", "heading", "route_s", "step", "view_lateral", "view_yaw", "view_ahead", "view_dspeed",
           "unseen_foe"]
MOVING = 1.0  # [m/s] a vehicle faster than this moves (unseen_foe)


def unseen_foe(env: UrbanDriveEnv, view: WorldView, label: np.ndarray | None, expert: RuleBasedExpert) -> bool:
    """Does the expert's ``label`` ([steer, throttle, brake]; None: no expert ran) hold the car only for
    SUMO's yield flag (``expert`` without the flag would go) while no vehicle moving faster than MOVING
    is inside the camera's frame from ``view``?"""
    if label is None or not view.must_yield or not label[2] > label[1]:
        return False
    free = expert.act(dataclasses.replace(view, must_yield=False, yield_wait=0.0))
    return bool(free[1] > free[2]) and not moving_vehicle_in_frame(env, view)


def moving_vehicle_in_frame(env: UrbanDriveEnv, view: WorldView) -> bool:
    """Does the camera's frame from ``view`` hold the centre of a vehicle moving faster than MOVING?"""
    return bool(env.in_frame(view.vehicles[view.vehicles[:, 3] > MOVING, :2], view).any())


@dataclass
class Recording:
    images: np.ndarray  # uint8 (frames, H, W, 3): the observation each decision was made from
    frames: pd.DataFrame  # one row per frame (the store's FRAME_COLUMNS less the store's own)
    info: dict  # the final info of the episode


def record_episode(env: UrbanDriveEnv, driver: Driver, *, seed: int, options: dict | None = None, every: int = 1,
                   recovery: RecoveryConfig = RecoveryConfig()) -> Recording:
    """Drive one episode with ``driver`` and keep every ``every``-th frame: its observation, the pose it
    was seen from, the decision made on it and the infractions the executed control led to (counted
    on the kept frame of the steps in between too), and its recovery views."""
    images, rows = [], []
    before = dict.fromkeys(INFRACTIONS, 0)  # reset() starts every counter at 0
    streams = np.random.SeedSequence([seed, 2]).spawn(2)  # displacements, and the views' weather noise
    draw, noise = np.random.default_rng(streams[0]), np.random.default_rng(streams[1])
    expert = RuleBasedExpert()  # labels the recovery views; tells the waits of unseen_foe
    step = -1
    pending: list[tuple[np.ndarray, dict]] = []  # this step's recovery views, stored after its frame

    def look(obs: dict, view: WorldView) -> None:
        nonlocal step
        step += 1
        pending.clear()
        if not recovery.views or step % every:
            return
        for _ in range(recovery.views):
            lateral, yaw = draw.uniform(-1, 1, 2) * (recovery.lateral, recovery.yaw)
            ahead = draw.uniform(-1, 1) * recovery.ahead if recovery.ahead else 0.0  # no draw: views as without it
            seen = env.displaced(float(lateral), float(yaw), noise, view, ahead=float(ahead))
            if seen is None:
                continue
            image, shifted = seen
            speed = float(obs["speed"][0])  # [m/s] the view's speed input: the ego's, as observed ...
            if recovery.speed:  # ... or drawn (no draw without it: views as before)
                speed = float(np.float32(draw.uniform(0.0, recovery.speed)))
                shifted = dataclasses.replace(shifted, ego_speed=speed)
            label = expert.act(shifted)
            row = {"command": int(obs["command"]), "speed": speed,
                   **Decision(action=label, expert=label).columns(),
                   "x": float(shifted.ego_position[0]), "y": float(shifted.ego_position[1]),
                   "heading": float(shifted.ego_heading), "route_s": float(shifted.route_s), "step": step,
                   "view_lateral": float(lateral), "view_yaw": float(yaw), "view_ahead": float(ahead),
                   "view_dspeed": speed - float(obs["speed"][0]),
                   "unseen_foe": unseen_foe(env, shifted, label, expert)}
            pending.append((image, row))

    def keep(obs: dict, view: WorldView, d: Decision, info: dict) -> None:
        happened = {k: info[k] > before[k] for k in INFRACTIONS}
        if step % every:
            if rows and any(happened.values()):  # on the last kept frame, so that none is lost
                for k, v in happened.items():
                    rows[-1][k] = rows[-1][k] or v
            before.update((k, info[k]) for k in INFRACTIONS)
            return
        images.append(obs["image"])
        rows.append({"command": int(obs["command"]), "speed": float(obs["speed"][0]), **d.columns(), **happened,
                     "x": float(view.ego_position[0]), "y": float(view.ego_position[1]),
                     "heading": float(view.ego_heading), "route_s": float(view.route_s), "step": step,
                     "view_lateral": 0.0, "view_yaw": 0.0, "view_ahead": 0.0, "view_dspeed": 0.0,
                     "unseen_foe": unseen_foe(env, view, d.expert, expert)})
        before.update((k, info[k]) for k in INFRACTIONS)
        for image, row in pending:
            images.append(image)
            rows.append({**row, **dict.fromkeys(INFRACTIONS, False)})

    info = run_episode(env, driver, seed=seed, options=options, on_view=look, on_step=keep)
    frames = pd.DataFrame(rows, columns=COLUMNS)
    for name, value in (("town", env.town.name), ("weather", env.weather.name),
                        ("density", env.density_name), ("driver", driver.name)):
        frames[name] = value
    frames["success"] = bool(info["success"])
    frames["failure"] = info["failure"]
    frames["route_completion"] = float(info["route_completion"])
    return Recording(np.stack(images), frames, info)

