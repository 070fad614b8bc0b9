"""Run benchmark episodes with a driver and write the per-episode table and a summary.

Output folder: ``episodes.parquet`` (one row per episode) and ``summary.json``, both written
atomically at the end; while running, finished episodes are appended to ``episodes.partial.jsonl`` so
an interrupted evaluation resumes (``resume=True``) without driving them again.
"""

from __future__ import annotations

import dataclasses
import json
import os
from itertools import groupby
from pathlib import Path

import pandas as pd
from tqdm import tqdm

from urbandrive.benchmark.protocol import EpisodeSpec, town_routes
from urbandrive.env.driving_env import FAILURES, EnvConfig, UrbanDriveEnv
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.rollouts.drivers import make_driver
from urbandrive.rollouts.episode import run_episode
from urbandrive.sim.town import load_town

INFRACTIONS = ("collision_vehicle", "collision_pedestrian", "collision_other", "red_light")
PARTIAL = "episodes.partial.jsonl"


def _key(spec: EpisodeSpec) -> tuple:
    """What identifies an episode in the log of an interrupted evaluation."""
    return spec.condition, spec.route, spec.repetition


def _row(spec: EpisodeSpec, info: dict) -> dict:
    return {**dataclasses.asdict(spec), **{k: info[k] for k in INFRACTIONS},
            "success": bool(info["success"]), "failure": info["failure"],
            "route_completion": info["route_completion"], "route_length": info["route_length"],
            "distance": info["distance"], "duration": info["t"], "timeout": info["timeout"],
            "end_x": info["x"], "end_y": info["y"]}


def summarize(rows: pd.DataFrame) -> dict:
    """Success rate, episode count, infraction and failure counts, overall and per condition."""
    def block(df: pd.DataFrame) -> dict:
        return {"success_rate": float(df["success"].mean()) if len(df) else 0.0,
                "episodes": int(len(df)),
                "infractions": {k: int(df[k].sum()) for k in INFRACTIONS},
                "failures": {k: int((df["failure"] == k).sum()) for k in FAILURES},
                "route_completion": float(df["route_completion"].mean()) if len(df) else 0.0}
    out = block(rows)
    out["conditions"] = {c: block(g) for c, g in rows.groupby("condition", sort=False)}
    return out


def evaluate(driver_spec: str, specs: list[EpisodeSpec], *, density: str, out: Path,
             resume: bool = False, image_size: int = 64, progress: bool = True) -> dict:
    """Drive every episode of ``specs``; returns the summary (also written to ``out``)."""
    out.mkdir(parents=True, exist_ok=True)
    partial = out / PARTIAL
    done: dict[tuple, dict] = {}
    if partial.exists():
        if not resume:
            raise UrbanDriveError(f"{out} holds an unfinished evaluation; pass --resume to continue it, "
                                  "or choose another --out")
        for line in partial.read_text().splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line cut short by a crash: that episode is driven again
            done[(row["condition"], row["route"], row["repetition"])] = row  # the fields of _key
    driver = make_driver(driver_spec)
    rows = []
    bar = tqdm(total=len(specs), desc=f"evaluate {driver_spec}", unit="ep", disable=not progress)
    with partial.open("a") as log:
        for town_name, group in groupby(specs, key=lambda s: s.town):
            group = list(group)
            todo = [s for s in group if _key(s) not in done]
            rows += [done[_key(s)] for s in group if _key(s) in done]
            bar.update(len(group) - len(todo))
            if not todo:
                continue
            routes = town_routes(load_town(town_name))
            env = UrbanDriveEnv(EnvConfig(town=town_name, density=density, image_size=image_size))
            try:
                for spec in todo:
                    info = run_episode(env, driver, seed=spec.seed,
                                       options={"route": routes[spec.route], "weather": spec.weather})
                    row = _row(spec, info)
                    log.write(json.dumps(row) + "\n")
                    log.flush()
                    os.fsync(log.fileno())
                    rows.append(row)
                    bar.update(1)
                    bar.set_postfix(success=f"{sum(r['success'] for r in rows) / len(rows):.0%}")
            finally:
                env.close()
    bar.close()
    table = pd.DataFrame(rows)
    summary = {"driver": driver_spec, "density": density, **summarize(table)}
    atomic_write(out / "episodes.parquet", lambda p: table.to_parquet(p, index=False))
    atomic_write(out / "summary.json", lambda p: p.write_text(json.dumps(summary, indent=2)))
    partial.unlink()
    return summary
