"""What a store holds (``info``) and whether its shards agree with its index (``check`` / repair)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.data.store import EpisodeStore, open_shard, recovery_views, sha256
from urbandrive.errors import UrbanDriveError


def info(root: Path) -> dict:
    """Frames, hours and episodes, broken down by town, weather, command and outcome."""
    store = EpisodeStore.open(root)
    index = store.index()
    episodes = index.drop_duplicates("episode")
    views = recovery_views(index)
    return {
        "store": str(store.root), "driver": store.meta.get("driver"),
        "frames": len(index), "recovery_views": int(views.sum()), "episodes": len(episodes),
        "hours": store.hours(int((~views).sum())),
        "every": store.every,
        "dropped_episodes": len(store.dropped()),
        "by_town": index["town"].value_counts().to_dict(),
        "by_weather": index["weather"].value_counts().to_dict(),
        "by_command": {int(k): int(v) for k, v in index["command"].value_counts().sort_index().items()},
        "outcomes": {"success": int(episodes["success"].sum()),
                     **{k: int(v) for k, v in episodes.loc[~episodes["success"], "failure"].value_counts().items()}},
        "noisy_frames": int(index["noise"].sum()), "learner_frames": int((~index["by_expert"]).sum()),
    }


def _problem(store: EpisodeStore, episode: str, frames: int, digest: str) -> str | None:
    path = store.shard_path(episode)
    if not path.is_file():
        return "shard is missing"
    try:
        shard = open_shard(path)
    except UrbanDriveError as exc:
        return str(exc).split(";")[0]
    if shard.frames != frames:
        return f"shard has {shard.frames} frames, the index {frames}"
    if sha256(path) != digest:
        return "checksum does not match the index"
    return None


def verify(table: pd.DataFrame) -> None:
    """Before training on ``table`` (a frame table): every shard it reads exists, holds as many frames
    as its store's index says and matches the index's checksum; an UrbanDriveError naming the shard
    and the fix otherwise. Stores with shards that have lost their index are refused too."""
    for root, episodes in table.groupby("root")["episode"].unique().items():
        store = EpisodeStore.open(Path(root))
        index = store.index()
        counts = index.groupby("episode").size()
        digests = index.groupby("episode")["shard_sha256"].first()
        for ep in episodes:
            problem = _problem(store, ep, int(counts[ep]), digests[ep]) if ep in counts.index else "not in the index"
            if problem:
                raise UrbanDriveError(f"episode {ep} of store {root}: {problem}; run `urbandrive data check "
                                      f"{root}` (and --repair to drop the bad episodes)")
        orphans = store.orphans()
        if orphans:
            raise UrbanDriveError(f"store {root} has shards without an index file ({', '.join(orphans[:3])}"
                                  f"{', ...' if len(orphans) > 3 else ''}); run `urbandrive data check {root}`")


def check(root: Path, *, repair: bool = False) -> dict:
    """Verify every shard (present, readable, frame count, checksum) and every index file; with
    ``repair`` remove the bad episodes (only those) from the store."""
    store = EpisodeStore.open(root)
    bad: dict[str, str] = {}
    for ep in store.episodes():
        try:
            rows = pd.read_parquet(store.index_path(ep), columns=["frame", "shard_sha256"])
        except Exception as exc:  # noqa: BLE001  a damaged parquet file raises pyarrow's own error types
            bad[ep] = f"index file is corrupt ({type(exc).__name__})"
            continue
        if not np.array_equal(rows["frame"].to_numpy(), np.arange(len(rows))):
            bad[ep] = "index frames are not 0..n-1"
            continue
        problem = _problem(store, ep, len(rows), rows["shard_sha256"].iloc[0])
        if problem:
            bad[ep] = problem
    for ep in store.orphans():
        bad[ep] = "shard has no index file (a deleted index, or a write cut short)"
    if repair:
        try:
            for ep in bad:
                store.remove_episode(ep)
        except OSError as exc:
            raise UrbanDriveError(f"--repair cannot remove files of {store.root} ({exc.strerror}); make the store "
                                  "writable and run it again") from None
    return {"store": str(store.root), "ok": not bad, "episodes": len(store.episodes()),
            "bad_shards": [str(store.shard_path(ep)) for ep in bad], "problems": bad, "repaired": repair and bool(bad)}
