"""Benchmark throughput: `bench eval`, the batched answers' threads, the agent-blocked rule.
Real SUMO and real torch models."""

from __future__ import annotations

import json
import subprocess
import sys

import libsumo
import numpy as np
import pandas as pd
import pytest
import torch

from urbandrive.benchmark.blocked import BLOCKED, RECORD, STANDING, BlockedWatch, blocked_effect
from urbandrive.benchmark.protocol import town_routes
from urbandrive.rollouts.drivers import Decision
from urbandrive.sim.town import load_town

DT = 0.1  # [s]


def _walk(watch: BlockedWatch, steps: list[tuple[float, bool]]) -> list[bool]:
    """Feed (speed [m/s], expert drives on) steps of DT; the watch's verdict after each."""
    return [watch.step(i * DT, speed, goes, DT) for i, (speed, goes) in enumerate(steps)]


def test_standing_where_the_expert_would_drive_is_blocked_at_the_limit():
    verdicts = _walk(BlockedWatch(3.0), [(8.0, True)] * 10 + [(0.0, True)] * 40)
    assert verdicts.index(True) == 10 + 29  # the 30th standing step completes 3 s
    assert not any(verdicts[:39])


def test_creeping_waiting_and_moving_off_are_never_blocked():
    creep = _walk(BlockedWatch(3.0), [(STANDING + 0.05, True)] * 100)  # slow, but it moves
    waits = _walk(BlockedWatch(3.0), [(0.0, False)] * 100)  # at a red light: the expert waits too
    # standing 2.5 s, moving off, standing 2.5 s again: no stretch reaches 3 s
    twice = _walk(BlockedWatch(3.0), [(0.0, True)] * 25 + [(1.0, True)] + [(0.0, True)] * 25)
    assert not any(creep) and not any(waits) and not any(twice)


def test_stalls_are_recorded_with_the_rule_off_and_only_from_five_seconds():
    watch = BlockedWatch(0.0)
    verdicts = _walk(watch, [(0.0, True)] * 40 + [(5.0, True)] * 5 + [(0.0, True)] * 70 + [(0.0, False)]
                     + [(0.0, True)] * 60)
    assert not any(verdicts)  # off: it only records
    assert RECORD == 5.0
    assert watch.finish() == [[4.5, 7.0], [11.6, 6.0]]  # the 4 s stretch is too short; the last one closes at the end


def test_blocked_effect_counts_the_successes_a_limit_would_end():
    table = pd.DataFrame({
        "success": [True, True, False, False],
        "duration": [100.0, 80.0, 200.0, 50.0],
        "stalls": [[[10.0, 25.0]], [], [[20.0, 150.0], [180.0, 15.0]], float("nan")],  # NaN: logged before stalls
    })
    effect = blocked_effect(table, [20.0, 30.0, 120.0]).set_index("limit_s")
    assert effect.loc[20.0, "outcomes_changed"] == 1 and effect.loc[20.0, "failures_ended_earlier"] == 1
    assert effect.loc[20.0, "sim_s_saved"] == (100 - 30) + (200 - 40)
    assert effect.loc[30.0, "outcomes_changed"] == 0 and effect.loc[30.0, "sim_s_saved"] == 200 - 50
    assert effect.loc[120.0, "failures_ended_earlier"] == 1 and effect.loc[120.0, "sim_s_saved"] == 200 - 140
    with pytest.raises(Exception, match="seconds >= 0"):
        BlockedWatch(float("nan"))


def _stand(env, watch: BlockedWatch, steps: int) -> str:
    """Brake for ``steps`` steps; the first verdict of the watch's stop hook that ends the episode, or ''."""
    brake = np.array([0.0, 0.0, 1.0])
    for _ in range(steps):
        view = env.world_view()
        obs, _, term, trunc, info = env.step(brake)
        assert not (term or trunc), info
        if failure := watch.hook(obs, view, Decision(brake), info):
            return failure
    return ""


def test_a_car_standing_at_a_red_light_is_not_blocked_and_one_standing_at_green_is(make_env, expert):
    env = make_env(density="empty")
    env.reset(seed=0, options={"route": town_routes(load_town("town01"))[0]})
    lights = load_town("town01").tls_ids
    for tls in lights:
        libsumo.trafficlight.setRedYellowGreenState(tls, "r" * len(libsumo.trafficlight.getRedYellowGreenState(tls)))
    for _ in range(400):  # the expert drives up to the red light and waits there
        env.step(expert.act(env.world_view()))
    assert env.world_view().ego_speed < STANDING
    watch = BlockedWatch(3.0)
    assert _stand(env, watch, 60) == ""  # 6 s at red: the expert waits there too
    for tls in lights:
        libsumo.trafficlight.setRedYellowGreenState(tls, "G" * len(libsumo.trafficlight.getRedYellowGreenState(tls)))
    env.step(np.array([0.0, 0.0, 1.0]))  # the green shows from the next step
    assert _stand(env, watch, 60) == BLOCKED


@pytest.mark.slow
def test_an_evaluation_with_the_rule_ends_a_standing_policy_blocked_and_records_its_stalls(tmp_path):
    from urbandrive.benchmark.evaluate import evaluate
    from urbandrive.benchmark.protocol import episodes
    from urbandrive.policy.checkpoint import save_policy
    from urbandrive.policy.model import CILRS, PolicyConfig

    model = CILRS(PolicyConfig(image_size=32))
    with torch.no_grad():  # a policy that always brakes: every branch's last layer says (0, 0, 1)
        for branch in model.branches:
            branch[-1].weight.zero_()
            branch[-1].bias.copy_(torch.tensor([0.0, 0.0, 1.0]))
    (tmp_path / "brakes").mkdir()
    run = save_policy(tmp_path / "brakes" / "policy.pt", model, env=_camera(), train={})
    specs = episodes(["train"], routes=1)
    off = evaluate(f"policy:{run.parent}", specs, density="empty", out=tmp_path / "off", timeout_cap=15.0,
                   progress=False, envs=1)
    on = evaluate(f"policy:{run.parent}", specs, density="empty", out=tmp_path / "on", timeout_cap=15.0,
                  progress=False, envs=1, blocked=8.0)
    rows_off, rows_on = (pd.read_parquet(tmp_path / f / "episodes.parquet") for f in ("off", "on"))
    assert off["failures"]["timeout"] == 1 and on["failures"]["blocked"] == 1
    assert rows_on["duration"].iloc[0] == pytest.approx(8.0, abs=0.11)  # it stood from the first step
    assert [list(s) for s in rows_off["stalls"].iloc[0]] == [[0.0, pytest.approx(15.0, abs=0.11)]]
    assert json.loads((tmp_path / "on" / "evaluation.json").read_text())["blocked"] == 8.0
    with pytest.raises(Exception, match="other settings"):  # a resume keeps the rule it began with
        evaluate(f"policy:{run.parent}", specs, density="empty", out=tmp_path / "on", timeout_cap=15.0,
                 progress=False, envs=1, resume=True)


def _camera(size: int = 32) -> dict:
    """A checkpoint's camera settings: EnvConfig's own at ``size`` px."""
    from urbandrive.env.driving_env import EnvConfig
    from urbandrive.policy.checkpoint import CAMERA_KEYS

    config = EnvConfig(image_size=size)
    return {k: getattr(config, k) for k in CAMERA_KEYS}


def _small_policy():
    from urbandrive.policy.model import CILRS, PolicyConfig

    return CILRS(PolicyConfig(image_size=32)).eval()


@pytest.mark.parametrize("argv, words", [
    (["bench", "eval", "--groups", "one"], "--groups one: a comma list"),
    (["bench", "eval", "--policy", "runs/x"], "--policy runs/x: give policy:RUN"),
    (["bench", "drive", "--steps", "0"], "--steps 0: at least 4"),
    (["bench", "train", "--steps", "0"], "--steps 0: training steps to time"),
    (["bench", "eval", "--envs", "0"], "--envs 0: at least 1"),
])
def test_bench_values_that_mean_nothing_are_refused(argv, words, capsys):
    from urbandrive.cli import main

    assert main(argv) == 2
    assert words in capsys.readouterr().err


def test_controls_are_forwards_controls_without_the_speed_branch():
    torch.manual_seed(0)
    model = _small_policy()
    image = torch.randint(0, 255, (6, 32, 32, 3), dtype=torch.uint8)
    speed, command = torch.rand(6) * 8, torch.tensor([0, 1, 2, 3, 0, 2])
    with torch.no_grad():
        assert torch.equal(model.controls(image, speed, command), model(image, speed, command)["controls"])


def test_one_thread_answers_as_many_do_and_leaves_torchs_threads_as_they_were(tmp_path):
    from urbandrive.policy.batched import InferenceServer
    from urbandrive.policy.checkpoint import save_policy

    torch.manual_seed(0)
    (tmp_path / "p").mkdir()
    run = save_policy(tmp_path / "p" / "policy.pt", _small_policy(), env=_camera(), train={})
    rng = np.random.default_rng(0)
    question = ("predict", (str(run.parent),), rng.integers(0, 255, (8, 32, 32, 3), dtype=np.uint8),
                rng.random(8).astype(np.float32) * 8, rng.integers(0, 4, 8))
    before = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        many = InferenceServer("cpu")([question])[0]
        one = InferenceServer("cpu", threads=1)([question])[0]
        assert torch.get_num_threads() == 2  # the answer's one thread was this call's only
    finally:
        torch.set_num_threads(before)
    assert np.array_equal(one, many)


@pytest.mark.slow
def test_bench_eval_prints_both_arms_on_the_same_trajectories_and_where_the_time_goes():
    done = subprocess.run([sys.executable, "-m", "urbandrive.cli", "bench", "eval", "--routes", "2", "--envs", "2",
                           "--timeout-cap", "6"], check=False, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    figures = json.loads(done.stdout.strip().splitlines()[-1])
    expert, learner = figures["expert"], figures["learner"]
    assert expert["episodes"] == learner["episodes"] == 2
    assert expert["steps"] == learner["steps"] >= 2 * 59  # the untrained policy rides along: the same steps
    assert expert["success"] == learner["success"]
    for arm in (expert, learner):
        parts = arm["cpu_ms_per_step"]
        assert set(parts) == {"sumo", "render", "world_view", "driver", "messages", "reset", "env_other",
                              "worker_untimed", "inference", "main_other", "idle"}
        assert min(parts.values()) >= 0 and parts["sumo"] > 0 and parts["render"] > 0
    assert expert["cpu_ms_per_step"]["inference"] == 0 and learner["cpu_ms_per_step"]["inference"] > 0
    assert learner["cpu_ms_per_step"]["messages"] > 0 and expert["cpu_ms_per_step"]["messages"] == 0
    assert figures["learner_vs_expert_steps_per_s"] == pytest.approx(learner["steps_per_s"] / expert["steps_per_s"],
                                                                      abs=0.002)
