"""What a store holds (``info``) and whether its shards agree with its index (``check`` / repair)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.data.store import FRAME_COLUMNS, LATER_COLUMNS, EpisodeStore, open_shard, recovery_views, sha256
from urbandrive.errors import UrbanDriveError


#: the label columns and their ranges; NaN is allowed where no expert or learner ran (``NAN_OK``)
RANGES = {"steer": (-1.0, 1.0), "throttle": (0.0, 1.0), "brake": (0.0, 1.0)}
CONTROLS = {f"{who}{c}": r for who in ("", "expert_", "learner_") for c, r in RANGES.items()}
NAN_OK = tuple(c for c in CONTROLS if c.startswith(("expert_", "learner_")))
MAX_SPEED = 100.0  # [m/s] the env's observation bound of the speed
COMMANDS = 4  # 0 follow lane, 1 left, 2 right, 3 straight
FINITE = ("x", "y", "heading", "route_s")  # the pose: finite on every frame


def bad_labels(rows: pd.DataFrame) -> tuple[np.ndarray, dict[str, str]]:
    """(N,) bool: which rows of ``rows`` (a frame index or table) hold a label out of its range (a
    control outside RANGES or NaN where one is needed, a command outside 0..3, a speed not finite in
    [0, MAX_SPEED], a pose not finite), and per failing column a description of it."""
    bad = np.zeros(len(rows), bool)
    why: dict[str, str] = {}

    def mark(column: str, wrong: np.ndarray, what: str) -> None:
        nonlocal bad
        if wrong.any():
            bad |= wrong
            example = rows[column].to_numpy()[wrong][0]
            why[column] = f"{int(wrong.sum())} frames with {column} {what} (e.g. {example})"

    for column, (low, high) in CONTROLS.items():
        if column in rows:
            value = rows[column].to_numpy(np.float64)
            allowed_nan = np.isnan(value) if column in NAN_OK else np.zeros(len(value), bool)
            mark(column, ~allowed_nan & ~((value >= low) & (value <= high)), f"outside [{low:g}, {high:g}]")
    if "command" in rows:
        command = pd.to_numeric(rows["command"], errors="coerce").to_numpy(np.float64)
        mark("command", ~np.isin(command, np.arange(COMMANDS)), f"not one of 0..{COMMANDS - 1}")
    if "speed" in rows:
        speed = rows["speed"].to_numpy(np.float64)
        mark("speed", ~((speed >= 0) & (speed <= MAX_SPEED)), f"not finite in [0, {MAX_SPEED:g}] m/s")
    for column in FINITE:
        if column in rows:
            mark(column, ~np.isfinite(rows[column].to_numpy(np.float64)), "not finite")
    return bad, why


def labels_in_range(table: pd.DataFrame) -> None:
    """Before training: every label of ``table`` (a frame table) in its range; an UrbanDriveError
    naming the first bad episode, its store and `data check --repair` otherwise."""
    bad, why = bad_labels(table)
    if bad.any():
        first = table.loc[bad].iloc[0]
        root = first.get("root", "STORE")
        episodes = table.loc[bad, "episode"].nunique()
        raise UrbanDriveError(f"episode {first['episode']} of store {root}: {'; '.join(why.values())} ({episodes} "
                              f"episode(s) in all); run `urbandrive data check {root} --repair` to drop them")


def info(root: Path) -> dict:
    """Frames, hours and episodes, broken down by town, weather, command and outcome; ``skipped``
    counts the episodes whose index file holds no rows (they add nothing; `data check` reports them)."""
    store = EpisodeStore.open(root)
    index = store.index()
    listed = store.episodes()
    empty = sorted(set(listed) - set(index["episode"].astype(str)))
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
        "skipped": {"empty_index_files": len(empty)}, "bad_label_frames": int(bad_labels(index)[0].sum()),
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
    labels_in_range(table)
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
    frames = 0
    for ep in store.episodes():
        try:
            rows = pd.read_parquet(store.index_path(ep))
        except Exception as exc:  # noqa: BLE001  a damaged parquet file raises pyarrow's own error types
            bad[ep] = f"index file is corrupt ({type(exc).__name__})"
            continue
        problem = _index_problem(ep, rows) or _problem(store, ep, len(rows), rows["shard_sha256"].iloc[0])
        if problem:
            bad[ep] = problem
        else:
            frames += len(rows)
    for ep in store.orphans():
        bad[ep] = "shard has no index file (a deleted index, or a write cut short)"
    notes_only: set[str] = set()
    for ep in store.dropped_episodes():
        try:
            note = json.loads(store.dropped_path(ep).read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError):
            note = None
        if not isinstance(note, dict) and ep not in bad:
            bad[ep] = "drop note is damaged (a resumed collection drives the episode again)"
            notes_only.add(ep)  # --repair removes the note, not the episode's index or shard
    if repair:
        try:
            for ep in bad:
                if ep in notes_only:
                    store.dropped_path(ep).unlink()
                else:
                    store.remove_episode(ep)
        except OSError as exc:
            raise UrbanDriveError(f"--repair cannot remove files of {store.root} ({exc.strerror}); make the store "
                                  "writable and run it again") from None
    return {"store": str(store.root), "ok": not bad, "episodes": len(store.episodes()), "frames": frames,
            "bad_shards": [str(store.shard_path(ep)) for ep in bad], "problems": bad, "repaired": repair and bool(bad),
            "removed": len(bad) if repair else 0}


def _index_problem(episode: str, rows: pd.DataFrame) -> str | None:
    """What is wrong with the index file of ``episode`` (its ``rows``) on its own, or None."""
    if not len(rows):
        return "index file has no rows (an episode of 0 frames)"
    missing = [c for c in FRAME_COLUMNS if c not in rows and c not in LATER_COLUMNS]
    if missing:
        return f"index file lacks the column(s) {', '.join(missing)}"
    names = rows["episode"].astype(str)
    if not (names == episode).all():
        return f"index rows name episode {names[names != episode].iloc[0]}, not {episode}"
    if not np.array_equal(rows["frame"].to_numpy(), np.arange(len(rows))):
        return "index frames are not 0..n-1"
    if rows["shard_sha256"].nunique() != 1:
        return "index rows disagree on the shard's checksum"
    _, why = bad_labels(rows)
    return "; ".join(why.values()) or None
