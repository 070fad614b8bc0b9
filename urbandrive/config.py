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


def _kind(field: dataclasses.Field) -> str:
    """The name of ``field``'s annotation: "int", "float", "str", "bool", "tuple" or another."""
    return field.type if isinstance(field.type, str) else getattr(field.type, "__name__", "")


def _typed(field: dataclasses.Field, value: Any, where: str) -> Any:
    """``value`` checked against ``field``'s annotation (lists become tuples); other annotations pass."""
    kinds = _TYPES.get(_kind(field))
    if kinds is None:
        return value
    if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
        want = {"int": "a whole number", "float": "a number", "str": "a string", "bool": "true or false",
                "tuple": "a list"}[_kind(field)]
        raise UrbanDriveError(f"{where}: {field.name} = {value!r} must be {want}")
    return tuple(value) if isinstance(value, list) else value


def _parse(field: dataclasses.Field, text: str, flag: str) -> Any:
    """The value of ``field`` written as ``text`` on the command line."""
    kind = _kind(field)
    if kind == "tuple":
        return tuple(x.strip() for x in text.split(",") if x.strip())
    if kind == "bool":
        if text.lower() not in ("true", "false"):
            raise UrbanDriveError(f"{flag} {field.name}={text}: give true or false")
        return text.lower() == "true"
    convert = {"int": int, "float": float}.get(kind, str)
    try:
        return convert(text)
    except ValueError:
        raise UrbanDriveError(f"{flag} {field.name}={text}: not a {convert.__name__}") from None


def assignments(items: list[str], flag: str, cls: type) -> dict[str, Any]:
    """``KEY=VALUE`` items of ``flag`` (``--set``, ``--rate``) as values of dataclass ``cls``'s fields."""
    by_name = {f.name: f for f in dataclasses.fields(cls)}
    out = {}
    for item in items:
        key, eq, value = item.partition("=")
        key = key.strip()
        if not eq or key not in by_name:
            what = "" if not eq else f"unknown key(s) {key}; "
            raise UrbanDriveError(f"{flag} {item!r}: {what}give key=value with a key from {', '.join(by_name)}")
        out[key] = _parse(by_name[key], value.strip(), flag)
    return out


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
