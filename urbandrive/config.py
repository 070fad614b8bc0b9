"""Typed configs from plain dicts (TOML files, CLI overrides): an unknown key is an error, not silence."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

from urbandrive.errors import UrbanDriveError

T = TypeVar("T")


def from_dict(cls: type[T], data: dict[str, Any], where: str) -> T:
    """Build dataclass ``cls`` from ``data``; ``where`` names the source in error messages."""
    names = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise UrbanDriveError(f"{where}: unknown key(s) {', '.join(unknown)}; valid keys are {', '.join(names)}")
    try:
        return cls(**data)
    except TypeError as exc:
        raise UrbanDriveError(f"{where}: {exc}") from exc
