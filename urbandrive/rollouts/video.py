"""Videos of an episode for people: the render frame with speed, command and infractions written on."""

from __future__ import annotations

from pathlib import Path

import cv2
import imageio.v2 as imageio
import numpy as np

from urbandrive.env.driving_env import UrbanDriveEnv
from urbandrive.env.route import COMMAND_NAMES
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.rollouts.drivers import Driver
from urbandrive.rollouts.episode import run_episode

VIDEO_SUFFIXES = (".gif", ".mp4")


def overlay(frame: np.ndarray, info: dict, command: int) -> np.ndarray:
    """Write speed [km/h], command and the infraction counters onto a copy of ``frame``."""
    img = frame.copy()
    lines = [f"{info['speed'] * 3.6:5.1f} km/h  {COMMAND_NAMES[command]}",
             (f"veh {info['collision_vehicle']} ped {info['collision_pedestrian']} "
             f"other {info['collision_other']} red {info['red_light']}"),
             f"t {info['t']:.1f}s  route {info['route_completion']:.0%}  sidewalk {info['sidewalk']}"]
    if info["failure"] or info["success"]:
        lines.append("SUCCESS" if info["success"] else info["failure"].upper())
    scale = img.shape[0] / 384 * 0.5
    for i, text in enumerate(lines):
        y = int((18 + 18 * i) * img.shape[0] / 384)
        cv2.putText(img, text, (6, y), cv2.FONT_HERSHEY_SIMPLEX, scale, (0, 0, 0), 3, cv2.LINE_AA)
        cv2.putText(img, text, (6, y), cv2.FONT_HERSHEY_SIMPLEX, scale, (255, 255, 255), 1, cv2.LINE_AA)
    return img


def record(env: UrbanDriveEnv, driver: Driver, out: Path, *, seed: int, options: dict | None = None,
           every: int = 1) -> dict:
    """Drive one episode and write every ``every``-th frame to ``out`` (.gif or .mp4)."""
    if out.suffix not in VIDEO_SUFFIXES:
        raise UrbanDriveError(f"video {out} must end in {' or '.join(VIDEO_SUFFIXES)}")
    if env.render_mode != "rgb_array":
        raise UrbanDriveError("recording needs an env made with render_mode='rgb_array'")
    frames = []
    step = 0

    def keep(obs: dict, view, decision, info: dict) -> None:
        nonlocal step
        if step % every == 0 or info["failure"] or info["success"]:
            frames.append(overlay(env.render(), info, obs["command"]))
        step += 1

    info = run_episode(env, driver, seed=seed, options=options, on_step=keep)
    out.parent.mkdir(parents=True, exist_ok=True)
    fps = env.metadata["render_fps"] / every
    if out.suffix == ".gif":
        atomic_write(out, lambda p: imageio.mimsave(p, frames, duration=1.0 / fps, loop=0))
    else:
        atomic_write(out, lambda p: imageio.mimsave(p, frames, fps=fps, macro_block_size=8))
    return info
