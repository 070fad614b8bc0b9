"""Training sets as tables of frame references, and a torch Dataset that reads their images lazily.

A *frame table* is a DataFrame with one row per frame: ``root`` (the store folder), ``episode``,
``frame`` and any label columns of the store's index (``FRAME_COLUMNS``), plus an optional ``weight``.
It can span several stores (the replay buffer is one) and never holds images. ``FrameDataset`` reads
each image with one ``os.pread`` of its compressed bytes, so the memory of training does not grow with
the size of the data.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd
import torch
from torch.utils.data import BatchSampler, DataLoader, Dataset

from urbandrive.data.store import SHARD_SUFFIX, EpisodeStore, Shard, open_shard
from urbandrive.errors import UrbanDriveError

LABELS = ("expert_steer", "expert_throttle", "expert_brake")
MAX_OPEN = 256  # shard files a reader keeps open


def frame_table(stores: list[Path | str]) -> pd.DataFrame:
    """The frames of every store in ``stores``, each row with its store's ``root``."""
    parts = []
    for root in stores:
        store = EpisodeStore.open(Path(root))
        index = store.index()
        parts.append(index.assign(root=str(store.root)))
    if not parts:
        raise UrbanDriveError("no stores given")
    return pd.concat(parts, ignore_index=True)


class FrameDataset(Dataset):
    """Items: ``image`` uint8 (H, W, 3), ``speed`` [m/s], ``command``, ``target`` (expert
    steer/throttle/brake) and ``weight`` (1 when the table has no ``weight`` column)."""

    def __init__(self, table: pd.DataFrame):
        missing = [c for c in ("root", "episode", "frame", "command", "speed", *LABELS) if c not in table]
        if missing:
            raise UrbanDriveError(f"frame table lacks column(s) {missing}")
        if not len(table):
            raise UrbanDriveError("the training set is empty: no frames to train on")
        labels = table[list(LABELS)].to_numpy(np.float32)
        if not np.isfinite(labels).all():
            raise UrbanDriveError(f"{int((~np.isfinite(labels)).any(axis=1).sum())} frames have no expert "
                                  "label; label on-policy data with the expert before training on it")
        self.roots = table["root"].to_numpy()
        self.episodes = table["episode"].to_numpy()
        self.frame = table["frame"].to_numpy(np.int64)
        self.speed = table["speed"].to_numpy(np.float32)
        self.command = table["command"].to_numpy(np.int64)
        self.target = torch.tensor(labels)
        self.weight = (table["weight"].to_numpy(np.float32) if "weight" in table
                       else np.ones(len(table), np.float32))
        self._shards: dict[tuple, Shard] = {}
        self._fds: dict[Path, int] = {}

    def __len__(self) -> int:
        return len(self.frame)

    def _shard(self, i: int) -> Shard:
        key = (self.roots[i], self.episodes[i])
        shard = self._shards.get(key)
        if shard is None:
            shard = self._shards[key] = open_shard(Path(self.roots[i]) / "shards" / f"{self.episodes[i]}{SHARD_SUFFIX}")
        return shard

    def image(self, i: int) -> np.ndarray:
        shard = self._shard(i)
        if not 0 <= self.frame[i] < shard.frames:
            raise UrbanDriveError(f"frame {self.frame[i]} is outside shard {shard.path} ({shard.frames} frames)")
        fd = self._fds.get(shard.path)
        if fd is None:
            if len(self._fds) >= MAX_OPEN:
                self._close_files()
            fd = self._fds[shard.path] = os.open(shard.path, os.O_RDONLY)
        return shard.read(fd, int(self.frame[i]))

    def __getitem__(self, i: int | list | np.ndarray) -> dict:
        """One frame's item, or with a list of indices the batch of them (each field stacked, as
        DataLoader's collation would stack the items), read in one call: a DataLoader with
        ``batch_size=None`` and a ``BatchSampler`` then skips the per-item Python and collation."""
        if np.ndim(i) == 0:
            return {"image": torch.from_numpy(self.image(i).copy()), "speed": self.speed[i],
                    "command": self.command[i], "target": self.target[i], "weight": self.weight[i]}
        rows = np.asarray(i, dtype=np.int64)
        images = np.stack([self.image(k) for k in rows]) if len(rows) else np.empty((0, 0, 0, 3), np.uint8)
        return {"image": torch.from_numpy(images), "speed": torch.from_numpy(self.speed[rows]),
                "command": torch.from_numpy(self.command[rows]), "target": self.target[rows],
                "weight": torch.from_numpy(self.weight[rows])}

    def __getstate__(self):  # file descriptors do not cross into DataLoader workers
        state = dict(self.__dict__)
        state["_fds"] = {}
        return state

    def _close_files(self) -> None:
        for fd in self._fds.values():
            os.close(fd)
        self._fds = {}

    def __del__(self):
        if getattr(self, "_fds", None):
            self._close_files()


def batch_loader(dataset: FrameDataset, order, size: int, workers: int = 0, drop_last: bool = False,
                 pin_memory: bool = False) -> DataLoader:
    """Batches of ``size`` frames of ``dataset`` in ``order`` (dataset indices), each read in one call
    (FrameDataset's batched indexing: 5-6 ms a batch of 120 at 64 px here, against 7-7.5 ms item by
    item with DataLoader's collation)."""
    return DataLoader(dataset, batch_size=None, sampler=BatchSampler(order, size, drop_last), num_workers=workers,
                      pin_memory=pin_memory, prefetch_factor=4 if workers else None)
