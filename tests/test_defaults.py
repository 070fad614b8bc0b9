"""Every default is written once: the CLI's flags either read the config dataclasses or leave the value
to them, and where a flag still carries a literal it equals the library's default."""

from __future__ import annotations

import dataclasses
import inspect

from urbandrive.algorithms.preset import StudyConfig
from urbandrive.benchmark.evaluate import evaluate
from urbandrive.benchmark.protocol import ROUTES_PER_TOWN, episodes
from urbandrive.cli import _collect_config, parser
from urbandrive.data.collect import CollectConfig
from urbandrive.env.driving_env import EnvConfig
from urbandrive.env.weather import weather_names
from urbandrive.policy.config import PolicyConfig, TrainConfig


def defaults(*command: str) -> dict:
    p = parser()
    for name in command:
        p = next(a for a in p._actions if a.dest in ("command", "what")).choices[name]
    return {a.dest: a.default for a in p._actions if a.option_strings}


def test_training_flags_default_to_the_configs():
    train, policy = TrainConfig(), PolicyConfig()
    for command in ("train", "curves"):
        flags = defaults(command)
        for name in ("epochs", "steps", "batch_size", "lr", "keep", "standstill_keep", "braking_weight",
                     "turning_weight", "start_weight", "command_balance", "seed", "device"):
            assert flags[name] == getattr(train, name), (command, name)
        assert tuple(float(w) for w in flags["control_weights"].split(",")) == train.control_weights
        assert (flags["backbone"], flags["pool"]) == (policy.backbone, policy.pool)
        assert flags["no_speed_input"] is (not policy.speed_input)
        assert flags["no_recovery"] is (not train.recovery) and flags["augment"] is train.augment


def test_collect_leaves_every_setting_to_collect_config():
    args = parser().parse_args(["collect", "--frames", "123", "--out", "x"])
    assert _collect_config(args) == CollectConfig(frames=123)
    assert CollectConfig().weathers == tuple(weather_names("train"))
    args = parser().parse_args(["collect", "--hours", "0.1", "--every", "4", "--weathers", "new", "--out", "x"])
    config = _collect_config(args)
    assert (config.frames, config.every, config.weathers) == (900, 4, tuple(weather_names("new")))  # 360 s x 10 Hz / 4
    args = parser().parse_args(["collect", "--frames", "10", "--view-ahead", "36", "--view-behind", "3", "--out", "x"])
    assert (_collect_config(args).view_ahead, _collect_config(args).view_behind) == (36.0, 3.0)


def test_evaluate_and_drive_leave_their_settings_to_the_library():
    flags = defaults("evaluate")
    for name in ("workers", "envs", "groups", "inference", "timeout_cap", "blocked", "routes", "conditions",
                 "density"):
        assert flags[name] is None, name  # the handler passes only what was given
    signature = inspect.signature(evaluate).parameters
    assert (signature["workers"].default, signature["envs"].default, signature["timeout_cap"].default) == (1, 8, 0.0)
    assert (signature["groups"].default, signature["blocked"].default, signature["inference"].default) == (
        1, 0.0, "batched")
    assert inspect.signature(episodes).parameters["routes"].default == ROUTES_PER_TOWN
    drive = defaults("drive")
    assert (drive["town"], drive["weather"], drive["density"]) == (None, None, None)


def test_bench_literals_equal_the_library_defaults():
    env = EnvConfig()
    for bench in ("env", "train", "drive"):
        assert defaults("bench", bench)["image_size"] == env.image_size == PolicyConfig().image_size
    assert defaults("bench", "train")["batch_size"] == TrainConfig().batch_size
    study = {f.name: f.default for f in dataclasses.fields(StudyConfig)}  # bench eval drives as a study does
    bench = defaults("bench", "eval")
    assert (bench["workers"], bench["envs"], bench["groups"]) == (study["workers"], study["eval_envs"],
                                                                  str(study["eval_groups"]))
    assert {f.name for f in dataclasses.fields(CollectConfig)} >= {"town", "density", "every", "image_size"}
