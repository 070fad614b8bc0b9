"""The variant kinds by name: every ``Strategy`` subclass decorated with ``register`` (each module of
this package registers its own, ``strategies/__init__.py`` imports them all), and what a kind declares
for the rest of the study - its variant bases, whether it iterates, its cost terms, its preset table.

Light on purpose: parsing a variant name, ``urbandrive study --list`` and the cost estimate read this
registry, so a strategy module imports torch-heavy modules inside its hooks, not at its top.
"""

from __future__ import annotations

import dataclasses

from urbandrive.algorithms.strategies.base import NoSettings, Strategy
from urbandrive.errors import UrbanDriveError

#: kind -> its strategy class, in the order they registered
REGISTRY: dict[str, type[Strategy]] = {}


def register(cls: type[Strategy]) -> type[Strategy]:
    """Class decorator: ``cls`` becomes the strategy of kind ``cls.kind`` and of every base in ``cls.bases``."""
    taken = {base: kind for kind, other in REGISTRY.items() for base in other.bases}
    clash = sorted(set(cls.bases) & set(taken))
    if cls.kind in REGISTRY or clash or not cls.bases:
        raise UrbanDriveError(f"strategy {cls.__name__}: kind {cls.kind!r} and bases {sorted(cls.bases)} must be new "
                              f"and at least one (registered kinds {', '.join(REGISTRY)}; bases taken {clash})")
    if not dataclasses.is_dataclass(cls.Settings):
        raise UrbanDriveError(f"strategy {cls.__name__}: its Settings must be a dataclass (its preset table)")
    if "Settings" not in vars(cls):  # a kind's table is its own: none where it declares none (not its parent's)
        cls.Settings = NoSettings
    REGISTRY[cls.kind] = cls
    return cls


def kinds() -> dict[str, type[Strategy]]:
    """kind -> strategy class."""
    return dict(REGISTRY)


def bases() -> dict[str, type[Strategy]]:
    """Variant base name (``dagger``, ``da-rb``, ...) -> its strategy class."""
    return {base: cls for cls in REGISTRY.values() for base in cls.bases}


def strategy_class(kind: str) -> type[Strategy]:
    """The strategy of ``kind``."""
    if kind not in REGISTRY:
        raise UrbanDriveError(f"no strategy of kind {kind!r}; the kinds are {', '.join(REGISTRY)}")
    return REGISTRY[kind]


def settings_tables() -> dict[str, type]:
    """kind -> the dataclass of its preset table ``[KIND]``, for the kinds that have keys of their own."""
    return {kind: cls.Settings for kind, cls in REGISTRY.items() if dataclasses.fields(cls.Settings)}
