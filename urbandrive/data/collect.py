"""Collecting a dataset: drive seeded episodes in worker processes and add them to an episode store.

The plan is an endless, seeded list of episodes: episode i drives a random route of the town in weather
``weathers[i % len(weathers)]`` with seed ``SeedSequence([seed, i])`` (with a comma list of densities, in
traffic ``densities[(i // len(weathers)) % len(densities)]``: each density meets every weather). The dataset is the shortest
prefix of that plan whose kept frames reach the target, so the same seed gives the same dataset
whatever the number of workers, and an interrupted collection resumes (``resume=True``) with the
episodes it has not yet finished. Failed episodes are dropped (``keep_failed=False``, the rule for
expert data) or kept (the rule for on-policy data); a dropped episode is remembered, not driven again.
With ``every`` > 1 only every N-th step of an episode is stored: the same number of frames then spans
N times the driving, on less disk (for BC it made no difference we could measure: README). With
``recovery_views`` > 0 each stored step also gets that many recovery views (displaced poses labelled by
the expert, urbandrive.rollouts.record); they come on top of the frame target, which counts the frames
driven from, as the paper's side cameras came with each of its frames.
"""

from __future__ import annotations

import dataclasses
import itertools
import shutil
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from tqdm import tqdm

from urbandrive.data.config import CollectConfig
from urbandrive.data.store import EpisodeStore, encode_shard, recovery_views
from urbandrive.env.config import EnvConfig
from urbandrive.env.weather import load_weather
from urbandrive.errors import UrbanDriveError
from urbandrive.files import writable_folder
from urbandrive.rollouts.config import RecoveryConfig
from urbandrive.rollouts.drivers import DriverFactory
from urbandrive.rollouts.pool import WorkerPool, pool_for
from urbandrive.rollouts.record import record_episode
from urbandrive.rollouts.worker import worker_driver, worker_env
from urbandrive.sim.town import load_town
from urbandrive.sim.density import density_for

GIVE_UP = 20  # episodes: when this many finished and none was kept, the collection stops with an error


@dataclass(frozen=True)
class EpisodeJob:
    """What a worker needs to drive and store one episode."""

    store: Path
    episode: str
    seed: int
    weather: str
    density: str
    env: EnvConfig
    driver: DriverFactory
    keep_failed: bool
    every: int = 1  # store every N-th step
    write: bool = True  # False: the worker does not share the store's disk and returns the episode
    recovery: RecoveryConfig = RecoveryConfig()

    def __str__(self) -> str:
        return f"episode {self.episode}"


def episode_seed(seed: int, i: int) -> int:
    return int(np.random.SeedSequence([seed, i]).generate_state(1)[0])


def drive_and_store(job: EpisodeJob) -> dict:
    """Worker side: drive the episode and write it (or its drop note) into the store, or, with
    ``job.write`` False, return it encoded for the caller to write (see ``store_result``)."""
    env = worker_env(job.env)
    rec = record_episode(env, worker_driver(job.driver), seed=job.seed,
                         options={"weather": job.weather, "density": job.density},
                         every=job.every, recovery=job.recovery)
    driven = int((~recovery_views(rec.frames)).sum())
    outcome = {"success": bool(rec.info["success"]), "failure": rec.info["failure"], "frames": driven}
    keep = bool(rec.info["success"] or job.keep_failed)
    result = {**outcome, "kept": driven if keep else 0}
    if not job.write:
        return {**result, "shard": encode_shard(rec.images), "table": rec.frames} if keep else result
    store = EpisodeStore.open(job.store)
    if keep:
        store.write_episode(job.episode, rec.images, rec.frames)
    else:
        store.write_dropped(job.episode, outcome)
    return result


def store_result(store: EpisodeStore, job: EpisodeJob, result: dict) -> None:
    """Caller side: write what a worker that does not share the disk returned."""
    if job.write:
        return
    if result["kept"]:
        store.write_encoded(job.episode, result.pop("shard"), result.pop("table"))
    else:
        store.write_dropped(job.episode, {k: result[k] for k in ("success", "failure", "frames")})


def collect(config: CollectConfig, driver: DriverFactory, out: Path, *, workers: int = 1, resume: bool = False,
            pool: WorkerPool | None = None, backend: str = "local", address: str | None = None,
            progress: bool = True, driver_spec: str | None = None) -> dict:
    """Fill the store at ``out`` up to ``config.frames`` kept frames; returns a summary. The episodes
    are driven by ``pool``, or by ``pool_for``'s pool of ``workers`` on ``backend`` (a learned driver's
    policy batched here)."""
    if workers < 1:
        raise UrbanDriveError(f"--workers must be at least 1, got {workers}")
    town = load_town(config.town)  # fail early on a bad town
    for w in config.weathers:
        load_weather(w)
    for d in config.densities:
        density_for(town, d)  # raises naming the density and the valid ones
    env_config = config.env()
    meta = {"collect": {**dataclasses.asdict(config), "weathers": list(config.weathers)},
            "driver": driver_spec or repr(driver), "env": dataclasses.asdict(env_config)}
    fresh = not (Path(out) / "store.json").exists()
    writable_folder(out, "--out")
    store = EpisodeStore.create(out, meta, resume=resume)
    try:
        return _fill(store, config, driver, env_config, pool, workers, backend, address, progress)
    except UrbanDriveError:
        if fresh and not store.episodes() and not store.dropped():
            shutil.rmtree(store.root)  # a refused collection leaves nothing behind: the corrected rerun starts clean
        raise


def _fill(store: EpisodeStore, config: CollectConfig, driver: DriverFactory, env_config: EnvConfig,
          pool: WorkerPool | None, workers: int, backend: str, address: str | None, progress: bool) -> dict:
    """``collect``'s work on a created ``store``."""
    out = store.root
    index = store.index()
    kept = {ep: len(g) for ep, g in index[~recovery_views(index)].groupby("episode")}
    finished: dict[int, int] = {int(ep): n for ep, n in kept.items()}
    finished.update({int(ep): 0 for ep in store.dropped()})
    log_file = store.root / "collect.log"

    def log(msg: str) -> None:
        with log_file.open("a") as f:
            f.write(f"{datetime.now(UTC).isoformat(timespec='seconds')} {msg}\n")
        tqdm.write(f"urbandrive collect: {msg}")

    def prefix_end() -> int | None:
        """Last episode of the shortest finished prefix that reaches the target, if there is one."""
        total = 0
        for i in itertools.count():
            if i not in finished:
                return None
            total += finished[i]
            if total >= config.frames:
                return i

    in_flight: set[int] = set()
    own_pool = pool is None
    pool = pool or pool_for(driver, workers, backend=backend, address=address, log=log)

    def jobs():
        """Next unfinished episodes, while the frames expected from what is finished and in flight
        (at the mean kept frames per finished episode) fall short of the target."""
        for i in itertools.count():
            if i in finished:
                continue
            if finished and sum(finished.values()) + len(in_flight) * np.mean(list(finished.values())) >= config.frames:
                return
            in_flight.add(i)
            yield EpisodeJob(store.root, f"{i:06d}", episode_seed(config.seed, i),
                             config.weathers[i % len(config.weathers)], config.episode_density(i), env_config,
                             driver, config.keep_failed, every=config.every, write=pool.shares_disk,
                             recovery=config.recovery)

    bar = tqdm(total=config.frames, initial=min(sum(finished.values()), config.frames), unit="frame",
               desc=f"collect {store.name}", disable=not progress)
    try:
        while prefix_end() is None:
            for job, result in pool.map_unordered(drive_and_store, jobs()):
                store_result(store, job, result)
                in_flight.discard(int(job.episode))
                finished[int(job.episode)] = result["kept"]
                bar.update(min(result["kept"], max(config.frames - bar.n, 0)))
                if prefix_end() is not None:
                    break
                if len(finished) >= GIVE_UP and not any(finished.values()):
                    failures = sorted({d.get("failure", "?") for d in store.dropped().values()})
                    raise UrbanDriveError(f"the first {len(finished)} episodes all failed ({', '.join(failures)}) and "
                                          "were dropped; the driver cannot drive this setting (or use --keep-failed)")
    finally:
        bar.close()
        if own_pool:
            pool.close()
    last = prefix_end()
    if last is not None:  # episodes past the prefix (finished while the target was being reached) go
        for ep in set(store.episodes()) | set(store.dropped()):
            if int(ep) > last:
                store.remove_episode(ep)
    store.remove_debris()
    store = EpisodeStore.open(out)
    index = store.index()
    return {"out": str(out), "frames": len(index), "recovery_views": int(recovery_views(index).sum()),
            "episodes": int(index["episode"].nunique()),
            "dropped": len(store.dropped()), "hours": store.hours(int((~recovery_views(index)).sum()))}
