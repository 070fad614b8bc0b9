"""What the car hit, seen from the car: the collisions of one or more evaluations, sorted by where the
vehicle or walker was and which way it moved.

Each folder is an `urbandrive evaluate --out` folder whose episodes.parquet has the ``contact_*``
columns (evaluations made after they were added; older ones are refused). A vehicle collision is

- ``rear-end``: the other car ahead (its centre in front of the ego's), heading within 30 deg of the ego's;
- ``from behind``: the other car behind, heading within 30 deg: it drove into the ego;
- ``crossing``: heading 30-150 deg off the ego's (a junction's cross traffic, or a car turning across);
- ``oncoming``: heading more than 150 deg off.

A walker is ``crossing`` when it walks 45-135 deg off the ego's heading, ``along`` otherwise, and
``standing`` below 0.2 m/s. Each kind is split by whether the ego's centre was inside a junction of its
route, with the median speeds (the ego's at the end, the other's) and the ego's median distance [m] to
the other's centre, ahead and to the left.

    python -m scripts.collision_geometry EVAL [EVAL ...]

Prints one JSON object.

Makes docs/policy.md, "What the car hits" and docs/world.md's table of collisions by kind.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd

from urbandrive.errors import UrbanDriveError

WALKER_STANDING = 0.2  # [m/s]


def vehicle_kind(forward: float, heading: float) -> str:
    off = abs(heading)
    if off > 150:
        return "oncoming"
    if off > 30:
        return "crossing"
    return "rear-end" if forward > 0 else "from behind"


def walker_kind(heading: float, speed: float) -> str:
    if speed < WALKER_STANDING:
        return "standing"
    return "crossing" if 45 <= abs(heading) <= 135 else "along"


def collisions(folders: list[Path]) -> pd.DataFrame:
    """The collision episodes of ``folders`` with their kind."""
    tables = []
    for folder in folders:
        table = pd.read_parquet(folder / "episodes.parquet")
        if "contact_forward" not in table:
            raise UrbanDriveError(f"{folder}: its episodes.parquet has no contact_* columns; evaluate the "
                                  "policy again with this version (urbandrive evaluate --out NEW)")
        tables.append(table.assign(evaluation=str(folder)))
    table = pd.concat(tables, ignore_index=True)
    hits = table[table["failure"].isin(["collision_vehicle", "collision_pedestrian"])].copy()
    hits["kind"] = [vehicle_kind(r.contact_forward, r.contact_heading) if r.failure == "collision_vehicle"
                    else walker_kind(r.contact_heading, r.contact_speed) for r in hits.itertuples()]
    return hits


def summary(hits: pd.DataFrame, episodes: int) -> dict:
    out: dict = {"episodes": episodes, "collisions": len(hits)}
    for failure, g in hits.groupby("failure"):
        rows = {}
        for (kind, junction), k in g.groupby(["kind", "contact_in_junction"]):
            rows[f"{kind}, {'in a junction' if junction else 'on a road'}"] = {
                "n": len(k), "ego_speed": round(float(np.median(k["end_speed"])), 2),
                "other_speed": round(float(np.median(k["contact_speed"])), 2),
                "ahead": round(float(np.median(k["contact_forward"])), 2),
                "left": round(float(np.median(k["contact_left"])), 2)}
        out[failure] = dict(sorted(rows.items(), key=lambda kv: -kv[1]["n"]))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("evaluations", nargs="+", type=Path)
    args = parser.parse_args()
    hits = collisions(args.evaluations)
    episodes = sum(len(pd.read_parquet(f / "episodes.parquet")) for f in args.evaluations)
    print(json.dumps(summary(hits, episodes), indent=1))


if __name__ == "__main__":
    main()
