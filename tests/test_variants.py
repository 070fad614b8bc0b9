"""The variant registry: what `study --list` shows is what is registered, a variant defined in this file
registers and runs through a smoke-scale study, and DAgger's beta follows its schedule."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import pandas as pd
import pytest

from urbandrive.algorithms.cost import work
from urbandrive.algorithms.preset import load_preset
from urbandrive.algorithms.strategies import registry
from urbandrive.algorithms.strategies.base import Cost, Strategy
from urbandrive.algorithms.strategies.dagger import BetaSchedule, DAgger
from urbandrive.algorithms.strategies.registry import bases, kinds, register
from urbandrive.algorithms.variants import parse_variant
from urbandrive.cli import main
from urbandrive.errors import UrbanDriveError


@dataclass(frozen=True)
class EveryNthSettings:  # the README's example, "Adding a variant"
    every: int = 2  # keep one on-policy frame in this many

    def __post_init__(self):
        if not 1 <= self.every <= 1000:
            raise UrbanDriveError(f"every {self.every}: a whole number in 1..1000")


class EveryNth(DAgger):
    kind = "nth"
    bases = {"nth-dagger": "every N-th on-policy frame, aggregated"}
    cost = Cost(shares_first=True)
    Settings = EveryNthSettings

    def keep(self, ctx, it, candidates, sel):
        return candidates.iloc[::self.settings.every]


@pytest.fixture
def every_nth(monkeypatch) -> type[Strategy]:
    """EveryNth registered for this test only (the registry as it was comes back after it)."""
    monkeypatch.setattr(registry, "REGISTRY", dict(registry.REGISTRY))
    return register(EveryNth)


def test_the_registry_holds_every_variant_study_list_shows(capsys):
    assert main(["study", "--list"]) == 0
    text = capsys.readouterr().out
    listed = text[text.index("variants ("):text.index("criteria of")].splitlines()[1:]
    assert [line.split()[0] for line in listed] == list(bases())
    assert set(bases()) == {"cilrs", "dart", "dagger", "hg-dagger", "safe-dagger", "smile", "da-cs", "da-rb"}
    assert [k for k, cls in kinds().items() if not cls.iterative] == ["bc"]
    assert {parse_variant(base).kind for base in bases()} == set(kinds())  # each kind runs a base


def test_a_registered_variant_is_parsed_configured_and_costed(every_nth):
    v = parse_variant("NTH-DAgger+(e)")
    assert (v.name, v.kind, v.trained, v.iterative) == ("nth-dagger+(e)", "nth", "nth-dagger+", True)
    config = load_preset("smoke", ["variants=dagger+,nth-dagger+", "nth.every=3"])
    assert config.table("nth") == EveryNthSettings(3) and load_preset("smoke").table("nth").every == 2
    with pytest.raises(UrbanDriveError, match=r"\[nth\] 'evry=3': unknown key\(s\) evry"):
        load_preset("smoke", ["nth.evry=3"])
    with pytest.raises(UrbanDriveError, match=r"smoke.toml \[nth\]: every 0: a whole number"):
        load_preset("smoke", ["nth.every=0"])
    # iteration 1 of both reads DAgger's rollouts of policy 0 (shares_first); later ones are each its own
    assert work(config)["policy_frames"] == (1 + 2 * (config.iterations - 1)) * config.onpolicy_frames
    with pytest.raises(UrbanDriveError, match="must be new"):
        register(type("Again", (DAgger,), {"kind": "again", "bases": {"nth-dagger": "taken"}}))
    plain = register(type("Plain", (DAgger,), {"kind": "plain", "bases": {"plain-dagger": "DAgger's keep"}}))
    assert dataclasses.fields(plain.Settings) == () and "plain" not in load_preset("smoke").kinds  # not [dagger]'s
    with pytest.raises(UrbanDriveError, match="Settings must be a dataclass"):
        register(type("Loose", (DAgger,), {"kind": "loose", "bases": {"loose": "x"}, "Settings": dict}))


def test_flat_keys_of_a_kind_read_into_its_table_and_unknown_ones_are_refused(tmp_path):
    flat = load_preset("smoke", ["target_share=0.2", "beta=0.5", "smile_rate=0.4", "safety_steps=9"])
    nested = load_preset("smoke", ["critical.target_share=0.2", "dagger.beta=0.5", "smile.rate=0.4", "safe.steps=9"])
    assert flat.kinds == nested.kinds and flat.table("critical").target_share == 0.2
    assert load_preset("smoke").table("critical").unc_passes == 10  # smoke.toml's flat unc_passes
    (tmp_path / "twice.toml").write_text('beta = 0.5\n[dagger]\nbeta = 0.3\n')
    with pytest.raises(UrbanDriveError, match=r"beta is \[dagger\] beta; give it once"):
        load_preset(str(tmp_path / "twice.toml"))
    (tmp_path / "typo.toml").write_text('[critical]\ntarget = 0.2\n')
    with pytest.raises(UrbanDriveError, match=r"typo.toml \[critical\]: unknown key\(s\) target; valid keys are "
                                              "target_share, floor_share, unc_passes"):
        load_preset(str(tmp_path / "typo.toml"))
    with pytest.raises(UrbanDriveError, match=r"\[critical\]: need 0 < floor_share < target_share < 1"):
        load_preset("smoke", ["critical.target_share=0.01"])
    with pytest.raises(UrbanDriveError, match=r"kinds is not a key; each kind's keys are its own table \(\[dagger\]"):
        load_preset("smoke", ["kinds=x"])


def test_dagger_beta_follows_its_schedule():
    assert [BetaSchedule()(i) for i in (1, 2, 5)] == [0.0, 0.0, 0.0]  # the default: the learner drives
    assert [BetaSchedule(0.5)(i) for i in (1, 2, 5)] == [0.5, 0.5, 0.5]
    linear = BetaSchedule(1.0, "linear", rampdown=2)
    assert [linear(i) for i in (1, 2, 3, 4)] == [1.0, 0.5, 0.0, 0.0]
    exponential = BetaSchedule(0.8, "exponential", decay=0.5)
    assert [exponential(i) for i in (1, 2, 3)] == pytest.approx([0.8, 0.4, 0.2])
    with pytest.raises(UrbanDriveError, match="1 and on"):
        linear(0)
    config = load_preset("smoke", ["dagger.beta=0.6", "dagger.schedule=exponential", "dagger.decay=0.5"])
    assert config.table("dagger")(3) == pytest.approx(0.15)
    with pytest.raises(UrbanDriveError, match=r"\[dagger\]: schedule 'cosine': choose from constant, linear"):
        load_preset("smoke", ["dagger.schedule=cosine"])


@pytest.mark.slow
def test_a_variant_defined_in_a_test_runs_through_a_smoke_study(every_nth, tmp_path):
    """Two iterations of nth-dagger+ with beta 0.5 falling linearly to 0: iteration 1 drives the shared
    rollouts of policy 0 with the expert on half the steps, iteration 2 its own without it, and each keeps
    every third frame."""
    out = tmp_path / "nth"
    args = ["study", "--preset", "smoke", "--set", "variants=cilrs+,nth-dagger+", "--set", "nth.every=3",
            "--set", "dagger.beta=0.5", "--set", "dagger.schedule=linear", "--set", "dagger.rampdown=1",
            "--set", "conditions=train", "--set", "onpolicy_frames=150", "--set", "data.frames=200",
            "--out", str(out), "--report-dir", str(tmp_path / "r"), "--no-progress"]
    assert main(args) == 0
    its = pd.read_parquet(out / "iterations.parquet").set_index(["variant", "iteration"])
    d0 = its.loc[("nth-dagger+", 0), "train_frames"]
    one, two = its.loc[("nth-dagger+", 1)], its.loc[("nth-dagger+", 2)]
    assert one["train_frames"] == d0 + math.ceil(one["frames"] / 3)
    assert two["train_frames"] == one["train_frames"] + math.ceil(two["frames"] / 3)
    assert 0.3 < one["expert_share"] < 0.7 and two["expert_share"] == 0  # beta 0.5, then 0
    rollouts = {p.name for p in (out / "rollouts").iterdir()}
    assert rollouts == {"cilrs+-s0-onpolicy-beta0.5", "nth-dagger+-s0-i1-onpolicy"}
    results = pd.read_parquet(out / "results.parquet")
    assert set(zip(results["variant"], results["iteration"])) == {
        ("expert", -1), ("cilrs+", 0), ("nth-dagger+", 0), ("nth-dagger+", 1), ("nth-dagger+", 2)}
    assert "nth-dagger+" in (tmp_path / "r" / "report.md").read_text()


def test_a_study_begun_with_the_kinds_keys_flat_resumes_with_the_same_values(tmp_path):
    import json

    from urbandrive.algorithms.study import Study

    smoke = load_preset("smoke", ["critical.target_share=0.2"])
    Study(smoke, tmp_path / "flat", progress=False)
    path = tmp_path / "flat" / "study.json"
    saved = json.loads(path.read_text())
    kinds = saved.pop("kinds")  # as a study.json of the version before the kinds had tables
    saved.update(target_share=kinds["critical"]["target_share"], floor_share=kinds["critical"]["floor_share"],
                 unc_passes=kinds["critical"]["unc_passes"], beta=kinds["dagger"]["beta"],
                 safety_steps=kinds["safe"]["steps"], smile_rate=kinds["smile"]["rate"], dart_trace=kinds["dart"]["trace"])
    path.write_text(json.dumps(saved))
    Study(smoke, tmp_path / "flat", resume=True, progress=False)
    path.write_text(json.dumps({**saved, "target_share": 0.3}))
    with pytest.raises(UrbanDriveError, match=r"other settings \(kinds differ\)"):
        Study(smoke, tmp_path / "flat", resume=True, progress=False)
