"""The Ray backend of the worker pool on a local Ray cluster: same data as the local backend, dead actors
replaced without losing an episode, and clear errors where Ray is missing or misnamed."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import pytest

from cameras import camera
from urbandrive.cli import main
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.store import EpisodeStore
from urbandrive.errors import UrbanDriveError
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.policy.batched import InferenceServer
from urbandrive.policy.driver import PolicyFactory
from urbandrive.rollouts.lockstep import LockstepPool
from urbandrive.rollouts.pool import LocalPool, make_pool, pool_for

CONFIG = CollectConfig(town="town01", weathers=("clear_noon", "wet_noon"), density="empty", frames=1500, seed=5,
                       min_route=100.0, max_route=180.0)


def _frames(root: Path) -> pd.DataFrame:
    return EpisodeStore.open(root).index().drop(columns="dataset")


@pytest.fixture(scope="module")
def local_store(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("cluster") / "local"
    collect(CONFIG, ExpertFactory("expert+triangular"), out, workers=2, progress=False)
    return out


def test_without_ray_the_backend_names_the_extra_to_install(tmp_path):
    code = ("import sys; sys.modules['ray'] = None\n"  # as if Ray were not installed
            "from urbandrive.cli import main\n"
            f"sys.exit(main(['collect', '--backend', 'ray', '--frames', '10', '--out', {str(tmp_path / 'a')!r}]))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert proc.returncode == 2
    assert "pip install -e '.[cluster]'" in proc.stderr and "--backend local" in proc.stderr
    assert not (tmp_path / "a").exists() or not any((tmp_path / "a" / "shards").iterdir())


def test_unknown_backend_and_stray_address_are_refused():
    with pytest.raises(UrbanDriveError, match="unknown backend 'spark'; choose from local, ray"):
        make_pool("spark", 2)
    with pytest.raises(UrbanDriveError, match="--ray-address needs --backend ray"):
        make_pool("local", 2, address="auto")


def test_one_place_chooses_each_drivers_pool():
    """Learned drivers get the lockstep pool with their networks batched here, the expert a process
    pool; one local worker of a caller that can drive itself gets none; a bad backend is named."""
    learned, expert = PolicyFactory((("run",),)), ExpertFactory()
    pools = [pool_for(learned, 2), pool_for(expert, 2), pool_for(expert, 1), pool_for(expert, 2, inline=True)]
    try:
        assert isinstance(pools[0], LockstepPool) and isinstance(pools[0].answer, InferenceServer)
        assert all(isinstance(pool, LocalPool) for pool in pools[1:])
    finally:
        for pool in pools:
            pool.close()
    assert pool_for(learned, 1, inline=True) is None and pool_for(expert, 1, inline=True) is None
    with pytest.raises(UrbanDriveError, match="unknown backend 'spark'"):
        pool_for(learned, 2, backend="spark")


@pytest.mark.slow
def test_ray_collects_the_same_dataset_as_the_local_backend(local_store, tmp_path):
    pytest.importorskip("ray", reason="the cluster extra is not installed")
    out = tmp_path / "ray"
    assert main(["collect", "--driver", "expert+triangular", "--town", "town01", "--weathers", "clear_noon,wet_noon",
                 "--density", "empty", "--frames", "1500", "--seed", "5", "--min-route", "100", "--max-route", "180",
                 "--backend", "ray", "--out", str(out), "--no-progress"]) == 0
    pd.testing.assert_frame_equal(_frames(out), _frames(local_store))


@pytest.mark.slow
def test_killing_an_actor_mid_collection_loses_no_episode(local_store, tmp_path):
    ray = pytest.importorskip("ray", reason="the cluster extra is not installed")
    log: list[str] = []
    pool = make_pool("ray", 2, log=log.append)
    killed = []

    def kill_one():  # as soon as the first episode is stored, the other actors are mid-episode
        deadline = time.time() + 120
        while time.time() < deadline and not any((tmp_path / "ray" / "index").glob("*.parquet")):
            time.sleep(0.05)
        actor = pool.actors[1]
        ray.kill(actor, no_restart=True)
        killed.append(actor)

    killer = threading.Thread(target=kill_one)
    killer.start()
    try:
        collect(CONFIG, ExpertFactory("expert+triangular"), tmp_path / "ray", pool=pool, progress=False)
    finally:
        killer.join()
        pool.close()
    assert killed and any("died" in m for m in log)
    pd.testing.assert_frame_equal(_frames(tmp_path / "ray"), _frames(local_store))


@dataclass(frozen=True)
class _Checkpoint:
    path: str

    def files(self) -> tuple:
        return (Path(self.path),)


@dataclass(frozen=True)
class _ReadsCheckpoint:
    driver: _Checkpoint


def _read_in_actor(job: _ReadsCheckpoint) -> tuple:
    from urbandrive.files import shipped
    from urbandrive.policy.checkpoint import read_checkpoint

    path = Path(job.driver.path)
    return shipped(path) is not None, read_checkpoint(path)["policy"]["backbone"]


@pytest.mark.slow
def test_checkpoints_reach_the_actors_through_the_object_store(tmp_path):
    pytest.importorskip("ray", reason="the cluster extra is not installed")
    import ray.cloudpickle
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # actors cannot import tests/
    from urbandrive.policy.checkpoint import save_policy
    from urbandrive.policy.model import CILRS, PolicyConfig
    from urbandrive.rollouts.ray_pool import RayPool

    path = save_policy(tmp_path / "policy.pt", CILRS(PolicyConfig(backbone="resnet18")), env=camera("image_size"),
                       train={})
    pool = RayPool(2)
    try:
        results = [r for _, r in pool.map_unordered(_read_in_actor, [_ReadsCheckpoint(_Checkpoint(str(path)))] * 3)]
        assert results == [(True, "resnet18")] * 3 and len(pool._objects) == 1  # put once, read from it
    finally:
        pool.close()


@pytest.mark.slow
def test_more_workers_than_the_cluster_holds_is_refused_not_left_waiting():
    pytest.importorskip("ray", reason="the cluster extra is not installed")
    from urbandrive.rollouts.ray_pool import RayPool

    with pytest.raises(UrbanDriveError, match="CPUs but 1000 workers were asked for"):
        RayPool(1000)
