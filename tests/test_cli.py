"""Every entry point, smoke-run at tiny scale through the real `urbandrive` command."""

from __future__ import annotations

import json
import subprocess
import sys

import imageio.v2 as imageio
import pandas as pd
import pytest

from urbandrive.env.weather import weather_names


def urbandrive(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    done = subprocess.run([sys.executable, "-m", "urbandrive.cli", *args], check=False, capture_output=True, text=True,
                          timeout=600)
    if check:
        assert done.returncode == 0, done.stderr
    return done


def last_json(done: subprocess.CompletedProcess) -> dict:
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_evaluate_writes_rows_and_a_summary_and_resumes(tmp_path):
    out = tmp_path / "ev"
    args = ["evaluate", "--driver", "expert", "--conditions", "train,ntw", "--density", "empty", "--routes", "1",
            "--out", str(out), "--json", "--no-progress"]
    summary = last_json(urbandrive(*args))
    assert summary["episodes"] == 2
    assert set(summary) >= {"success_rate", "episodes", "infractions"}
    assert set(summary["infractions"]) == {"collision_vehicle", "collision_pedestrian", "collision_other",
                                           "red_light", "sidewalk"}
    rows = pd.read_parquet(out / "episodes.parquet")
    assert list(rows["condition"]) == ["train", "ntw"] and list(rows["town"]) == ["town01", "town02"]
    assert rows["weather"].iloc[1] in weather_names("new")
    # an interrupted run: one finished episode in the log, the other not yet driven; the logged row is
    # from before sidewalk incursions were counted (no such column): it counts 0
    old_row = {k: v for k, v in rows.iloc[0].to_dict().items() if k not in ("sidewalk", "stalls")}
    (out / "episodes.partial.jsonl").write_text(json.dumps(old_row) + "\n{\"cut")
    again = last_json(urbandrive(*args, "--resume", "--trace"))
    assert again["episodes"] == 2 and again["success_rate"] == summary["success_rate"]
    assert again["conditions"]["train"]["infractions"]["sidewalk"] == 0
    assert pd.read_parquet(out / "episodes.parquet")["sidewalk"].dtype.kind == "i"
    assert not (out / "episodes.partial.jsonl").exists()  # a finished evaluation leaves no log behind
    # --trace: the one episode driven again has its per-step trace; the plain expert's label is its action
    assert [p.name for p in (out / "traces").iterdir()] == ["ntw-route00-rep0-cloudy_noon.parquet"]
    steps = pd.read_parquet(out / "traces" / "ntw-route00-rep0-cloudy_noon.parquet")
    assert len(steps) == round(rows["duration"].iloc[1] / 0.1) and steps["learner_steer"].isna().all()
    assert (steps[["steer", "throttle", "brake"]].to_numpy() == steps[["expert_steer", "expert_throttle",
                                                                      "expert_brake"]].to_numpy()).all()
    assert steps["speed"].max() > 3.0 and steps["route_s"].is_monotonic_increasing


@pytest.mark.slow
def test_evaluate_bad_input_exits_2_with_the_fix(tmp_path):
    done = urbandrive("evaluate", "--conditions", "train,mars", "--out", str(tmp_path), check=False)
    assert done.returncode == 2 and "unknown condition" in done.stderr and "ntw" in done.stderr
    done = urbandrive("evaluate", "--town", "nowhere", "--out", str(tmp_path), check=False)
    assert done.returncode == 2 and "unknown town 'nowhere'" in done.stderr
    (tmp_path / "episodes.partial.jsonl").write_text("")
    done = urbandrive("evaluate", "--routes", "1", "--density", "empty", "--out", str(tmp_path), check=False)
    assert done.returncode == 2 and "--resume" in done.stderr


@pytest.mark.slow
def test_drive_writes_a_video(tmp_path):
    out = tmp_path / "ep.gif"
    result = last_json(urbandrive("drive", "--driver", "expert", "--town", "town02", "--weather", "night",
                                  "--density", "regular", "--route", "0", "--every", "10", "--out", str(out),
                                  "--json"))
    frames = imageio.mimread(out)
    assert frames[0].shape[0] == 384
    # every 10th of the episode's 10 Hz steps, the first frame (at reset) included
    assert abs(len(frames) - result["t"] / 0.1 / 10) <= 2
    assert result["success"] is True and result["failure"] == ""


@pytest.mark.slow
def test_bench_env_prints_the_three_figures():
    figures = last_json(urbandrive("bench", "env", "--steps", "200"))
    for key in ("env_steps_per_s", "sumo_steps_per_s", "highway_env_steps_per_s"):
        assert figures[key] > 0
    # whole episodes, the last one cut short at the step budget, each with its own floor run
    assert figures["steps"] == 200
    assert len(figures["env_vs_sumo_per_episode"]) == figures["episodes"] >= 1


@pytest.mark.slow
def test_same_seed_same_expert_benchmark_results(tmp_path):
    from urbandrive.benchmark.evaluate import evaluate
    from urbandrive.benchmark.protocol import episodes

    specs = episodes(["nt"], routes=2, seed=3)
    a = evaluate("expert", specs, density="regular", out=tmp_path / "a", progress=False)
    b = evaluate("expert", specs, density="regular", out=tmp_path / "b", progress=False)
    assert a == b
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "a" / "episodes.parquet"),
                                  pd.read_parquet(tmp_path / "b" / "episodes.parquet"))
