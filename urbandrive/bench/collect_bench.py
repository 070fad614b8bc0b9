"""`urbandrive bench collect`: collection with 1 and 2 workers, and reading through the torch Dataset.

Both collections run in this call, one after the other, with the same plan (so the 2-worker store
is the 1-worker store, only faster). Reading is measured twice: random batches of 128 through
``FrameDataset`` + ``DataLoader`` on the collected store, and the peak memory of a child process that
reads random frames from a store holding more than ``read_gb`` GB of images (decoded; 10 GB is about
820,000 frames of 64 px, 23 h of driving). That large store repeats the collected shards under new
episode names as hard links: the reader sees and indexes every episode while the disk holds one copy.

With ``--backend ray`` both collections run on Ray actors (a local cluster unless ``--ray-address``),
and a third, local, 2-worker collection runs beside them: ``ray_vs_local_2_workers`` is the engine's
overhead, and ``same_dataset`` says whether Ray's store equals the local one frame by frame.
"""

from __future__ import annotations

import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import FrameDataset, frame_table
from urbandrive.data.store import SHARD_SUFFIX, EpisodeStore
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.rollouts.forkserver import start_fork_server
from urbandrive.rollouts.pool import pool_for

BATCH = 128


def _collect_rate(config: CollectConfig, out: Path, workers: int, backend: str = "local",
                  address: str | None = None) -> float:
    expert = ExpertFactory()
    pool = pool_for(expert, workers, backend=backend, address=address)  # Ray itself starts here, outside the timing
    try:
        t0 = time.perf_counter()
        summary = collect(config, expert, out, pool=pool, progress=False, driver_spec="expert")
        return summary["frames"] / (time.perf_counter() - t0)
    finally:
        pool.close()


def _same_dataset(a: Path, b: Path) -> bool:
    return EpisodeStore.open(a).index().drop(columns="dataset").equals(EpisodeStore.open(b).index().drop(columns="dataset"))


def read_rate(roots: list[Path], batches: int, seed: int = 0, workers: int = 0) -> float:
    """Frames/s of random-access batches of 128 through the torch Dataset and DataLoader."""
    ds = FrameDataset(frame_table(roots))
    sampler = torch.utils.data.RandomSampler(ds, num_samples=batches * BATCH,
                                             generator=torch.Generator().manual_seed(seed))
    loader = torch.utils.data.DataLoader(ds, batch_size=BATCH, sampler=sampler, num_workers=workers)
    t0 = time.perf_counter()
    n = sum(len(b["image"]) for b in loader)
    return n / (time.perf_counter() - t0)


def make_large_store(source: Path, dest: Path, gigabytes: float) -> tuple[int, int]:
    """A store at ``dest`` of at least ``gigabytes`` GB of decoded images made of ``source``'s episodes
    repeated (shards as hard links); returns its decoded and its on-disk (compressed) size [bytes]."""
    src = EpisodeStore.open(source)
    dest.mkdir(parents=True)
    shutil.copy(source / "store.json", dest / "store.json")
    (dest / "shards").mkdir()
    (dest / "index").mkdir()
    episodes = src.episodes()
    index = src.index()
    frame_bytes = int(src.meta["env"]["image_size"]) ** 2 * 3
    sizes = (index.groupby("episode").size() * frame_bytes).to_dict()
    total, disk, copy = 0, 0, 0
    while total < gigabytes * 1e9:
        for ep in episodes:
            new = f"{copy:04d}{ep}"
            os.link(src.shard_path(ep), dest / "shards" / f"{new}{SHARD_SUFFIX}")
            rows = pd.read_parquet(src.index_path(ep)).assign(episode=new)
            rows.to_parquet(dest / "index" / f"{new}.parquet", index=False)
            total += sizes[ep]
            disk += src.shard_path(ep).stat().st_size
        copy += 1
    return total, disk


def _read_child(root: str, frames: int) -> None:
    """Run in a child process: index the large store and read ``frames`` random frames."""
    index = EpisodeStore.open(Path(root)).index()
    ds = FrameDataset(index.assign(root=root))
    rng = np.random.default_rng(0)
    for i in rng.integers(0, len(ds), frames):
        ds.image(int(i))
    print(json.dumps({"frames_indexed": len(ds),
                      "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))


def bench_collect(frames: int, town: str = "town01", density: str = "dense", read_gb: float = 10.0,
                  read_frames: int = 20000, backend: str = "local", address: str | None = None) -> dict:
    config = CollectConfig(town=town, weathers=("clear_noon", "wet_noon"), density=density, frames=frames)
    with tempfile.TemporaryDirectory(prefix="urbandrive-bench-", dir=os.environ.get("URBANDRIVE_BENCH_DIR")) as tmp:
        tmp = Path(tmp)
        start_fork_server()  # local workers fork from it: its one start is no collection's cost
        one = _collect_rate(config, tmp / "w1", 1, backend, address)
        two = _collect_rate(config, tmp / "w2", 2, backend, address)
        beside = {}
        if backend != "local":
            local = _collect_rate(config, tmp / "local", 2)
            beside = {"local_frames_per_s_2_workers": round(local, 1), f"{backend}_vs_local_2_workers":
                      round(two / local, 2), "same_dataset": _same_dataset(tmp / "w2", tmp / "local")}
        read = read_rate([tmp / "w1"], batches=max(4, frames // BATCH))
        large_bytes, disk_bytes = make_large_store(tmp / "w1", tmp / "large", read_gb)
        child = subprocess.run([sys.executable, "-c", ("import sys; from urbandrive.bench.collect_bench import "
                                "_read_child; _read_child(sys.argv[1], int(sys.argv[2]))"),
                                str(tmp / "large"), str(read_frames)], capture_output=True, text=True, check=True)
        large = json.loads(child.stdout.strip().splitlines()[-1])
    return {"frames": frames, "town": town, "density": density, "backend": backend, **beside,
            "frames_per_s_1_worker": round(one, 1), "frames_per_s_2_workers": round(two, 1),
            "speedup_2_workers": round(two / one, 2), "read_frames_per_s": round(read, 1),
            "read_store_gb": round(large_bytes / 1e9, 2),
            "read_store_disk_gb": round(disk_bytes / 1e9, 2), "read_frames_indexed": large["frames_indexed"],
            "read_peak_rss_mb": round(large["peak_rss_mb"], 1)}
