"""No silent success (issue 59): training that diverges, resumes that change their settings, labels
nobody checks, values that mean nothing, tracebacks - each refused with one line naming the fix,
through the real CLI on a real (small) store, real torch checkpoints and real files."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from cli_checks import copy_store, refused
from urbandrive.cli import main
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.store import EpisodeStore
from urbandrive.rollouts.drivers import ExpertFactory


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bad2") / "store"
    collect(CollectConfig(town="town01", weathers=("clear_noon",), density="empty", frames=120, every=4, seed=5,
                          min_route=100.0, max_route=180.0), ExpertFactory("expert"), out, workers=1, progress=False,
            driver_spec="expert")
    assert len(EpisodeStore.open(out).episodes()) >= 2
    return out


@pytest.fixture(scope="module")
def run(store, tmp_path_factory) -> Path:
    """A finished 2-step training run on ``store``."""
    out = tmp_path_factory.mktemp("bad2run") / "run"
    assert main(train_args(store, out)) == 0
    return out


def train_args(store: Path, out: Path, *extra) -> list[str]:
    return [str(a) for a in ["train", "--data", store, "--out", out, "--steps", "2", "--batch-size", "8",
                             "--no-progress", *extra]]


def rewrite_index(store: Path, episode: str, columns: dict) -> None:
    """Set ``columns`` (name: value or callable of the old column) in ``episode``'s index file."""
    path = store / "index" / f"{episode}.parquet"
    rows = pd.read_parquet(path)
    for name, value in columns.items():
        rows[name] = value(rows[name]) if callable(value) else value
    rows.to_parquet(path, index=False)


# ------------------------------------------------------------------ 1. training that does not succeed
@pytest.mark.parametrize("flag, value", [("--braking-weight", "inf"), ("--braking-weight", "nan"),
                                         ("--turning-weight", "1e300"), ("--unseen-foe-weight", "nan"),
                                         ("--lr", "nan"), ("--standstill-keep", "nan"), ("--ema", "nan"),
                                         ("--command-balance", "nan"), ("--control-weights", "inf,1,1"),
                                         ("--seed", "-1"), ("--batch-size", "100000000")])
def test_training_settings_that_mean_nothing_are_refused(flag, value, store, tmp_path, capsys):
    refused(capsys, train_args(store, tmp_path / "r", flag, value), flag.removeprefix("--").replace("-", "_"))
    assert not (tmp_path / "r").exists()


@pytest.mark.slow
def test_a_diverging_run_stops_naming_the_step_the_store_and_the_flag(store, tmp_path, capsys):
    out = tmp_path / "r"
    line = refused(capsys, train_args(store, out, "--lr", "1e30"), "diverged", "at step", str(store), "--lr",
                   "data check")
    assert "not finite" in line
    assert not (out / "policy.pt").exists() and not (out / "last.pt").exists()  # nothing that looks finished
    assert (out / "diverged.json").is_file()
    assert main(train_args(store, out)) == 0  # nothing was kept of it: the same --out trains afresh
    assert not (out / "diverged.json").exists() and (out / "policy.pt").is_file()


def test_init_from_a_checkpoint_with_nan_weights_is_refused(run, store, tmp_path, capsys):
    payload = torch.load(run / "policy.pt", weights_only=True)
    name = next(k for k, v in payload["state_dict"].items() if v.is_floating_point())
    payload["state_dict"][name] = torch.full_like(payload["state_dict"][name], float("nan"))
    torch.save(payload, tmp_path / "nan.pt")
    refused(capsys, train_args(store, tmp_path / "r", "--init", tmp_path / "nan.pt"), "nan.pt", "NaN or inf",
            "train the policy again")
    assert not (tmp_path / "r" / "policy.pt").exists()


# ------------------------------------------------------------------ 2. a resume with other settings
@pytest.mark.parametrize("extra, words", [
    (["--lr", "1e-3"], ["train.lr", "0.0002 then, 0.001 now"]),
    (["--batch-size", "16"], ["train.batch_size"]),
    (["--steps", "4"], ["train.steps"]),
    (["--braking-weight", "2"], ["train.braking_weight"]),
    (["--width", "8"], ["policy.width"]),
    (["--augment"], ["train.augment"]),
])
def test_a_resume_with_another_setting_is_refused_naming_it(extra, words, run, store, capsys):
    before = (run / "train.json").read_text()
    refused(capsys, [*train_args(store, run, *extra), "--resume"], "other settings", *words)
    assert (run / "train.json").read_text() == before  # the run's record is left as it was


def test_a_resume_on_other_data_is_refused_and_the_same_one_returns(run, store, tmp_path, capsys):
    fewer = copy_store(store, tmp_path / "fewer")
    EpisodeStore.open(fewer).remove_episode(EpisodeStore.open(fewer).episodes()[0])
    refused(capsys, [*train_args(fewer, run), "--resume"], "training data")
    refused(capsys, [*train_args(store, run, "--init", run), "--resume"], "init")
    before = {p.name: p.read_bytes() for p in run.iterdir() if p.is_file()}
    assert main([*train_args(store, run), "--resume", "--device", "cpu"]) == 0  # where it runs may change
    assert {p.name: p.read_bytes() for p in run.iterdir() if p.is_file() and p.name != "train.json"} == {
        k: v for k, v in before.items() if k != "train.json"}


def test_a_damaged_train_json_on_resume_is_named(run, store, tmp_path, capsys):
    broken = tmp_path / "run"
    shutil.copytree(run, broken)
    (broken / "train.json").write_bytes(b"\xff\xfe{not json")
    refused(capsys, [*train_args(store, broken), "--resume"], "train.json", "damaged")


# ------------------------------------------------------------------ 3. labels and index files
@pytest.mark.parametrize("column, value, words", [
    ("expert_steer", 1e6, ["expert_steer outside [-1, 1]"]),
    ("expert_brake", -50.0, ["expert_brake outside [0, 1]"]),
    ("command", 9, ["command not one of 0..3"]),
    ("speed", float("nan"), ["speed not finite"]),
    ("throttle", float("nan"), ["throttle outside [0, 1]"]),
])
def test_labels_out_of_range_are_found_refused_by_training_and_repaired(column, value, words, store, tmp_path,
                                                                        capsys):
    bad = copy_store(store, tmp_path / "s")
    first, *rest = EpisodeStore.open(bad).episodes()
    rewrite_index(bad, first, {column: lambda old: old.where(old.index != 3, value)})
    assert main(["data", "check", str(bad)]) == 1
    out = capsys.readouterr().out
    assert "BAD" in out and f"episode {first}" in out and all(w in out for w in words), out
    refused(capsys, train_args(bad, tmp_path / "r"), f"episode {first}", *words, "data check", "--repair")
    assert main(["data", "check", str(bad), "--repair"]) == 0
    assert "removed 1 episode(s)" in capsys.readouterr().out
    assert EpisodeStore.open(bad).episodes() == rest
    assert main(["data", "check", str(bad)]) == 0


def test_an_index_file_naming_another_episode_is_found_and_repaired(store, tmp_path, capsys):
    bad = copy_store(store, tmp_path / "s")
    a, b, *_ = EpisodeStore.open(bad).episodes()
    rewrite_index(bad, a, {"episode": b})
    refused(capsys, train_args(bad, tmp_path / "r"), f"names episode {b}", "--repair")
    assert main(["data", "check", str(bad)]) == 1
    assert f"index rows name episode {b}, not {a}" in capsys.readouterr().out
    assert main(["data", "check", str(bad), "--repair"]) == 0
    assert a not in EpisodeStore.open(bad).episodes() and main(["data", "check", str(bad)]) == 0


def test_a_zero_row_index_file_is_reported_counted_and_repaired(store, tmp_path, capsys):
    bad = copy_store(store, tmp_path / "s")
    first = EpisodeStore.open(bad).episodes()[0]
    path = bad / "index" / f"{first}.parquet"
    pd.read_parquet(path).iloc[:0].to_parquet(path, index=False)
    assert main(["data", "info", str(bad), "--json"]) == 0
    info = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert info["skipped"]["empty_index_files"] == 1
    assert main(["data", "check", str(bad)]) == 1
    assert "no rows" in capsys.readouterr().out
    assert main(["data", "check", str(bad), "--repair"]) == 0
    assert first not in EpisodeStore.open(bad).episodes()
    assert main(["data", "check", str(bad)]) == 0


def test_learner_frames_without_an_expert_label_are_not_bad_labels(store):
    from urbandrive.data.inspect import bad_labels

    rows = EpisodeStore.open(store).index().assign(expert_steer=np.nan, learner_brake=np.nan)
    bad, why = bad_labels(rows)
    assert not bad.any() and not why


# ------------------------------------------------------------------ 4. no worker outlives its caller
def _children(pid: int) -> list[int]:
    """Every descendant of ``pid`` now (from /proc: no psutil)."""
    kids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            if ppid == pid:
                kids.append(int(entry.name))
    return [d for k in kids for d in (k, *_children(k))]


def _running(pid: int) -> bool:
    try:
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads processes from /proc")
@pytest.mark.parametrize("how, command", [
    ("SIGTERM", "collect"), ("SIGKILL", "collect"),
    # a policy's lockstep workers (they also end on their pipe's EOF: a guard)
    ("SIGTERM", "evaluate"), ("SIGKILL", "evaluate"),
])
def test_a_killed_command_leaves_no_worker_behind(how, command, request, tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    err = tmp_path / "err.txt"
    argv = (["collect", "--frames", "20000", "--every", "1", "--density", "empty", "--weathers", "clear_noon",
             "--workers", "2", "--out", str(tmp_path / "store")] if command == "collect" else
            ["evaluate", "--driver", f"policy:{request.getfixturevalue('run')}", "--envs", "2", "--conditions", "train",
             "--routes", "6", "--density", "empty", "--out", str(tmp_path / "ev")])
    with err.open("w") as stderr:
        proc = subprocess.Popen([sys.executable, "-m", "urbandrive.cli", *argv, "--no-progress"], stderr=stderr)
    family: list[int] = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len(_children(proc.pid)) < 4:  # the fork server, its resource
            time.sleep(0.5)  # tracker and 2 workers
        time.sleep(2.0)  # the workers drive
        family = _children(proc.pid)
        assert len(family) >= 3 and proc.poll() is None, (family, err.read_text())
        os.kill(proc.pid, getattr(signal, how))
        code = proc.wait(timeout=30)
        left = family
        for _ in range(20):
            left = [p for p in family if _running(p)]
            if not left:
                break
            time.sleep(0.5)
        assert not left, f"{how}: processes {left} outlived their caller"
        if how == "SIGTERM":
            assert code == 143 and "terminated (SIGTERM)" in err.read_text() and "Traceback" not in err.read_text()
    finally:
        proc.kill()
        for p in family:  # whatever the assertion found left, so that a failure leaves no orphan either
            if _running(p):
                os.kill(p, signal.SIGKILL)


# ------------------------------------------------------------------ 5. values that mean nothing
@pytest.mark.parametrize("argv, words", [
    (["--set", "timeout_cap=nan"], ["timeout_cap nan"]),
    (["--set", "onpolicy_cap=inf"], ["onpolicy_cap inf"]),
    (["--set", "train.val_share=1.5"], ["val_share 1.5"]),
    (["--set", "train.plateau_factor=-3"], ["plateau_factor -3"]),
    (["--set", "train.early_stop=-1"], ["early_stop -1"]),
    (["--set", "data.density=nonsense"], ["density 'nonsense'"]),
    (["--set", "data.image_size=10000"], ["image_size 10000"]),
    (["--set", "gate.steer=nan"], ["takeover gate"]),
    (["--set", "iter_epochs=nan"], ["iter_epochs", "nan"]),
    (["--set", "eval_density=foggy"], ["eval_density 'foggy'"]),
    (["--set", "workers=100000000"], ["workers 100000000"]),
    (["--set", "seed=-1"], ["seed -1"]),
    (["--set", "policy.dropout=5"], ["dropout 5"]),
    (["--set", "policy.dropout=nan"], ["dropout nan"]),
    (["--rate", "train_samples_per_s=-100"], ["train_samples_per_s=-100"]),
    (["--rate", "train_samples_per_s=nan"], ["train_samples_per_s=nan"]),
    (["--rate", "train_samples_per_s=0"], ["train_samples_per_s=0"]),
    (["--rate", "sim_steps_per_s_per_core=inf"], ["sim_steps_per_s_per_core=inf"]),
])
def test_study_values_that_mean_nothing_are_refused(argv, words, capsys):
    refused(capsys, ["study", "--preset", "smoke", "--estimate", *argv], *words)


@pytest.mark.parametrize("argv, words", [
    (["collect", "--hours", "nan"], ["--hours nan"]),
    (["collect", "--hours", "inf"], ["--hours inf"]),
    (["collect", "--hours", "-1"], ["--hours -1"]),
    (["collect", "--frames", "10", "--seed", "-1"], ["--seed -1"]),
    (["collect", "--frames", "10", "--image-size", "10000"], ["image_size 10000", "16..512"]),
    (["collect", "--frames", "10", "--view-ahead", "nan"], ["view_ahead nan"]),
    (["collect", "--frames", "10", "--view-ahead", "inf"], ["view_ahead inf"]),
    (["collect", "--frames", "10", "--trail", "nan"], ["trail nan"]),
    (["collect", "--frames", "10", "--recovery-views", "1", "--recovery-lateral", "nan"], ["lateral nan"]),
    (["collect", "--frames", "10", "--density", "nonsense"], ["density 'nonsense'"]),
    (["collect", "--frames", "10", "--max-route", "inf"], ["--max-route inf"]),
    (["collect", "--frames", "10", "--min-route", "nan"], ["--min-route nan"]),
    (["collect", "--frames", "10", "--workers", "100000"], ["--workers 100000", "per core"]),
    (["collect", "--frames", "10", "--driver", "expert+gaussian:1e300,1,1"], ["covariance", "at most 4"]),
    (["evaluate", "--workers", "100000"], ["--workers 100000"]),
    (["evaluate", "--envs", "100000"], ["--envs 100000"]),
    (["evaluate", "--seed", "-1"], ["--seed -1"]),
    (["evaluate", "--blocked", "nan"], ["blocked limit nan"]),
    (["evaluate", "--blocked", "-5"], ["blocked limit -5"]),
    (["evaluate", "--groups", "0"], ["--groups 0", "1..--envs"]),
    (["evaluate", "--envs", "4", "--groups", "5"], ["--groups 5"]),
    (["drive", "--seed", "-1"], ["--seed -1"]),
])
def test_run_values_that_mean_nothing_are_refused_before_any_work(argv, words, tmp_path, capsys):
    out = tmp_path / ("ep.gif" if argv[0] == "drive" else "out")
    refused(capsys, [*argv, "--out", out], *words)
    assert not out.exists()


def test_a_ray_address_where_nothing_listens_exits_2_within_seconds(tmp_path, capsys):
    import socket
    import time

    pytest.importorskip("ray")
    with socket.socket() as probe:  # a port on 127.0.0.1 that nothing listens on once closed
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    t0 = time.monotonic()
    refused(capsys, ["collect", "--frames", "5", "--backend", "ray", "--ray-address", f"127.0.0.1:{port}",
                     "--out", tmp_path / "s"], f"127.0.0.1:{port}", "ray start --head")
    assert time.monotonic() - t0 < 30
    refused(capsys, ["collect", "--frames", "5", "--backend", "ray", "--ray-address", "nowhere", "--out",
                     tmp_path / "s"], "HOST:PORT")


# ------------------------------------------------------------------ 6. one line, not a traceback
def test_a_preset_that_is_not_utf8_is_named(tmp_path, capsys):
    preset = tmp_path / "p.toml"
    preset.write_bytes("iterations = 2\n# café\n".encode("latin-1"))
    refused(capsys, ["study", "--preset", preset, "--estimate"], "p.toml", "not UTF-8")


@pytest.mark.parametrize("change, words", [
    (lambda p: p["policy"].update(colour="red"), ["unknown key(s) colour"]),
    (lambda p: p["policy"].update(width=8), ["do not fit its policy config"]),
    (lambda p: p["state_dict"].pop(next(iter(p["state_dict"]))), ["do not fit its policy config"]),
    (lambda p: p.update(policy=[1, 2]), ["not tables"]),
    (lambda p: p["policy"].update(blocks="many"), ["blocks"]),
])
def test_a_checkpoint_whose_config_does_not_fit_is_named(change, words, run, store, tmp_path, capsys):
    payload = torch.load(run / "policy.pt", weights_only=True)
    change(payload)
    torch.save(payload, tmp_path / "odd.pt")
    refused(capsys, train_args(store, tmp_path / "r", "--init", tmp_path / "odd.pt"), "odd.pt", *words)


def test_a_damaged_evaluation_json_on_resume_is_named(tmp_path, capsys):
    out = tmp_path / "ev"
    out.mkdir()
    (out / "episodes.partial.jsonl").write_text("")
    for garbage in (b"{\"driver\": ", b"\x80\x81 not text", b"[1, 2]"):
        (out / "evaluation.json").write_bytes(garbage)
        refused(capsys, ["evaluate", "--conditions", "train", "--routes", "1", "--density", "empty", "--out", out,
                         "--resume", "--no-progress"], "evaluation.json", "damaged", "--out")


def test_report_on_a_folder_with_a_garbage_results_file_is_named(tmp_path, capsys):
    run = tmp_path / "study"
    run.mkdir()
    (run / "study.json").write_text(json.dumps({"name": "x", "conditions": ["train"]}))
    (run / "results.parquet").write_bytes(b"PAR1 garbage")
    refused(capsys, ["report", run, "--out", tmp_path / "rep"], "results.parquet", "damaged", "--resume")
    pd.DataFrame({"x": [1]}).to_parquet(run / "results.parquet")
    refused(capsys, ["report", run, "--out", tmp_path / "rep"], "not a study's results table")
    (run / "study.json").write_text("{")
    refused(capsys, ["report", run, "--out", tmp_path / "rep"], "study.json", "damaged")


def test_a_full_disk_says_where_and_that_resume_continues(tmp_path):
    from urbandrive.errors import UrbanDriveError
    from urbandrive.files import atomic_write, temp_path

    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    target = tmp_path / "summary.json"
    target.write_text("before")

    def write(tmp: Path) -> None:  # the kernel's own ENOSPC: /dev/full refuses every write
        tmp.write_text("half")
        with open("/dev/full", "w") as full:
            full.write("x" * 10_000)
            full.flush()

    with pytest.raises(UrbanDriveError, match=rf"no space left on the disk of {tmp_path} .*--resume"):
        atomic_write(target, write)
    assert target.read_text() == "before" and not temp_path(target).exists()


@pytest.mark.slow
def test_a_run_that_diverges_after_an_epoch_is_marked_so_its_earlier_policy_is_not_taken_for_it(store, tmp_path,
                                                                                               capsys):
    from urbandrive.policy.checkpoint import read_checkpoint

    out = tmp_path / "r"
    args = [str(a) for a in ["train", "--data", store, "--out", out, "--batch-size", "8", "--no-progress"]]
    assert main([*args, "--epochs", "1"]) == 0
    # that run killed after epoch 1 of 2 with its weights gone to NaN in it: resumed, its loss is NaN
    settings = json.loads((out / "train.json").read_text())
    settings["train"]["epochs"] = 2
    (out / "train.json").write_text(json.dumps(settings))
    last = torch.load(out / "last.pt", weights_only=True)
    name = next(k for k, v in last["model"].items() if v.is_floating_point() and "weight" in k)
    last["model"][name] = torch.full_like(last["model"][name], float("nan"))
    torch.save(last, out / "last.pt")
    refused(capsys, [*args, "--epochs", "2", "--resume"], "diverged", "at step")
    assert (out / "diverged.json").is_file() and (out / "policy.pt").is_file()  # epoch 1's, kept
    refused(capsys, ["evaluate", "--driver", f"policy:{out}", "--routes", "1", "--out", tmp_path / "ev"],
            "diverged", "policy.pt")
    refused(capsys, [*args, "--epochs", "2", "--resume"], "diverged", "new --out")
    assert read_checkpoint(out / "policy.pt")["epoch"] == 1  # the file itself, asked for by name, still loads


@pytest.mark.slow
def test_a_collection_that_fills_its_disk_says_so_and_resumes_once_there_is_space(tmp_path, capsys):
    """A real full disk: a 32 KiB tmpfs (root only), grown once the collection has stopped."""
    import os
    import subprocess

    disk = tmp_path / "disk"
    disk.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=32k", "tmpfs", str(disk)],
                                           capture_output=True).returncode:
        pytest.skip("needs root to mount a small tmpfs")
    try:
        argv = ["collect", "--frames", "150", "--every", "1", "--density", "empty", "--weathers", "clear_noon",
                "--min-route", "100", "--max-route", "180", "--workers", "1", "--no-progress", "--out", disk / "s"]
        line = refused(capsys, argv, "no space left on the disk of", str(disk / "s"), "--resume")
        assert "Traceback" not in line
        subprocess.run(["mount", "-o", "remount,size=64m", str(disk)], check=True)
        assert main([str(a) for a in [*argv, "--resume"]]) == 0, capsys.readouterr().err
        assert main(["data", "check", str(disk / "s")]) == 0
    finally:
        subprocess.run(["umount", str(disk)], capture_output=True)


def test_ray_address_auto_without_a_cluster_exits_2(tmp_path, capsys):
    pytest.importorskip("ray")
    import os

    if os.environ.get("RAY_ADDRESS") or Path("/tmp/ray/ray_current_cluster").exists():
        pytest.skip("a Ray cluster was started on this machine")
    refused(capsys, ["collect", "--frames", "5", "--backend", "ray", "--ray-address", "auto", "--out", tmp_path / "s"],
            "--ray-address auto", "no Ray cluster", "ray start --head")


def test_damaged_store_files_are_named_and_a_damaged_drop_note_repaired(store, tmp_path, capsys):
    utf = copy_store(store, tmp_path / "utf")
    (utf / "store.json").write_bytes(b"\xff\xfe\x00")
    refused(capsys, ["data", "info", utf], "store.json", "corrupt")
    noted = copy_store(store, tmp_path / "noted")
    kept = EpisodeStore.open(noted).episodes()
    (noted / "index" / "000099.dropped.json").write_text("{garbage")
    refused(capsys, ["data", "info", noted], "000099.dropped.json", "data check", "--repair")
    assert main(["data", "check", str(noted)]) == 1
    assert "drop note is damaged" in capsys.readouterr().out
    assert main(["data", "check", str(noted), "--repair"]) == 0
    assert EpisodeStore.open(noted).episodes() == kept and main(["data", "info", str(noted)]) == 0


@pytest.mark.parametrize("text, words", [
    ("[data]\nweathers = 5\n", ["weathers = 5"]),
    ("conditions = 5\n", ["conditions = 5", "list"]),
    ("variants = 7\n", ["variants = 7"]),
])
def test_preset_values_of_the_wrong_shape_are_named(text, words, tmp_path, capsys):
    preset = tmp_path / "p.toml"
    preset.write_text(text)
    refused(capsys, ["study", "--preset", preset, "--estimate"], *words)
