"""A study end to end at smoke scale: killed mid-way, resumed without redoing stages, reported."""

from __future__ import annotations

import contextlib
import io
import json
import os
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

from urbandrive.algorithms.preset import load_preset
from urbandrive.cli import main
from urbandrive.data.frames import frame_table
from urbandrive.data.store import EpisodeStore
from urbandrive.policy.config import TrainConfig
from urbandrive.policy.train import split_episodes

MARKER_WAIT = 240  # [s] the smoke study's D0, its policy and first on-policy rollouts: 36 s on 2 idle cores


@pytest.fixture(scope="module")
def smoke(tmp_path_factory) -> dict:
    """The smoke study killed with kill -9 after its first stages, then resumed by the CLI."""
    tmp = tmp_path_factory.mktemp("study")
    out, report = tmp / "smoke", tmp / "report"
    args = ["study", "--preset", "smoke", "--out", str(out), "--report-dir", str(report), "--no-progress"]
    proc = subprocess.Popen([sys.executable, "-m", "urbandrive.cli", *args], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    marker = out / "rollouts" / "cilrs+-s0-onpolicy" / "done.json"
    deadline = time.monotonic() + MARKER_WAIT
    while not marker.exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.5)
    os.killpg(proc.pid, signal.SIGKILL)  # the study and its workers, somewhere after its first stages
    proc.wait()
    if not marker.exists():
        pytest.fail(f"the smoke study wrote no {marker} within {MARKER_WAIT} s (exit {proc.returncode})")
    killed = {"finished": {p: p.stat().st_mtime_ns for p in out.rglob("done.json")}}
    calls = []
    for extra in ([], ["--resume", "--set", "iterations=3"], ["--resume"]):
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            calls.append((main([*args, *extra]), err.getvalue()))
    return {"out": out, "report": report, **killed, "calls": calls}


@pytest.mark.slow
def test_smoke_study_killed_resumed_and_reported(smoke):
    out, report = smoke["out"], smoke["report"]
    (rc, err), (rc_changed, err_changed), (rc_resumed, err_resumed) = smoke["calls"]
    assert rc == 2 and "pass --resume" in err  # an existing study needs --resume
    assert rc_changed == 2 and "iterations differ" in err_changed
    assert rc_resumed == 0, err_resumed  # the message says why a resume was refused
    assert all(p.stat().st_mtime_ns == t for p, t in smoke["finished"].items())  # nothing finished was redone
    log = (out / "study.log").read_text()
    assert log.count("start D0") == 1 and log.count("start iteration 0 policy") == 1
    d0 = EpisodeStore.open(out / "data" / "expert+")
    assert d0.meta["collect"]["every"] == 2 and len(d0.index()) >= 600  # every other step of the driving

    t2 = pd.read_csv(report / "table2_success_by_iteration.csv")
    rows = set(zip(t2["variant"], t2["iteration"]))
    assert {("cilrs+", 0), ("dagger+", 0), ("dagger+", 1), ("dagger+", 2), ("da-rb+", 0), ("da-rb+", 1)} <= rows
    assert set(t2["condition"]) == {"train", "ntw"}
    t3 = pd.read_csv(report / "table3_final.csv")
    assert set(t3["variant"]) == {"expert", "cilrs+", "dagger+", "da-rb+", "da-rb+(e)"}
    assert (t3.groupby("variant")["n"].sum() == 2).all()  # 1 route x 2 conditions each
    text = (report / "report.md").read_text()
    assert "Table 2" in text and "Table 3" in text and "DA-RB+(E) reach" in text and "one step in 2 stored" in text
    assert "towns: TRAIN town01, NTW town02." in text
    camera = load_preset("smoke").data  # the camera its D0 was drawn with
    assert (f"{camera.image_size} px images of the road {camera.view_ahead:g} m ahead of the car to "
            f"{camera.view_behind:g} m behind it") in text
    assert "the network's brake x 3 (at most 1" in text  # the drive-time rules in the header (issue 52)
    assert "Weathers: TRAIN clear_noon, wet_noon, hard_rain_noon, clear_sunset; NTW cloudy_noon" in text
    assert json.loads((out / "study.json").read_text())["condition_weathers"]["ntw"][-1] == "soft_rain_sunset"
    board = pd.read_csv(report / "leaderboard_final.csv")  # the CARLA Leaderboard's figures
    assert set(board["variant"]) == set(t3["variant"]) and (board["driving_score"] <= board["route_completion"]).all()
    assert "Needs 3 iterations" in text  # the smoke study has 2: no decline verdict
    infractions = pd.read_csv(report / "infractions_final.csv")  # every counter, sidewalk incursions included
    assert {"sidewalk", "sidewalk_per_km", "red_light", "collision_other"} <= set(infractions.columns)
    assert set(infractions["variant"]) == set(t3["variant"]) and "Infractions of the final policies" in text
    weather = pd.read_csv(report / "weather_final.csv")  # the final policies weather by weather
    assert set(weather["split"]) == {"train", "new"} and "weather by weather" in text
    assert weather.groupby("variant")["successes"].sum().equals(t3.groupby("variant")["successes"].sum())
    for png in ("fig2_success_vs_iteration.png", "fig3_failures.png", "kept_share.png", "map_town01.png"):
        assert (report / png).stat().st_size > 1000
    results = pd.read_parquet(report / "results.parquet")
    assert len(results) == 2 * (1 + 1 + 3 + results[results["variant"] == "da-rb+"]["iteration"].nunique() + 1)
    driven = len(results.drop_duplicates(["policy", "condition", "route", "repetition"]))
    assert driven < len(results)  # iteration 0 is a row of every variant, driven once
    assert f"study finished: {driven} benchmark episodes ({len(results)} result rows)" in log


def test_study_list_shows_presets_and_variants(capsys):
    assert main(["study", "--list"]) == 0
    text = capsys.readouterr().out
    assert all(name in text for name in ("quick", "smoke", "paper", "da-rb", "smile", "ae_b"))


@pytest.mark.slow
def test_every_other_variant_kind_runs_an_iteration(tmp_path):
    variants = "dart+,smile+,hg-dagger+,safe-dagger+,da-cs+/unc,da-rb+/rank,da-rb+/it"
    out = tmp_path / "kinds"
    assert main(["study", "--preset", "smoke", "--set", f"variants={variants}", "--set", "iterations=1",
                 "--set", "conditions=train", "--set", "onpolicy_cap=5", "--set", "final_routes=2",
                 "--out", str(out),
                 "--report-dir", str(tmp_path / "r"), "--no-progress"]) == 0
    its = pd.read_parquet(out / "iterations.parquet").set_index(["variant", "iteration"])
    assert its.loc[("dart+", 1), "frames"] > 0  # noisy expert data with the fitted covariance
    assert {"dart+", "smile+", "da-cs+/unc", "da-rb+/rank", "da-rb+/it"} <= set(its.index.get_level_values(0))
    assert its.loc[("smile+", 1), "expert_weight"] == 0.7  # (1 - a) with a = 0.3 after one learner
    assert 0 < its.loc[("da-cs+/unc", 1), "kept_share"] < 0.5
    assert its.loc[("da-rb+/rank", 1), "train_frames"] <= its.loc[("da-rb+/rank", 0), "train_frames"] + 1
    hg = its.loc[("hg-dagger+", 1)]  # only the expert's takeover frames are aggregated
    assert 0 < hg["expert_share"] <= 1 and hg["kept_share"] == hg["expert_share"]
    assert hg["train_frames"] == its.loc[("hg-dagger+", 0), "train_frames"] + hg["kept"]
    driven = frame_table([out / "rollouts" / "cilrs+-s0-hg"]).groupby("episode")  # its collection, on disk
    assert hg["collection_episodes"] == driven.ngroups >= 1
    assert hg["collection_crashes"] == driven["failure"].first().fillna("").str.startswith("collision").sum()
    safe = its.loc[("safe-dagger+", 1)]  # the frames its safety head handed to the expert
    head = json.loads((out / "variants" / "safe-dagger+" / "s0" / "iter1" / "safety" / "done.json").read_text())
    d0 = frame_table([out / "data" / "expert+"])  # the head is fitted on D0's held-out episodes
    assert head["frames"] == split_episodes(d0, TrainConfig.val_share, load_preset("smoke").seed).sum() > 0
    assert 0 < head["departs_share"] < 1 and head["balanced_accuracy"] > 0.5  # both classes, above chance
    assert safe["kept_share"] == safe["expert_share"] and safe["collection_episodes"] >= 1
    assert its.loc[("da-cs+/unc", 1), "expert_share"] == 0  # the learner drove every on-policy frame
    onpolicy = frame_table([out / "rollouts" / "cilrs+-s0-onpolicy"]).groupby("episode")
    assert onpolicy.size().max() <= 51  # onpolicy_cap=5 s at 10 Hz, not the smoke preset's 15 s
    assert (onpolicy["failure"].last().isin(["timeout", "collision_vehicle", "collision_pedestrian",
                                              "collision_other"])).all()
    rollouts = {p.name for p in (out / "rollouts").iterdir()}
    assert {"cilrs+-s0-onpolicy", "cilrs+-s0-expert-states", "cilrs+-s0-hg", "safe-dagger+-s0-i1-safe",
            "dart+-s0-i1-dart", "smile+-s0-i1-mixture"} <= rollouts
    results = pd.read_parquet(out / "results.parquet")
    assert set(results["variant"]) == {"expert", *variants.split(",")}
    # final policies and the expert drive final_routes; the shared iteration 0, final for none of these
    # variants, drives routes
    per_policy = results.groupby(["variant", "iteration"])["route"].nunique()
    assert (per_policy.drop(index=0, level="iteration") == 2).all() and (per_policy.xs(0, level="iteration") == 1).all()
    text = (tmp_path / "r" / "report.md").read_text()
    assert "Table 5" in text  # four criteria were run
    assert "collection_crashes" in text and "expert_share" in text


@pytest.mark.slow
def test_a_variant_with_more_training_seeds_trains_and_benchmarks_each(tmp_path):
    out = tmp_path / "seeds"
    assert main(["study", "--preset", "smoke", "--set", "variants=cilrs+,dagger+", "--set", "iterations=1",
                 "--set", "conditions=train", "--set", "variant_seeds=dagger+:2", "--out", str(out),
                 "--report-dir", str(tmp_path / "r"), "--no-progress"]) == 0
    results = pd.read_parquet(out / "results.parquet")
    seeds = results.groupby("variant")["seed"].unique().map(sorted)
    assert seeds["dagger+"] == [0, 1] and seeds["cilrs+"] == [0]  # cilrs+ keeps the preset's one seed
    assert (out / "policies" / "cilrs+-s1").is_dir()  # dagger+'s seed 1 starts from its own iteration 0
    assert (out / "variants" / "dagger+" / "s1" / "iter1" / "policy").is_dir()
    assert "Seed variance (Table 4)" in (tmp_path / "r" / "report.md").read_text()


@pytest.mark.slow
def test_the_smoke_study_on_a_local_ray_cluster_gives_the_local_numbers(smoke, tmp_path):
    pytest.importorskip("ray", reason="the cluster extra is not installed")
    out = tmp_path / "ray"
    assert main(["study", "--preset", "smoke", "--set", "variants=dagger+", "--set", "iterations=1", "--backend",
                 "ray", "--out", str(out), "--report-dir", str(tmp_path / "r"), "--no-progress"]) == 0
    # the same stages as the local study: D0, its policy, the on-policy rollouts, iteration 1, benchmarks
    local, ray = EpisodeStore.open(smoke["out"] / "data" / "expert+"), EpisodeStore.open(out / "data" / "expert+")
    assert local.index().drop(columns="dataset").equals(ray.index().drop(columns="dataset"))
    rollouts = "rollouts/cilrs+-s0-onpolicy"  # driven by the iteration-0 policy, shipped to the actors
    assert frame_table([smoke["out"] / rollouts]).drop(columns="root").equals(
        frame_table([out / rollouts]).drop(columns="root"))
    for key in ("expert", "cilrs+-s0", "dagger+-s0-i1"):
        pd.testing.assert_frame_equal(pd.read_parquet(smoke["out"] / "evals" / key / "episodes.parquet"),
                                      pd.read_parquet(out / "evals" / key / "episodes.parquet"))
    t2 = pd.read_csv(tmp_path / "r" / "table2_success_by_iteration.csv")
    ref = pd.read_csv(smoke["report"] / "table2_success_by_iteration.csv")
    ref = ref[ref["variant"].isin(t2["variant"]) & (ref["iteration"] <= 1)]
    pd.testing.assert_frame_equal(t2.reset_index(drop=True), ref.reset_index(drop=True))
