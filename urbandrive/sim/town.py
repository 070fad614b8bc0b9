"""A town: a SUMO network plus the static geometry the rest of urbandrive needs from it.

Loaded once per process with sumolib (no simulation needed). Checks that the network has what the env
needs (roads for cars, sidewalks for pedestrians) and says what is missing otherwise.
"""

from __future__ import annotations

import functools
import os
import subprocess
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumolib

from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.paths import TOWNS
from urbandrive.sim import ring_town

CAR = "passenger"
WALKER = "pedestrian"
#: towns whose sources code writes (``build.toml``'s ``sources``): the writer, given the build's folder
SOURCES = {"ring": ring_town.write_sources}


def shipped_towns() -> list[str]:
    """Names of the towns in ``scenarios/towns/`` (each a folder with a ``build.toml``)."""
    return sorted(p.name for p in TOWNS.iterdir() if (p / "build.toml").is_file())


def resolve_town(town: str) -> Path:
    """A shipped town name or a path to any ``.net.xml``; returns the network file."""
    if town.endswith(".net.xml") or "/" in town:
        path = Path(town).expanduser().resolve()
        if path.is_dir():
            nets = sorted(path.glob("*.net.xml"))
            if len(nets) != 1:
                raise UrbanDriveError(f"town {town!r} is a folder with {len(nets)} .net.xml files; give the "
                                      "path of the network file itself")
            path = nets[0]
        if not path.is_file():
            raise UrbanDriveError(f"town network {town!r} does not exist; give a shipped town "
                                  f"({', '.join(shipped_towns())}) or the path of a SUMO .net.xml")
        return path
    if town not in shipped_towns():
        raise UrbanDriveError(f"unknown town {town!r}; shipped towns are {', '.join(shipped_towns())}, "
                              "or give the path of a SUMO .net.xml with sidewalks")
    spec = tomllib.loads((TOWNS / town / "build.toml").read_text())
    path = TOWNS / town / spec["output"]
    if not path.is_file():
        raise UrbanDriveError(f"town {town!r} has no built network {path}; run `urbandrive towns build {town}`")
    return path


def build_town(name: str, dest: Path | None = None) -> Path:
    """Rebuild a shipped town's ``.net.xml`` from its sources with SUMO's netconvert / netgenerate,
    into its own folder or into ``dest``. A town whose sources code writes (``SOURCES``) has them
    written first, beside the network."""
    if name not in shipped_towns():
        raise UrbanDriveError(f"unknown town {name!r}; shipped towns are {', '.join(shipped_towns())}")
    folder = TOWNS / name
    spec = tomllib.loads((folder / "build.toml").read_text())
    if spec["tool"] not in ("netgenerate", "netconvert"):
        raise UrbanDriveError(f"{folder / 'build.toml'}: tool must be netgenerate or netconvert")
    out = Path(dest or folder)
    sources = folder
    if "sources" in spec:
        if spec["sources"] not in SOURCES:
            raise UrbanDriveError(f"{folder / 'build.toml'}: sources must be one of {', '.join(SOURCES)}")
        SOURCES[spec["sources"]](out)
        sources = out
    return run_net_tool(spec["tool"], spec["args"], out / spec["output"], name, cwd=sources)


def run_net_tool(tool: str, args: list[str], path: Path, name: str, cwd: Path | None = None) -> Path:
    """Write ``path`` (atomically) with SUMO's ``tool`` (netconvert / netgenerate) and ``args``; in
    ``cwd`` if given, with the output named relative to it, so the net's header records no machine's
    absolute path. A failure names the town ``name`` and the tool's last words."""
    binary = sumolib.checkBinary(tool)

    def run(tmp: Path) -> None:
        out = os.path.relpath(tmp.resolve(), cwd) if cwd is not None else str(tmp)
        done = subprocess.run([binary, *args, "-o", out], check=False, cwd=cwd, capture_output=True, text=True)
        if done.returncode != 0:
            raise UrbanDriveError(f"{tool} failed for town {name}: {done.stderr.strip()[-500:]}")

    return atomic_write(path, run)


@dataclass(frozen=True)
class LaneGeom:
    """One lane's centre-line and width, as drawn and as driven."""

    id: str
    shape: np.ndarray  # (n, 2) centre-line points [m]
    width: float  # [m]
    kind: str  # "road", "internal", "sidewalk", "crossing", "walkingarea"
    leftmost: bool  # the road lane next to the opposite direction (draws the centre marking)
    divider: bool = False  # a road lane with another car lane of its direction on its left (draws
    # the dashed lane divider between them)


class Town:
    """A SUMO network read with sumolib, validated, with the lists the simulation and env need."""

    def __init__(self, net_file: Path, name: str | None = None):
        self.net_file = Path(net_file)
        self.name = name or self.net_file.name.removesuffix(".net.xml")
        try:
            self.net = sumolib.net.readNet(str(self.net_file), withInternal=True,
                                           withPedestrianConnections=True)
        except Exception as exc:  # sumolib raises plain SAX/XML errors for corrupt files
            what = (f"a missing attribute {exc}" if isinstance(exc, KeyError)
                    else f"{type(exc).__name__}: {str(exc).strip() or 'no detail'}")
            raise UrbanDriveError(f"town network {self.net_file} is not a readable SUMO network ({what}); "
                                  "rebuild it with netconvert or `urbandrive towns build`") from exc
        normal = [e for e in self.net.getEdges(withInternal=False) if e.getFunction() == ""]
        self.road_edges = [e.getID() for e in normal if any(ln.allows(CAR) for ln in e.getLanes())]
        self.walk_edges = [e.getID() for e in normal
                           if any(ln.allows(WALKER) and not ln.allows(CAR) for ln in e.getLanes())]
        missing = []
        if not self.road_edges:
            missing.append("roads that allow passenger cars")
        if not self.walk_edges:
            missing.append("sidewalks (build it with `netconvert --sidewalks.guess true "
                           "--crossings.guess true`)")
        if missing:
            raise UrbanDriveError(f"town network {self.net_file} lacks {' and '.join(missing)}")
        self.lanes = self._lane_geometry()
        self.junctions = [np.asarray(n.getShape(), dtype=np.float64) for n in self.net.getNodes()
                          if len(n.getShape()) >= 3]
        (x0, y0), (x1, y1) = self.net.getBBoxXY()
        self.bbox = (x0, y0, x1, y1)  # [m]
        self.road_length = sum(self.net.getEdge(e).getLength() for e in self.road_edges)  # [m]
        self.tls_ids = sorted({c.getTLSID() for e in normal for c in self._connections(e) if c.getTLSID()})

    @staticmethod
    def _connections(edge) -> list:
        return [c for conns in edge.getOutgoing().values() for c in conns]

    def _lane_geometry(self) -> list[LaneGeom]:
        out = []
        for edge in self.net.getEdges(withInternal=True):
            func = edge.getFunction()
            lanes = edge.getLanes()
            for lane in lanes:
                shape = np.asarray(lane.getShape(), dtype=np.float64)
                if func in ("crossing", "walkingarea"):
                    kind = func
                elif lane.allows(CAR):
                    kind = "internal" if func == "internal" else "road"
                elif lane.allows(WALKER) and func == "":
                    kind = "sidewalk"
                else:
                    continue
                leftmost = kind == "road" and lane.getIndex() == len(lanes) - 1
                divider = kind == "road" and not leftmost and lanes[lane.getIndex() + 1].allows(CAR)
                out.append(LaneGeom(lane.getID(), shape, lane.getWidth(), kind, leftmost, divider))
        return out


@functools.lru_cache(maxsize=8)
def load_town(town: str) -> Town:
    """Load (once per process) a shipped town by name or any network by path."""
    path = resolve_town(town)
    return Town(path, name=town if "/" not in town and not town.endswith(".net.xml") else None)
