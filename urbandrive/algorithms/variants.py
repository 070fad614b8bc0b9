"""The study's variants by name (Table 1 of the paper), parsed into what each one does.

A name is a base, an optional ``+`` (initial expert data with triangular perturbations), an optional
``/CRITERION`` for the critical-state variants (default ``ae_b``) and an optional ``(e)`` (evaluate the
ensemble of all its iterations, 0..N). Examples: ``cilrs+``, ``dagger``, ``da-rb+``, ``da-rb+/unc``,
``da-rb+(e)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from urbandrive.algorithms.strategies.registry import bases
from urbandrive.errors import UrbanDriveError


@dataclass(frozen=True)
class Variant:
    name: str
    base: str
    kind: str  # its strategy's (urbandrive.algorithms.strategies.registry)
    plus: bool  # D0 collected with triangular perturbations
    criterion: str = ""  # of the kinds that take one (Strategy.criteria) only
    ensemble: bool = False  # evaluated as the ensemble of iterations 0..N of ``trained``

    @property
    def iterative(self) -> bool:
        """Whether it has iterations after 0 (its strategy's ``iterative``)."""
        return bases()[self.base].iterative

    @property
    def trained(self) -> str:
        """The variant whose iterations are trained (an (E) variant reuses them)."""
        return self.name[:-3] if self.ensemble else self.name


def parse_variant(name: str) -> Variant:
    raw = name.strip().lower()
    ensemble = raw.endswith("(e)")
    core = raw[:-3] if ensemble else raw
    core, _, criterion = core.partition("/")
    plus = core.endswith("+")
    base = core.rstrip("+")
    known = bases()
    takes = [b for b, cls in known.items() if cls.criteria]
    if base not in known:
        every = dict.fromkeys(c for b in takes for c in known[b].criteria)
        raise UrbanDriveError(f"unknown variant {name!r}; variants are {', '.join(b + '[+]' for b in known)} "
                              f"({' and '.join(takes)} take /CRITERION from {', '.join(every)}; add (e) for the "
                              "ensemble)")
    cls = known[base]
    if criterion and not cls.criteria:
        raise UrbanDriveError(f"variant {name!r}: only {' and '.join(takes)} take a /criterion")
    if criterion and criterion not in cls.criteria:
        raise UrbanDriveError(f"variant {name!r}: unknown criterion {criterion!r}; choose from {', '.join(cls.criteria)}")
    if ensemble and not cls.iterative:
        raise UrbanDriveError(f"variant {name!r}: (e) needs an iterative variant")
    default = cls.criteria[0] if cls.criteria else ""
    criterion = criterion or default
    canonical = f"{base}{'+' if plus else ''}{'/' + criterion if criterion != default else ''}" \
                f"{'(e)' if ensemble else ''}"
    return Variant(canonical, base, cls.kind, plus, criterion, ensemble=ensemble)
