"""A collection's typed config (``urbandrive.data.collect`` drives it): what is driven, kept and
drawn. It imports no simulator, so presets and the CLI's flags load without libsumo."""

from __future__ import annotations

from dataclasses import dataclass, field

from urbandrive.env.config import EnvConfig
from urbandrive.env.weather import SPLITS, load_weather, weather_names
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.config import RecoveryConfig
from urbandrive.sim.density import DENSITIES

MAX_FRAMES = 100_000_000  # kept frames of one collection (about 65 GB of 64 px shards)
MAX_EVERY = 10_000  # steps between stored frames
MAX_RECOVERY_VIEWS = 16  # recovery views tried per stored step


@dataclass(frozen=True)
class CollectConfig:
    town: str = "town01"
    weathers: tuple = field(default_factory=lambda: tuple(weather_names("train")))  # the 4 training weathers
    density: str = "dense"  # a density, or a comma list: episode i drives densities[(i // len(weathers)) % n]
    frames: int = 10_000  # target of kept frames (10 per second of driving, divided by ``every``)
    every: int = 1  # store every N-th step of an episode (1: all of them, 10 Hz)
    seed: int = 0
    keep_failed: bool = False  # False for expert data (as the paper's code), True for on-policy data
    image_size: int = EnvConfig.image_size  # [px]
    view_ahead: float = EnvConfig.view_ahead  # [m] the camera sees this far ahead of the ego's centre ...
    view_behind: float = EnvConfig.view_behind  # [m] ... and this far behind it
    trail: float = EnvConfig.trail  # [s] other road users also drawn, faded, where they were this long ago
    walker_size: float = EnvConfig.walker_size  # [m] side of the square a walker is drawn as
    bar_depth: float = EnvConfig.bar_depth  # [m] a signal's stop bar along its lane
    min_route: float = EnvConfig.min_route  # [m]
    max_route: float = EnvConfig.max_route  # [m]
    timeout_cap: float = 0.0  # [s] > 0: cap episode length (smoke runs)
    recovery_views: int = 0  # recovery views tried per stored step (RecoveryConfig.views)
    recovery_lateral: float = RecoveryConfig.lateral  # [m] their sideways displacement range
    recovery_yaw: float = RecoveryConfig.yaw  # [rad] their yaw range
    recovery_ahead: float = RecoveryConfig.ahead  # [m] their forward shift range (0: none)
    recovery_speed: float = RecoveryConfig.speed  # [m/s] their speeds drawn from [0, this] (0: the ego's)

    def __post_init__(self):
        """The fields in their ranges where the config is made (the env's fields through ``env()``)."""
        for name, most in (("frames", MAX_FRAMES), ("every", MAX_EVERY)):
            value = getattr(self, name)
            if not (isinstance(value, int) and not isinstance(value, bool) and 1 <= value <= most):
                raise UrbanDriveError(f"--{name} {value!r}: a whole number in 1..{most:,}"
                                      + (" (store every N-th step)" if name == "every" else ""))
        if not (isinstance(self.seed, int) and not isinstance(self.seed, bool) and 0 <= self.seed < 2**32):
            raise UrbanDriveError(f"--seed {self.seed!r}: a whole number in 0..2**32-1")
        if not (isinstance(self.min_route, (int, float)) and isinstance(self.max_route, (int, float))
                and 0.0 < self.min_route <= self.max_route < float("inf")):
            raise UrbanDriveError(f"--min-route {self.min_route} / --max-route {self.max_route}: route lengths "
                                  "[m] with 0 < min <= max")
        if not self.densities:
            raise UrbanDriveError("--density is empty; give empty, regular, dense or a comma list of them")
        for d in self.densities:
            if d not in DENSITIES:
                raise UrbanDriveError(f"unknown density {d!r}; choose one of {', '.join(DENSITIES)} (or a comma list)")
        if not self.weathers:
            raise UrbanDriveError("--weathers is empty; give train, new, all or a comma list of weather names")
        _ = self.recovery  # its own checks
        if self.recovery_views > MAX_RECOVERY_VIEWS:
            raise UrbanDriveError(f"--recovery-views {self.recovery_views}: at most {MAX_RECOVERY_VIEWS} a step")
        if self.recovery_speed and self.trail:
            raise UrbanDriveError(f"--recovery-speed {self.recovery_speed} with --trail {self.trail}: the trails "
                                  "show the car's real motion, not the views' drawn speeds; use one of the two")
        self.env()  # the camera, route and timeout fields: EnvConfig's ranges

    def env(self) -> EnvConfig:
        """The env config of the first episode (its density the first of ``densities``)."""
        return EnvConfig(town=self.town, density=self.densities[0], image_size=self.image_size,
                         view_ahead=self.view_ahead, view_behind=self.view_behind, trail=self.trail,
                         walker_size=self.walker_size, bar_depth=self.bar_depth, min_route=self.min_route,
                         max_route=self.max_route, timeout_cap=self.timeout_cap)

    @property
    def densities(self) -> tuple[str, ...]:
        return tuple(d.strip() for d in self.density.split(",") if d.strip())

    def episode_density(self, i: int) -> str:
        """Episode ``i``'s traffic: every weather in turn at each density, the densities in turn."""
        return self.densities[(i // len(self.weathers)) % len(self.densities)]

    @property
    def recovery(self) -> RecoveryConfig:
        return RecoveryConfig(self.recovery_views, self.recovery_lateral, self.recovery_yaw, self.recovery_ahead,
                              self.recovery_speed)


def resolve_weathers(spec: str) -> tuple:
    """A split (``train``, ``new``, ``hard``), ``all`` or a comma list of weather names (each checked)."""
    if spec == "all":
        return tuple(weather_names())
    if spec in SPLITS:
        return tuple(weather_names(spec))
    names = tuple(w.strip() for w in spec.split(",") if w.strip())
    for name in names:
        load_weather(name)  # raises naming the weather and the valid ones
    if not names:
        raise UrbanDriveError("--weathers is empty; give train, new, hard, all or a comma list of weather names")
    return names
