"""The names of a study's policies, rollouts and iteration folders (the layout in ``study.py``'s
docstring), written once: the caches of rollouts and benchmarks are found by these names, so every
stage that reads one and the stage that wrote it must spell it alike."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from urbandrive.algorithms.variants import Variant

EXPERT = "expert"  # the expert's benchmark (evals/expert) and its rows' variant in results.parquet


def policy_key(variant: Variant, seed: int, i: int) -> str:
    """Policy ``i`` of ``variant`` for training seed ``seed``, as named in ``policies/``, ``rollouts/``
    and ``evals/``. Iteration 0 is BC on D0, shared by every variant of that D0: ``cilrs[+]-s<seed>``."""
    return f"cilrs{'+' if variant.plus else ''}-s{seed}" if i == 0 else f"{variant.name}-s{seed}-i{i}"


def rollout_key(variant: Variant, seed: int, i: int, how: str, *, shared: bool) -> str:
    """The rollouts iteration ``i`` drives, ``how`` they are driven (``onpolicy``, ``hg``, ...).
    ``shared``: policy i-1 drives as it is, so every variant of its D0 that drives it ``how`` reads
    the same rollouts (named after policy i-1); otherwise they are the variant's own iteration's."""
    return f"{policy_key(variant, seed, i - 1 if shared else i)}-{how}"


def ensemble_key(variant: Variant, seed: int) -> str:
    """The benchmark of an (E) variant's ensemble of every iteration."""
    return f"{variant.name}-s{seed}"


def iteration_folder(root: Path, variant: Variant, seed: int, i: int) -> Path:
    """``variants/<v>/s<seed>/iter<i>/`` of the study at ``root``: iteration ``i``'s training set,
    selection and policy, and any stage of its own (SafeDAgger's safety head)."""
    return Path(root) / "variants" / variant.name / f"s{seed}" / f"iter{i}"


def iter0_folder(root: Path, variant: Variant, seed: int) -> Path:
    """``policies/cilrs[+]-s<seed>``: the iteration-0 policy every variant of ``variant``'s D0 starts from."""
    return Path(root) / "policies" / policy_key(variant, seed, 0)
