"""Bad input gets one line naming it and the fix, exit 2, and changes no earlier result: every case of
the careless-user review, through the real CLI on a real (small) store, then a fuzz of the CLI."""

from __future__ import annotations

import json
import random
import shutil
from pathlib import Path

import pytest

from cameras import camera
from cli_checks import copy_store, refused
from urbandrive.cli import main, parser
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.store import EpisodeStore
from urbandrive.policy.config import BRAKE_GAIN
from urbandrive.rollouts.drivers import ExpertFactory

UNWRITABLE = Path("/sys/urbandrive-test/out")  # not writable even for root (Linux sysfs)


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bad") / "store"
    collect(CollectConfig(town="town01", weathers=("clear_noon",), density="empty", frames=120, every=4, seed=5,
                          min_route=100.0, max_route=180.0), ExpertFactory("expert"), out, workers=1, progress=False,
            driver_spec="expert")
    assert len(EpisodeStore.open(out).episodes()) >= 2
    return out


def evaluate_args(out: Path, *extra) -> list:
    return ["evaluate", "--conditions", "train", "--routes", "1", "--density", "empty", "--timeout-cap", "3",
            "--out", out, "--no-progress", *extra]


def test_a_finished_evaluation_is_never_overwritten_and_resumes_only_with_its_settings(tmp_path, capsys):
    out = tmp_path / "ev"
    assert main([str(a) for a in evaluate_args(out)]) == 0
    capsys.readouterr()
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    refused(capsys, evaluate_args(out), "finished evaluation", "--out")
    refused(capsys, evaluate_args(out, "--resume", "--seed", "4"), "other settings", "episodes")
    refused(capsys, [*evaluate_args(out, "--resume")[:-2], "--driver", "expert+triangular", "--no-progress",
                     "--resume"], "driver")
    assert main([str(a) for a in evaluate_args(out, "--resume")]) == 0  # the same settings: returned as it is
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    # an interrupted one: resumed with other settings is refused, its log left as it was
    (out / "summary.json").unlink()
    (out / "episodes.partial.jsonl").write_text("")
    refused(capsys, [*evaluate_args(out, "--resume")[:-1], "--timeout-cap", "4", "--resume"], "timeout_cap")
    assert (out / "episodes.partial.jsonl").read_text() == ""


def test_an_evaluation_begun_before_a_camera_key_existed_resumes_as_drawn_with_its_default(tmp_path):
    """evaluation.json of a policy's evaluation records its camera; one written before ``trail`` and
    ``walker_size`` existed resumes with their defaults and is refused with other values."""
    from urbandrive.benchmark.evaluate import SETTINGS, _check_settings
    from urbandrive.errors import UrbanDriveError
    from urbandrive.policy.checkpoint import CAMERA_DEFAULTS

    old = camera("image_size", "view_ahead", "view_behind", "supersample")
    settings = {"driver": "policy:run", "density": "empty", "timeout_cap": 0.0, "episodes": []}
    (tmp_path / SETTINGS).write_text(json.dumps({**settings, "camera": old}))
    now = {**old, "trail": CAMERA_DEFAULTS["trail"], "walker_size": CAMERA_DEFAULTS["walker_size"]}
    _check_settings(tmp_path, {**settings, "camera": now})
    with pytest.raises(UrbanDriveError, match="camera differ"):
        _check_settings(tmp_path, {**settings, "camera": {**now, "walker_size": 2.0}})


def test_an_evaluation_begun_before_route_sets_existed_resumes_on_the_benchmark_routes(tmp_path):
    import dataclasses

    from urbandrive.benchmark.evaluate import SETTINGS, _check_settings
    from urbandrive.benchmark.protocol import episodes
    from urbandrive.errors import UrbanDriveError

    specs = [dataclasses.asdict(s) for s in episodes(["train"], routes=2)]
    old = [{k: v for k, v in s.items() if k != "route_set"} for s in specs]
    settings = {"driver": "expert", "density": "empty", "timeout_cap": 0.0, "camera": camera("image_size")}
    (tmp_path / SETTINGS).write_text(json.dumps({**settings, "episodes": old}))
    _check_settings(tmp_path, {**settings, "episodes": specs})
    val = [dataclasses.asdict(s) for s in episodes(["train"], routes=2, route_set="validation")]
    with pytest.raises(UrbanDriveError, match="episodes differ"):
        _check_settings(tmp_path, {**settings, "episodes": val})


def test_a_policy_evaluation_resumes_only_with_the_brake_gain_it_was_driven_with(tmp_path):
    """The driver's spec names a gain only when it is not the default, so evaluation.json records the
    gain itself: another one, or none recorded (an evaluation made before it was), is refused."""
    from urbandrive.benchmark.evaluate import SETTINGS, _check_settings
    from urbandrive.errors import UrbanDriveError

    settings = {"driver": "policy:run", "density": "empty", "timeout_cap": 0.0, "camera": camera("image_size"),
                "episodes": []}
    (tmp_path / SETTINGS).write_text(json.dumps({**settings, "brake_gain": BRAKE_GAIN}))
    _check_settings(tmp_path, {**settings, "brake_gain": BRAKE_GAIN})
    with pytest.raises(UrbanDriveError, match="brake_gain differ"):
        _check_settings(tmp_path, {**settings, "brake_gain": BRAKE_GAIN / 2})
    (tmp_path / SETTINGS).write_text(json.dumps(settings))
    with pytest.raises(UrbanDriveError, match="before urbandrive recorded the drive-time brake gain"):
        _check_settings(tmp_path, {**settings, "brake_gain": BRAKE_GAIN})


@pytest.mark.parametrize("argv, words", [
    (["evaluate", "--conditions", ","], ["no condition"]),
    (["evaluate", "--timeout-cap", "-5"], ["--timeout-cap -5"]),
    (["evaluate", "--envs", "0"], ["--envs"]),
    (["evaluate", "--envs", "-2"], ["--envs"]),
    (["evaluate", "--workers", "0"], ["--workers"]),
    (["drive", "--route", "-1"], ["--route -1", "0..24"]),
    (["drive", "--route", "99"], ["--route 99"]),
    (["drive", "--every", "0"], ["--every 0"]),
    (["study", "--estimate", "--cores", "0"], ["--cores 0"]),
    (["bench", "env", "--steps", "0"], ["--steps 0"]),
    (["collect", "--frames", "10", "--min-route", "300", "--max-route", "100"], ["--min-route"]),
    (["evaluate", "--town", "TMP"], ["folder with 0 .net.xml"]),
    (["evaluate", "--conditions", "nw,hard"], ["unknown condition", "'hard'", "hw, htw"]),
    (["evaluate", "--weathers", "nw:wet_sunset,sunny"], ["weathers of nw", "'sunny'", "valid weathers"]),
    (["evaluate", "--weathers", "nw:night"], ["weathers of nw", "night not of the 'new' split"]),
    (["evaluate", "--weathers", "wet_sunset"], ["CONDITION:WEATHER"]),
    (["evaluate", "--weathers", "rain:wet_sunset"], ["unknown condition", "rain"]),
    (["evaluate", "--weathers-per-route", "some"], ["weathers_per_route", "all"]),
    (["evaluate", "--route-set", "test"], ["unknown route set", "validation"]),
])
def test_bad_values_are_refused_before_any_work(argv, words, tmp_path, capsys):
    argv = [str(tmp_path) if a == "TMP" else a for a in argv]
    if argv[0] in ("evaluate", "collect"):
        argv += ["--out", str(tmp_path / "out")]
    if argv[0] == "drive":
        argv += ["--out", str(tmp_path / "ep.gif")]
    refused(capsys, argv, *words)
    assert not (tmp_path / "ep.gif").exists()


@pytest.mark.parametrize("extra, words", [
    (["--epochs", "0"], ["epochs 0"]),
    (["--epochs", "-1"], ["epochs -1"]),
    (["--steps", "-3"], ["steps -3"]),
    (["--batch-size", "0"], ["batch_size 0"]),
    (["--lr", "-1"], ["lr -1"]),
    (["--control-weights", "1,2"], ["--control-weights"]),
])
def test_bad_training_settings_are_refused(extra, words, store, tmp_path, capsys):
    refused(capsys, ["train", "--data", store, "--out", tmp_path / "run", *extra], *words)
    assert not (tmp_path / "run" / "policy.pt").exists()


def test_bad_training_data_is_refused(store, tmp_path, capsys):
    out = tmp_path / "run"
    refused(capsys, ["train", "--data", "", "--out", out], "--data", "store folders")
    refused(capsys, ["train", "--data", ",,", "--out", out], "--data")
    refused(capsys, ["train", "--data", f"{store},{store}/", "--out", out], "twice")
    refused(capsys, ["train", "--data", store, "--out", store / "run"], "inside the episode store")
    # a shard swapped with another episode's: the counts and checksums differ from the index
    swapped = copy_store(store, tmp_path / "swapped")
    a, b = EpisodeStore.open(swapped).episodes()[:2]
    shutil.copy(swapped / "shards" / f"{b}.shard", swapped / "shards" / f"{a}.shard")
    refused(capsys, ["train", "--data", swapped, "--out", out, "--steps", "2"], f"episode {a}", "data check")
    # flipped bytes inside a frame: the checksum says so before the first step
    flipped = copy_store(store, tmp_path / "flipped")
    shard = flipped / "shards" / f"{a}.shard"
    data = bytearray(shard.read_bytes())
    data[-40:-20] = bytes(x ^ 0xFF for x in data[-40:-20])
    shard.write_bytes(bytes(data))
    refused(capsys, ["train", "--data", flipped, "--out", out, "--epochs", "1"], "checksum")
    assert not out.exists() or not (out / "policy.pt").exists()


def test_a_deleted_index_file_is_reported_and_repaired(store, tmp_path, capsys):
    damaged = copy_store(store, tmp_path / "s")
    episodes = EpisodeStore.open(damaged).episodes()
    (damaged / "index" / f"{episodes[0]}.parquet").unlink()
    assert main(["data", "check", str(damaged)]) == 1
    out = capsys.readouterr().out
    assert "BAD" in out and "no index file" in out
    refused(capsys, ["train", "--data", damaged, "--out", tmp_path / "run"], "without an index file")
    assert main(["data", "check", str(damaged), "--repair"]) == 0
    assert not (damaged / "shards" / f"{episodes[0]}.shard").exists()
    assert main(["data", "check", str(damaged)]) == 0


def test_damaged_store_metadata_is_refused(store, tmp_path, capsys):
    listed = copy_store(store, tmp_path / "list")
    (listed / "store.json").write_text("[1, 2]")
    refused(capsys, ["data", "check", listed], "JSON object")
    no_env = copy_store(store, tmp_path / "noenv")
    meta = json.loads((no_env / "store.json").read_text())
    del meta["env"]
    (no_env / "store.json").write_text(json.dumps(meta))
    refused(capsys, ["data", "check", no_env], "'env' block")
    refused(capsys, ["train", "--data", no_env, "--out", tmp_path / "run"], "'env' block")


def test_damaged_checkpoints_are_refused(store, tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["train", "--data", str(store), "--out", str(run), "--steps", "2", "--no-progress"]) == 0
    last = (run / "last.pt").read_bytes()
    (run / "last.pt").write_bytes(last[: len(last) // 2])
    refused(capsys, ["train", "--data", store, "--out", run, "--steps", "4", "--resume", "--no-progress"],
            "last.pt", "not a readable torch file")
    (tmp_path / "weights.pt").write_text("not a state dict")
    refused(capsys, ["train", "--data", store, "--out", tmp_path / "r2", "--pretrained", tmp_path / "weights.pt"],
            "--pretrained", "not a readable torch state dict")


def test_a_refused_collection_leaves_nothing_behind_so_the_rerun_starts_clean(tmp_path, capsys):
    out = tmp_path / "c"
    refused(capsys, ["collect", "--frames", "10", "--min-route", "4000", "--max-route", "5000", "--workers", "1",
                     "--density", "empty", "--out", out, "--no-progress"], "no route of 4000-5000 m")
    assert not out.exists()


def test_a_renamed_store_resumes(store, tmp_path, capsys):
    moved = copy_store(store, tmp_path / "renamed")
    meta = json.loads((moved / "store.json").read_text())
    c = meta["collect"]
    argv = ["collect", "--driver", "expert", "--town", "town01", "--weathers", "clear_noon", "--density", "empty",
            "--frames", str(c["frames"]), "--every", "4", "--seed", "5", "--min-route", "100", "--max-route", "180",
            "--workers", "1", "--out", str(moved), "--resume", "--no-progress"]
    assert main(argv) == 0, capsys.readouterr().err
    assert EpisodeStore.open(moved).episodes() == EpisodeStore.open(store).episodes()


WRITING_COMMANDS = [["collect", "--frames", "5"], ["evaluate", "--routes", "1"], ["study", "--preset", "smoke"],
                    ["train", "--data", "STORE"]]
NO_SYSFS = pytest.mark.skipif(not UNWRITABLE.parent.parent.is_dir(), reason="no /sys here (Linux sysfs)")


@pytest.mark.parametrize("command", WRITING_COMMANDS)
def test_output_folders_blocked_by_a_file_are_refused(command, store, tmp_path, capsys):
    command = [str(store) if a == "STORE" else a for a in command]
    (tmp_path / "afile").write_text("")
    refused(capsys, [*command, "--out", tmp_path / "afile"], "a file is in the way")
    refused(capsys, [*command, "--out", tmp_path / "afile" / "x"], "is a file, not a folder")


@NO_SYSFS
@pytest.mark.parametrize("command", WRITING_COMMANDS)
def test_unwritable_output_folders_are_refused(command, store, capsys):
    command = [str(store) if a == "STORE" else a for a in command]
    refused(capsys, [*command, "--out", UNWRITABLE], "cannot write there")


@NO_SYSFS
def test_drive_refuses_an_unwritable_video_before_driving(capsys):
    refused(capsys, ["drive", "--density", "empty", "--out", UNWRITABLE / "x.gif"], "cannot write there")


def test_a_preset_value_of_the_wrong_type_is_named(tmp_path, capsys):
    preset = tmp_path / "p.toml"
    preset.write_text('iterations = "3"\n')
    refused(capsys, ["study", "--preset", preset, "--estimate"], "iterations = '3'", "whole number")
    preset.write_text("routes = 2.5\n")
    refused(capsys, ["study", "--preset", preset, "--estimate"], "routes", "whole number")


# ----------------------------------------------------------------------------------------------- fuzz
BAD_VALUES = ["-1", "0", "", ",", "nan", "inf", "-inf", "abc", "1e309", "3.5", "/nonexistent/x", "..", "99999"]
CHEAP = {  # a valid, cheap base per command: the fuzz changes one to three of its flags to bad values
    "evaluate": ["--conditions", "train", "--routes", "1", "--density", "empty", "--timeout-cap", "2",
                 "--workers", "1", "--envs", "1", "--no-progress"],
    "collect": ["--frames", "3", "--every", "1", "--density", "empty", "--min-route", "100", "--max-route", "180",
                "--workers", "1", "--weathers", "clear_noon", "--no-progress"],
    "train": ["--data", "STORE", "--steps", "1", "--batch-size", "4", "--no-progress"],
    "drive": ["--density", "empty", "--route", "0", "--every", "50"],
    "study": ["--estimate"],
}


def _flags(command: str) -> dict[str, object]:
    """The value-taking flags of ``command`` (their argparse actions) from the real parser."""
    sub = next(a for a in parser()._actions if a.dest == "command").choices[command]
    return {s: a for a in sub._actions for s in a.option_strings if s.startswith("--") and a.nargs is None}


@pytest.mark.slow
def test_fuzz_the_cli_raises_nothing_but_its_own_errors(store, tmp_path, capsys):
    rng = random.Random(0)
    done = 0
    for case in range(60):
        command = list(CHEAP)[case % len(CHEAP)]
        argv = [command, *[str(store) if a == "STORE" else a for a in CHEAP[command]]]
        flags = sorted(f for f in _flags(command) if f not in ("--out", "--backend", "--ray-address", "--preset"))
        for flag in rng.sample(flags, k=min(len(flags), rng.randint(1, 3))):
            argv += [flag, rng.choice(BAD_VALUES)]
        out = tmp_path / f"case{case}"
        argv += ["--out", str(out / ("ep.gif" if command == "drive" else "o"))]
        try:
            code = main(argv)
        except SystemExit as exc:  # argparse's own refusal of a value of the wrong type: exit 2
            code = exc.code
        err = capsys.readouterr().err
        assert code in (0, 1, 2), (argv, code, err)
        assert "Traceback" not in err, (argv, err)
        done += code == 0
    assert done < 60  # the bad values were refused at least somewhere


def test_a_store_whose_folder_name_holds_a_comma_is_one_store(store, tmp_path):
    from urbandrive.cli import _stores

    odd = copy_store(store, tmp_path / "run 3,final")
    assert _stores(str(odd)) == [odd]
    assert _stores(f"{store}, {tmp_path}") == [store, tmp_path]  # otherwise a comma separates stores


def test_repair_that_cannot_remove_a_file_says_so(store, tmp_path, capsys):
    damaged = copy_store(store, tmp_path / "s")
    ep = EpisodeStore.open(damaged).episodes()[0]
    shard = damaged / "shards" / f"{ep}.shard"
    shard.unlink()
    shard.mkdir()  # a folder where the shard should be: unreadable, and unlink cannot remove it
    (shard / "keep").write_text("")
    refused(capsys, ["data", "check", damaged, "--repair"], "--repair cannot remove", "writable")
    assert (shard / "keep").exists()


def test_a_garbage_network_is_named_with_what_is_wrong(tmp_path, capsys):
    net = tmp_path / "junk.net.xml"
    net.write_text("<net><edge id='a'><lane/></edge></net>")
    line = refused(capsys, ["evaluate", "--town", net, "--routes", "1", "--out", tmp_path / "o"], "junk.net.xml",
                   "not a readable SUMO network")
    assert "towns build" in line
