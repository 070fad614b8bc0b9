"""Weathers as data (``scenarios/weathers.toml``): a palette and image effects, plus road friction."""

from __future__ import annotations

import functools
import tomllib
from dataclasses import dataclass

import cv2
import numpy as np

from urbandrive.config import from_dict
from urbandrive.errors import UrbanDriveError
from urbandrive.paths import SCENARIOS

PALETTE_KEYS = ("offroad", "road", "sidewalk", "crossing", "marking", "vehicle", "pedestrian", "ego",
                "red", "yellow", "green", "fog")
SPLITS = ("train", "new")


@dataclass(frozen=True)
class Weather:
    """One weather; see the header of ``scenarios/weathers.toml`` for every field."""

    name: str
    split: str  # "train" or "new"
    friction: float = 1.0  # scales the ego's brake deceleration
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)  # RGB multiplier
    palette: dict | None = None  # overrides of the base palette, name -> RGB
    brightness: float = 0.0  # [grey levels] added
    contrast: float = 1.0  # multiplier around mid-grey
    noise: float = 0.0  # [grey levels] std of Gaussian sensor noise
    rain: int = 0  # streaks per 64x64 frame
    fog: float = 0.0  # [m] visibility, 0 = none
    night: bool = False  # headlights only

    @functools.cached_property
    def colours(self) -> np.ndarray:
        """(len(PALETTE_KEYS), 3) uint8 colours: the base palette with this weather's overrides and
        tint, index = PALETTE_KEYS order (computed once per weather)."""
        merged = {**base_palette(), **(self.palette or {})}
        rgb = np.array([merged[k] for k in PALETTE_KEYS], dtype=np.float64) * np.asarray(self.tint)
        return np.clip(rgb, 0, 255).astype(np.uint8)

    def apply(self, image: np.ndarray, dist: np.ndarray, ahead: np.ndarray, rng: np.random.Generator,
              fog_rgb: np.ndarray) -> np.ndarray:
        """Post-effects on a rendered frame. ``dist`` [m] from the ego and ``ahead`` (cosine of the
        bearing from the ego's heading) are per-pixel maps of the frame."""
        if not (self.fog or self.night or self.rain or self.noise or self.brightness or self.contrast != 1.0):
            return image
        img = image.astype(np.float32)
        if self.fog > 0:
            keep = np.exp(-dist / self.fog)[..., None]  # Koschmieder-like extinction
            img = img * keep + fog_rgb.astype(np.float32) * (1 - keep)
        if self.night:
            beam = np.clip((ahead - 0.75) / 0.25, 0, 1) * np.exp(-dist / 25.0)
            light = 0.12 + 0.88 * np.maximum(beam, np.exp(-dist / 4.0))
            img *= light[..., None]
        if self.contrast != 1.0 or self.brightness:
            img = (img - 128.0) * self.contrast + 128.0 + self.brightness
        if self.rain:
            h, w = img.shape[:2]
            n = max(1, round(self.rain * h * w / 4096))
            x0 = rng.uniform(0, w, n)
            y0 = rng.uniform(-h * 0.1, h, n)
            length = rng.uniform(0.05, 0.12, n) * h
            overlay = np.zeros((h, w), np.uint8)
            for a, b, ln in zip(x0, y0, length, strict=True):
                cv2.line(overlay, (int(a), int(b)), (int(a - ln * 0.25), int(b + ln)), 255, 1)
            img = np.where(overlay[..., None] > 0, img * 0.5 + 110.0, img)
        if self.noise:
            img += rng.normal(0.0, self.noise, img.shape).astype(np.float32)
        return np.clip(img, 0, 255).astype(np.uint8)


@functools.lru_cache(maxsize=1)
def _table() -> dict:
    return tomllib.loads((SCENARIOS / "weathers.toml").read_text())


def base_palette() -> dict:
    return _table()["base"]["palette"]


def weather_names(split: str | None = None) -> list[str]:
    """Names of the shipped weathers, optionally only those of ``split`` ("train" / "new")."""
    return [k for k, v in _table().items() if k != "base" and (split is None or v["split"] == split)]


@functools.lru_cache(maxsize=32)
def load_weather(name: str) -> Weather:
    """The weather called ``name``; an unknown name lists the valid ones."""
    table = _table()
    if name == "base" or name not in table:
        raise UrbanDriveError(f"unknown weather {name!r}; valid weathers are {', '.join(weather_names())}")
    spec = dict(table[name])
    if spec.get("split") not in SPLITS:
        raise UrbanDriveError(f"weather {name!r}: split must be one of {SPLITS}")
    unknown = set(spec.get("palette", {})) - set(PALETTE_KEYS)
    if unknown:
        raise UrbanDriveError(f"weather {name!r}: unknown palette colour(s) {sorted(unknown)}; "
                              f"valid colours are {', '.join(PALETTE_KEYS)}")
    if "tint" in spec:
        spec["tint"] = tuple(spec["tint"])
    return from_dict(Weather, {"name": name, **spec}, f"weather {name!r} in scenarios/weathers.toml")
