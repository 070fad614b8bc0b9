"""Run benchmark episodes with a driver and write the per-episode table and a summary.

Output folder: ``evaluation.json`` (the settings, written first), ``episodes.parquet`` (one row per
episode) and ``summary.json``, both written atomically at the end; a finished evaluation is never
overwritten, and a resumed one must have the same settings. While running, finished episodes are
appended to ``episodes.partial.jsonl`` so an interrupted evaluation resumes (``resume=True``) without
driving them again. With ``trace=True``
each episode's per-step trace (``urbandrive.benchmark.trace``) goes to ``traces/``, written before the
episode is logged as done.
"""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import pandas as pd
from tqdm import tqdm

from urbandrive.benchmark.blocked import BlockedWatch
from urbandrive.benchmark.protocol import EpisodeSpec, town_routes
from urbandrive.benchmark.trace import Trace, trace_path
from urbandrive.env.driving_env import FAILURES, INFRACTIONS, NO_CONTACT, EnvConfig
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, read_json, writable_folder
from urbandrive.policy.checkpoint import CAMERA_DEFAULTS
from urbandrive.policy.driver import PolicyFactory, driver_factory
from urbandrive.resume import refuse_other_settings, refuse_without_resume
from urbandrive.rollouts.drivers import DriverFactory
from urbandrive.rollouts.episode import run_episode
from urbandrive.rollouts.config import check_inference, check_local_workers, max_local_workers
from urbandrive.rollouts.pool import WorkerPool, pool_for
from urbandrive.rollouts.worker import reset_worker, worker_driver, worker_env
from urbandrive.sim.town import load_town

PARTIAL = "episodes.partial.jsonl"
SETTINGS = "evaluation.json"
SUMMARY = "summary.json"
TRACE_KEY = "_trace"  # a row's trace on its way from the worker; never written to the table


def _key(spec: EpisodeSpec) -> tuple:
    """What identifies an episode in the log of an interrupted evaluation."""
    return _row_key(dataclasses.asdict(spec))


def _row_key(row: dict) -> tuple:
    """``_key`` of a logged row (one logged before route sets existed drove the benchmark routes)."""
    return row["condition"], row["route"], row["repetition"], row["weather"], row.get("route_set", "benchmark")


def _row(spec: EpisodeSpec, info: dict) -> dict:
    return {**dataclasses.asdict(spec), **{k: info[k] for k in INFRACTIONS},
            "success": bool(info["success"]), "failure": info["failure"],
            "route_completion": info["route_completion"], "route_length": info["route_length"],
            "distance": info["distance"], "duration": info["t"], "timeout": info["timeout"],
            "end_x": info["x"], "end_y": info["y"], "end_speed": info["speed"],
            **{f"contact_{k}": info["contact"].get(k, none) for k, none in NO_CONTACT.items()}}


def with_infractions(table: pd.DataFrame) -> pd.DataFrame:
    """``table`` of episodes with every INFRACTIONS counter as an int column, 0 where a table (or log)
    written before a counter existed lacks it (``sidewalk``: older tables ended such episodes instead)."""
    return table.assign(**{k: table[k].fillna(0).astype(int) if k in table else 0 for k in INFRACTIONS})


def summarize(rows: pd.DataFrame) -> dict:
    """Success rate, episode count, infraction and failure counts, overall and per condition."""
    rows = with_infractions(rows)

    def block(df: pd.DataFrame) -> dict:
        return {"success_rate": float(df["success"].mean()) if len(df) else 0.0,
                "episodes": len(df),
                "infractions": {k: int(df[k].sum()) for k in INFRACTIONS},
                "failures": {k: int((df["failure"] == k).sum()) for k in FAILURES},
                "route_completion": float(df["route_completion"].mean()) if len(df) else 0.0}
    out = block(rows)
    out["conditions"] = {c: block(g) for c, g in rows.groupby("condition", sort=False)}
    return out


@dataclass(frozen=True)
class BenchmarkJob:
    spec: EpisodeSpec
    env: EnvConfig
    driver: DriverFactory
    trace: bool = False  # also return the episode's per-step trace (as rows under TRACE_KEY)
    blocked: float = 0.0  # [s] > 0: end the episode as failure "blocked" after standing this long where
    # the expert would drive (urbandrive.benchmark.blocked); 0: NoCrash's timeout only

    def __str__(self) -> str:
        return f"{self.spec.condition} route {self.spec.route} repetition {self.spec.repetition}"


@lru_cache(maxsize=8)
def _routes(town: str, route_set: str) -> list:
    return town_routes(load_town(town), route_set)


def benchmark_options(spec: EpisodeSpec) -> dict:
    """Reset options of a benchmark episode (built where the env runs)."""
    return {"route": _routes(spec.town, spec.route_set)[spec.route], "weather": spec.weather}


def drive_benchmark_episode(job: BenchmarkJob) -> dict:
    """Drive one benchmark episode (in this process's env for the job's config); its table row."""
    env = worker_env(job.env)
    trace = Trace() if job.trace else None
    watch = BlockedWatch(job.blocked)
    info = run_episode(env, worker_driver(job.driver), seed=job.spec.seed, options=benchmark_options(job.spec),
                       on_step=trace.hook if trace else None, stop=watch.hook)
    row = {**_row(job.spec, info), "stalls": watch.finish()}
    if trace:
        row[TRACE_KEY] = trace.rows
    return row


def _check_settings(out: Path, settings: dict) -> None:
    """An evaluation in ``out`` continues only with the settings it began with (``evaluation.json``,
    read with the defaults of keys added since it was written)."""
    path = out / SETTINGS
    if not path.is_file():
        raise UrbanDriveError(f"{out} holds an evaluation without its {SETTINGS} (made by an older urbandrive); "
                              "choose another --out")
    have = read_json(path, "the evaluation's settings", f"move {out} away and evaluate again in a new --out")
    want = json.loads(json.dumps(settings))
    if isinstance(have.get("camera"), dict):  # one begun before a camera key existed was drawn with its default
        have["camera"] = {**{k: v for k, v in CAMERA_DEFAULTS.items() if k in want["camera"]}, **have["camera"]}
    for episode in have.get("episodes", []):  # one begun before route sets existed drove the benchmark routes
        episode.setdefault("route_set", "benchmark")
    if "brake_gain" in want and "brake_gain" not in have:
        raise UrbanDriveError(f"{out} holds a policy's evaluation made before urbandrive recorded the drive-time "
                              "brake gain, so with which gain it was driven is unknown; choose another --out")
    refuse_other_settings(out, have, want, "an evaluation", "resume it with the same ones or choose another --out")


def _same_finished(out: Path, settings: dict, resume: bool) -> bool:
    """True when ``out`` holds this finished evaluation and ``resume`` asks to continue it (nothing is
    left to drive); an error when it holds a finished one and ``resume`` is not given."""
    if not (out / SUMMARY).is_file() or (out / PARTIAL).exists():
        return False
    if not resume:
        raise UrbanDriveError(f"{out} holds a finished evaluation; choose another --out (or --resume, which "
                              "returns it when the settings are the same)")
    if (out / SETTINGS).is_file():  # one finished before settings were written is returned as it is
        _check_settings(out, settings)
    return True


def _driven(out: Path, settings: dict, resume: bool) -> dict[tuple, dict]:
    """The resume point of an unfinished evaluation in ``out``: its logged rows by ``_key`` (none for
    one that begins now, whose settings are written here)."""
    partial_log = out / PARTIAL
    if not partial_log.exists():
        atomic_write(out / SETTINGS, lambda p: p.write_text(json.dumps(settings, indent=1)))
        return {}
    refuse_without_resume(out, "an unfinished evaluation", resume)
    _check_settings(out, settings)
    done = {}
    for line in partial_log.read_text().splitlines():
        try:
            row = json.loads(line)
            key = _row_key(row)
        except (json.JSONDecodeError, KeyError, TypeError):
            continue  # a line cut short by a crash (or damaged): that episode is driven again
        done[key] = row
    return done


def _checked_camera(factory: DriverFactory, image_size: int | None) -> dict:
    """The camera ``factory`` drives with: a learned driver's own (``image_size``, if given, must be its
    size), other drivers' ``image_size`` px (default the env's)."""
    if not isinstance(factory, PolicyFactory):
        return {"image_size": image_size or EnvConfig.image_size}
    camera = factory.camera()
    if image_size is not None and image_size != camera["image_size"]:
        raise UrbanDriveError(f"the policy was trained on {camera['image_size']} px images, not {image_size}; "
                              "evaluate it at its own size")
    return camera


def _check_runners(workers: int, envs: int, backend: str, timeout_cap: float, blocked: float, groups: int,
                   inference: str) -> None:
    """Refuse settings of who drives (before they are capped at the number of episodes) and of the rules."""
    if workers < 1:
        raise UrbanDriveError(f"--workers must be at least 1, got {workers}")
    if backend == "local":
        check_local_workers(workers)
        if envs > max_local_workers():
            raise UrbanDriveError(f"--envs {envs}: at most {max_local_workers()} here (each is a worker process)")
    if envs < 1:
        raise UrbanDriveError(f"--envs must be at least 1 (envs driven at once by a policy), got {envs}")
    if not timeout_cap >= 0.0:
        raise UrbanDriveError(f"--timeout-cap {timeout_cap}: seconds >= 0 (0: NoCrash's own timeout)")
    BlockedWatch(blocked)  # refuses a bad limit here, not in a worker
    if not 1 <= groups <= envs:
        raise UrbanDriveError(f"--groups {groups}: a whole number in 1..--envs ({envs}); the envs a policy drives "
                              "take turns in that many groups")
    check_inference(inference)


def _settings(name: str, factory: DriverFactory, specs: list[EpisodeSpec], density: str, timeout_cap: float,
              camera: dict, blocked: float, inference: str) -> dict:
    """What an evaluation is (``evaluation.json``): a resume must have the same."""
    settings = {"driver": name, "density": density, "timeout_cap": timeout_cap, "camera": camera,
                "episodes": [dataclasses.asdict(s) for s in specs]}
    if blocked:  # written only when on, so evaluations begun before the rule existed still resume
        settings["blocked"] = blocked
    if isinstance(factory, PolicyFactory):  # the spec names a gain only when it is not the default
        settings["brake_gain"] = factory.brake_gain
        if inference != "batched":  # written only then, so evaluations begun before the choice still resume
            settings["inference"] = inference
    return settings


def evaluate(driver: str | DriverFactory, specs: list[EpisodeSpec], *, density: str, out: Path,
             resume: bool = False, image_size: int | None = None, workers: int = 1, envs: int = 8,
             timeout_cap: float = 0.0, backend: str = "local", address: str | None = None,
             pool: WorkerPool | None = None, progress: bool = True, trace: bool = False,
             blocked: float = 0.0, groups: int = 1, inference: str = "batched") -> dict:
    """Drive every episode of ``specs``; returns the summary (also written to ``out``). Episodes are
    jobs of ``pool`` if given, else of ``pool_for``'s: a learned driver drives ``envs`` simulations at
    once with one batched policy here, other drivers run in ``workers`` processes, on ``backend``
    (one local simulation: in this process). ``trace``: write each episode's per-step trace,
    a learned driver's with the expert's label of every step. A learned driver sees the camera it was
    trained with (``image_size``, if given, must match it); other drivers ``image_size`` px (default 64).
    ``blocked`` [s] > 0 ends an episode that stands that long where the expert would drive
    (``urbandrive.benchmark.blocked``); every row records such stretches (``stalls``) either way.
    ``groups``: a learned driver's envs take turns in that many groups (``rollouts.lockstep``).
    ``inference``: ``batched`` (the ``envs`` above) or ``worker`` (``workers`` processes, each with its
    own copy of the networks, one frame at a time: ``rollouts.pool.pool_for``). Resumes as every job
    does (``urbandrive.resume``)."""
    factory = driver_factory(driver) if isinstance(driver, str) else driver
    camera = _checked_camera(factory, image_size)
    if trace and isinstance(factory, PolicyFactory):
        factory = dataclasses.replace(factory, label=True)  # labelling does not change what it drives
    name = driver if isinstance(driver, str) else getattr(factory, "spec", repr(factory))
    _check_runners(workers, envs, backend, timeout_cap, blocked, groups, inference)
    settings = _settings(name, factory, specs, density, timeout_cap, camera, blocked, inference)
    if _same_finished(out, settings, resume):
        return read_json(out / SUMMARY, "the evaluation's summary", f"delete it and rerun with --resume (its "
                         f"episodes are in {out / 'episodes.parquet'})")
    writable_folder(out, "--out")
    done = _driven(out, settings, resume)
    rows = [done[_key(s)] for s in specs if _key(s) in done]
    jobs = [BenchmarkJob(s, EnvConfig(town=s.town, density=density, timeout_cap=timeout_cap, **camera),
                         factory, trace, blocked)
            for s in specs if _key(s) not in done]
    own_pool = pool is None
    if own_pool:
        at_once = envs if isinstance(factory, PolicyFactory) and inference == "batched" else workers
        pool = pool_for(factory, min(at_once, max(len(jobs), 1)), backend=backend, address=address, log=tqdm.write,
                        inline=True, groups=groups, inference=inference)
    try:
        _drive(pool, jobs, rows, out, tqdm(total=len(specs), initial=len(rows), desc=f"evaluate {name}", unit="ep",
                                           disable=not progress))
    finally:
        if pool is None:
            reset_worker()
        elif own_pool:
            pool.close()
    order = {_key(s): i for i, s in enumerate(specs)}
    table = with_infractions(pd.DataFrame(sorted(rows, key=lambda r: order[_row_key(r)])))
    summary = {"driver": name, "density": density, "timeout_cap": timeout_cap, "blocked": blocked,
               **summarize(table)}
    atomic_write(out / "episodes.parquet", lambda p: table.to_parquet(p, index=False))
    atomic_write(out / SUMMARY, lambda p: p.write_text(json.dumps(summary, indent=2)))
    (out / PARTIAL).unlink()
    return summary


def _drive(pool: WorkerPool | None, jobs: list[BenchmarkJob], rows: list[dict], out: Path, bar: tqdm) -> None:
    """Drive ``jobs`` (in ``pool``, or here), each row appended to ``rows`` and to the log of ``out`` as it
    comes (its trace written first); ``bar`` counts them and is closed."""
    if pool is not None:
        results = pool.map_unordered(drive_benchmark_episode, jobs)
    else:
        results = ((job, drive_benchmark_episode(job)) for job in jobs)
    try:
        with (out / PARTIAL).open("a") as log:
            for job, row in results:
                if TRACE_KEY in row:
                    steps = pd.DataFrame(row.pop(TRACE_KEY))
                    path = trace_path(out, job.spec)
                    path.parent.mkdir(exist_ok=True)
                    atomic_write(path, lambda p, steps=steps: steps.to_parquet(p, index=False))
                log.write(json.dumps(row) + "\n")
                log.flush()
                os.fsync(log.fileno())
                rows.append(row)
                bar.update(1)
                bar.set_postfix(success=f"{sum(r['success'] for r in rows) / len(rows):.0%}")
    finally:
        bar.close()
