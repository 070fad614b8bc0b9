"""Towns nobody here drew: SUMO's netgenerate builds grid, spider and random networks, with sidewalks
and zebra crossings guessed, so the expert and the env can be tried on layouts other than the
right-angled lattices of town01 / town02 (sharp junction angles, rings, unsignalised crossings,
several lanes per direction)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from urbandrive.errors import UrbanDriveError
from urbandrive.sim.town import run_net_tool

LAYOUTS = ("grid", "spider", "random")
JUNCTIONS = ("traffic_light", "priority", "right_before_left")  # netgenerate's --default-junction-type

# Each layout's size: about town01's (25-40 junctions, blocks of 80-150 m). Our choice of numbers.
LAYOUT_ARGS = {
    "grid": ["--grid", "--grid.number", "5", "--grid.length", "100"],
    # 5 arms meet the rings at 72 / 108 degrees
    "spider": ["--spider", "--spider.arm-number", "5", "--spider.circle-number", "3",
               "--spider.space-radius", "60", "--spider.omit-center", "true"],
    "random": ["--rand", "--rand.iterations", "60", "--rand.min-distance", "80", "--rand.max-distance", "150"],
}


@dataclass(frozen=True)
class TownSpec:
    """One generated town: its layout, the type of every junction, lanes per direction, the seed."""

    layout: str = "grid"
    junctions: str = "traffic_light"
    lanes: int = 1  # per direction
    seed: int = 0  # netgenerate's (random layouts and guessed signal plans)

    def __post_init__(self):
        if self.layout not in LAYOUTS:
            raise UrbanDriveError(f"unknown layout {self.layout!r}; choose from {', '.join(LAYOUTS)}")
        if self.junctions not in JUNCTIONS:
            raise UrbanDriveError(f"unknown junction type {self.junctions!r}; choose from {', '.join(JUNCTIONS)}")
        if not 1 <= self.lanes <= 3:
            raise UrbanDriveError(f"lanes {self.lanes}: 1..3 per direction")

    @property
    def name(self) -> str:
        return f"{self.layout}-{self.junctions}-{self.lanes}lane-s{self.seed}"

    def args(self) -> list[str]:
        """netgenerate's arguments for this town (without the output file)."""
        return [*LAYOUT_ARGS[self.layout], "--default-junction-type", self.junctions,
                "--sidewalks.guess", "true", "--crossings.guess", "true", "--no-turnarounds", "true",
                "--default.lanenumber", str(self.lanes), "--seed", str(self.seed)]


def generate_town(spec: TownSpec, folder: Path) -> Path:
    """Build ``spec``'s network into ``folder`` / ``spec.name``.net.xml (atomically) and return its path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    return run_net_tool("netgenerate", spec.args(), folder / f"{spec.name}.net.xml", spec.name)
