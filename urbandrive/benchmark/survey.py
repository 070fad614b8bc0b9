"""The expert on towns nobody here drew: each generated town (``urbandrive.sim.generate``) driven by the
expert on its seeded benchmark routes, one table row per town. A town the env or the route maker
cannot use is refused before any episode, and its row keeps the one-line reason."""

from __future__ import annotations

import itertools
from pathlib import Path

import pandas as pd

from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write
from urbandrive.sim.generate import JUNCTIONS, LAYOUTS, TownSpec, generate_town
from urbandrive.sim.town import load_town

SURVEY_FILE = "survey.csv"


def town_set(layouts=LAYOUTS, junctions=JUNCTIONS, lanes=(1, 2), seeds=(0,)) -> list[TownSpec]:
    """Every combination of ``layouts`` x ``junctions`` x ``lanes`` x ``seeds``."""
    return [TownSpec(*combo) for combo in itertools.product(layouts, junctions, lanes, seeds)]


def survey(specs: list[TownSpec], out: Path, *, density: str = "regular", routes: int = 25, workers: int = 1,
           progress: bool = True) -> pd.DataFrame:
    """Generate each town of ``specs`` into ``out``/towns, drive the expert on ``routes`` of its
    benchmark routes (training weathers) at ``density``, and write ``out``/survey.csv. Finished
    evaluations are reused (``out``/evals), so an interrupted survey continues where it stopped."""
    out = Path(out)
    rows = []
    for spec in specs:
        row = {"town": spec.name, "layout": spec.layout, "junctions": spec.junctions, "lanes": spec.lanes,
               "seed": spec.seed, "density": density}
        net = out / "towns" / f"{spec.name}.net.xml"
        if not net.is_file():
            generate_town(spec, net.parent)
        try:
            town_routes(load_town(str(net)))  # refused here, before any episode, when it cannot be used
        except UrbanDriveError as exc:
            rows.append({**row, "refused": str(exc)})
            continue
        summary = evaluate("expert", episodes(["train"], routes=routes, town=str(net)), density=density,
                           out=out / "evals" / f"{spec.name}-{density}-{routes}routes", resume=True,
                           workers=workers, progress=progress)
        rows.append({**row, "refused": "", "episodes": summary["episodes"], "success": summary["success_rate"],
                     "route_completion": summary["route_completion"],
                     **{f"failure_{k}": v for k, v in summary["failures"].items()},
                     "sidewalk": summary["infractions"].get("sidewalk", 0)})
    table = pd.DataFrame(rows)
    atomic_write(out / SURVEY_FILE, lambda p: table.to_csv(p, index=False))
    return table
