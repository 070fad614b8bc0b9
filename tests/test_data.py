"""Collection into the episode store, its index, checks and repair, lazy reading; real SUMO throughout."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from urbandrive.cli import main
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import FrameDataset, batch_loader, frame_table
from urbandrive.data.inspect import check, info
from urbandrive.data.store import EpisodeStore, open_shard
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.pool import LocalPool

# small and quick: short routes in an empty town (the store does not care about traffic)
CONFIG = CollectConfig(town="town01", weathers=("clear_noon", "wet_noon"), density="empty", frames=900, seed=3,
                       min_route=100.0, max_route=180.0)
CLI = ["--driver", "expert+triangular", "--town", "town01", "--weathers", "clear_noon,wet_noon",
       "--density", "empty", "--frames", "900", "--seed", "3", "--min-route", "100", "--max-route", "180",
       "--no-progress"]


def _frames(root: Path) -> pd.DataFrame:
    return EpisodeStore.open(root).index().drop(columns="dataset")


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("data") / "ref"
    collect(CONFIG, ExpertFactory("expert+triangular"), out, workers=1, progress=False,
            driver_spec="expert+triangular")
    return out


def test_index_and_shards_agree(store):
    index = EpisodeStore.open(store).index()
    assert len(index) >= CONFIG.frames
    assert index.groupby("episode")["frame"].apply(lambda f: (f.to_numpy() == np.arange(len(f))).all()).all()
    assert set(index["weather"]) == {"clear_noon", "wet_noon"} and index["success"].all()
    noisy = index[index["noise"]]
    clean = index[~index["noise"]]
    assert len(noisy)  # perturbed frames: executed differs from the clean label, which is kept
    controls, labels = ["steer", "throttle", "brake"], ["expert_steer", "expert_throttle", "expert_brake"]
    changed = np.abs(noisy[controls].to_numpy() - noisy[labels].to_numpy()).max(axis=1) > 0
    assert changed.mean() > 0.5  # the rest were clipped (e.g. more throttle at full throttle)
    assert np.array_equal(clean[controls].to_numpy(), clean[labels].to_numpy())
    assert index["learner_steer"].isna().all()
    assert check(store)["ok"]
    summary = info(store)
    assert summary["frames"] == len(index) and summary["episodes"] == index["episode"].nunique()
    ep = index["episode"].iloc[0]
    images = open_shard(EpisodeStore.open(store).shard_path(ep)).read_all()
    ds = FrameDataset(frame_table([store]))
    assert np.array_equal(ds.image(5), images[5]) and ds[5]["image"].dtype == torch.uint8
    # a batch read in one call equals DataLoader's collation of the same items, field by field
    rows = [7, 2, 7, len(ds) - 1, 0]
    one_call = next(iter(batch_loader(ds, np.array(rows), size=len(rows))))
    item_by_item = torch.utils.data.default_collate([ds[i] for i in rows])
    assert set(one_call) == set(item_by_item)
    for key, value in item_by_item.items():
        assert one_call[key].dtype == value.dtype and torch.equal(one_call[key], value), key


@pytest.mark.slow
def test_every_nth_step_stores_the_same_episodes_thinned(store, tmp_path):
    out = tmp_path / "every3"
    collect(CollectConfig(**{**CONFIG.__dict__, "frames": 300, "every": 3}), ExpertFactory("expert+triangular"), out,
            workers=1, progress=False)
    ref, thin = _frames(store), _frames(out)
    ep = thin["episode"].iloc[0]
    a, b = ref[ref["episode"] == ep].iloc[::3].reset_index(drop=True), thin[thin["episode"] == ep]
    assert len(b) == len(a) and np.array_equal(b["frame"], np.arange(len(b)))  # shard positions are dense
    assert np.allclose(a[["expert_steer", "speed", "x", "y"]], b[["expert_steer", "speed", "x", "y"]])
    images = open_shard(EpisodeStore.open(out).shard_path(ep)).read_all()
    assert np.array_equal(images, open_shard(EpisodeStore.open(store).shard_path(ep)).read_all()[::3])
    assert info(out)["hours"] == pytest.approx(len(thin) * 3 / 36000) and info(out)["every"] == 3
    with pytest.raises(UrbanDriveError, match="--every 0: a whole number in 1"):
        collect(CollectConfig(every=0), ExpertFactory(), tmp_path / "bad", progress=False)


@pytest.mark.slow
def test_kill_9_then_resume_gives_the_uninterrupted_dataset_with_two_workers(store, tmp_path, capsys):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "urbandrive.cli", "collect", *CLI, "--workers", "2", "--out", str(out)]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    # until the first episode is in the store (an index file still named EP.tmp.parquet does not count),
    # the others are being driven
    while not ((out / "store.json").is_file() and EpisodeStore.open(out).episodes()) and time.time() < deadline:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)  # the collector and its workers, mid-episode
    proc.wait()
    partial = EpisodeStore.open(out).episodes()
    assert 0 < len(partial) < EpisodeStore.open(store).index()["episode"].nunique()
    assert main(["collect", *CLI, "--workers", "2", "--out", str(out), "--resume"]) == 0
    summary = info(out)  # --no-progress still ends with a line of what the store holds
    assert capsys.readouterr().out.strip().splitlines()[-1].startswith(
        f"{out}: {summary['frames']} frames (0 of them recovery views, {summary['hours']:.2f} h driven) in "
        f"{summary['episodes']} episodes")
    assert check(out)["ok"]
    assert not [p for p in out.rglob("*") if ".tmp" in p.name]
    pd.testing.assert_frame_equal(_frames(out), _frames(store))  # no duplicate, no partial episode


def test_a_collection_killed_inside_its_stores_creation_resumes(tmp_path, capsys):
    short = [*CLI[:CLI.index("--frames")], "--frames", "60", *CLI[CLI.index("--frames") + 2:]]
    out = tmp_path / "early"
    (out / "shards").mkdir(parents=True)
    (out / "index").mkdir()
    (out / "store.tmp.json").write_text('{"kind": "urbandr')  # what a kill inside the store's creation leaves
    assert main(["collect", *short, "--out", str(out), "--resume"]) == 0
    assert len(EpisodeStore.open(out).index()) >= 60 and check(out)["ok"] and not (out / "store.tmp.json").exists()
    other = tmp_path / "other"
    (other / "shards").mkdir(parents=True)
    (other / "shards" / "mine.bin").write_bytes(b"not ours")  # not an empty subfolder: someone's data
    assert main(["collect", *short, "--out", str(other), "--resume"]) == 2
    assert "holds other data" in capsys.readouterr().err
    assert (other / "shards" / "mine.bin").read_bytes() == b"not ours"


def test_a_corrupt_shard_is_found_and_repair_drops_only_it(store, tmp_path, capsys):
    copy = tmp_path / "copy"
    shutil.copytree(store, copy)
    episodes = EpisodeStore.open(copy).episodes()
    victim = EpisodeStore.open(copy).shard_path(episodes[1])
    data = bytearray(victim.read_bytes())
    data[-100] ^= 0xFF
    victim.write_bytes(bytes(data))
    assert main(["data", "check", str(copy), "--json"]) == 1
    result = capsys.readouterr().out.strip().splitlines()[-1]
    assert str(victim) in result and '"ok": false' in result
    assert main(["data", "check", str(copy), "--repair"]) == 0
    assert EpisodeStore.open(copy).episodes() == [e for e in episodes if e != episodes[1]]
    assert check(copy)["ok"]
    first = EpisodeStore.open(copy).shard_path(episodes[0])
    first.write_bytes(first.read_bytes()[:-10])  # a truncated shard
    assert check(copy)["bad_shards"] == [str(first)] and "truncated" in check(copy)["problems"][episodes[0]]


def test_an_index_written_before_the_sidewalk_counter_reads_as_no_incursion(store, tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(store, copy)
    old = EpisodeStore.open(copy)
    ep = old.episodes()[0]
    pd.read_parquet(old.index_path(ep)).drop(columns="sidewalk").to_parquet(old.index_path(ep), index=False)
    index = EpisodeStore.open(copy).index()
    assert len(index) == len(EpisodeStore.open(store).index()) and index["sidewalk"].dtype == bool
    assert not index.loc[index["episode"] == ep, "sidewalk"].any()
    assert info(copy)["frames"] == len(index)


def test_datasets_compose_and_load_lazily_with_weights(store, tmp_path):
    other = tmp_path / "other"
    collect(CollectConfig(town="town02", density="empty", frames=200, seed=5, min_route=80.0, max_route=150.0),
            ExpertFactory(), other, workers=1, progress=False)
    table = frame_table([store, other])
    assert set(table["town"]) == {"town01", "town02"}
    table["weight"] = np.where(table["town"] == "town02", 2.0, 1.0)
    loader = torch.utils.data.DataLoader(FrameDataset(table), batch_size=128, shuffle=True, num_workers=1)
    batch = next(iter(loader))
    assert batch["image"].shape == (128, 64, 64, 3) and batch["target"].shape == (128, 3)
    assert set(batch["weight"].tolist()) <= {1.0, 2.0}


def _die_once(marker: str) -> int:
    if not os.path.exists(marker):
        Path(marker).write_text("died")
        os._exit(9)  # the worker process dies without a word
    return os.getpid()


def test_a_dead_worker_is_replaced_and_its_job_retried(tmp_path):
    log = []
    pool = LocalPool(1, log=log.append)
    try:
        results = list(pool.map_unordered(_die_once, [str(tmp_path / "marker")]))
    finally:
        pool.close()
    assert len(results) == 1 and any("died" in m for m in log)


def _where(_job) -> tuple[str, int, int]:
    return os.getcwd(), torch.get_num_threads(), os.getppid()


def _run(pool, jobs) -> list:
    try:
        return [r for _, r in pool.map_unordered(_where, jobs)]
    finally:
        pool.close()


def test_workers_fork_from_the_server_into_the_callers_folder_with_one_thread(tmp_path, monkeypatch):
    _run(LocalPool(1), [0])  # the fork server runs (started here or by an earlier test) in the old folder
    monkeypatch.chdir(tmp_path)
    for pool in (LocalPool(2), LockstepPool(2, lambda questions: questions)):
        out = _run(pool, [0, 1])
        assert {os.path.realpath(cwd) for cwd, _, _ in out} == {os.path.realpath(tmp_path)}
        assert {threads for _, threads, _ in out} == {1}
        assert os.getpid() not in {parent for _, _, parent in out}  # forked by the server, not by us


_CLI_LAUNCH = """
import os
import sys
from multiprocessing import forkserver

from urbandrive.cli import main

if __name__ == "__main__":
    code = main(sys.argv[1:])
    server = forkserver._forkserver._forkserver_pid  # CPython's record of the server this process started
    print(code, server is not None and os.waitpid(server, os.WNOHANG) == (0, 0))  # (0, 0): still running
"""


@pytest.mark.slow
def test_cli_commands_that_start_local_workers_launch_the_fork_server_first(tmp_path):
    script = tmp_path / "launch.py"
    script.write_text(_CLI_LAUNCH)

    def run(*argv: str) -> list[str]:
        return subprocess.run([sys.executable, str(script), *argv], capture_output=True, text=True, timeout=300,
                              check=True).stdout.split()

    # bad input ends both commands before any work: collect (which starts workers) has launched the server
    # by then, data info (which does not) has not; neither does a study's --estimate
    assert run("collect", "--weathers", "tornado", "--frames", "10", "--out", str(tmp_path / "a")) == ["2", "True"]
    assert run("data", "info", str(tmp_path / "none")) == ["2", "False"]
    assert run("study", "--preset", "smoke", "--estimate")[-2:] == ["0", "False"]


def _always_fail(job: int) -> int:
    raise RuntimeError(f"simulated SUMO failure {job}")


def test_a_job_that_keeps_failing_stops_the_pool_after_its_retries():
    log = []
    pool = LocalPool(1, retries=1, log=log.append)
    try:
        with pytest.raises(UrbanDriveError, match="job 7 failed 2 times; last error: RuntimeError"):
            list(pool.map_unordered(_always_fail, [7]))
    finally:
        pool.close()
    assert log == ["job 7 failed (RuntimeError: simulated SUMO failure 7); retrying (attempt 2)"]


def test_bad_collect_input_is_refused(tmp_path, capsys):
    assert main(["collect", "--driver", "pilot", "--frames", "10", "--out", str(tmp_path / "a")]) == 2
    assert "unknown driver 'pilot'" in capsys.readouterr().err
    assert main(["collect", "--workers", "0", "--frames", "10", "--out", str(tmp_path / "b")]) == 2
    assert "--workers must be at least 1" in capsys.readouterr().err
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "notes.txt").write_text("mine")
    assert main(["collect", "--frames", "10", "--out", str(tmp_path / "c")]) == 2
    assert "holds other data" in capsys.readouterr().err
    assert (tmp_path / "c" / "notes.txt").read_text() == "mine"
    assert main(["collect", "--weathers", "tornado", "--frames", "10", "--out", str(tmp_path / "d")]) == 2
    assert "tornado" in capsys.readouterr().err
    assert main(["collect", "--recovery-views", "1", "--recovery-speed", "8", "--trail", "1", "--frames", "10",
                 "--out", str(tmp_path / "e")]) == 2
    assert "--recovery-speed 8.0 with --trail 1.0" in capsys.readouterr().err
    assert not (tmp_path / "e").exists()
    with pytest.raises(UrbanDriveError, match="not an episode store"):
        EpisodeStore.open(tmp_path / "nothing")
