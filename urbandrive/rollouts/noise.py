"""Noise injected into the expert's executed controls; the recorded labels stay clean.

Triangular perturbations (the '+' data of CILRS+, DA-RB+; numbers of coiltraine's noiser):
per episode, lateral and longitudinal noise are each enabled with probability 0.2; an enabled channel
starts events at a per-second rate (lateral 0.41, longitudinal 0.25) that last 0.5 + U[0.5, 2] s
(lateral) or 2 + U[0.5, 2] s (longitudinal), with a random sign and a triangular envelope: a linear
ramp from 0 to the peak at mid-event and back to 0. The peak is the cap (0.55); our choice, the
intensity schedule of coiltraine's noiser is not reproduced exactly. Steer noise is scaled by
25 / (2.3 v[km/h] + 5) and then capped again; positive longitudinal noise adds to throttle, negative
to brake.

Gaussian noise (DART): the executed action is drawn from N(expert action, Sigma).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from urbandrive.errors import UrbanDriveError


@dataclass(frozen=True)
class TriangularConfig:
    enable_p: float = 0.2  # per episode, for each channel
    lateral_rate: float = 0.41  # [1/s] event starts while enabled and idle
    longitudinal_rate: float = 0.25  # [1/s]
    lateral_base: float = 0.5  # [s] event length = base + U[extra_low, extra_high]
    longitudinal_base: float = 2.0  # [s]
    extra_low: float = 0.5  # [s]
    extra_high: float = 2.0  # [s]
    cap: float = 0.55  # peak |noise| of an event (control units)

    def __post_init__(self):
        if not (0 <= self.enable_p <= 1 and 0 <= self.cap <= 1):
            raise UrbanDriveError(f"triangular noise: enable_p {self.enable_p} and cap {self.cap} must lie in 0..1")
        times = (self.lateral_rate, self.longitudinal_rate, self.lateral_base, self.longitudinal_base,
                 self.extra_low, self.extra_high)
        if not all(0 <= t < float("inf") for t in times) or self.extra_low > self.extra_high:
            raise UrbanDriveError(f"triangular noise: rates and durations {times} must be finite and >= 0, "
                                  "with extra_low <= extra_high")


class _Channel:
    """One noise channel: idle, or inside an event of known length and sign."""

    def __init__(self, enabled: bool, rate: float, base: float, cfg: TriangularConfig):
        self.enabled, self.rate, self.base, self.cfg = enabled, rate, base, cfg
        self.t = self.length = 0.0  # [s] time into / length of the current event (0 = idle)
        self.sign = 1.0

    def step(self, rng: np.random.Generator, dt: float) -> float:
        """Envelope value in [-cap, cap] for this step."""
        if not self.enabled:
            return 0.0
        if self.length == 0.0:
            if rng.random() >= 1.0 - (1.0 - min(self.rate, 1.0)) ** dt:
                return 0.0
            self.length = self.base + rng.uniform(self.cfg.extra_low, self.cfg.extra_high)
            self.sign = 1.0 if rng.random() < 0.5 else -1.0
            self.t = 0.0
        self.t += dt
        phase = min(self.t / self.length, 1.0)
        value = self.sign * self.cfg.cap * (1.0 - abs(2.0 * phase - 1.0))
        if self.t >= self.length:
            self.length = 0.0
        return value


class TriangularNoise:
    """Per-episode triangular perturbations; ``reset`` draws which channels are on."""

    def __init__(self, config: TriangularConfig | None = None):
        self.config = config or TriangularConfig()

    def reset(self, rng: np.random.Generator) -> None:
        c = self.config
        self.rng = rng
        self.lateral = _Channel(rng.random() < c.enable_p, c.lateral_rate, c.lateral_base, c)
        self.longitudinal = _Channel(rng.random() < c.enable_p, c.longitudinal_rate, c.longitudinal_base, c)

    def apply(self, action: np.ndarray, speed: float, dt: float) -> tuple[np.ndarray, bool]:
        """Noisy copy of ``action`` at ``speed`` [m/s]; also whether any noise was added."""
        lat = self.lateral.step(self.rng, dt)
        lon = self.longitudinal.step(self.rng, dt)
        out = np.array(action, dtype=np.float64)
        cap = self.config.cap
        if lat:
            out[0] = np.clip(out[0] + np.clip(lat * 25.0 / (2.3 * speed * 3.6 + 5.0), -cap, cap), -1.0, 1.0)
        if lon > 0:
            out[1] = min(out[1] + lon, 1.0)
        elif lon < 0:
            out[2] = min(out[2] - lon, 1.0)
        return out, bool(lat or lon)


MAX_VARIANCE = 4.0  # of DART's covariance entries (controls span at most 2)


class GaussianNoise:
    """DART: executed action ~ N(expert action, covariance), clipped to the action box."""

    def __init__(self, covariance):
        cov = np.asarray(covariance, dtype=np.float64)
        if cov.shape == (3,):
            cov = np.diag(cov)
        if cov.shape != (3, 3) or not np.all(np.isfinite(cov)) or not np.allclose(cov, cov.T):
            raise UrbanDriveError(f"Gaussian noise needs a symmetric 3x3 covariance (or 3 variances), got {cov.tolist()}")
        if np.abs(cov).max() > MAX_VARIANCE:
            raise UrbanDriveError(f"Gaussian noise covariance {cov.tolist()}: every entry at most {MAX_VARIANCE:g} (a "
                                  "standard deviation of 2 already spans the whole action box)")
        if np.linalg.eigvalsh(cov).min() < -1e-12:
            raise UrbanDriveError("Gaussian noise covariance must be positive semi-definite")
        self.covariance = cov
        w, v = np.linalg.eigh(cov)
        self._factor = v * np.sqrt(np.clip(w, 0.0, None))  # factor @ factor.T == cov

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def apply(self, action: np.ndarray, speed: float, dt: float) -> tuple[np.ndarray, bool]:
        noisy = np.asarray(action, dtype=np.float64) + self._factor @ self.rng.standard_normal(3)
        return np.clip(noisy, [-1.0, 0.0, 0.0], [1.0, 1.0, 1.0]), bool(self.covariance.any())
