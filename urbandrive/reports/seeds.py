"""Comparisons over training seeds, with the seed as a source of variance.

A study trains each variant once per training seed, and variant A's seed s drives exactly the episodes
variant B's seed s drives. Pooling 3 seeds x 100 episodes into one McNemar test would treat 300 episodes
as independent draws of one policy, although a seed's policy is itself a draw: one lucky seed would carry
the whole verdict. Here each seed pair gives its own paired difference of success rates, and the seeds'
differences are pooled by a random-effects meta-analysis (DerSimonian & Laird, Controlled Clinical Trials
1986): the spread between seeds beyond what their episodes explain (tau^2) widens the pooled interval.
Three seeds with equal gains therefore make a stronger verdict than one seed's large gain and two seeds'
none with the same total.

statsmodels' ``combine_effects`` (0.15) does not truncate a negative DerSimonian-Laird tau^2 at zero and
then reports a random-effects error below the fixed-effect one, so the dozen lines are written here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd
from scipy.stats import chi2, norm

from urbandrive.reports.pairs import paired


@dataclass(frozen=True)
class SeedPair:
    """The paired episodes of two policies of one training seed: ``wins`` where only the first reached
    the goal, ``losses`` where only the second did."""

    seed: int
    n: int
    wins: int
    losses: int

    @property
    def difference(self) -> float:
        """The first policy's success rate minus the second's, on these episodes."""
        return (self.wins - self.losses) / self.n

    @property
    def variance(self) -> float:
        """The paired difference's variance, (b + c - (b - c)^2 / n) / n^2, floored at one discordant
        pair's worth so that a seed whose policies agree on every episode gets a finite weight."""
        b, c = self.wins, self.losses
        return max(b + c - (b - c) ** 2 / self.n, 1.0) / self.n**2


@dataclass(frozen=True)
class Pooled:
    """A random-effects pooled difference of success rates (first minus second) over seed pairs."""

    pairs: tuple[SeedPair, ...]
    difference: float
    se: float  # the pooled difference's standard error, tau^2 included
    tau2: float  # the variance of the seeds' true differences (0: no spread beyond the episodes')

    @property
    def p(self) -> float:
        """Two-sided p-value of a zero difference (normal reference)."""
        return float(2 * norm.sf(abs(self.difference) / self.se))

    def describe(self) -> str:
        per_seed = ", ".join(f"{100 * s.difference:+.0f}" for s in self.pairs)
        return (f"random effects over {len(self.pairs)} training seeds of paired episodes "
                f"({sum(s.n for s in self.pairs)} pairs; per seed {per_seed} points, pooled "
                f"{100 * self.difference:+.1f} ± {100 * 1.96 * self.se:.1f}, tau = {100 * math.sqrt(self.tau2):.1f})")


def seed_pairs(first: pd.DataFrame, other: pd.DataFrame) -> list[SeedPair] | None:
    """One SeedPair per training seed both tables hold, episodes matched on the EPISODE columns; None
    where the tables do not pair one to one (an episode repeated, one driven by only one of the two,
    or no ``seed`` column)."""
    whole = paired(other, first)
    if "seed" not in first or "seed" not in other or whole is None or not whole[0] == len(first) == len(other):
        return None
    return by_seed(first, other)


def by_seed(first: pd.DataFrame, other: pd.DataFrame) -> list[SeedPair]:
    """``seed_pairs`` of two tables already known to pair one to one."""
    return [SeedPair(int(seed), *paired(other[other["seed"] == seed], mine)) for seed, mine in first.groupby("seed")]


def pool(pairs: list[SeedPair]) -> Pooled:
    """DerSimonian-Laird random-effects pooling of the seeds' paired differences."""
    if not pairs:
        raise ValueError("pool needs at least one seed pair")
    d = [s.difference for s in pairs]
    w = [1 / s.variance for s in pairs]
    fixed = sum(wi * di for wi, di in zip(w, d, strict=True)) / sum(w)
    q = sum(wi * (di - fixed) ** 2 for wi, di in zip(w, d, strict=True))
    scale = sum(w) - sum(wi**2 for wi in w) / sum(w)
    tau2 = max(0.0, (q - (len(pairs) - 1)) / scale) if scale > 0 else 0.0
    w_re = [1 / (s.variance + tau2) for s in pairs]
    pooled = sum(wi * di for wi, di in zip(w_re, d, strict=True)) / sum(w_re)
    return Pooled(tuple(pairs), pooled, math.sqrt(1 / sum(w_re)), tau2)


def detectable(pooled: Pooled, tests: int = 1, alpha: float = 0.05, power: float = 0.8) -> float:
    """The smallest true difference this design finds with ``power``: two-sided at ``alpha / tests``
    (Holm's strictest step over ``tests`` comparisons), at the standard error the pooled comparison
    measured (its seeds, their episodes, their discordance and spread)."""
    return (norm.ppf(1 - alpha / (2 * max(tests, 1))) + norm.ppf(power)) * pooled.se


def seed_spread(results: pd.DataFrame, keys: list[str], confidence: float = 0.95) -> pd.DataFrame:
    """The paper's Table 4: per ``keys`` + condition, the success rate of each training seed, their mean
    and standard deviation over seeds, and the chi-square interval of that standard deviation (which
    assumes normal seed means; with 3 seeds it spans a factor of about 14)."""
    rates = results.groupby([*keys, "condition", "seed"], sort=False)["success"].mean()
    rows = []
    for key, r in rates.groupby(level=list(range(len(keys) + 1)), sort=False):
        k, sd = len(r), float(r.std(ddof=1)) if len(r) > 1 else float("nan")
        lo = hi = float("nan")
        if k > 1:
            lo = sd * math.sqrt((k - 1) / chi2.ppf(1 - (1 - confidence) / 2, k - 1))
            hi = sd * math.sqrt((k - 1) / chi2.ppf((1 - confidence) / 2, k - 1))
        key = key if isinstance(key, tuple) else (key,)
        rows.append({**dict(zip([*keys, "condition"], key, strict=True)), "seeds": k, "mean": float(r.mean()),
                     "std": sd, "std_low": lo, "std_high": hi,
                     "per_seed": " ".join(f"{100 * x:.0f}" for x in r.to_numpy())})
    return pd.DataFrame(rows)
