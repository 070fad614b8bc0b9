"""Writing files so that a crash never leaves a half-written one: write a temp beside it, then rename."""

from __future__ import annotations

import errno
import json
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

from urbandrive.errors import UrbanDriveError


def temp_path(path: Path) -> Path:
    """Where ``atomic_write`` writes ``path`` before moving it into place. It keeps ``path``'s suffix,
    so writers that pick a format from the name (imageio, pandas) see the right one."""
    path = Path(path)
    return path.with_name(f"{path.stem}.tmp{path.suffix}")


NO_SPACE = (errno.ENOSPC, errno.EDQUOT)  # a full disk, an exhausted quota


def no_space(path: Path | str | None) -> UrbanDriveError:
    """The error of a full disk met writing ``path`` (None: unknown): where, and that what was
    written before is intact."""
    where = f"the disk of {Path(path).parent} (writing {Path(path).name})" if path else "the output disk"
    return UrbanDriveError(f"no space left on {where}; every file finished before is intact: free some space and "
                           "rerun the same command with --resume to continue")


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp)`` then move ``tmp`` (``temp_path``) onto ``path``. A full disk leaves ``path``
    as it was, removes ``tmp`` and is an UrbanDriveError (``no_space``)."""
    path = Path(path)
    tmp = temp_path(path)
    try:
        write(tmp)
    except (OSError, RuntimeError) as exc:  # torch.save and pyarrow report a full disk in their own types
        full = getattr(exc, "errno", None) in NO_SPACE or _full(tmp.parent)  # asked before tmp frees its space
        tmp.unlink(missing_ok=True)
        if full:
            raise no_space(path) from None
        raise
    os.replace(tmp, path)
    return path


def _full(folder: Path) -> bool:
    """Is the disk of ``folder`` (nearly) full: under 1 MiB left?"""
    try:
        return shutil.disk_usage(folder).free < 1 << 20
    except OSError:
        return False


def writable_folder(folder: Path, flag: str) -> Path:
    """Make ``folder`` (and its parents) and check that files can be written in it, before any work
    starts; a clear error naming ``flag`` otherwise (a file in the way, no permission, a full disk)."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=folder):  # nameless where Linux allows (O_TMPFILE): a kill leaves no probe
            pass
    except FileExistsError:
        raise UrbanDriveError(f"{flag} {folder}: a file is in the way (a folder is needed there)") from None
    except NotADirectoryError:
        raise UrbanDriveError(f"{flag} {folder}: a part of this path is a file, not a folder") from None
    except OSError as exc:
        raise UrbanDriveError(f"{flag} {folder}: cannot write there ({exc.strerror}); give a writable folder") from None
    return folder


# Files shipped to a worker that cannot read the driver's disk (a Ray actor on another node): the pool
# puts their bytes here, keyed by the driver's absolute path, and readers look here before the disk.
_shipped: dict[str, bytes] = {}


def ship(path: Path, data: bytes) -> None:
    _shipped[str(Path(path).absolute())] = data


def shipped(path: Path) -> bytes | None:
    """The bytes shipped for ``path`` in this process, or None (then read the disk)."""
    return _shipped.get(str(Path(path).absolute()))


def read_json(path: Path, what: str, fix: str) -> dict:
    """The JSON object in ``path``; a damaged file (not UTF-8, not JSON, not an object) is an
    UrbanDriveError naming ``what`` it is and the ``fix``, not a traceback."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UrbanDriveError(f"{what} {path} is damaged ({type(exc).__name__}: {str(exc).splitlines()[0]}); "
                              f"{fix}") from None
    if not isinstance(data, dict):
        raise UrbanDriveError(f"{what} {path} is damaged (a JSON object is needed, not {type(data).__name__}); "
                              f"{fix}")
    return data


def read_parquet(path: Path, what: str, fix: str):
    """The table (a DataFrame) in the parquet file ``path``; a damaged one is an UrbanDriveError
    naming ``what`` it is and the ``fix``."""
    import pandas as pd

    try:
        return pd.read_parquet(path)
    except Exception as exc:  # noqa: BLE001  pyarrow raises several types for a damaged file
        raise UrbanDriveError(f"{what} {path} is damaged ({type(exc).__name__}); {fix}") from None
