"""The probes behind the docs' figures (the ``scripts`` package, ``python -m scripts.NAME``): their
attribution on crafted views."""

from __future__ import annotations

import importlib
import re
import subprocess
import sys
from pathlib import Path

import pytest
from test_expert_views import LANE, straight_view

import numpy as np
import pandas as pd
import torch

from experts import RuleBasedExpert
from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.env.config import EnvConfig
from urbandrive.env.world import Signal
from urbandrive.sim.town import load_town

ROOT = Path(__file__).resolve().parents[1]
PROBES = sorted(p.stem for p in (ROOT / "scripts").glob("*.py") if p.stem != "__init__")


def script(name: str):
    """The probe ``scripts.NAME``, imported as the package's module (as ``python -m`` runs it)."""
    return importlib.import_module(f"scripts.{name}")


@pytest.mark.parametrize("name", PROBES)
def test_each_probe_says_how_it_runs_and_which_doc_figure_it_makes(name):
    probe = script(name)
    assert f"python -m scripts.{name}" in probe.__doc__ and callable(probe.main)
    makes = probe.__doc__[probe.__doc__.index("\nMakes "):]
    docs = re.findall(r"docs/\w+\.md", makes)
    assert docs and all((ROOT / d).is_file() for d in docs), makes


def test_a_probe_runs_from_the_repo_root_as_a_module_importing_another():
    """right_turns imports expert_failures, which imports brake_causes: as ``scripts.*`` modules."""
    done = subprocess.run([sys.executable, "-m", "scripts.right_turns", "--help"], cwd=ROOT, capture_output=True,
                          text=True, timeout=120, check=False)
    assert done.returncode == 0 and "usage: right_turns.py" in done.stdout, done.stderr


@pytest.mark.parametrize("view, cause", [
    (dict(speed=5.0, pedestrians=[(56.5, -LANE, 0.0, 0.0)]), ["pedestrian in view"]),
    (dict(speed=5.0, vehicles=[(57.0, -LANE, 0.0, 0.0, 4.5, 1.8)]), ["vehicle in view"]),
    (dict(speed=5.0, signal=Signal("r", 3.0)), ["signal r"]),
])
def test_brake_causes_names_what_made_the_expert_brake_hard(view, cause):
    causes = script("brake_causes").causes
    crafted = straight_view(**view)
    assert RuleBasedExpert().act(crafted)[2] > 0.5  # the case is one of hard braking
    assert causes(RuleBasedExpert(), crafted, EnvConfig()) == cause


def test_standing_decisions_groups_frames_by_what_the_expert_did_and_where_the_view_was_moved():
    frames = pd.DataFrame({
        "view_lateral": [0.0, 0.0, 0.3, -0.2, 0.1, 0.4],
        "view_yaw": [0.0, 0.0, 0.05, 0.0, -0.1, 0.0],
        "view_ahead": [0.0, 0.0, -4.0, -3.0, 5.0, 1.0],
        "expert_throttle": [0.0, 1.0, 0.9, 0.0, 0.0, 0.8],
        "expert_brake": [1.0, 0.0, 0.0, 1.0, 1.0, 0.0],
    })
    masks = {name: np.flatnonzero(m).tolist() for name, m in script("standing_decisions").groups(frames).items()}
    assert list(masks.values()) == [[0], [1], [2], [3], [4], [5]]


def test_green_light_stops_where_the_car_stands_at_a_light_turned_green(make_env):
    """The expert on benchmark route 0 (empty roads) stops for a red light and waits it out: the probe
    hands back the frame of the first green step it still stands in."""
    spec = episodes(["train"])[0]
    env = make_env(density="empty", weather=spec.weather)
    obs, _ = env.reset(seed=spec.seed, options={"route": town_routes(load_town(spec.town))[0]})
    expert = RuleBasedExpert()
    obs = script("green_light").stand_until_green(env, obs, lambda _: expert.act(env.world_view()))
    assert obs is not None
    view = env.world_view()
    assert view.ego_speed < 0.05 and view.signal.state == "g" and view.signal.distance < 6.0
    assert expert.act(view)[1] > 0.3  # and the expert sets off there


def test_before_collisions_reads_the_last_seconds_of_each_collision_episode_only():
    # episode 0: a vehicle collision after 10 frames, the expert braking hard in its last 3; episode 1: a goal
    table = pd.DataFrame({
        "episode": [0] * 10 + [1] * 5, "step": list(range(10)) + list(range(5)),
        "failure": ["collision_vehicle"] * 10 + [""] * 5,
        "speed": [5.0] * 8 + [4.0, 3.0] + [2.0] * 5,
        "expert_brake": [0.0] * 7 + [1.0] * 3 + [1.0] * 5,
        "learner_throttle": [0.6] * 15, "learner_brake": [0.0] * 15,
    }).sample(frac=1.0, random_state=0)  # the rows out of step order, as shards may hand them
    rows = script("before_collisions").before_collisions(table, window=0.5)  # the last 5 frames
    assert [r["episode"] for r in rows] == [0]
    (row,) = rows
    assert row["speed_at_end"] == 3.0 and row["speed_mean"] == pytest.approx((5 * 3 + 4 + 3) / 5, abs=0.01)
    assert row["expert_hard_share"] == 0.6 and row["expert_hard_for_s"] == pytest.approx(0.3)
    assert row["learner_throttle"] == 0.6


def test_before_collisions_reads_an_evaluations_traces_as_episodes(tmp_path):
    # two traces as `evaluate --trace` writes them: one row per step, the failure on the last step only
    (tmp_path / "traces").mkdir()
    pd.DataFrame({"t": [0.1, 0.2, 0.3], "speed": [4.0, 4.0, 3.0], "expert_brake": [0.0, 1.0, 1.0],
                  "learner_throttle": [0.5] * 3, "learner_brake": [0.0] * 3,
                  "failure": ["", "", "collision_pedestrian"]}).to_parquet(tmp_path / "traces" / "train-route00-rep0.parquet")
    pd.DataFrame({"t": [0.1, 0.2], "speed": [1.0, 1.0], "expert_brake": [1.0, 1.0], "learner_throttle": [0.0] * 2,
                  "learner_brake": [1.0] * 2, "failure": ["", ""]}).to_parquet(tmp_path / "traces" / "train-route01-rep0.parquet")
    mod = script("before_collisions")
    rows = mod.before_collisions(mod.trace_table(tmp_path), window=0.2)
    assert [(r["episode"], r["failure"], r["expert_hard_for_s"]) for r in rows] == [
        ("train-route00-rep0", "collision_pedestrian", 0.2)]
    with pytest.raises(SystemExit, match="holds no trace"):
        mod.trace_table(tmp_path / "nothing")


def test_pedal_decisions_groups_frames_by_motion_and_the_expert_pedal():
    frames = pd.DataFrame({
        "speed": [5.0, 5.0, 5.0, 0.0, 0.0, 0.5],
        "expert_steer": [0.0] * 6,
        "expert_throttle": [0.0, 0.0, 0.8, 0.0, 0.9, 0.1],
        "expert_brake": [0.9, 0.2, 0.0, 1.0, 0.0, 0.0],
    })
    masks = {name: np.flatnonzero(m).tolist() for name, m in script("pedal_decisions").decision_groups(frames).items()}
    assert list(masks.values()) == [[0], [1], [2], [3], [4]]  # frame 5 (creeping, no pedal) is in none


def test_expert_failures_reads_a_turn_and_places_a_car_in_the_frame_of_the_road_turned_into():
    from urbandrive.env.route import RIGHT, STRAIGHT, Junction, Route

    failures = script("expert_failures")
    # along +x to x = 50 m, a right turn on a 5 m quarter circle, then down -y; a straight crossing at 150-160 m
    arc = np.linspace(0.0, np.pi / 2, 40)
    points = np.concatenate([np.stack([np.arange(0.0, 50.0, 0.5), np.zeros(100)], axis=1),
                             np.stack([50.0 + 5.0 * np.sin(arc), -5.0 + 5.0 * np.cos(arc)], axis=1),
                             np.stack([np.full(200, 55.0), -5.5 - 0.5 * np.arange(200)], axis=1)])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    heading = np.unwrap(np.arctan2(*np.diff(points, axis=0).T[::-1]))
    bend = np.gradient(np.concatenate([heading, heading[-1:]])) / np.gradient(s)
    turn = Junction(50.0, 50.0 + 2.5 * np.pi, RIGHT, "", -1, "", "", 30.0)
    route = Route(("a", "b"), points, s, (turn, Junction(150.0, 160.0, STRAIGHT, "", -1, "", "", 130.0)),
                  5.0, 200.0, bend)
    smooth, sharp = failures.turn_radii(route, turn)
    assert smooth == pytest.approx(5.0, abs=0.3) and sharp == pytest.approx(5.0, abs=0.3)
    assert failures.turn_radii(route, route.junctions[1]) == (np.inf, np.inf)
    up, left = failures.exit_frame(route, turn, np.array([[58.2, -8.0], [55.0, 0.0]]))
    assert up == pytest.approx([3.0, -5.0], abs=0.05) and left == pytest.approx([3.2, 0.0], abs=0.05)
    assert [failures.junction_near(route, x) for x in (48.0, 60.0, 100.0, 148.0)] == [0, 0, 0, 1]


def test_expert_failures_drives_a_failed_expert_episode_again_as_it_was(tmp_path):
    """A real evaluation on disk (town01, one route, capped at 6 s so the expert times out) is driven
    again under the same cap: one row, the same failure at the same time; a learner's evaluation is
    refused."""
    from urbandrive.benchmark.evaluate import evaluate

    failures = script("expert_failures")
    out = tmp_path / "eval"
    evaluate("expert", episodes(["train"], routes=1), density="regular", out=out, timeout_cap=6.0, progress=False)
    (row,) = failures.describe(out)
    ep = pd.read_parquet(out / "episodes.parquet").iloc[0]
    assert ep.failure == "timeout" and 6.0 <= ep.duration <= 6.15
    assert (row["route"], row["failure"], row["t"]) == (0, ep.failure, round(ep.duration, 1))
    assert set(row) >= {"stood_s", "stood_before_junction_s"} and "hit" not in row
    settings = out / "evaluation.json"
    settings.write_text(settings.read_text().replace('"driver": "expert"', '"driver": "policy:x"'))
    with pytest.raises(SystemExit, match="policy:x"):
        list(failures.describe(out))


def test_right_turns_finds_the_car_wider_out_of_its_lane_in_tighter_turns():
    """town03's right turns bend at 3.5 m, town01's at 5 m: the expert's car leaves SUMO's band farther in
    town03's, and in both stays within the 0.7 m a car centred in the next lane leaves free (the bound
    TIGHTEST_RIGHT_TURN was read off this measure)."""
    turns = script("right_turns")
    ring, lattice = turns.intrusions("town03", turns=2), turns.intrusions("town01", turns=2)
    assert len(ring) == len(lattice) == 2
    assert all(3.5 <= r["radius"] < 4.5 for r in ring) and all(4.5 <= r["radius"] < 5.5 for r in lattice)
    assert max(r["intrusion"] for r in lattice) < min(r["intrusion"] for r in ring) < 0.7


def test_train_step_variants_times_the_step_before_and_now_on_the_same_controls():
    variants = script("train_step_variants")
    data = variants.batch(8, 64)
    before, now = variants.variant(set(), 1e-3), variants.variant(set(variants.CHANGES), 1e-3)
    for run in (before, now):
        run["model"].eval()
    with torch.no_grad():  # the old forward and the new give each frame the same commanded controls
        args = (data["image"], data["speed"], data["command"])
        assert torch.allclose(before["forward"](*args)["controls"], now["forward"](*args)["controls"], atol=1e-6)
    figures = variants.measure(rounds=1, steps=1, size=8)
    assert set(figures["samples_per_s"]) == {"before", *variants.CHANGES, "now"}
    assert all(v > 0 for v in figures["samples_per_s"].values()) and figures["vs_before"]["before"] == 1.0


def test_collision_geometry_sorts_each_collision_by_where_the_other_was_and_which_way_it_moved(tmp_path):
    from urbandrive.errors import UrbanDriveError

    # a rear-end, a car that drove into the ego, a crossing car in a junction, a crossing walker, a goal
    pd.DataFrame({
        "failure": ["collision_vehicle"] * 3 + ["collision_pedestrian", ""],
        "contact_forward": [4.4, -4.5, 2.0, 2.5, np.nan], "contact_left": [0.0, 0.1, 2.0, 0.5, np.nan],
        "contact_heading": [3.0, -2.0, 95.0, -80.0, np.nan], "contact_speed": [0.0, 6.0, 5.0, 1.2, np.nan],
        "contact_in_junction": [False, False, True, False, False], "end_speed": [5.0, 0.0, 4.0, 3.0, 0.5],
    }).to_parquet(tmp_path / "episodes.parquet")
    mod = script("collision_geometry")
    hits = mod.collisions([tmp_path])
    assert hits["kind"].tolist() == ["rear-end", "from behind", "crossing", "crossing"]
    out = mod.summary(hits, episodes=5)
    assert out["collisions"] == 4 and set(out["collision_vehicle"]) == {
        "rear-end, on a road", "from behind, on a road", "crossing, in a junction"}
    assert out["collision_pedestrian"]["crossing, on a road"]["other_speed"] == 1.2
    (tmp_path / "old").mkdir()  # an evaluation made before the contact was recorded
    pd.DataFrame({"failure": ["collision_vehicle"]}).to_parquet(tmp_path / "old" / "episodes.parquet")
    with pytest.raises(UrbanDriveError, match="no contact_\\* columns"):
        mod.collisions([tmp_path / "old"])


def test_unseen_waits_finds_the_oncoming_cars_inside_the_frame_only(make_env):
    oncoming = [(x, LANE, np.pi, 0.0, 4.5, 1.8) for x in (70.0, 82.0, 95.0, 40.0)]  # 20, 32, 45 m ahead; 10 m behind
    view = straight_view(vehicles=[(60.0, -LANE, 0.0, 5.0, 4.5, 1.8), *oncoming])  # and one in the car's own lane
    mod = script("unseen_waits")
    assert mod.oncoming_in_frame(make_env(density="empty"), view).tolist() == pytest.approx([20.0])
    assert mod.oncoming_in_frame(make_env(density="empty", view_ahead=36.0), view).tolist() == pytest.approx([20.0, 32.0])
