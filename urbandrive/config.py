"""Typed configs from plain dicts (TOML files, CLI overrides): an unknown key or a value of the wrong
type is an error naming the key, not silence or a comparison failing later."""

from __future__ import annotations

import dataclasses
from typing import Any, TypeVar

from urbandrive.errors import UrbanDriveError

T = TypeVar("T")

#: the annotation (as written, ``from __future__ import annotations``) -> the types its values may have
_TYPES: dict[str, tuple[type, ...]] = {"int": (int,), "float": (int, float), "str": (str,), "bool": (bool,),
                                       "tuple": (tuple, list)}


def _typed(field: dataclasses.Field, value: Any, where: str) -> Any:
    """``value`` checked against ``field``'s annotation (lists become tuples); other annotations pass."""
    kinds = _TYPES.get(field.type if isinstance(field.type, str) else getattr(field.type, "__name__", ""))
    if kinds is None:
        return value
    if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
        want = {"int": "a whole number", "float": "a number", "str": "a string", "bool": "true or false",
                "tuple": "a list"}[field.type if isinstance(field.type, str) else field.type.__name__]
        raise UrbanDriveError(f"{where}: {field.name} = {value!r} must be {want}")
    return tuple(value) if isinstance(value, list) else value


def from_dict(cls: type[T], data: dict[str, Any], where: str) -> T:
    """Build dataclass ``cls`` from ``data``; ``where`` names the source in error messages."""
    by_name = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(by_name))
    if unknown:
        raise UrbanDriveError(f"{where}: unknown key(s) {', '.join(unknown)}; valid keys are {', '.join(by_name)}")
    data = {k: _typed(by_name[k], v, where) for k, v in data.items()}
    try:
        return cls(**data)
    except TypeError as exc:
        raise UrbanDriveError(f"{where}: {exc}") from exc
