"""The episode store: a folder of driven episodes, images in per-episode shards and a parquet frame index.

Layout of a store ``DIR``::

    store.json               kind, format version, the env and collection configs
    shards/EP.shard          the images of episode EP, one zlib stream per frame (format below)
    index/EP.parquet         one row per frame of episode EP (columns: FRAME_COLUMNS)
    index/EP.dropped.json    an episode that was driven but not kept (failed expert run), with its outcome
    collect.log              failures of workers (retried)

A shard is ``UDSHARD2``, a little-endian uint32 header length, a JSON header (frame shape and the
byte offset of every frame) and the frames, each compressed on its own with zlib level 1, so one frame
is read with one ``pread`` and one ``zlib.decompress``. Measured on 751 dense-town frames of 64 px:
raw .npy 12,288 bytes a frame read at 55,000 frames/s by offset; per-frame zlib 650 bytes (19 x
smaller) read at 71,000 frames/s; a compressed .npz of the whole episode 220 bytes a frame but it must
be decompressed whole (105 episodes/s) to read one frame. Per-frame zlib keeps random access and the
reader's memory flat (no memory map: reading a store larger than RAM does not grow the process).
Every file is written atomically; an episode is in the store exactly when its index file exists (the
shard is written first, and a shard without an index file is debris from a crash, removed on resume).
"""

from __future__ import annotations

import hashlib
import json
import os
import struct
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, temp_path
from urbandrive.resume import refuse_other_settings, refuse_without_resume

KIND = "urbandrive-episodes"
VERSION = 2
MAGIC = b"UDSHARD2"
SHARD_SUFFIX = ".shard"
_SUBFOLDERS = ("shards", "index")  # what create makes inside a store's folder
FPS = 10  # frames per second of driving (the env's 10 Hz control)

#: every column of the frame index, in order. Controls are [steer, throttle, brake].
FRAME_COLUMNS = (
    "dataset", "episode", "frame", "town", "weather", "density", "driver",
    "command", "speed",  # speed [m/s]
    "expert_steer", "expert_throttle", "expert_brake",  # clean expert label (NaN when no expert ran)
    "steer", "throttle", "brake",  # executed
    "learner_steer", "learner_throttle", "learner_brake",  # learner prediction (NaN when none ran)
    "noise", "by_expert",  # executed control was perturbed / was the expert's
    "collision_vehicle", "collision_pedestrian", "collision_other", "red_light", "sidewalk",  # happened at this step
    "x", "y", "heading", "route_s",  # pose [m, m, rad] and progress along the route [m]
    "step",  # the episode's step (10 Hz) the frame was recorded at
    "view_lateral", "view_yaw", "view_ahead",  # [m, rad, m] a recovery view's displacement from the ego's pose
    # (sideways, in yaw, forward; 0, 0, 0: the frame driven from)
    "view_dspeed",  # [m/s] a recovery view's speed input minus the ego's (0: the ego's)
    "unseen_foe",  # the expert label waits for a foe of SUMO's that the image does not show (rollouts.record)
    "success", "failure", "route_completion",  # episode outcome, repeated on every frame
    "shard_sha256",
)
#: columns added to FRAME_COLUMNS after stores were written, with the value their older index files read as
#: ("sidewalk": before sidewalk incursions were counted, a corner on the sidewalk ended the episode)
LATER_COLUMNS = {"sidewalk": False, "step": -1, "view_lateral": 0.0, "view_yaw": 0.0, "view_ahead": 0.0,
                 "view_dspeed": 0.0, "unseen_foe": False}


def recovery_views(index: pd.DataFrame) -> np.ndarray:
    """(N,) bool: which frames of ``index`` are recovery views (urbandrive.rollouts.record), not frames
    a driver drove from."""
    if "view_lateral" not in index:
        return np.zeros(len(index), bool)
    moved = (index["view_lateral"] != 0) | (index["view_yaw"] != 0)
    for later in ("view_ahead", "view_dspeed"):
        if later in index:
            moved |= index[later] != 0
    return moved.to_numpy()


@dataclass(frozen=True)
class Shard:
    """Where the frames of one episode lie in its shard file."""

    path: Path
    start: int  # [bytes] where frame data begins
    offsets: np.ndarray  # (frames + 1,) [bytes] from ``start``
    shape: tuple  # (H, W, 3)

    @property
    def frames(self) -> int:
        return len(self.offsets) - 1

    def read(self, fd: int, i: int) -> np.ndarray:
        """Frame ``i`` (uint8 (H, W, 3)) through the open file ``fd``."""
        a, b = int(self.offsets[i]), int(self.offsets[i + 1])
        try:
            return np.frombuffer(zlib.decompress(os.pread(fd, b - a, self.start + a)), np.uint8).reshape(self.shape)
        except (zlib.error, ValueError) as exc:
            raise UrbanDriveError(f"frame {i} of shard {self.path} is damaged ({exc}); run `urbandrive data check "
                                  f"{self.path.parent.parent} --repair`") from exc

    def read_all(self) -> np.ndarray:
        fd = os.open(self.path, os.O_RDONLY)
        try:
            return np.stack([self.read(fd, i) for i in range(self.frames)])
        finally:
            os.close(fd)


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def encode_shard(images: np.ndarray) -> bytes:
    """The bytes of a shard holding ``images`` (uint8 (N, H, W, 3); see the module docstring)."""
    chunks = [zlib.compress(np.ascontiguousarray(f).tobytes(), 1) for f in images]
    offsets = np.concatenate([[0], np.cumsum([len(c) for c in chunks])]).tolist()
    header = json.dumps({"shape": list(images.shape[1:]), "offsets": offsets}).encode()
    return b"".join([MAGIC, struct.pack("<I", len(header)), header, *chunks])


def open_shard(path: Path) -> Shard:
    """Read a shard's header; a damaged shard raises UrbanDriveError naming the file and the fix."""
    fix = f"run `urbandrive data check {path.parent.parent} --repair`"
    try:
        with open(path, "rb") as f:
            head = f.read(len(MAGIC) + 4)
            if len(head) < len(MAGIC) + 4 or head[:len(MAGIC)] != MAGIC:
                raise ValueError("not an urbandrive shard")
            (length,) = struct.unpack("<I", head[len(MAGIC):])
            header = json.loads(f.read(length))
        shape, offsets = tuple(header["shape"]), np.asarray(header["offsets"], dtype=np.int64)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise UrbanDriveError(f"shard {path} is unreadable ({exc}); {fix}") from exc
    start = len(MAGIC) + 4 + length
    if len(shape) != 3 or shape[2] != 3 or len(offsets) < 2 or np.any(np.diff(offsets) <= 0):
        raise UrbanDriveError(f"shard {path} has a damaged header; {fix}")
    size = os.path.getsize(path)
    if size != start + int(offsets[-1]):
        raise UrbanDriveError(f"shard {path} is truncated ({size} bytes, its header says {start + int(offsets[-1])}); {fix}")
    return Shard(Path(path), start, offsets, shape)


def _bare(root: Path) -> bool:
    """Is ``root`` absent, empty, or what a ``create`` killed before its store.json leaves (the empty
    subfolders, a store.json not yet moved into place)?"""
    def debris(p: Path) -> bool:
        return p == temp_path(root / "store.json") or p.name in _SUBFOLDERS and p.is_dir() and not any(p.iterdir())

    return not root.is_dir() or all(debris(p) for p in root.iterdir())


class EpisodeStore:
    """A store folder (see the module docstring). ``meta`` is what ``store.json`` holds."""

    def __init__(self, root: Path, meta: dict):
        self.root = Path(root)
        self.meta = meta
        self.name = meta.get("name", self.root.name)

    @property
    def every(self) -> int:
        """Steps of driving per stored frame (a collection may store every N-th step)."""
        return int(self.meta.get("collect", {}).get("every", 1))

    def hours(self, frames: int) -> float:
        """Hours of driving behind ``frames`` stored frames."""
        return frames * self.every / FPS / 3600

    # ------------------------------------------------------------------------------ open / create
    @classmethod
    def open(cls, root: Path) -> EpisodeStore:
        root = Path(root)
        meta_file = root / "store.json"
        if not meta_file.is_file():
            if root.is_dir() and any(root.iterdir()):
                raise UrbanDriveError(f"{root} holds other data (no store.json): it is not an urbandrive "
                                      "episode store; choose another folder")
            raise UrbanDriveError(f"{root} is not an episode store (no store.json); collect one with "
                                  "`urbandrive collect --out DIR`")
        try:
            meta = json.loads(meta_file.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise UrbanDriveError(f"{meta_file} is corrupt ({exc})") from exc
        if not isinstance(meta, dict):
            raise UrbanDriveError(f"{meta_file} is corrupt (a JSON object is needed, not {type(meta).__name__})")
        if meta.get("kind") != KIND:
            raise UrbanDriveError(f"{root} holds {meta.get('kind')!r} data, not an episode store")
        if meta.get("version") != VERSION:
            raise UrbanDriveError(f"{root} is store format {meta.get('version')}; this urbandrive reads {VERSION}")
        if not isinstance(meta.get("env"), dict):
            raise UrbanDriveError(f"{meta_file} lacks its 'env' block (the camera the images were drawn with); "
                                  "the store cannot be used without guessing it")
        return cls(root, meta)

    def orphans(self) -> list[str]:
        """Episodes with a shard but no index file: an interrupted write, or a deleted index file."""
        kept = set(self.episodes())
        return sorted(p.name[:-len(SHARD_SUFFIX)] for p in (self.root / "shards").glob(f"*{SHARD_SUFFIX}")
                      if ".tmp" not in p.name and p.name[:-len(SHARD_SUFFIX)] not in kept)

    @classmethod
    def create(cls, root: Path, meta: dict, *, resume: bool = False) -> EpisodeStore:
        """A new store at ``root``, or (``resume``) the existing one if its ``meta`` matches."""
        root = Path(root)
        meta = {"kind": KIND, "version": VERSION, "name": root.name, **meta}
        if (root / "store.json").exists():
            store = cls.open(root)
            refuse_without_resume(root, "a store", resume)
            # the name is the folder's at creation: a renamed or copied store resumes under its old name
            meta = {**meta, "name": store.meta.get("name", meta["name"])}
            refuse_other_settings(root, store.meta, meta, "a store", "resume with the same settings or choose "
                                  "another --out")
            store.remove_debris()
            return store
        if not _bare(root):
            raise UrbanDriveError(f"{root} holds other data (no store.json); choose an empty or new folder")
        for sub in _SUBFOLDERS:
            (root / sub).mkdir(parents=True, exist_ok=True)
        # store.json last: it marks a finished create
        atomic_write(root / "store.json", lambda p: p.write_text(json.dumps(meta, indent=2)))
        return cls(root, meta)

    # ----------------------------------------------------------------------------------- writing
    def shard_path(self, episode: str) -> Path:
        return self.root / "shards" / f"{episode}{SHARD_SUFFIX}"

    def index_path(self, episode: str) -> Path:
        return self.root / "index" / f"{episode}.parquet"

    def dropped_path(self, episode: str) -> Path:
        return self.root / "index" / f"{episode}.dropped.json"

    def write_episode(self, episode: str, images: np.ndarray, frames: pd.DataFrame) -> None:
        """Add one episode: shard first, then its index file (which makes it part of the store)."""
        if images.dtype != np.uint8 or images.ndim != 4 or len(images) != len(frames) or not len(frames):
            raise UrbanDriveError(f"episode {episode}: {len(frames)} frames and images of shape {images.shape}")
        self.write_encoded(episode, encode_shard(images), frames)

    def write_encoded(self, episode: str, shard: bytes, frames: pd.DataFrame) -> None:
        """``write_episode`` for a shard encoded elsewhere (by a worker that does not share this disk)."""
        atomic_write(self.shard_path(episode), lambda p: p.write_bytes(shard))
        frames = frames.assign(dataset=self.name, episode=episode, frame=np.arange(len(frames)),
                               shard_sha256=hashlib.sha256(shard).hexdigest())
        table = frames[list(FRAME_COLUMNS)]
        atomic_write(self.index_path(episode), lambda p: table.to_parquet(p, index=False))

    def write_dropped(self, episode: str, outcome: dict) -> None:
        atomic_write(self.dropped_path(episode), lambda p: p.write_text(json.dumps(outcome)))

    def remove_episode(self, episode: str) -> None:
        for path in (self.index_path(episode), self.dropped_path(episode), self.shard_path(episode)):
            path.unlink(missing_ok=True)
        self._index = None

    def remove_debris(self) -> None:
        """Temp files and shards without an index file (an interrupted write)."""
        kept = set(self.episodes())
        for path in list((self.root / "shards").iterdir()) + list((self.root / "index").iterdir()):
            if ".tmp" in path.name or (path.parent.name == "shards" and path.stem not in kept):
                path.unlink()

    # ----------------------------------------------------------------------------------- reading
    def episodes(self) -> list[str]:
        """Kept episodes, sorted."""
        return sorted(p.name[:-len(".parquet")] for p in (self.root / "index").glob("*.parquet")
                      if ".tmp" not in p.name)

    def dropped_episodes(self) -> list[str]:
        """Episodes driven but not kept (their drop notes), sorted."""
        return [p.name[:-len(".dropped.json")] for p in sorted((self.root / "index").glob("*.dropped.json"))
                if ".tmp" not in p.name]

    def dropped(self) -> dict[str, dict]:
        """The drop note (outcome) of every dropped episode; a damaged one is an UrbanDriveError naming
        `data check --repair`, which removes it (the episode is then driven again on --resume)."""
        notes = {}
        for ep in self.dropped_episodes():
            try:
                notes[ep] = json.loads(self.dropped_path(ep).read_text(encoding="utf-8"))
            except (json.JSONDecodeError, UnicodeDecodeError):
                raise UrbanDriveError(f"drop note {self.dropped_path(ep)} is damaged; run `urbandrive data check "
                                      f"{self.root} --repair` to remove it") from None
            if not isinstance(notes[ep], dict):
                raise UrbanDriveError(f"drop note {self.dropped_path(ep)} is damaged (not a JSON object); run "
                                      f"`urbandrive data check {self.root} --repair` to remove it")
        return notes

    def index(self) -> pd.DataFrame:
        """The frame index of every kept episode (one row per frame, FRAME_COLUMNS), cached."""
        if getattr(self, "_index", None) is None:
            parts = []
            for ep in self.episodes():
                try:
                    part = pd.read_parquet(self.index_path(ep))
                except Exception as exc:  # pyarrow raises several types for a damaged file
                    raise UrbanDriveError(f"index file {self.index_path(ep)} is corrupt ({exc}); run "
                                          f"`urbandrive data check {self.root} --repair`") from exc
                if len(part) and "episode" in part and not (part["episode"].astype(str) == ep).all():
                    other = part.loc[part["episode"].astype(str) != ep, "episode"].iloc[0]
                    raise UrbanDriveError(f"index file {self.index_path(ep)} names episode {other}, not {ep}; run "
                                          f"`urbandrive data check {self.root} --repair` to drop it")
                missing = {c: v for c, v in LATER_COLUMNS.items() if c not in part}
                parts.append(part.assign(**missing) if missing else part)
            self._index = (pd.concat(parts, ignore_index=True) if parts
                           else pd.DataFrame({c: [] for c in FRAME_COLUMNS}))
        return self._index

    def frames(self) -> int:
        return len(self.index())
