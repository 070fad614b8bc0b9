"""The conditional ResNet policy: model, loss, training, resume, uncertainty, ensembles, driving."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from cameras import OLD, camera
from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import episodes
from urbandrive.cli import main
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import FrameDataset, frame_table
from urbandrive.data.store import EpisodeStore
from urbandrive.env.config import EnvConfig
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.augment import Augment
from urbandrive.policy.checkpoint import (
    CAMERA_DEFAULTS,
    agreed_camera,
    load_policy,
    read_checkpoint,
    save_policy,
)
from urbandrive.policy.config import BRAKE_GAIN, Gate
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.ensemble import Ensemble
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.rules import drive_rules
from urbandrive.policy.train import (
    STANDSTILL,
    TrainConfig,
    camera_config,
    epoch_frames,
    frame_weights,
    loss_fn,
    train,
)
from urbandrive.rollouts.drivers import ExpertFactory

ENV = OLD  # a camera without the keys added since (CAMERA_DEFAULTS fill them)


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    out = tmp_path_factory.mktemp("policy") / "expert"
    collect(CollectConfig(town="town01", density="empty", frames=300, seed=1, min_route=80.0, max_route=150.0),
            ExpertFactory(), out, workers=1, progress=False)
    return out


def _batch(n=6, size=64, seed=0):
    g = torch.Generator().manual_seed(seed)
    return (torch.randint(0, 256, (n, size, size, 3), dtype=torch.uint8, generator=g),
            torch.rand(n, generator=g) * 10, torch.arange(n) % 4)


def test_outputs_and_branch_selection():
    model = CILRS(PolicyConfig()).eval()
    image, speed, command = _batch()
    with torch.no_grad():
        out = model(image, speed, command)
        branches = model.heads(model.encode(image, speed)[0])
    assert out["controls"].shape == (6, 3) and branches.shape == (6, 4, 3) and out["speed"].shape == (6,)
    # each frame gets its own command's branch, run on that command's frames alone
    assert torch.allclose(out["controls"], branches[torch.arange(6), command], atol=1e-6)


def test_a_withheld_speed_changes_nothing_and_the_choice_is_saved(store, tmp_path):
    image, speed, command = _batch()
    for speed_input in (True, False):
        torch.manual_seed(0)
        model = CILRS(PolicyConfig(speed_input=speed_input)).eval()
        same = torch.equal(model(image, speed, command)["controls"], model(image, speed + 7.0, command)["controls"])
        assert same is not speed_input  # with the input, the speed changes the controls; without, it cannot
    run = tmp_path / "blind"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "2", "--batch-size", "16",
                 "--no-speed-input", "--no-progress"]) == 0
    assert load_policy(run)[0].config.speed_input is False


def test_a_flattened_feature_map_is_saved_and_old_checkpoints_load_as_averaged(store, tmp_path):
    run = tmp_path / "flat"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "2", "--batch-size", "16",
                 "--pool", "flatten", "--no-progress"]) == 0
    model, _ = load_policy(run)
    assert model.config.pool == "flatten"
    assert model.join[0].in_features == 8 * 16 * 2 * 2 + 128  # 8 x width 16 channels, 2 x 2 at 64 px
    image, speed, command = _batch()
    with torch.no_grad():
        before = model(image, speed, command)["controls"]
    # a checkpoint written before the option existed has no 'pool' key: it was averaged
    old = CILRS(PolicyConfig())
    legacy = tmp_path / "legacy.pt"
    save_policy(legacy, old, env=ENV, train={})
    data = torch.load(legacy, weights_only=False)
    del data["policy"]["pool"]
    torch.save(data, legacy)
    assert load_policy(legacy)[0].config.pool == "avg"
    with torch.no_grad():  # the flattened run reloads to the same outputs
        assert torch.equal(load_policy(run)[0](image, speed, command)["controls"], before)
    with pytest.raises(UrbanDriveError, match="unknown pool 'max'"):
        PolicyConfig(pool="max")
    for size, side in ((16, 1), (88, 3)):  # the join's width matches what the backbone gives
        small = CILRS(PolicyConfig(image_size=size, pool="flatten")).eval()
        assert small.join[0].in_features == 8 * small.config.width * side * side + 128
        assert small.backbone.bn1.num_batches_tracked == 0  # building the model ran nothing through it
        with torch.no_grad():
            assert small(*_batch(2, size))["controls"].shape == (2, 3)
    with pytest.raises(UrbanDriveError, match="with flatten pooling; this run trains .* with avg pooling"):
        train(frame_table([store]), tmp_path / "next", config=TrainConfig(steps=1), env=ENV, init=run)


def test_the_loss_uses_only_the_commanded_branch():
    model = CILRS(PolicyConfig())
    image, speed, _ = _batch(4)
    command = torch.full((4,), 2)
    batch = {"target": torch.rand(4, 3), "speed": speed, "weight": torch.ones(4)}
    loss, _ = loss_fn(model(image, speed, command), batch, TrainConfig(), "cpu")
    loss.backward()
    grads = [sum(p.grad.abs().sum() for p in b.parameters() if p.grad is not None) for b in model.branches]
    assert grads[2] > 0 and all(g == 0 for i, g in enumerate(grads) if i != 2)


def test_the_brake_loss_l2_squares_only_the_brake_error():
    """With brake_loss "l2" the loss is CILRS's weighted sum with the brake's error squared; the per-frame
    control error it returns stays the L1 of all three."""
    out = {"controls": torch.tensor([[0.1, 0.5, 0.1], [0.0, 0.0, 0.2]]), "speed": torch.zeros(2)}
    batch = {"target": torch.tensor([[0.0, 0.3, 0.9], [0.0, 0.0, 0.0]]), "speed": torch.zeros(2),
             "weight": torch.ones(2)}
    cfg = TrainConfig(brake_loss="l2")
    loss, control = loss_fn(out, batch, cfg, "cpu")
    steer, throttle, brake = cfg.control_weights
    frames = [steer * 0.1 + throttle * 0.2 + brake * 0.8 ** 2, brake * 0.2 ** 2]
    assert float(loss) == pytest.approx(cfg.branch_weight * sum(frames) / 2)
    assert torch.allclose(control, torch.tensor([(0.1 + 0.2 + 0.8) / 3, 0.2 / 3]))
    l1, _ = loss_fn(out, batch, TrainConfig(), "cpu")
    assert float(l1) == pytest.approx(cfg.branch_weight * (steer * 0.1 + throttle * 0.2 + brake * 1.0) / 2)
    with pytest.raises(UrbanDriveError, match="brake_loss 'l3'"):
        TrainConfig(brake_loss="l3")


@pytest.mark.slow
def test_a_small_model_overfits_a_small_dataset(store, tmp_path):
    table = frame_table([store]).iloc[:48]
    cfg = TrainConfig(epochs=25, batch_size=16, lr=1e-3, val_share=0.0, early_stop=99, plateau_patience=99)
    result = train(table, tmp_path / "run", config=cfg, policy=PolicyConfig(dropout=0.0), env=ENV, progress=False)
    losses = pd.read_csv(tmp_path / "run" / "metrics.csv")["train_loss"].to_numpy()
    assert losses[-3:].mean() < 0.4 * losses[0], losses  # from ~0.3 to under 0.1 when tried
    assert result["epoch"] == 25 and (tmp_path / "run" / "tb").is_dir()


def test_save_load_identical_and_resume_equals_an_uninterrupted_run(store, tmp_path):
    table = frame_table([store])
    cfg = {"batch_size": 32, "early_stop": 99, "plateau_patience": 99, "val_share": 0.3, "ema": 0.9}
    train(table, tmp_path / "full", config=TrainConfig(epochs=2, **cfg), env=ENV, progress=False)
    train(table, tmp_path / "cut", config=TrainConfig(epochs=1, **cfg), env=ENV, progress=False)
    # a 2-epoch run killed after its first epoch: the same last.pt, its train.json saying 2 epochs (a resume
    # with other settings than the run began with is refused, issue 59)
    settings = json.loads((tmp_path / "cut" / "train.json").read_text())
    settings["train"]["epochs"] = 2
    (tmp_path / "cut" / "train.json").write_text(json.dumps(settings))
    train(table, tmp_path / "cut", config=TrainConfig(epochs=2, **cfg), env=ENV, progress=False, resume=True)
    a = torch.load(tmp_path / "full" / "last.pt", weights_only=False)["model"]
    b = torch.load(tmp_path / "cut" / "last.pt", weights_only=False)["model"]
    assert all(torch.allclose(a[k].float(), b[k].float(), atol=1e-6) for k in a)
    a, b = (read_checkpoint(tmp_path / run)["state_dict"] for run in ("full", "cut"))  # the averaged weights too
    assert all(torch.allclose(a[k].float(), b[k].float(), atol=1e-6) for k in a)
    model, payload = load_policy(tmp_path / "full")
    assert payload["env"] == ENV and payload["policy"]["image_size"] == ENV["image_size"]
    save_policy(tmp_path / "again.pt", model, env=ENV, train={})
    again, _ = load_policy(tmp_path / "again.pt")
    image, speed, command = _batch()
    with torch.no_grad():
        assert torch.equal(model(image, speed, command)["controls"], again(image, speed, command)["controls"])
    with pytest.raises(UrbanDriveError, match="holds a training run"):
        train(table, tmp_path / "full", config=TrainConfig(epochs=3, **cfg), env=ENV, progress=False)


def test_averaged_weights_are_the_ramped_moving_average_and_leave_the_training_unchanged(store, tmp_path):
    table = frame_table([store])
    cfg = {"batch_size": 16, "keep": "last", "val_share": 0.3}

    def weights(run: str, name: str = "policy.pt") -> dict:
        return read_checkpoint(tmp_path / run / name)["state_dict"]

    for steps in (1, 2):
        train(table, tmp_path / f"plain{steps}", config=TrainConfig(steps=steps, **cfg), env=ENV, progress=False)
    train(table, tmp_path / "ema", config=TrainConfig(steps=2, ema=0.999, **cfg), env=ENV, progress=False)
    w1, w2, raw, ema = weights("plain1"), weights("plain2"), weights("ema", "raw.pt"), weights("ema")
    assert all(torch.equal(raw[k], w2[k]) for k in w2)  # the averaging does not touch the training
    d = 2 / 11  # the second update's decay, min(0.999, (1 + 1) / (10 + 1))
    floats = [k for k in w2 if w2[k].is_floating_point()]
    assert all(torch.allclose(ema[k], d * w1[k] + (1 - d) * w2[k], atol=1e-6) for k in floats)
    assert max(float((w2[k] - w1[k]).abs().max()) for k in floats) > 1e-4  # the two steps differ
    model, _ = load_policy(tmp_path / "ema")  # the averaged policy drives as any other
    with torch.no_grad():
        assert torch.isfinite(model(*_batch())["controls"]).all()
    with pytest.raises(UrbanDriveError, match=r"train.ema differs: 0.0 then, 0.999 now"):  # issue 59
        train(table, tmp_path / "plain2", config=TrainConfig(steps=3, ema=0.999, **cfg), env=ENV, progress=False,
              resume=True)
    with pytest.raises(UrbanDriveError, match="ema 1.0"):
        TrainConfig(ema=1.0)


def test_mc_dropout_variance_is_zero_without_dropout_and_positive_with_it():
    image, speed, command = _batch(3)
    torch.manual_seed(0)
    _, var_off = CILRS(PolicyConfig(dropout=0.0)).mc_dropout(image, speed, command, passes=20)
    _, var_on = CILRS(PolicyConfig(dropout=0.5)).mc_dropout(image, speed, command, passes=20)
    assert torch.all(var_off == 0) and torch.all(var_on.max(1).values > 0)


def test_an_ensemble_of_one_is_the_model_and_of_two_is_the_mean():
    a, b = CILRS(PolicyConfig()).eval(), CILRS(PolicyConfig()).eval()
    image, speed, command = _batch()
    with torch.no_grad():
        ca, cb = a(image, speed, command)["controls"].numpy(), b(image, speed, command)["controls"].numpy()
    args = (image.numpy(), speed.numpy(), command.numpy())
    assert np.allclose(Ensemble([a], torch.device("cpu")).predict(*args), ca, atol=1e-6)
    assert np.allclose(Ensemble([a, b], torch.device("cpu")).predict(*args), (ca + cb) / 2, atol=1e-6)


def test_drive_rules():
    raw = np.array([[1.4, 0.6, 0.3], [0.0, 0.1, 0.04], [-0.2, 0.1, 0.5], [0.0, 0.2, 0.1]])
    # CILRS's rules (gain 1): clipped, a brake under 0.05 or under the throttle is no brake
    assert np.allclose(drive_rules(raw, 1.0), [[1.0, 0.6, 0.0], [0.0, 0.1, 0.0], [-0.2, 0.1, 0.5], [0.0, 0.2, 0.0]])
    # the default gain of 3 first: 0.04 -> 0.12 now beats the throttle 0.1, 0.5 -> 1 (at most), 0.1 -> 0.3 > 0.2
    assert np.allclose(drive_rules(raw), [[1.0, 0.6, 0.9], [0.0, 0.1, 0.12], [-0.2, 0.1, 1.0], [0.0, 0.2, 0.3]])
    assert np.allclose(raw, [[1.4, 0.6, 0.3], [0.0, 0.1, 0.04], [-0.2, 0.1, 0.5], [0.0, 0.2, 0.1]])  # input kept


@pytest.mark.slow
def test_a_trained_policy_drives_the_benchmark_and_bad_input_is_refused(store, tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "3", "--no-progress"]) == 0
    for envs, routes in ((2, 3), (1, 1)):  # batched over 2 env processes; in this process
        out = tmp_path / f"eval{envs}"
        assert main(["evaluate", "--driver", f"policy:{run}", "--conditions", "train", "--routes", str(routes),
                     "--envs", str(envs), "--density", "empty", "--timeout-cap", "20", "--out", str(out),
                     "--trace", "--no-progress", "--json"]) == 0
        summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
        assert summary["episodes"] == routes and summary["driver"] == f"policy:{run}"
        assert summary["timeout_cap"] == 20.0
        rows = pd.read_parquet(out / "episodes.parquet")
        assert rows["route"].tolist() == list(range(routes)) and (rows["duration"] > 0).all()
        assert (rows["duration"] <= 20.0 + 1e-6).all()  # the cap ends every episode
        assert "_trace" not in rows
        for row in rows.itertuples():  # one trace per episode, one row per 0.1 s step, labelled by the expert
            steps = pd.read_parquet(out / "traces" / f"train-route{row.route:02d}-rep0-{row.weather}.parquet")
            assert len(steps) == round(row.duration / 0.1) and np.allclose(steps["t"].iloc[-1], row.duration)
            assert steps[["learner_steer", "expert_steer", "expert_throttle", "expert_brake"]].notna().all().all()
            np.testing.assert_allclose(steps["steer"], steps["learner_steer"], atol=1e-6)  # drive rules keep steer
            assert not np.allclose(steps["expert_steer"], steps["learner_steer"])  # two drivers, not one column twice
            assert set(steps["signal"]) <= {"r", "y", "g", ""} and steps["failure"].iloc[-1] == row.failure
    # the drive-time rules' brake gain: the default's, or CILRS's own rules with --brake-gain 1
    assert main(["evaluate", "--driver", f"policy:{run}", "--conditions", "train", "--routes", "1", "--envs", "1",
                 "--density", "empty", "--timeout-cap", "20", "--out", str(tmp_path / "gain1"), "--brake-gain", "1",
                 "--trace", "--no-progress", "--json"]) == 0
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1])["driver"] == f"policy:{run} (brake x1)"
    for folder, gain in ((tmp_path / "eval1", BRAKE_GAIN), (tmp_path / "gain1", 1.0)):
        steps = pd.read_parquet(folder / "traces" / "train-route00-rep0-clear_noon.parquet")
        learner = steps[["learner_steer", "learner_throttle", "learner_brake"]].to_numpy()
        np.testing.assert_allclose(steps[["steer", "throttle", "brake"]], drive_rules(learner, gain), atol=1e-6)
    assert main(["evaluate", "--driver", "expert", "--brake-gain", "2", "--out", str(tmp_path / "e3")]) == 2
    assert "--brake-gain is a learned policy's drive-time rule" in capsys.readouterr().err
    assert main(["drive", "--driver", "expert", "--brake-gain", "2", "--out", str(tmp_path / "e.gif")]) == 2
    assert "--brake-gain is a learned policy's drive-time rule" in capsys.readouterr().err
    with pytest.raises(UrbanDriveError, match="brake_gain 0.0: a factor > 0"):
        PolicyFactory(((str(run),),), brake_gain=0.0)
    # another image size
    from urbandrive.env.driving_env import UrbanDriveEnv
    from urbandrive.rollouts.episode import run_episode

    env = UrbanDriveEnv(density="empty", image_size=48)
    try:
        with pytest.raises(UrbanDriveError, match="made for 64 px"):
            run_episode(env, PolicyFactory(((str(run),),))(), seed=0)
    finally:
        env.close()
    # ... but the benchmark builds a policy's env from the camera it was trained with
    small = save_policy(tmp_path / "small.pt", CILRS(PolicyConfig(image_size=48)),
                        env={**ENV, "image_size": 48}, train={})
    assert main(["evaluate", "--driver", f"policy:{small}", "--conditions", "train", "--routes", "1", "--envs", "1",
                 "--density", "empty", "--timeout-cap", "2", "--out", str(tmp_path / "e48"), "--no-progress"]) == 0
    assert len(pd.read_parquet(tmp_path / "e48" / "episodes.parquet")) == 1
    with pytest.raises(UrbanDriveError, match="trained on 48 px images, not 64"):
        evaluate(PolicyFactory(((str(small),),)), episodes(["train"], routes=1), density="empty",
                 out=tmp_path / "e64", image_size=64)
    with pytest.raises(UrbanDriveError, match="different cameras"):
        PolicyFactory(((str(run), str(small)),)).camera()
    with pytest.raises(UrbanDriveError, match=r"old lacks the camera settings \['view_behind'\]"):
        agreed_camera({"old": camera("image_size", "view_ahead")}, "stores were collected")
    assert camera_config([store, store]) == camera()  # collected with the env's camera
    # data and checkpoints made before the anti-aliased camera (trails, walker sizes) read as drawn without them
    old = agreed_camera({"old": OLD}, "x")
    assert old == {**OLD, **CAMERA_DEFAULTS} and old["supersample"] == 1 != EnvConfig.supersample
    # a checkpoint without its config, an empty dataset, a missing run
    payload = torch.load(run / "policy.pt", weights_only=False)
    del payload["env"]
    torch.save(payload, tmp_path / "bare.pt")
    with pytest.raises(UrbanDriveError, match="lacks its 'env' config"):
        read_checkpoint(tmp_path / "bare.pt")
    with pytest.raises(UrbanDriveError, match="empty"):
        FrameDataset(frame_table([store]).iloc[:0])
    assert main(["evaluate", "--driver", f"policy:{tmp_path / 'nope'}", "--out", str(tmp_path / "e2")]) == 2
    assert "no policy at" in capsys.readouterr().err
    assert EpisodeStore.open(store).frames() >= 300


def test_the_takeover_gate_departs_beyond_its_thresholds_and_hands_back_below_half_of_them():
    gate, expert = Gate(), [0.0, 0.5, 0.0]  # steer 0.3, pedal 0.6, lateral 1 m, back at half
    assert not gate.departs([0.25, 0.5, 0.0], expert, 0.9)
    assert gate.departs([0.35, 0.5, 0.0], expert, 0.0)  # steers away from the label
    assert gate.departs([0.0, 0.0, 0.0], [0.0, 0.0, 0.7], 0.0)  # coasts where the expert brakes
    assert gate.departs([0.0, 0.0, 0.0], [0.0, 0.7, 0.0], 0.0)  # stands where the expert goes
    assert not gate.departs([0.0, 0.0, 0.0], [0.0, 0.5, 0.0], 0.0)
    assert gate.departs([0.0, 0.5, 0.0], expert, -1.1)  # off the line, either side
    assert gate.departs([0.2, 0.5, 0.0], expert, 0.0, scale=gate.back)  # close, but not yet back
    for bad in ({"steer": 0.0}, {"back": 1.5}):
        with pytest.raises(UrbanDriveError, match="takeover gate"):
            Gate(**bad)


def test_with_a_gate_the_expert_drives_where_the_learner_departs_and_only_there(store, tmp_path):
    from urbandrive.env.driving_env import UrbanDriveEnv
    from urbandrive.rollouts.record import record_episode

    run = tmp_path / "run"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "3", "--no-progress"]) == 0
    env = UrbanDriveEnv(density="empty", timeout_cap=40.0)
    try:
        gated = record_episode(env, PolicyFactory(((str(run),),), label=True, gate=Gate())(), seed=3)
        never = record_episode(env, PolicyFactory(((str(run),),), label=True,
                                                  gate=Gate(steer=9.0, pedal=9.0, lateral=99.0))(), seed=3)
    finally:
        env.close()
    f = gated.frames
    took = f["by_expert"].to_numpy(bool)
    assert took.any() and (~took).any() and (f["driver"] == "gated").all()
    executed, expert = f[["steer", "throttle", "brake"]].to_numpy(), f[["expert_steer", "expert_throttle",
                                                                        "expert_brake"]].to_numpy()
    learner = drive_rules(f[["learner_steer", "learner_throttle", "learner_brake"]].to_numpy())
    np.testing.assert_allclose(executed[took], expert[took])
    np.testing.assert_allclose(executed[~took], learner[~took])
    # the learner held the wheel only where its controls were within the thresholds
    assert not any(Gate().departs(a, b, 0.0) for a, b in zip(learner[~took], expert[~took], strict=True))
    assert not never.frames["by_expert"].any()  # a gate nothing passes leaves the learner at the wheel
    # the expert's takeovers keep an untrained learner going along its route
    assert gated.info["route_completion"] > never.info["route_completion"]


def test_a_safety_head_learns_where_its_policy_departs_and_the_expert_drives_exactly_there(store, tmp_path):
    from urbandrive.algorithms.scoring import predict
    from urbandrive.env.driving_env import UrbanDriveEnv
    from urbandrive.policy.safety import SafetyNet, departures, train_safety
    from urbandrive.rollouts.record import record_episode

    run = tmp_path / "run"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "3", "--no-progress"]) == 0
    table = frame_table([store])
    head = tmp_path / "head" / "safety.pt"
    summary = train_safety(run, table, head, steps=300)
    labels = table[["expert_steer", "expert_throttle", "expert_brake"]].to_numpy()
    departs = departures(predict(run, table), labels, Gate())
    assert summary["frames"] == len(table) and summary["departs_share"] == pytest.approx(departs.mean())
    assert 0 < departs.mean() < 1
    assert summary["balanced_accuracy"] > 0.6  # better than chance (0.5) on both classes together
    env = UrbanDriveEnv(density="empty", timeout_cap=30.0)
    try:
        rec = record_episode(env, PolicyFactory(((str(run),),), label=True, safety=str(head))(), seed=3)
    finally:
        env.close()
    said = SafetyNet(head).unsafe(rec.images, rec.frames["speed"].to_numpy(), rec.frames["command"].to_numpy())
    np.testing.assert_array_equal(said, rec.frames["by_expert"].to_numpy(bool))
    with pytest.raises(UrbanDriveError, match="not an urbandrive safety head"):
        SafetyNet(run / "policy.pt")
    with pytest.raises(UrbanDriveError, match="either a takeover gate"):
        PolicyFactory(((str(run),),), gate=Gate(), safety=str(head))
    assert Path(head) in PolicyFactory(((str(run),),), safety=str(head)).files()  # shipped to remote workers


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA GPU")
def test_on_cuda_mixed_precision_training_learns_and_batched_inference_agrees_with_cpu(store, tmp_path):
    from urbandrive.policy.batched import InferenceServer

    table = frame_table([store]).iloc[:64]
    cfg = TrainConfig(epochs=15, batch_size=16, lr=1e-3, val_share=0.0, early_stop=99, plateau_patience=99,
                      device="cuda")
    train(table, tmp_path / "run", config=cfg, policy=PolicyConfig(dropout=0.0), env=ENV, progress=False)
    losses = pd.read_csv(tmp_path / "run" / "metrics.csv")["train_loss"].to_numpy()
    assert losses[-3:].mean() < 0.5 * losses[0], losses
    image, speed, command = (t.numpy() for t in _batch(4))
    question = ("predict", (str(tmp_path / "run"),), image, speed, command)
    on_gpu, on_cpu = InferenceServer("cuda")([question])[0], InferenceServer("cpu")([question])[0]
    np.testing.assert_allclose(on_gpu, on_cpu, atol=1e-3)


def test_keep_last_makes_the_final_epoch_the_policy(store, tmp_path):
    table = frame_table([store])
    cfg = TrainConfig(epochs=3, batch_size=32, val_share=0.3, keep="last")
    train(table, tmp_path / "run", config=cfg, env=ENV, progress=False)
    payload = read_checkpoint(tmp_path / "run")
    last = torch.load(tmp_path / "run" / "last.pt", weights_only=False)["model"]
    assert payload["epoch"] == 3 and all(torch.equal(payload["state_dict"][k], last[k]) for k in last)
    with pytest.raises(UrbanDriveError, match="keep 'middle'"):
        TrainConfig(keep="middle")


@pytest.mark.slow
def test_the_plateau_rule_never_cuts_the_rate_below_its_floor(store, tmp_path):
    table = frame_table([store]).iloc[:48]
    # patience 0: every epoch whose training loss does not improve cuts the rate x 0.1, floored at lr x 0.3;
    # one batch an epoch, so the loss of each epoch is that batch's, dropout and augmentation making it jitter
    cfg = TrainConfig(epochs=12, batch_size=64, lr=2e-3, keep="last", plateau_patience=0, plateau_floor=0.3)
    train(table, tmp_path / "run", config=cfg, env=ENV, progress=False)
    rates = pd.read_csv(tmp_path / "run" / "metrics.csv")["lr"]
    assert rates.min() == pytest.approx(2e-3 * 0.3)  # it was cut (0.1 x would give 2e-4) and held
    assert (rates >= 2e-3 * 0.3 - 1e-12).all()


def test_the_cosine_schedule_falls_every_epoch_and_reaches_zero_at_the_last_step(store, tmp_path):
    table = frame_table([store])
    cfg = TrainConfig(epochs=4, batch_size=32, lr=1e-3, keep="last", schedule="cosine")
    train(table, tmp_path / "run", config=cfg, env=ENV, progress=False)
    metrics = pd.read_csv(tmp_path / "run" / "metrics.csv")
    rates = metrics["lr"].to_numpy()
    assert (np.diff(rates) < 0).all() and rates[0] < 1e-3  # stepped within the first epoch already
    assert rates[-1] == pytest.approx(0.0, abs=1e-12)  # the run's step count was foreseen exactly
    with pytest.raises(UrbanDriveError, match="schedule 'linear'"):
        TrainConfig(schedule="linear")


def test_standstill_thinning_draws_a_share_of_the_standing_frames_anew_each_epoch():
    speed = np.array([0.0, 5.0, 0.05, 3.0, 0.0, 0.0, 0.0, 7.0, 0.0, 0.0] * 10)
    idx = np.arange(0, 100, dtype=np.int64)
    standing = set(np.flatnonzero(speed < STANDSTILL))
    a, b = epoch_frames(idx, speed, 0.25, seed=1), epoch_frames(idx, speed, 0.25, seed=2)
    for e in (a, b):
        assert set(np.flatnonzero(speed >= STANDSTILL)) <= set(e)  # every moving frame
        assert len(set(e) & standing) == round(0.25 * len(standing))
    assert set(a) != set(b) and np.array_equal(a, epoch_frames(idx, speed, 0.25, seed=1))
    assert epoch_frames(idx, speed, 1.0, seed=1) is idx
    with pytest.raises(UrbanDriveError, match="standstill_keep 0"):
        TrainConfig(standstill_keep=0.0)


def test_braking_and_turning_frames_weigh_more_and_the_training_knobs_reach_training(store, tmp_path):
    speed = np.array([0.0, 5.0, 5.0, 0.5, 3.0, 4.0])
    labels = np.array([[0.5, 0.0, 1.0], [0.0, 0.5, 0.0], [0.1, 0.0, 0.6], [0.9, 0.0, 0.8], [0.0, 0.3, 0.04],
                       [-0.4, 0.0, 0.5]])  # [steer, throttle, brake]
    weight = np.array([1.0, 1.0, 0.5, 1.0, 1.0, 1.0])
    braking = frame_weights(speed, labels, weight, TrainConfig(braking_weight=4.0))
    np.testing.assert_allclose(braking, [1.0, 1.0, 2.0, 1.0, 1.0, 4.0])  # moving and braking
    turning = frame_weights(speed, labels, np.ones(6), TrainConfig(turning_weight=3.0))
    np.testing.assert_allclose(turning, [1, 1, 1, 1, 1, 3])  # moving and |steer| > 0.3
    both = frame_weights(speed, labels, weight, TrainConfig(braking_weight=4.0, turning_weight=3.0))
    np.testing.assert_allclose(both, [1.0, 1.0, 2.0, 1.0, 1.0, 12.0])
    # setting off: throttle label > 0.3 below 1 m/s (standing, creeping); not at speed, not a light throttle
    setting_off = frame_weights(np.array([0.0, 0.6, 0.0, 5.0]), np.array([[0.0, 0.9, 0.0], [0.2, 0.5, 0.0],
                                [0.0, 0.2, 0.0], [0.0, 0.9, 0.0]]), np.ones(4), TrainConfig(start_weight=5.0))
    np.testing.assert_allclose(setting_off, [5.0, 5.0, 1.0, 1.0])
    for knob in ("braking_weight", "turning_weight", "start_weight"):
        with pytest.raises(UrbanDriveError, match=f"{knob} 0"):
            TrainConfig(**{knob: 0.0})
    frames = frame_table([store])
    cfg = {"epochs": 1, "batch_size": 32, "val_share": 0.3}
    plain = train(frames, tmp_path / "plain", config=TrainConfig(**cfg), env=ENV, progress=False)
    heavy = train(frames, tmp_path / "heavy", config=TrainConfig(braking_weight=5.0, **cfg), env=ENV, progress=False)
    assert json.loads((tmp_path / "heavy" / "train.json").read_text())["train"]["braking_weight"] == 5.0
    assert main(["train", "--data", str(store), "--out", str(tmp_path / "cli"), "--steps", "2", "--batch-size", "16",
                 "--braking-weight", "5", "--turning-weight", "3", "--start-weight", "2", "--no-progress"]) == 0
    saved = read_checkpoint(tmp_path / "cli")["train"]
    assert (saved["braking_weight"], saved["turning_weight"], saved["start_weight"]) == (5.0, 3.0, 2.0)
    augmented = train(frames, tmp_path / "aug", config=TrainConfig(augment=True, **cfg), env=ENV, progress=False)
    # same seed, same frames: only the weights (the augmentation) differ
    assert heavy["last"]["val_loss"] != plain["last"]["val_loss"]
    assert augmented["last"]["train_loss"] != plain["last"]["train_loss"]
    assert read_checkpoint(tmp_path / "aug")["train"]["augment"] is True


def test_augmentation_changes_the_look_per_image_and_is_seeded():
    image, _, _ = _batch(8)
    image[:] = image[:1] // 2 + 60  # eight copies of one image, away from the clip limits
    a = Augment()(image, torch.Generator().manual_seed(3))
    again = Augment()(image, torch.Generator().manual_seed(3))
    assert a.dtype == torch.uint8 and a.shape == image.shape and torch.equal(a, again)
    means = a.float().mean(dim=(1, 2, 3))
    assert means.std() > 2.0  # each image its own brightness / contrast / tint
    assert not torch.equal(a, Augment()(image, torch.Generator().manual_seed(4)))
    off = Augment(brightness=0.0, contrast=0.0, tint=0.0, noise=0.0)(image, torch.Generator().manual_seed(3))
    assert torch.equal(off, image)
