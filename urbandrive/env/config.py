"""The env's typed config: the one place its defaults and ranges are written. It imports no
simulator, so the configs above it (collection, policy, presets) and the CLI's flags load without
libsumo; ``urbandrive.env.driving_env`` is the env that runs it."""

from __future__ import annotations

from dataclasses import dataclass

from urbandrive.errors import UrbanDriveError
from urbandrive.sim.density import DENSITIES

MAX_IMAGE = 512  # [px] EnvConfig.image_size: drawn at supersample x this (2,048 px: 12 MB a canvas)
MAX_RENDER = 2048  # [px] EnvConfig.render_size
MAX_VIEW = 200.0  # [m] of the camera's reach and the world view's radius
MAX_ROUTE = 100_000.0  # [m] a random route's length
MAX_SECONDS = 86_400.0  # [s] one day: of timeout caps and warm-up
MAX_TRAIL = 3.0  # [s] of EnvConfig.trail
MAX_WALKER_SIZE = 3.0  # [m] of EnvConfig.walker_size
MAX_BAR_DEPTH = 6.0  # [m] of EnvConfig.bar_depth


@dataclass(frozen=True)
class EnvConfig:
    """Everything that defines an env; saved with datasets and models so nothing is guessed later."""

    town: str = "town01"  # shipped town name or path to a .net.xml with sidewalks
    weather: str = "clear_noon"  # default weather (reset(options={"weather": ...}) overrides)
    density: str = "dense"  # empty / regular / dense
    image_size: int = 64  # [px] square observation image
    render_size: int = 384  # [px] frames of render_mode="rgb_array"
    view_ahead: float = 28.0  # [m] the camera sees this far ahead of the ego's centre
    view_behind: float = 4.0  # [m] ... and this far behind
    supersample: int = 4  # the observation is drawn at this many times image_size and area-averaged down
    # (anti-aliasing: urbandrive.env.camera); 1 = nearest-neighbour at image_size
    trail: float = 0.0  # [s] > 0: every vehicle and walker is also drawn, faded, where it was this long ago
    # (motion a single frame cannot show: a car ahead that starts, a walker stepping out); 0 = no trail
    walker_size: float = 0.7  # [m] side of the square a walker is drawn as (0.7: about a person's shoulders;
    # at 64 px and a 32 m view that is 1.4 px, so larger values make walkers easier to see)
    bar_depth: float = 0.8  # [m] a signal's stop bar along its lane (0.8: a line, 1.6 px; deeper, painted
    # from the line forward over the crossing, so the colour covers more pixels in front of a waiting car)
    jaywalk_share: float = 0.1  # share of pedestrians that cross mid-block
    warmup_s: float = 20.0  # [s] traffic runs before the ego starts
    sense_radius: float = 40.0  # [m] vehicles / pedestrians within this reach the world view (or within
    # the camera frame's farthest corner, if that is farther: what the image shows must be in the world view)
    min_route: float = 250.0  # [m] random routes are at least this long ...
    max_route: float = 600.0  # [m] ... and at most this
    timeout_cap: float = 0.0  # [s] > 0: end episodes after this long at most (smoke tests; 0 = NoCrash rule)

    def __post_init__(self):
        """Every field in its range where the config is made (not later in a worker): sizes bounded so
        that no value exhausts the memory (a 10,000 px image asks for gigabytes a frame)."""
        def number(name: str, low: float, high: float, what: str) -> None:
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and not isinstance(value, bool) and low <= value <= high):
                raise UrbanDriveError(f"{name} {value!r}: {what}")

        def whole(name: str, low: int, high: int, what: str) -> None:
            value = getattr(self, name)
            if not (isinstance(value, int) and not isinstance(value, bool) and low <= value <= high):
                raise UrbanDriveError(f"{name} {value!r}: {what}")

        whole("image_size", 16, MAX_IMAGE, f"a whole number of pixels in 16..{MAX_IMAGE} (default 64)")
        whole("render_size", 16, MAX_RENDER, f"a whole number of pixels in 16..{MAX_RENDER} (default 384)")
        whole("supersample", 1, 8, "an integer in 1..8 (4 = anti-aliased, 1 = none)")
        number("trail", 0.0, MAX_TRAIL, f"seconds in 0..{MAX_TRAIL} (0 = no trail)")
        number("walker_size", 0.2, MAX_WALKER_SIZE, f"metres in 0.2..{MAX_WALKER_SIZE} (default 0.7)")
        number("bar_depth", 0.4, MAX_BAR_DEPTH, f"metres in 0.4..{MAX_BAR_DEPTH} (default 0.8)")
        number("view_ahead", 1.0, MAX_VIEW, f"metres in 1..{MAX_VIEW:g} (default 28)")
        if not (isinstance(self.view_behind, (int, float)) and 0.0 <= self.view_behind < self.view_ahead):
            raise UrbanDriveError(f"view_ahead {self.view_ahead} / view_behind {self.view_behind}: metres with "
                                  "0 <= view_behind < view_ahead (default 28 / 4)")
        number("jaywalk_share", 0.0, 1.0, "a share in [0, 1] (default 0.1)")
        number("warmup_s", 0.0, MAX_SECONDS, f"seconds in 0..{MAX_SECONDS:g} (default 20)")
        number("sense_radius", 1.0, MAX_VIEW, f"metres in 1..{MAX_VIEW:g} (default 40)")
        number("min_route", 1.0, MAX_ROUTE, f"metres in 1..{MAX_ROUTE:g} (default 250)")
        number("max_route", self.min_route, MAX_ROUTE,
               f"metres in min_route ({self.min_route})..{MAX_ROUTE:g} (default 600)")
        number("timeout_cap", 0.0, MAX_SECONDS, f"seconds in 0..{MAX_SECONDS:g} (0: NoCrash's timeout)")
        if self.density not in DENSITIES:
            raise UrbanDriveError(f"unknown density {self.density!r}; choose one of {', '.join(DENSITIES)}")
