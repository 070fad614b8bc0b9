"""Recovery views, the anti-aliased camera and command-balanced sampling; real SUMO and real stores."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pandas as pd
import pytest

from cameras import camera
from experts import RuleBasedExpert
from urbandrive.algorithms.curves import CurvesConfig
from urbandrive.benchmark.evaluate import benchmark_options
from urbandrive.benchmark.protocol import episodes, town_routes
from urbandrive.cli import main
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import frame_table
from urbandrive.data.store import recovery_views
from urbandrive.env.camera import MARKING
from urbandrive.env.route import FOLLOW, LEFT
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.checkpoint import load_policy
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.config import PolicyConfig, TrainConfig
from urbandrive.policy.train import balanced_order, camera_config, command_shares, train
from urbandrive.rollouts.config import RecoveryConfig
from urbandrive.rollouts.drivers import ExpertDriver, ExpertFactory
from urbandrive.rollouts.episode import run_episode
from urbandrive.rollouts.record import MOVING, record_episode, unseen_foe
from urbandrive.sim.town import load_town


def _route():
    return town_routes(load_town("town01"))[0]


def test_a_recovery_view_is_the_frame_and_the_label_of_its_displaced_pose(make_env):
    """The view of a pose displaced from the start equals the first frame of an episode started at that
    pose (empty roads, clear weather: nothing else differs), and its label the expert's action there."""
    expert = RuleBasedExpert()
    for lateral, yaw in ((0.6, 0.12), (-0.4, -0.08)):
        env = make_env(density="empty")
        env.reset(seed=4, options={"route": _route()})
        image, view = env.displaced(lateral, yaw, np.random.default_rng(0))
        label = expert.act(view)
        moved = make_env(density="empty")
        obs, _ = moved.reset(seed=4, options={"route": _route(), "start_offset": (lateral, yaw, 0.0)})
        there = moved.world_view()
        assert np.array_equal(image, obs["image"])
        np.testing.assert_allclose(view.ego_position, there.ego_position, atol=1e-9)
        assert view.route_s == pytest.approx(there.route_s, abs=1e-6)
        assert view.lateral_offset == pytest.approx(there.lateral_offset, abs=1e-6)
        np.testing.assert_allclose(label, expert.act(there), atol=1e-6)
        assert abs(label[0]) > 0.05 and np.sign(label[0]) == np.sign(lateral)  # steers back (> 0: right)


def test_a_view_moved_ahead_is_the_frame_and_the_label_of_a_start_that_much_further(make_env):
    """Moved 3 m forward (and 0.4 m left) on the straight start of a route, the view equals the first frame of
    the same route started 3 m further on, at that offset, and its label the expert's action there."""
    expert = RuleBasedExpert()
    route = _route()
    env = make_env(density="empty")
    env.reset(seed=4, options={"route": route})
    image, view = env.displaced(0.4, 0.0, np.random.default_rng(0), ahead=3.0)
    assert view.route_s == pytest.approx(route.start_s + 3.0, abs=1e-3)
    further = make_env(density="empty")
    obs, _ = further.reset(seed=4, options={"route": dataclasses.replace(route, start_s=route.start_s + 3.0),
                                            "start_offset": (0.4, 0.0, 0.0)})
    there = further.world_view()
    np.testing.assert_allclose(view.ego_position, there.ego_position, atol=1e-6)
    assert np.array_equal(image, obs["image"])
    np.testing.assert_allclose(expert.act(view), expert.act(there), atol=1e-6)


def test_poses_off_the_road_or_on_someone_are_not_used(make_env):
    env = make_env(density="dense")
    env.reset(seed=2)
    for _ in range(30):
        env.step([0.0, 0.0, 1.0])
    rng = np.random.default_rng(0)
    h = env.car.heading
    assert env.pose_free(env.car.position, h)
    assert env.displaced(6.0, 0.0, rng) is None  # beyond the kerb
    assert env.displaced(0.0, np.pi / 2, rng) is None  # across the road: the corners on the sidewalks
    veh = env.world_view().vehicles
    assert len(veh), "dense traffic has vehicles near the ego"
    for x, y, heading, *_ in veh[:5]:
        assert not env.pose_free(np.array([x, y]), heading)  # on a vehicle
    peds = env.world_view().pedestrians
    for x, y, *_ in peds[:5]:
        assert not env.pose_free(np.array([x, y]), h)


def _straight_frames(images, frames, route):
    """Frames on a straight road with no junction from 5 m behind to 20 m ahead of the ego."""
    keep = []
    for i, s in enumerate(frames["route_s"]):
        near = any(j.s_enter - 25 < s < j.s_exit + 8 for j in route.junctions)
        if not near and frames["command"].iloc[i] == FOLLOW and abs(frames["heading"].iloc[i]
                                                                        - route.heading_at(s)) < 0.05:
            keep.append(i)
    return images[keep]


def test_the_centre_line_shows_in_every_straight_road_frame(make_env):
    route = _route()
    env = make_env(density="empty")
    rec = record_episode(env, ExpertFactory()(), seed=1, options={"route": route})
    straight = _straight_frames(rec.images, rec.frames, route)
    assert len(straight) > 50
    colours = env.weather.colours
    from urbandrive.env.weather import PALETTE_KEYS

    road, line = (colours[PALETTE_KEYS.index(k)].astype(float) for k in ("road", "marking"))
    assert MARKING == PALETTE_KEYS.index("marking")
    rows = slice(8, env.camera.ego_px.astype(int)[1] - 4)  # from the ego to ~20 m ahead
    img = straight[:, rows].astype(float)
    nearer_line = np.linalg.norm(img - line, axis=-1) < np.linalg.norm(img - road, axis=-1)
    assert nearer_line.any(axis=2).all(), "a row ahead of the ego without the centre line"


def test_lateral_offsets_a_quarter_metre_apart_give_different_images(make_env):
    env = make_env(density="empty")
    env.reset(seed=4, options={"route": _route()})
    rng = np.random.default_rng(0)
    images = [env.displaced(d, 0.0, rng)[0] for d in np.arange(-0.5, 0.51, 0.25)]
    for a, b in zip(images, images[1:]):
        assert not np.array_equal(a, b)


@pytest.mark.slow
def test_recording_with_recovery_views_keeps_the_driven_frames_and_labels_each_view(make_env, tmp_path):
    env = make_env(density="regular", min_route=100.0, max_route=160.0)
    plain = record_episode(env, ExpertFactory()(), seed=7, every=3)
    rec = record_episode(env, ExpertFactory()(), seed=7, every=3,
                         recovery=RecoveryConfig(views=2, lateral=1.0, ahead=3.0))
    views = recovery_views(rec.frames)
    assert views.sum() > len(plain.frames)  # nearly two per driven frame
    assert np.array_equal(rec.images[~views], plain.images)  # the driven frames are as without views
    driven = rec.frames[~views].reset_index(drop=True)
    assert driven[["expert_steer", "speed", "step"]].equals(plain.frames[["expert_steer", "speed", "step"]])
    assert (driven["step"] % 3 == 0).all()
    shifted = rec.frames[views]
    assert shifted["view_lateral"].abs().max() <= 1.0 and shifted["view_yaw"].abs().max() <= 0.25
    assert shifted["view_ahead"].between(-3.0, 3.0).all() and shifted["view_ahead"].std() > 1.0
    assert (driven["view_ahead"] == 0).all()
    # a view left of the line (or turned left) is labelled with steer to the right (> 0)
    assert np.corrcoef(shifted["view_lateral"] + 2 * shifted["view_yaw"], shifted["expert_steer"])[0, 1] > 0.5
    # every view comes after the driven frame it was made from and carries its step
    step_of = rec.frames["step"].to_numpy()
    driven_at, view_at = np.flatnonzero(~views), np.flatnonzero(views)
    source = driven_at[np.searchsorted(driven_at, view_at) - 1]
    assert (source < view_at).all() and (step_of[source] == step_of[view_at]).all()


def test_views_at_drawn_speeds_carry_that_speed_and_the_experts_label_at_it(make_env):
    """With ``speed`` the views' speed inputs are drawn from [0, speed] (recorded as ``view_dspeed``) and
    labelled at that speed: the faster a view, the less throttle; the driven frames stay as they were."""
    env = make_env(density="empty", min_route=100.0, max_route=160.0)
    plain = record_episode(env, ExpertFactory()(), seed=7, every=3)
    rec = record_episode(env, ExpertFactory()(), seed=7, every=3, recovery=RecoveryConfig(views=2, speed=9.0))
    views = recovery_views(rec.frames)
    driven = rec.frames[~views].reset_index(drop=True)
    assert driven[["expert_throttle", "speed", "step"]].equals(plain.frames[["expert_throttle", "speed", "step"]])
    assert (driven["view_dspeed"] == 0).all()
    shifted = rec.frames[views]
    assert shifted["speed"].between(0.0, 9.0).all() and shifted["speed"].std() > 2.0
    ego_speed = driven.set_index("step")["speed"]
    np.testing.assert_allclose(shifted["view_dspeed"], shifted["speed"] - ego_speed[shifted["step"]].to_numpy(),
                               atol=1e-6)
    # an empty road: where the car drives on (faster than 4 m/s), a view slowed to a crawl is labelled
    # with setting off; the expert throttles less the faster a view, and not at all above its cruise speed
    moving = shifted["speed"] - shifted["view_dspeed"] > 4.0
    assert shifted.loc[moving & (shifted["speed"] < 1.0), "expert_throttle"].min() > 0.3
    assert np.corrcoef(shifted["speed"], shifted["expert_throttle"])[0, 1] < -0.5
    assert (shifted.loc[shifted["speed"] > 8.0, "expert_throttle"] == 0).all()


def test_a_collection_over_two_densities_drives_each_in_every_weather(tmp_path):
    """``density = "empty,dense"``: with two weathers, episodes 0-1 drive on empty roads and 2-3 in dense
    traffic (each in both weathers); the frames say which, and the dense ones see other road users."""
    config = CollectConfig(density="empty,dense", weathers=("clear_noon", "wet_noon"), frames=120, seed=1,
                           min_route=100.0, max_route=140.0, every=5)
    summary = collect(config, ExpertFactory(), tmp_path / "d", workers=1, progress=False)
    assert summary["frames"] >= 120
    table = frame_table([tmp_path / "d"])
    per = table.groupby("episode")[["density", "weather"]].first()
    expected = [config.episode_density(int(ep)) for ep in per.index]
    assert per["density"].tolist() == expected and set(expected) == {"empty", "dense"}
    assert [config.episode_density(i) for i in range(6)] == ["empty", "empty", "dense", "dense", "empty", "empty"]
    with pytest.raises(UrbanDriveError, match="unknown density 'rush'"):
        collect(dataclasses.replace(config, density="dense,rush"), ExpertFactory(), tmp_path / "e", workers=1,
                progress=False)


def test_the_camera_frame_ends_where_its_view_ends(make_env):
    """``in_frame`` holds for points just inside the square the camera shows (view_ahead ahead,
    view_behind behind, half their sum to each side) and not for points just outside it, in the car's
    own frame."""
    env = make_env(density="empty")
    env.reset(seed=4, options={"route": _route()})
    view = env.world_view()
    front, back = env.config.view_ahead, env.config.view_behind
    side = (front + back) / 2
    ahead = np.array([front - 0.1, front + 0.1, 0.1 - back, -back - 0.1, 10.0, 10.0, 10.0, 10.0])  # [m]
    left = np.array([0.0, 0.0, 0.0, 0.0, side - 0.1, side + 0.1, 0.1 - side, -side - 0.1])  # [m]
    c, s = np.cos(view.ego_heading), np.sin(view.ego_heading)
    xy = view.ego_position + np.stack([ahead * c - left * s, ahead * s + left * c], axis=1)
    assert env.in_frame(xy, view).tolist() == [True, False, True, False, True, False, True, False]


def test_unseen_foe_marks_the_waits_for_a_foe_the_frame_does_not_show(make_env):
    """On the second Train route in dense traffic the expert waits at a red light, then at the green
    before its left turn for SUMO's foe, first with no moving vehicle in the frame, then with one: only
    the waits at the green without one are marked, and recording stores the same marks."""
    spec = episodes(["train"])[1]
    expert, marks, waits = RuleBasedExpert(), [], []

    def look(obs, view, d, info):
        mark = unseen_foe(env, view, d.expert, expert)
        marks.append(mark)
        if view.must_yield and d.expert[2] > d.expert[1]:
            moving = env.in_frame(view.vehicles[view.vehicles[:, 3] > MOVING, :2], view).any()
            waits.append((view.signal.state, int(obs["command"]), bool(moving), mark))
        else:
            assert not mark

    env = make_env(town=spec.town, density="dense", weather=spec.weather, timeout_cap=31.0)
    run_episode(env, ExpertDriver(), seed=spec.seed, options=benchmark_options(spec), on_step=look)
    assert {command for _, command, _, _ in waits} == {LEFT}
    red = [mark for state, _, _, mark in waits if state == "r"]
    seen = [mark for state, _, moving, mark in waits if state == "g" and moving]
    unseen = [mark for state, _, moving, mark in waits if state == "g" and not moving]
    assert red and seen and not any(red + seen)  # the red light and a moving car explain these waits
    assert sum(unseen) > 50
    env = make_env(town=spec.town, density="dense", weather=spec.weather, timeout_cap=31.0)
    frames = record_episode(env, ExpertDriver(), seed=spec.seed, options=benchmark_options(spec)).frames
    assert frames["unseen_foe"].tolist() == marks and 50 < sum(marks) < len(marks) / 2


def test_training_can_leave_out_or_weight_down_the_unseen_foe_waits(store, tmp_path):
    root, _ = store
    table = frame_table([root])
    table["unseen_foe"] = np.arange(len(table)) % 5 == 0  # real frames, marked as if each waited for one
    policy = PolicyConfig(backbone="resnet", width=8, blocks=(1, 1, 1, 1))
    env = camera_config([root])
    for weight, frames in ((0.0, len(table) - table["unseen_foe"].sum()), (0.5, len(table))):
        out = tmp_path / f"w{weight}"
        train(table, out, config=TrainConfig(steps=1, batch_size=8, unseen_foe_weight=weight, device="cpu"),
              policy=policy, env=env, progress=False)
        assert json.loads((out / "train.json").read_text())["train"]["frames"] == frames
    table["unseen_foe"] = False  # what a store collected before the column reads as: the key would do nothing
    with pytest.warns(UserWarning, match="unseen_foe_weight 0.0 changes nothing here.*collect it again"):
        train(table, tmp_path / "unmarked", config=TrainConfig(steps=1, batch_size=8, unseen_foe_weight=0.0,
                                                                 device="cpu"), policy=policy, env=env, progress=False)
    with pytest.raises(UrbanDriveError, match="unseen_foe_weight -1"):
        TrainConfig(unseen_foe_weight=-1)


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    out = tmp_path_factory.mktemp("recovery") / "d"
    config = CollectConfig(density="empty", frames=240, seed=1, min_route=100.0, max_route=140.0, every=3,
                           recovery_views=1)
    return out, collect(config, ExpertFactory(), out, workers=1, progress=False)


def test_collect_counts_driven_frames_and_training_can_leave_the_views_out(store):
    root, summary = store
    table = frame_table([root])
    views = recovery_views(table)
    assert (~views).sum() >= 240 and summary["recovery_views"] == views.sum() > 120
    assert table["episode"].nunique() >= 3  # so that some are held out (the steer slope of the curves)
    assert summary["frames"] == len(table)


def test_steer_slope_script_probes_a_runs_averaged_and_raw_weights_on_its_held_out_views(store, tmp_path):
    from test_scripts import script

    from urbandrive.policy.train import split_episodes

    root, _ = store
    table = frame_table([root])
    config = TrainConfig(steps=3, batch_size=16, ema=0.999, device="cpu")
    train(table, tmp_path / "run", config=config, env=camera_config([root]), progress=False)
    rows = script("steer_slope").slopes([root], [tmp_path / "run" / "policy.pt", tmp_path / "run" / "raw.pt"], config)
    held_out = split_episodes(table, config.val_share, config.split_seed) & recovery_views(table)
    assert [r["views"] for r in rows] == [held_out.sum()] * 2 and held_out.sum() > 0
    assert all(np.isfinite(r["steer_l1"]) for r in rows) and rows[0]["steer_l1"] != rows[1]["steer_l1"]


def test_curves_train_to_checkpoints_drive_them_and_probe_the_views(store, tmp_path):
    """``urbandrive curves`` end to end at toy size: two checkpoints, each driven and probed; the
    checkpoints carry the backbone's size and the camera, which the benchmark's env reads back."""
    root, _ = store
    out = tmp_path / "curves"
    args = ["curves", "--data", str(root), "--out", str(out), "--backbone", "resnet", "--width", "8",
            "--blocks", "1,1,1,1", "--steps", "4", "--checkpoint-every", "2", "--batch-size", "16",
            "--densities", "empty", "--routes", "1", "--timeout-cap", "4", "--envs", "1", "--no-progress", "--json"]
    assert main(args) == 0
    curves = pd.read_csv(out / "curves.csv")
    assert curves["step"].tolist() == [2, 4] and (curves["episodes"] == 1).all()
    assert np.isfinite(curves["steer_slope"]).all() and (curves["views"] > 0).all()
    assert (out / "curves.png").stat().st_size > 0
    ckpt = out / "run" / "checkpoints" / "step_0000004.pt"
    model, payload = load_policy(ckpt)
    assert (model.config.width, model.config.blocks) == (8, (1, 1, 1, 1))
    assert PolicyFactory(((str(ckpt),),)).camera() == camera()  # its store's: the env's camera
    episodes = out / "evals" / "step_0000004-empty-validation" / "episodes.parquet"
    driven = pd.read_parquet(episodes)  # checkpoints are measured on the validation routes, not the test ones
    assert driven["duration"].max() <= 4.0 + 1e-6 and set(driven["route_set"]) == {"validation"}
    # run again: the finished training and evaluations are reused, not driven again
    written = episodes.stat().st_mtime_ns
    assert main(args) == 0
    assert episodes.stat().st_mtime_ns == written and pd.read_csv(out / "curves.csv").equals(curves)
    # another drive-time brake gain drives the checkpoints again, into folders of their own
    assert main(args + ["--brake-gain", "1"]) == 0
    assert episodes.stat().st_mtime_ns == written
    summary = json.loads((out / "evals" / "step_0000004-empty-brake1-validation" / "summary.json").read_text())
    assert summary["driver"] == f"policy:{ckpt} (brake x1)"
    assert main(args + ["--brake-gain", "0"]) == 2
    with pytest.raises(UrbanDriveError, match="brake_gain -1: a factor > 0"):
        CurvesConfig(brake_gain=-1)
    with pytest.raises(UrbanDriveError, match="unknown route set 'test'"):
        CurvesConfig(route_set="test")
    with pytest.raises(UrbanDriveError, match="timeout_cap nan"):
        CurvesConfig(timeout_cap=float("nan"))
    with pytest.raises(UrbanDriveError, match="envs 0"):
        CurvesConfig(envs=0)


def test_balanced_epochs_give_each_command_its_share():
    rng = np.random.default_rng(0)
    command = rng.choice(4, size=20_000, p=[0.8, 0.06, 0.1, 0.04])
    frames = np.arange(len(command))
    for balance in (1.0, 0.5):
        want = command_shares(command, balance)
        got = np.bincount(command[balanced_order(frames, command, balance, seed=3)], minlength=4) / len(frames)
        np.testing.assert_allclose(got, want, atol=0.02)
    assert command_shares(command, 1.0) == pytest.approx([0.25] * 4)
    assert command_shares(command, 0.0) == pytest.approx(np.bincount(command) / len(command))
    only_two = np.array([0, 0, 0, 2])
    assert command_shares(only_two, 1.0) == pytest.approx([0.5, 0, 0.5, 0])  # no frames, no share
