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
#: CARLA 0.8.4's training weathers (1, 3, 6, 8), its 10 others (NoCrash / Prakash et al. 2020's new
#: weathers) and this project's own hard ones (night, snow, fog: not in CARLA 0.8.4)
SPLITS = ("train", "new", "hard")


@dataclass(frozen=True)
class Weather:
    """One weather; see the header of ``scenarios/weathers.toml`` for every field."""

    name: str
    split: str  # one of SPLITS
    friction: float = 1.0  # scales the ego's brake deceleration
    tint: tuple[float, float, float] = (1.0, 1.0, 1.0)  # RGB multiplier
    palette: dict | None = None  # overrides of the base palette, name -> RGB
    brightness: float = 0.0  # [grey levels] added
    contrast: float = 1.0  # multiplier around mid-grey
    noise: float = 0.0  # [grey levels] std of Gaussian sensor noise (per pixel, the same on R, G, B)
    rain: int = 0  # streaks per 64x64 frame
    fog: float = 0.0  # [m] visibility, 0 = none
    night: bool = False  # headlights only

    @functools.cached_property
    def colours(self) -> np.ndarray:
        """(len(PALETTE_KEYS), 3) uint8 colours: the base palette with this weather's overrides and
        tint, index = PALETTE_KEYS order (computed once per weather). Without fog or night the
        contrast and brightness are applied here too: every pixel of a frame is a palette colour
        before the effects, so that is the same as applying them to each frame."""
        merged = {**base_palette(), **(self.palette or {})}
        rgb = np.array([merged[k] for k in PALETTE_KEYS], dtype=np.float64) * np.asarray(self.tint)
        if not self._per_pixel:
            rgb = (rgb - 128.0) * self.contrast + 128.0 + self.brightness
        return np.clip(rgb, 0, 255).astype(np.uint8)

    @functools.cached_property
    def colour_lut(self) -> np.ndarray:
        """(256, 1, 3) uint8: ``colours`` as a lookup table for ``cv2.applyColorMap`` (a class map
        to an RGB frame in one call; rows past the palette are unused)."""
        lut = np.zeros((256, 1, 3), np.uint8)
        lut[:len(PALETTE_KEYS), 0] = self.colours
        return lut

    @property
    def _per_pixel(self) -> bool:
        """Fog and night change each pixel by its place in the frame; then contrast and brightness
        come after them, per pixel."""
        return bool(self.fog > 0 or self.night)

    def light_maps(self, dist: np.ndarray, ahead: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """(gain (H, W, 1), offset (H, W, 3)) float32 with ``frame * gain + offset`` = fog, night,
        contrast and brightness, from the per-pixel maps ``dist`` [m] from the ego and ``ahead``
        (cosine of the bearing from the ego's heading); None without fog or night. The same for
        every frame of a camera: compute once per camera and weather."""
        if not self._per_pixel:
            return None
        gain = np.ones(dist.shape, np.float64)
        offset = np.zeros((*dist.shape, 3), np.float64)
        if self.fog > 0:
            keep = np.exp(-dist / self.fog)  # Koschmieder-like extinction
            gain *= keep
            offset += self.colours[PALETTE_KEYS.index("fog")].astype(np.float64) * (1 - keep)[..., None]
        if self.night:
            beam = np.clip((ahead - 0.75) / 0.25, 0, 1) * np.exp(-dist / 25.0)
            light = 0.12 + 0.88 * np.maximum(beam, np.exp(-dist / 4.0))
            gain *= light
            offset *= light[..., None]
        gain *= self.contrast
        offset = (offset - 128.0) * self.contrast + 128.0 + self.brightness
        return gain[..., None].astype(np.float32), offset.astype(np.float32)

    def apply(self, image: np.ndarray, maps: tuple[np.ndarray, np.ndarray] | None,
              rng: np.random.Generator) -> np.ndarray:
        """Post-effects on a rendered frame; ``maps`` from ``light_maps`` for this frame's camera."""
        if maps is None and not (self.rain or self.noise):
            return image
        img = image * maps[0] + maps[1] if maps is not None else image.astype(np.float32)
        if self.rain:
            h, w = img.shape[:2]
            n = max(1, round(self.rain * h * w / 4096))
            x0 = rng.uniform(0, w, n)
            y0 = rng.uniform(-h * 0.1, h, n)
            length = rng.uniform(0.05, 0.12, n) * h
            # [px] each streak's two ends, truncated to whole pixels; one polylines call draws them all
            ends = np.stack([x0, y0, x0 - length * 0.25, y0 + length], axis=1).astype(np.int32).reshape(n, 2, 2)
            overlay = np.zeros((h, w), np.uint8)
            cv2.polylines(overlay, list(ends), False, 255, 1)
            img = np.where(overlay[..., None] > 0, img * 0.5 + 110.0, img)
        if self.noise:  # one draw per pixel for all three channels: the grain of a sensor's brightness
            img += rng.standard_normal((*img.shape[:2], 1), dtype=np.float32) * np.float32(self.noise)
        return np.clip(img, 0, 255, out=img).astype(np.uint8)


@functools.lru_cache(maxsize=1)
def _table() -> dict:
    return tomllib.loads((SCENARIOS / "weathers.toml").read_text())


def base_palette() -> dict:
    return _table()["base"]["palette"]


def weather_names(split: str | None = None) -> list[str]:
    """Names of the shipped weathers in file order, optionally only those of ``split`` (one of SPLITS)."""
    if split is not None and split not in SPLITS:
        raise UrbanDriveError(f"unknown weather split {split!r}; the splits are {', '.join(SPLITS)}")
    return [k for k, v in _table().items() if k != "base" and (split is None or v["split"] == split)]


def check_weathers(names, what: str) -> tuple[str, ...]:
    """``names`` (a list of weather names) as a tuple, each a shipped weather; ``what`` names the setting
    in the error (one line naming the unknown weather and the valid ones)."""
    if isinstance(names, str) or not names:
        raise UrbanDriveError(f"{what}: give a non-empty list of weather names, not {names!r}")
    known = weather_names()
    bad = [n for n in names if n not in known]
    if bad:
        raise UrbanDriveError(f"{what}: unknown weather(s) {', '.join(map(repr, bad))}; valid weathers are "
                              f"{', '.join(known)}")
    return tuple(names)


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
