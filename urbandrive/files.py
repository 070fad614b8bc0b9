"""Writing files so that a crash never leaves a half-written one: write a temp beside it, then rename."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

from urbandrive.errors import UrbanDriveError


def temp_path(path: Path) -> Path:
    """Where ``atomic_write`` writes ``path`` before moving it into place. It keeps ``path``'s suffix,
    so writers that pick a format from the name (imageio, pandas) see the right one."""
    path = Path(path)
    return path.with_name(f"{path.stem}.tmp{path.suffix}")


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp)`` then move ``tmp`` (``temp_path``) onto ``path``."""
    path = Path(path)
    tmp = temp_path(path)
    write(tmp)
    os.replace(tmp, path)
    return path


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
