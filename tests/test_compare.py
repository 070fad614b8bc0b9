"""``urbandrive compare``: evaluations side by side, on crafted episode tables (every figure known)
and on real evaluations driven here."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from cli_checks import refused

from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import episodes
from urbandrive.cli import main
from urbandrive.reports.compare import compare
from urbandrive.reports.tables import mcnemar_p


def test_compare_counts_failures_and_collisions_per_km_against_the_first(tmp_path):
    def evaluation(name: str, success: list[bool], failure: list[str], distance: list[float]) -> Path:
        folder = tmp_path / name
        folder.mkdir()
        n = len(success)
        pd.DataFrame({"success": success, "failure": failure, "distance": distance,
                      "route_completion": [1.0 if s else 0.5 for s in success],
                      "collision_vehicle": [int(f == "collision_vehicle") for f in failure],
                      "collision_pedestrian": [int(f == "collision_pedestrian") for f in failure],
                      "collision_other": [0] * n, "red_light": [1] * n,
                      "route": list(range(n)), "weather": ["clear_noon"] * n, "seed": [7] * n,
                      }).to_parquet(folder / "episodes.parquet")
        return folder

    a = evaluation("a", [True] * 10 + [False] * 10, [""] * 10 + ["collision_vehicle"] * 10, [100.0] * 20)
    b = evaluation("b", [True] * 2 + [False] * 18, [""] * 2 + ["collision_pedestrian"] * 8 + ["timeout"] * 10,
                   [200.0] * 20)
    table = compare([a, b]).set_index("evaluation")
    assert table.loc[str(a), "success"] == 0.5 and table.loc[str(b), "goals"] == 2
    assert table.loc[str(a), "collisions_per_km"] == pytest.approx(10 / 2.0)
    assert table.loc[str(b), "collisions_per_km"] == pytest.approx(8 / 4.0)
    assert table.loc[str(b), ["collision_pedestrian", "timeout", "red_light"]].tolist() == [8, 10, 20]
    assert table.loc[str(a), "fisher_p"] == 1.0 and table.loc[str(b), "fisher_p"] < 0.05
    # paired by route: b reaches 2 of a's 10 goals and none of the others
    assert table.loc[str(b), ["paired", "wins", "losses"]].tolist() == [20, 0, 8]
    assert table.loc[str(b), "mcnemar_p"] == pytest.approx(2 * 0.5**8)
    assert table.loc[str(a), ["wins", "losses", "mcnemar_p"]].tolist() == [0, 0, 1.0]

    # arms of two members each, paired member by member: (a, b) against (b, a) swaps 8 losses for 8 wins
    pooled = compare([f"{a},{b}", f"{b},{a}", str(a)]).set_index("evaluation")
    assert pooled.loc[f"{a},{b}", ["episodes", "goals"]].tolist() == [40, 12]
    assert pooled.loc[f"{b},{a}", ["paired", "wins", "losses"]].tolist() == [40, 8, 8]
    assert pooled.loc[str(a), "paired"] == 0  # one member against two: not paired, Fisher's test only


def _rows(out: str) -> dict[str, dict[str, str]]:
    """The markdown table ``compare`` printed, by evaluation: column -> cell."""
    lines = [line.strip("|").split(" | ") for line in out.strip().splitlines()]
    head, rule, *rows = [[cell.strip() for cell in line] for line in lines]
    assert set("".join(rule)) <= {"-", "|"}
    return {row[0]: dict(zip(head, row)) for row in rows}


@pytest.fixture(scope="module")
def driven(tmp_path_factory) -> tuple[Path, Path]:
    """Two real evaluations of the expert on the same 2 empty-road Train episodes: one as NoCrash
    times them, one capped at 6 s (too short to reach any goal)."""
    root = tmp_path_factory.mktemp("compare")
    specs = episodes(["train"], routes=2)
    for name, cap in (("full", 0.0), ("capped", 6.0)):
        evaluate("expert", specs, density="empty", out=root / name, timeout_cap=cap, progress=False)
    return root / "full", root / "capped"


def test_compare_pairs_real_evaluations_episode_by_episode(driven, capsys):
    full, capped = driven
    goals = int(pd.read_parquet(full / "episodes.parquet")["success"].sum())
    assert goals >= 1  # the expert reaches a goal on empty roads, so the pairs below differ
    assert main(["compare", str(full), str(capped)]) == 0
    rows = _rows(capsys.readouterr().out)
    assert list(rows) == [str(full), str(capped)]
    assert (rows[str(full)]["episodes"], rows[str(full)]["goals"]) == ("2", str(goals))
    assert (rows[str(capped)]["goals"], rows[str(capped)]["timeout"]) == ("0", "2")
    assert float(rows[str(capped)]["km"]) < float(rows[str(full)]["km"])
    assert [rows[str(capped)][k] for k in ("paired", "wins", "losses")] == ["2", "0", str(goals)]
    assert float(rows[str(capped)]["mcnemar_p"]) == pytest.approx(mcnemar_p(0, goals), rel=1e-2)

    # two arms of two members, paired member by member: (full, capped) against (capped, full)
    assert main(["compare", f"{full},{capped}", f"{capped},{full}"]) == 0
    pooled = _rows(capsys.readouterr().out)[f"{capped},{full}"]
    assert [pooled[k] for k in ("episodes", "paired", "wins", "losses")] == ["4", "4", str(goals), str(goals)]


def test_compare_names_a_folder_that_is_no_evaluation(driven, tmp_path, capsys):
    refused(capsys, ["compare", driven[0], tmp_path], str(tmp_path / "episodes.parquet"), "urbandrive evaluate --out")
