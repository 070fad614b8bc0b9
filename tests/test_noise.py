"""Noise injected into the expert's controls: triangular perturbations and DART's Gaussian noise."""

from __future__ import annotations

import numpy as np
import pytest

from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.rollouts.noise import GaussianNoise, TriangularConfig, TriangularNoise

DT = 0.1  # [s]


def _run(noise: TriangularNoise, steps: int, speed: float = 0.0, action=(0.0, 0.5, 0.0)) -> np.ndarray:
    out = []
    for _ in range(steps):
        noisy, _ = noise.apply(np.array(action), speed, DT)
        out.append(noisy - action)
    return np.array(out)


def test_triangular_events_ramp_up_then_down_and_stay_under_the_cap():
    cfg = TriangularConfig(enable_p=1.0, lateral_rate=10.0, longitudinal_rate=0.0)
    noise = TriangularNoise(cfg)
    noise.reset(np.random.default_rng(0))
    steer = _run(noise, 400, speed=20 / 3.6)[:, 0]  # at 20 km/h the steer scale is 25 / 51 < 1
    assert np.abs(steer).max() <= cfg.cap + 1e-9
    assert np.abs(steer).max() > 0.8 * cfg.cap * 25 / (2.3 * 20 + 5)
    # the first event: strictly rising magnitude to a peak, then strictly falling back to ~0
    mag = np.abs(steer)
    start = int(np.argmax(mag > 0))
    end = start + int(np.argmax(mag[start:] < 1e-9))
    event = mag[start:end]
    peak = int(np.argmax(event))
    assert 0 < peak < len(event) - 1
    assert np.all(np.diff(event[:peak + 1]) > 0) and np.all(np.diff(event[peak:]) < 0)
    assert 0.5 + 0.5 <= len(event) * DT <= 0.5 + 2.0 + 2 * DT  # lateral length 0.5 + U[0.5, 2] s


def test_triangular_longitudinal_noise_goes_to_throttle_or_brake_only():
    noise = TriangularNoise(TriangularConfig(enable_p=1.0, lateral_rate=0.0, longitudinal_rate=10.0))
    noise.reset(np.random.default_rng(1))
    delta = _run(noise, 2000, action=(0.0, 0.3, 0.3))
    assert np.all(delta[:, 0] == 0)
    assert (delta[:, 1] > 0).any() and (delta[:, 2] > 0).any()  # both signs happen
    assert not ((delta[:, 1] != 0) & (delta[:, 2] != 0)).any()  # never both at once
    assert np.all(delta >= 0)


def test_triangular_channels_are_enabled_per_episode_at_their_rate():
    noise = TriangularNoise()
    lat, lon = [], []
    for seed in range(3000):
        noise.reset(np.random.default_rng(seed))
        lat.append(noise.lateral.enabled)
        lon.append(noise.longitudinal.enabled)
    assert abs(np.mean(lat) - 0.2) < 0.025 and abs(np.mean(lon) - 0.2) < 0.025
    assert abs(np.corrcoef(lat, lon)[0, 1]) < 0.06  # independent


def test_gaussian_noise_matches_its_covariance():
    cov = np.array([[0.004, 0.001, 0.0], [0.001, 0.002, -0.0005], [0.0, -0.0005, 0.003]])
    noise = GaussianNoise(cov)
    noise.reset(np.random.default_rng(0))
    action = np.array([0.0, 0.5, 0.5])
    samples = np.array([noise.apply(action, 5.0, DT)[0] for _ in range(20000)])
    assert np.allclose(samples.mean(axis=0), action, atol=0.003)
    assert np.allclose(np.cov(samples.T), cov, atol=3e-4)


def test_noise_specs_are_checked():
    gaussian = ExpertFactory.parse("expert+gaussian:0.01,0.02,0.03")
    assert gaussian.covariance == (0.01, 0.02, 0.03)
    assert gaussian.spec == "expert+gaussian:[0.01, 0.02, 0.03]"  # results name the covariance they used
    assert ExpertFactory.parse("expert+triangular").spec == "expert+triangular"
    for bad in ("expert+gaussian", "expert+gaussian:1,2", "expert+gaussian:-1,0,0", "expert:3", "learner"):
        with pytest.raises(UrbanDriveError):
            ExpertFactory.parse(bad)


@pytest.mark.parametrize("field, value", [("enable_p", 1.5), ("cap", -0.1), ("lateral_rate", float("nan")),
                                          ("longitudinal_base", float("inf")), ("extra_low", 3.0)])
def test_triangular_settings_that_mean_nothing_are_refused(field, value):
    with pytest.raises(UrbanDriveError, match="triangular noise"):
        TriangularConfig(**{field: value})
