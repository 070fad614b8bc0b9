"""The study's variants by name (Table 1 of the paper), parsed into what each one does.

A name is a base, an optional ``+`` (initial expert data with triangular perturbations), an optional
``/CRITERION`` for the critical-state variants (default ``ae_b``) and an optional ``(e)`` (evaluate the
ensemble of all its iterations, 0..N). Examples: ``cilrs+``, ``dagger``, ``da-rb+``, ``da-rb+/unc``,
``da-rb+(e)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from urbandrive.algorithms.criteria import CRITERIA
from urbandrive.errors import UrbanDriveError

#: base -> (kind, description)
BASES = {
    "cilrs": ("bc", "behaviour cloning on the expert data (CILRS)"),
    "dart": ("dart", "expert data with Gaussian noise fitted to the learner's error, aggregated (DART)"),
    "dagger": ("dagger", "every on-policy frame, expert-labelled, aggregated (DAgger)"),
    "hg-dagger": ("hg", "the expert takes over where the learner departs from it; its frames aggregated (HG-DAgger)"),
    "safe-dagger": ("safe", "the expert drives where a safety head says the learner would depart; its frames "
                            "aggregated (SafeDAgger)"),
    "smile": ("smile", "stochastic mixture of the expert and every learner (SMILe)"),
    "da-cs": ("critical", "critical on-policy states, aggregated (DA-CS)"),
    "da-rb": ("critical", "critical on-policy states into the fixed-size replay buffer (DA-RB)"),
}


@dataclass(frozen=True)
class Variant:
    name: str
    base: str
    kind: str  # bc / dart / dagger / hg / safe / smile / critical
    plus: bool  # D0 collected with triangular perturbations
    criterion: str = ""  # critical kinds only
    buffer: bool = False  # DA-RB: fixed-size buffer with expert-only eviction
    ensemble: bool = False  # evaluated as the ensemble of iterations 0..N of ``trained``

    @property
    def iterative(self) -> bool:
        return self.kind != "bc"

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
    if base not in BASES:
        raise UrbanDriveError(f"unknown variant {name!r}; variants are {', '.join(b + '[+]' for b in BASES)} "
                              f"(critical ones take /CRITERION from {', '.join(CRITERIA)}; add (e) for the ensemble)")
    kind = BASES[base][0]
    if criterion and kind != "critical":
        raise UrbanDriveError(f"variant {name!r}: only da-cs and da-rb take a /criterion")
    if criterion and criterion not in CRITERIA:
        raise UrbanDriveError(f"variant {name!r}: unknown criterion {criterion!r}; choose from {', '.join(CRITERIA)}")
    if ensemble and kind == "bc":
        raise UrbanDriveError(f"variant {name!r}: (e) needs an iterative variant")
    criterion = criterion or ("ae_b" if kind == "critical" else "")
    canonical = f"{base}{'+' if plus else ''}{'/' + criterion if criterion and criterion != 'ae_b' else ''}" \
                f"{'(e)' if ensemble else ''}"
    return Variant(canonical, base, kind, plus, criterion, buffer=base == "da-rb", ensemble=ensemble)
