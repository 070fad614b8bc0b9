"""Sampling criteria, the threshold rule, the replay buffer, DART's covariance, SMILe's mixture, presets."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from urbandrive.algorithms import buffer, criteria, dart, smile
from urbandrive.algorithms.preset import load_preset
from urbandrive.algorithms.variants import parse_variant
from urbandrive.cli import main
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.rules import drive_rules


def _frames(n=200, seed=0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    expert = rng.uniform(0, 1, (n, 3))
    learner = expert.copy()
    df = pd.DataFrame({"command": rng.integers(0, 4, n), "episode": "e", "frame": np.arange(n)})
    for i, c in enumerate(("steer", "throttle", "brake")):
        df[f"expert_{c}"] = expert[:, i]
        df[f"learner_{c}"] = learner[:, i]
    return df


def test_each_criterion_picks_the_frames_it_should():
    df = _frames()
    df.loc[10, "learner_brake"] += 0.9  # a brake mistake
    df.loc[20, ["learner_steer", "learner_throttle"]] += 0.6  # steering and throttle mistakes, brake right
    # with no gain and the raw scores (no drive-time rule changes these frames' errors but for clipping)
    assert np.argmax(criteria.score(df, "rank", brake_gain=1.0)) == 20  # steer, throttle weigh more in the loss
    raw = criteria._errors(df, None)
    assert np.argmax(raw[:, 2]) == 10 and np.argmax(raw.mean(axis=1)) == 20  # 1.2 / 3 > 0.9 / 3
    it = criteria.score(df, "it", brake_gain=1.0)
    assert np.array_equal(it > 0, df["command"].to_numpy() != 0)
    unc = np.zeros(len(df))
    unc[33] = 0.2
    assert np.argmax(criteria.score(df, "unc", unc, brake_gain=1.0)) == 33
    with pytest.raises(UrbanDriveError, match="unknown criterion"):
        criteria.score(df, "vibes", brake_gain=1.0)
    df.loc[3, "learner_brake"] = np.nan
    with pytest.raises(UrbanDriveError, match="learner's prediction"):
        criteria.score(df, "ae_b", brake_gain=1.0)


def test_the_brake_error_scores_the_brake_the_car_executes():
    """Issue 52: the car executes drive_rules(prediction, brake_gain) - the brake times the gain (at most
    1), then CILRS's rules (brake < 0.05 -> 0; throttle > brake -> 0) - so AE_b and AE_all compare that
    with the expert's brake, not the network's raw output. Crafted frames, gain 3:"""
    learner = [  # steer, throttle, brake as the network predicted (recorded); what the car did
        (0.0, 0.0, 0.30),  # brakes 0.90
        (0.0, 0.95, 0.30),  # 0.90 < throttle 0.95: brake 0
        (0.0, 0.0, 0.40),  # 1.0 (capped)
        (0.0, 0.0, 0.50),  # 1.0 (capped): raw right, executed 0.5 too hard
        (0.0, 0.0, 0.01),  # 0.03 < 0.05: brake 0
    ]
    expert_brake = [0.90, 0.0, 1.0, 0.50, 0.0]
    df = pd.DataFrame({"command": 0, "expert_steer": 0.0, "expert_throttle": [0.0, 0.95, 0.0, 0.0, 0.0],
                       "expert_brake": expert_brake, **{f"learner_{c}": [row[i] for row in learner]
                                                        for i, c in enumerate(("steer", "throttle", "brake"))}})
    executed = criteria.score(df, "ae_b", brake_gain=3.0)
    np.testing.assert_allclose(executed, [0.0, 0.0, 0.0, 0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(criteria._errors(df, None)[:, 2], [0.6, 0.3, 0.6, 0.0, 0.01])  # raw: other frames
    np.testing.assert_allclose(criteria.score(df, "ae_all", brake_gain=3.0), executed / 3, atol=1e-12)
    assert np.argmax(executed) == 3  # the one frame the car braked wrongly
    np.testing.assert_allclose(criteria.score(df, "ae_b", brake_gain=1.0), [0.6, 0.0, 0.6, 0.0, 0.0], atol=1e-12)


@pytest.mark.parametrize("share", [0.13, 0.05, 0.3])
def test_the_threshold_calibration_hits_the_target_share(share):
    h = np.random.default_rng(1).gamma(1.0, 1.0, 10_000)
    alpha = criteria.calibrate(h, share)
    assert abs(criteria.critical(h, alpha).mean() - share) < 0.005
    # held fixed: a later iteration with smaller errors keeps a smaller share (Eq. 3 is relative to max)
    later = np.concatenate([h[:9000] * 0.3, h[9000:]])
    assert criteria.critical(later, alpha).mean() < share


def test_the_replay_buffer_keeps_its_size_evicts_only_expert_frames_and_keeps_critical_ones():
    d0 = pd.DataFrame({"root": "d0", "episode": "x", "frame": np.arange(1000)}).assign(source=buffer.EXPERT_SOURCE)
    table = d0
    rng = np.random.default_rng(0)
    added = []
    for i in range(1, 4):
        new = pd.DataFrame({"root": f"r{i}", "episode": "y", "frame": np.arange(150)})
        table = buffer.replay_buffer(table, new, f"iter{i}", 1000, rng)
        added.append(new)
        assert len(table) == 1000
        assert (table["source"] == f"iter{i}").sum() == 150  # every critical frame is in
        assert (table["source"] == buffer.EXPERT_SOURCE).sum() == 1000 - 150 * i
    assert len(set(table.loc[table["source"] == buffer.EXPERT_SOURCE, "frame"])) == 550  # no duplicates

    def run(seed):
        t, r = d0, np.random.default_rng(seed)
        for i, new in enumerate(added, 1):
            t = buffer.replay_buffer(t, new, f"iter{i}", 1000, r)
        return t
    assert run(0).equals(table) and not run(1).equals(table)  # seeded
    assert len(buffer.aggregate(d0, added[0], "iter1")) == 1150


def test_dart_covariance_from_known_errors():
    rng = np.random.default_rng(0)
    true = np.array([[0.02, 0.005, 0.0], [0.005, 0.01, 0.0], [0.0, 0.0, 0.004]])
    deltas = [rng.multivariate_normal(np.zeros(3), true, 4000) for _ in range(5)]
    assert np.allclose(dart.fit_covariance(deltas), true, atol=1.5e-3)
    single = [np.array([[1.0, 0.0, 2.0], [1.0, 0.0, 0.0]])]
    assert np.allclose(dart.fit_covariance(single), [[1, 0, 1], [0, 0, 0], [1, 0, 2]])
    assert np.isclose(np.trace(dart.fit_covariance(deltas, scale_to=0.1)), 0.1)


def test_smile_mixture_weights_and_final_renormalisation():
    expert, learners = smile.mixture_weights(3, 0.3)
    assert np.isclose(expert, 0.7 ** 3)
    assert np.allclose(learners, [0.3 * 0.7 ** 2, 0.3 * 0.7, 0.3])
    assert np.isclose(expert + learners.sum(), 1.0)
    final = smile.final_weights(3, 0.3)
    assert np.isclose(final.sum(), 1.0) and np.allclose(final / final[-1], learners / learners[-1])
    with pytest.raises(UrbanDriveError):
        smile.mixture_weights(2, 0.0)


def test_variant_names_and_presets_are_validated(tmp_path):
    v = parse_variant("DA-RB+(E)")
    assert (v.name, v.kind, v.plus, v.ensemble, v.trained) == ("da-rb+(e)", "critical", True, True, "da-rb+")
    assert parse_variant("da-cs/unc").criterion == "unc" and not parse_variant("dagger").plus
    for bad in ("dagger/unc", "cilrs(e)", "da-rb+/vibes", "bc"):
        with pytest.raises(UrbanDriveError):
            parse_variant(bad)
    quick = load_preset("quick")
    assert {"cilrs+", "dagger+", "da-rb+"} <= set(quick.variants) and quick.iterations >= 2  # aggregation to compare
    assert set(load_preset("paper").criteria()) == set(criteria.CRITERIA)  # every criterion of the paper
    from urbandrive.algorithms.cost import estimate
    from urbandrive.algorithms.preset import preset_names

    assert {"smoke", "quick", "standard", "paper"} <= set(preset_names())
    standard = load_preset("standard")  # seeds and criteria to compare, every route in every weather (NoCrash)
    assert standard.seeds > quick.seeds and len(standard.criteria()) >= 2 and standard.weathers_per_route == 0
    assert estimate(load_preset("standard", ["weathers_per_route=1"]))["wall_hours_on_cores"] <= 8.0  # overnight
    assert estimate(standard)["wall_hours_on_cores"] <= 36.0 and estimate(load_preset("quick"))["wall_hours_on_cores"] <= 1.5
    with pytest.raises(UrbanDriveError, match="with a key from name, description, variants"):
        load_preset("smoke", ["iterationz=2"])
    (tmp_path / "mine.toml").write_text('variants = ["cilrs+"]\nitterations = 2\n')
    with pytest.raises(UrbanDriveError, match="unknown key.*itterations.*valid keys are"):
        load_preset(str(tmp_path / "mine.toml"))
    with pytest.raises(UrbanDriveError, match="unknown variant 'magic'"):
        load_preset("smoke", ["variants=cilrs+,magic"])
    with pytest.raises(UrbanDriveError, match="unknown preset 'fast'"):
        load_preset("fast")
    assert load_preset("smoke", ["iterations=1", "routes=2", "final_routes=3"]).routes == 2
    with pytest.raises(UrbanDriveError, match="need 1 <= routes <= final_routes"):
        load_preset("smoke", ["routes=2"])  # its final policies would get fewer episodes than the others
    with pytest.raises(UrbanDriveError, match="iter_epochs must be > 0"):
        load_preset("smoke", ["iter_epochs=0"])
    ablation = load_preset("smoke", ["policy.pool=flatten", "policy.speed_input=false"])
    assert ablation.policy.pool == "flatten" and ablation.policy.speed_input is False
    with pytest.raises(UrbanDriveError, match=r"smoke.toml \[policy\]: unknown pool 'max'"):
        load_preset("smoke", ["policy.pool=max"])
    with pytest.raises(UrbanDriveError, match="speed_input=no: give true or false"):
        load_preset("smoke", ["policy.speed_input=no"])
    with pytest.raises(UrbanDriveError, match="preset smoke: onpolicy_cap and timeout_cap are seconds >= 0"):
        load_preset("smoke", ["onpolicy_cap=-5"])
    with pytest.raises(UrbanDriveError, match="preset smoke: brake_gain 0.0: a factor > 0"):
        load_preset("smoke", ["brake_gain=0"])
    # every learner the study drives, on-policy and in the benchmark, drives with the preset's brake gain
    from urbandrive.algorithms.strategies import strategy

    config = load_preset("smoke", ["brake_gain=1.5", "variants=dagger+,smile"])
    records = [{"iteration": i, "seed": 0, "policy": f"p{i}"} for i in range(2)]
    for name in ("dagger+", "smile"):
        factories = [f for _, _, f in strategy(parse_variant(name), config).policies(records)]
        assert factories and {f.brake_gain for f in factories} == {1.5}


def test_presets_are_nested_tables_of_the_library_configs(tmp_path):
    """[data], [policy], [train] and [gate] are CollectConfig, PolicyConfig, TrainConfig and Gate:
    their defaults are those classes' own, a key of theirs is checked by them, ``--set table.key``
    overrides one, and what the study sets itself is refused with where it comes from."""
    import dataclasses
    import tomllib

    from urbandrive.algorithms.preset import PRESETS, SECTIONS, preset_names
    from urbandrive.data.config import CollectConfig
    from urbandrive.env.config import EnvConfig
    from urbandrive.policy.config import Gate, PolicyConfig, TrainConfig

    quick = load_preset("quick")
    assert isinstance(quick.data, CollectConfig) and isinstance(quick.policy, PolicyConfig)
    assert isinstance(quick.train, TrainConfig) and quick.gate == Gate()
    for name in preset_names():  # every key of a preset's tables is its config's field, as the file says
        preset, written = load_preset(name), tomllib.loads((PRESETS / f"{name}.toml").read_text())
        for table in SECTIONS:
            for key, value in written.get(table, {}).items():
                got = getattr(getattr(preset, table), key)
                assert got == (tuple(value) if isinstance(value, list) else value), (name, table, key, got)
    assert quick.data.recovery.ahead == quick.data.recovery_ahead > 0  # what the collector is given
    standard = load_preset("standard")  # quick's D0 and recipe ("as quick's")
    assert (standard.data, standard.train, standard.policy) == (quick.data, quick.train, quick.policy)
    # keys the preset leaves out are the classes' defaults, written there only
    assert quick.data.view_behind == EnvConfig.view_behind and quick.data.view_ahead != EnvConfig.view_ahead
    assert quick.data.town == CollectConfig.town and quick.train.batch_size == TrainConfig.batch_size
    assert quick.policy == PolicyConfig() and quick.train.keep == "last"  # the study keeps the last epoch
    paper = load_preset("paper")
    assert paper.policy.image_size == paper.data.image_size == 88 and paper.policy.backbone == "resnet34"
    tuned = load_preset("quick", ["train.lr=1e-4", "data.frames=600", "gate.steer=0.2", "data.weathers=wet_noon",
                                  "policy.blocks=2,2,2,2", "iterations=1"])
    assert (tuned.train.lr, tuned.data.frames, tuned.gate.steer, tuned.iterations) == (1e-4, 600, 0.2, 1)
    assert tuned.data.weathers == ("wet_noon",) and tuned.policy.blocks == (2, 2, 2, 2)
    assert tuned.train.epochs == 15 and dataclasses.replace(tuned, name="x").data.every == 4  # the rest stays
    with pytest.raises(UrbanDriveError, match=r"\[train\] 'lrr=1': unknown key\(s\) lrr; give key=value with a key from epochs"):
        load_preset("quick", ["train.lrr=1"])
    with pytest.raises(UrbanDriveError, match="no table 'optim'; the tables are data, policy, train, gate, dagger"):
        load_preset("quick", ["optim.lr=1"])
    with pytest.raises(UrbanDriveError, match=r"\[data\] seed: set by the study \(from seed\)"):
        load_preset("quick", ["data.seed=3"])
    with pytest.raises(UrbanDriveError, match=r"\[policy\] image_size: set by the study \(from data.image_size\)"):
        load_preset("quick", ["policy.image_size=88"])
    with pytest.raises(UrbanDriveError, match="unknown weather 'monsoon'"):
        load_preset("quick", ["data.weathers=monsoon"])
    (tmp_path / "flat.toml").write_text('variants = ["cilrs+"]\nlr = 1e-4\n')  # a key of a table at the top
    with pytest.raises(UrbanDriveError, match="unknown key.*lr.*valid keys are"):
        load_preset(str(tmp_path / "flat.toml"))
    (tmp_path / "gate.toml").write_text('variants = ["hg-dagger+"]\n[gate]\nsteer = -1.0\n')
    with pytest.raises(UrbanDriveError, match=r"gate.toml \[gate\]: takeover gate"):
        load_preset(str(tmp_path / "gate.toml"))


def test_the_new_town_of_nt_and_ntw_is_a_preset_key():
    """``new_town`` moves nt and ntw (only) to town03 or any network; an unknown town is named with the key."""
    from urbandrive.benchmark.protocol import episodes

    assert load_preset("quick").new_town == "town02"
    ring = load_preset("quick", ["new_town=town03"])
    specs = episodes(["train", "nw", "nt", "ntw"], routes=2, new_town=ring.new_town)
    assert [s.town for s in specs] == ["town01"] * 4 + ["town03"] * 4
    plain = episodes(["nt", "ntw"], routes=2)
    assert [s.town for s in plain] == ["town02"] * 4
    assert [(s.weather, s.seed) for s in plain] == [(s.weather, s.seed) for s in specs[4:]]  # same episodes otherwise
    assert {s.town for s in episodes(["nt"], routes=1, town="town01", new_town="town03")} == {"town01"}
    with pytest.raises(UrbanDriveError,
                       match="preset quick: new_town: unknown town 'town99'; shipped towns are town01, town02, town03"):
        load_preset("quick", ["new_town=town99"])


def test_the_cost_estimate_counts_the_work_a_preset_asks_for(capsys):
    from urbandrive.algorithms.cost import EPISODE_S, LEARNER_EPISODE_S, Rates, estimate, work

    five = ["variants=cilrs+,dagger+,da-cs+,da-rb+,da-rb+(e)", "iterations=3"]
    quick = load_preset("quick", five)
    w = work(quick)
    # one D0; iteration 1 rollouts shared by dagger+, da-cs+ and da-rb+; iterations 2-3 per variant
    assert w["expert_frames"] == quick.data.frames * quick.data.every  # driven, not stored
    assert w["policy_frames"] == (1 + 2 * 3) * quick.onpolicy_frames
    assert w["policies_benchmarked"] == 1 + 3 * 3 + 1  # iteration 0, three variants x 3, one ensemble
    # finals (cilrs+, three variants' last iterations, the ensemble) on final_routes, iterations 1-2 of
    # three variants on routes; the expert on final_routes
    learner = (5 * quick.final_routes + 3 * 2 * quick.routes) * LEARNER_EPISODE_S
    assert w["benchmark_steps"] == (quick.final_routes * EPISODE_S + learner) * 10 * len(quick.conditions)
    every = work(load_preset("quick", [*five, "weathers_per_route=all"]))  # NoCrash's count: 4 + 10 + 4 + 10
    assert every["benchmark_steps"] == w["benchmark_steps"] / len(quick.conditions) * 28
    two_nw = load_preset("quick", [*five, "weathers_per_route=all", "weathers=nw:wet_sunset,soft_rain_sunset"])
    assert work(two_nw)["benchmark_steps"] == w["benchmark_steps"] / len(quick.conditions) * 20
    alone = work(load_preset("quick", [*five, "variants=da-rb+"]))  # its iteration 0 is intermediate now
    assert alone["policies_benchmarked"] == 1 + 3
    two = work(load_preset("quick", [*five, "seeds=2"]))
    assert two["train_samples"] == 2 * w["train_samples"] and two["expert_frames"] == w["expert_frames"]
    # three seeds for da-rb+: seeds 1 and 2 are each what a study of da-rb+ alone does (its iteration 0 too)
    more = work(load_preset("quick", [*five, "variant_seeds=da-rb+:3"]))
    for key in ("policies_benchmarked", "train_samples", "policy_frames", "learner_benchmark_steps"):
        assert more[key] == w[key] + 2 * alone[key]
    assert more["expert_frames"] == w["expert_frames"]  # one D0
    with pytest.raises(UrbanDriveError, match="variant_seeds names 'dart', which is not among its variants"):
        load_preset("quick", [*five, "variant_seeds=dart:2"])
    with pytest.raises(UrbanDriveError, match="variant_seeds da-rb\\+ = 0: a whole number"):
        load_preset("quick", [*five, "variant_seeds=da-rb+:0"])
    slow, fast = estimate(quick), estimate(quick, Rates(train_samples_per_s=3000.0))
    assert fast["network_hours"] < slow["network_hours"] and fast["sim_core_hours"] == slow["sim_core_hours"]
    assert w["learner_benchmark_steps"] == learner * 10 * len(quick.conditions)
    # the benchmarks' networks in the workers: their steps move from network hours to the cores' hours
    batched, in_worker = (estimate(load_preset("quick", [*five, f"eval_inference={m}"])) for m in ("batched", "worker"))
    rates = Rates()
    assert batched["network_hours"] - in_worker["network_hours"] == pytest.approx(
        w["learner_benchmark_steps"] / rates.inference_steps_per_s / 3600, abs=0.11)  # both rounded to 0.1 h
    assert in_worker["sim_core_hours"] - batched["sim_core_hours"] == pytest.approx(
        w["learner_benchmark_steps"] / rates.worker_inference_steps_per_s_per_core / 3600, abs=0.11)  # both rounded to 0.1 h
    assert main(["study", "--preset", "paper", "--estimate", "--cores", "64", "--json"]) == 0
    assert json.loads(capsys.readouterr().out.strip().splitlines()[-1])["cores"] == 64
    assert main(["study", "--estimate", "--rate", "gpu=9"]) == 2
    assert "unknown key(s) gpu" in capsys.readouterr().err


def test_every_variant_kind_has_a_strategy_and_an_ensemble_benchmarks_one_driver():
    from urbandrive.algorithms.strategies import strategy
    from urbandrive.algorithms.strategies.registry import bases, kinds

    smoke = load_preset("smoke")
    assert {cls.kind for cls in bases().values()} == set(kinds())  # every registered kind runs a base
    assert strategy(parse_variant("da-rb+"), smoke).buffer  # DA-RB's replay buffer; DA-CS aggregates
    assert not strategy(parse_variant("da-cs+"), smoke).buffer
    assert not strategy(parse_variant("cilrs+"), smoke).iterative
    records = [{"seed": 0, "iteration": i, "policy": f"runs/p{i}"} for i in range(3)] + [
        {"seed": 0, "iteration": 3, "policy": None}]  # a critical variant that stopped before iteration 3
    each = strategy(parse_variant("da-rb+"), smoke).policies(records)
    assert [(it, key) for it, key, _ in each] == [(0, "cilrs+-s0"), (1, "da-rb+-s0-i1"), (2, "da-rb+-s0-i2")]
    (it, key, factory), = strategy(parse_variant("da-rb+(e)"), smoke).policies(records)
    assert (it, key, factory.members) == (2, "da-rb+(e)-s0", (("runs/p0", "runs/p1", "runs/p2"),))
    mixture = strategy(parse_variant("smile+"), smoke).policies(records)[-1][2]  # the learners, expert removed
    assert mixture.members == (("runs/p0",), ("runs/p1",), ("runs/p2",)) and sum(mixture.weights) == pytest.approx(1)


def _on_policy(n: int, rng: np.random.Generator) -> pd.DataFrame:
    """A crafted frame table of ``n`` on-policy frames (labels, predictions, who drove)."""
    return pd.DataFrame({"root": "r", "episode": rng.integers(0, 3, n), "frame": np.arange(n), "command": 0,
                         "speed": 3.0, "expert_steer": 0.0, "expert_throttle": 0.5, "expert_brake": rng.uniform(0, 1, n),
                         "learner_steer": 0.0, "learner_throttle": 0.5, "learner_brake": rng.uniform(0, 1, n),
                         "by_expert": rng.uniform(size=n) < 0.3, "failure": "timeout", "source": "x"})


def test_the_strategies_hooks_keep_the_frames_their_rule_names(tmp_path):
    from urbandrive.algorithms.strategies import Iteration, strategy
    from urbandrive.algorithms.study import Study

    rng = np.random.default_rng(0)
    smoke = load_preset("smoke")
    ctx = Study(smoke, tmp_path / "study", progress=False).context  # what the hooks get of a study
    d0 = _on_policy(200, rng).assign(source=buffer.EXPERT_SOURCE)
    frames = _on_policy(100, rng)
    it = Iteration(1, 0, Path("p"), d0, d0, [Path("p")], None)
    # HG-DAgger and SafeDAgger: exactly the frames the expert drove
    for name in ("hg-dagger+", "safe-dagger+"):
        sel = {}
        kept = strategy(parse_variant(name), smoke).keep(ctx, it, frames, sel)
        assert kept["frame"].tolist() == frames.loc[frames["by_expert"], "frame"].tolist()
        assert sel["kept_share"] == pytest.approx(frames["by_expert"].mean())
    # DA-CS: exactly the frames with H > alpha max H; alpha fixed in iteration 1, then held
    dacs = strategy(parse_variant("da-cs+"), smoke)
    sel = {"stopped": False}
    kept = dacs.keep(ctx, it, frames, sel)
    executed = drive_rules(frames[["learner_steer", "learner_throttle", "learner_brake"]].to_numpy(), smoke.brake_gain)
    h = np.abs(executed[:, 2] - frames["expert_brake"].to_numpy())  # the brake the car executed
    assert kept["frame"].tolist() == frames.loc[h > sel["alpha"] * h.max(), "frame"].tolist()
    later = Iteration(2, 0, Path("p"), d0, d0, [Path("p")], alpha=0.999)
    sel = {"stopped": False}
    assert len(dacs.keep(ctx, later, frames, sel)) <= 1 and sel["stopped"]  # below the floor share
    # DA-RB: the buffer stays at |D0| and evicts only D0 frames; DA-CS aggregates all
    new = frames.iloc[:40]
    table = strategy(parse_variant("da-rb+"), smoke).update(ctx, it, new, "iter1")
    assert len(table) == len(d0) and (table["source"] == "iter1").sum() == 40
    assert len(dacs.update(ctx, it, new, "iter1")) == len(d0) + 40


def test_a_study_begun_on_the_old_weather_split_is_not_resumed_on_the_new_one(tmp_path):
    import dataclasses

    from urbandrive.algorithms.study import Study

    smoke = load_preset("smoke")
    Study(smoke, tmp_path / "new", progress=False)
    Study(smoke, tmp_path / "new", resume=True, progress=False)  # one of this version resumes
    saved = json.loads((tmp_path / "new" / "study.json").read_text())
    assert saved["condition_weathers"] == {"train": ["clear_noon", "wet_noon", "hard_rain_noon", "clear_sunset"],
                                           "ntw": list(smoke.weather_lists()["ntw"])}
    old = tmp_path / "old"
    old.mkdir()
    config = dataclasses.asdict(smoke)
    for key in ("weathers", "weathers_per_route"):
        config.pop(key)
    (old / "study.json").write_text(json.dumps(config))
    with pytest.raises(UrbanDriveError, match="begun on the weather split before CARLA 0.8.4's"):
        Study(smoke, old, resume=True, progress=False)
