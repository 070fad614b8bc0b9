"""Writing files so that a crash never leaves a half-written one: write a temp beside it, then rename."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp)`` then move ``tmp`` onto ``path``. The temp keeps ``path``'s suffix, so
    writers that pick a format from the name (imageio, pandas) see the right one."""
    path = Path(path)
    tmp = path.with_name(f"{path.stem}.tmp{path.suffix}")
    write(tmp)
    os.replace(tmp, path)
    return path
