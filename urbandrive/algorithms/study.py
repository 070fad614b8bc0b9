"""Running a study: shared expert data and iteration-0 policies, each variant's iterations, the benchmark.

Folder of a study run ``RUN`` (every stage is a folder with a ``done.json`` written last, so a stage is
either finished or redone; stores, training runs and evaluations also resume from inside)::

    study.json                      the resolved preset, with each condition's weathers (condition_weathers)
    data/expert, data/expert+       D0: expert data, plain and with triangular perturbations
    policies/cilrs[+]-s<seed>       iteration 0: BC on D0 (shared by every variant of that D0)
    rollouts/<policy>-<how>         on-policy (or expert / noisy) driving of a policy, shared by variants
    variants/<v>/s<seed>/iter<i>/   table.parquet (the training set), selection.json, policy/
    evals/<policy>/                 benchmark episodes of a policy (episodes.parquet, summary.json)
    results.parquet                 one row per benchmark episode with variant, seed, iteration
    iterations.parquet              one row per variant iteration (frames, kept share, alpha, stop)

Iteration i of a variant (Algorithm 1 and the baselines of Table 1): drive with policy i-1 (its
rollouts are labelled by the expert), choose frames by the variant's rule, update the training set,
train policy i from policy i-1 for ``iter_epochs`` epochs of its training set, then benchmark it: the
final policy of each variant (and the expert) on ``final_routes`` routes per condition, the
intermediate ones on ``routes``.
"""

from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from urbandrive.algorithms import buffer
from urbandrive.algorithms.layout import EXPERT, iter0_folder, iteration_folder
from urbandrive.algorithms.preset import MOVED, SECTIONS, StudyConfig
from urbandrive.algorithms.strategies import Iteration, StudyContext, strategy
from urbandrive.algorithms.variants import Variant, parse_variant
from urbandrive.benchmark.evaluate import evaluate, with_infractions
from urbandrive.benchmark.protocol import episodes
from urbandrive.data.collect import CollectConfig, collect
from urbandrive.data.frames import frame_table
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, read_json, read_parquet, writable_folder
from urbandrive.policy.driver import PolicyFactory
from urbandrive.policy.train import camera_config, train
from urbandrive.resume import refuse_other_settings, refuse_without_resume
from urbandrive.rollouts.drivers import ExpertFactory
from urbandrive.rollouts.pool import pool_for

DONE = "done.json"
WEATHER_LISTS = "condition_weathers"  # study.json's key of each condition's weathers, as resolved


def _with_defaults(saved: dict, path: Path) -> dict:
    """A saved study config with the defaults of keys added since it was written, in its nested tables too."""
    if "data" not in saved:
        raise UrbanDriveError(f"{path} was written by a version whose presets had no [data] table; finish that "
                              "study with that version, or start anew with another --out")
    defaults = json.loads(json.dumps(dataclasses.asdict(StudyConfig(name="defaults"))))
    defaults.pop("name")
    have = {**defaults, **{k: v for k, v in saved.items() if k not in MOVED}}
    for key in SECTIONS:
        have[key] = {**defaults[key], **saved.get(key, {})}
    kinds = saved.get("kinds", {})
    for key, (kind, sub) in MOVED.items():  # written before each kind had its table
        if key in saved:
            kinds = {**kinds, kind: {**kinds.get(kind, {}), sub: saved[key]}}
    have["kinds"] = {kind: {**table, **kinds.get(kind, {})} for kind, table in defaults["kinds"].items()}
    return have


def iteration_steps(config: StudyConfig, rows: int) -> int:
    """Optimiser steps of a later iteration: ``iter_epochs`` passes over its ``rows`` training frames."""
    return max(1, round(config.iter_epochs * rows / config.train.batch_size))


def _done(folder: Path) -> dict | None:
    f = folder / DONE
    return read_json(f, "a finished stage's record", f"delete it; --resume then redoes the stage {folder}") \
        if f.is_file() else None


def _finish(folder: Path, result: dict) -> dict:
    folder.mkdir(parents=True, exist_ok=True)
    atomic_write(folder / DONE, lambda p: p.write_text(json.dumps(result, indent=2, default=str)))
    return result


class Study:
    def __init__(self, config: StudyConfig, root: Path, *, resume: bool = False, progress: bool = True,
                 backend: str = "local", address: str | None = None):
        """``backend`` / ``address``: where rollouts run (``pool_for``); not a setting of the study, so a
        study begun on one backend resumes on another with the same results."""
        self.config, self.root, self.progress = config, Path(root), progress
        self.backend, self.address = backend, address
        self._pool = self._policy_pool = None
        self.log_file = self.root / "study.log"
        saved = self.root / "study.json"
        # with each condition's weathers as resolved now, so a study begun on another weather split (before
        # CARLA 0.8.4's became the default) is not resumed on this one
        wanted = {**dataclasses.asdict(config), WEATHER_LISTS: config.weather_lists()}
        if saved.is_file():
            have = _with_defaults(read_json(saved, "the study's settings", f"move {self.root} away and run the "
                                            "study in a new --out"), saved)
            refuse_without_resume(self.root, "a study", resume)
            if WEATHER_LISTS not in have:
                raise UrbanDriveError(f"{self.root} was begun on the weather split before CARLA 0.8.4's (its study.json "
                                      "names no condition weathers); finish it with that version, or start anew with "
                                      "another --out (`urbandrive report` still reads it)")
            refuse_other_settings(self.root, have, wanted, "a study", "resume with the same preset and overrides or "
                                  "choose another --out")
        elif self.root.is_dir() and any(self.root.iterdir()):
            raise UrbanDriveError(f"{self.root} holds other files; choose an empty or new --out")
        writable_folder(self.root, "--out")
        atomic_write(saved, lambda p: p.write_text(json.dumps(wanted, indent=2)))
        self.t0 = time.time()
        self.stages_done = 0
        self.context = StudyContext(self.root, self.rollouts, self.stage, self.seed)

    # ------------------------------------------------------------------------------------ helpers
    def log(self, msg: str) -> None:
        line = f"[{time.strftime('%H:%M:%S')} +{(time.time() - self.t0) / 60:5.1f} min] {msg}"
        with self.log_file.open("a") as f:
            f.write(line + "\n")
        if self.progress:
            tqdm.write(line)

    def pool(self, factory):
        """The workers that drive ``factory``'s episodes (``pool_for`` chooses them), kept across
        stages: one pool for learned drivers (their policies batched here) and, on Ray, one for the
        expert's; the expert's on the local backend get None (each stage starts its own processes)."""
        learned = isinstance(factory, PolicyFactory)
        if learned and self._policy_pool is None or not learned and self._pool is None and (
                self.backend != "local" or self.address):
            self.close()  # one set of workers at a time: a cluster's CPUs hold `workers` actors
            pool = pool_for(factory, self.config.workers, backend=self.backend, address=self.address, log=self.log,
                            device=self.config.train.device)
            self._policy_pool, self._pool = (pool, None) if learned else (None, pool)
        return self._policy_pool if learned else self._pool

    def close(self) -> None:
        for pool in (self._pool, self._policy_pool):
            if pool is not None:
                pool.close()
        self._pool = self._policy_pool = None

    def stage(self, folder: Path, what: str, run) -> dict:
        done = _done(folder)
        if done is not None:
            return done
        self.log(f"start {what}")
        result = _finish(folder, run())
        self.stages_done += 1
        self.log(f"done  {what}")
        return result

    def _collect_config(self, frames: int, seed: int, keep_failed: bool, every: int = 1) -> CollectConfig:
        """Expert data (``keep_failed`` False) runs to the NoCrash timeout and carries the preset's
        recovery views (every variant's D0, as the paper's loader used its side cameras for all);
        kept on-policy episodes end at the shorter of ``onpolicy_cap`` and the benchmark's
        ``timeout_cap`` (each 0 = no cap)."""
        c = self.config
        caps = [cap for cap in (c.onpolicy_cap, c.timeout_cap) if cap > 0]
        if not keep_failed:
            return dataclasses.replace(c.data, frames=frames, every=every, seed=seed)
        return dataclasses.replace(c.data, frames=frames, every=every, seed=seed, keep_failed=True, recovery_views=0,
                                   timeout_cap=min(caps) if caps else 0.0)

    def seed(self, *parts) -> int:
        text = "/".join(map(str, (self.config.seed, *parts)))
        return int(np.random.SeedSequence([ord(ch) for ch in text]).generate_state(1)[0] % (2**31))

    def _train(self, folder: Path, table: pd.DataFrame, seed: int, init: Path | None, what: str) -> Path:
        c = self.config
        env = camera_config(table["root"].unique())
        base = dataclasses.replace(c.train, seed=seed, split_seed=c.seed)
        cfg = base if init is None else dataclasses.replace(base, steps=iteration_steps(c, len(table)))

        def run() -> dict:
            result = train(table, folder, config=cfg, policy=c.policy, env=env, init=init, resume=True,
                           progress=self.progress)
            return {"policy": str(folder), **{k: result[k] for k in ("epoch", "step", "best", "frames")}}

        self.stage(folder, what, run)
        return folder

    # ---------------------------------------------------------------------------------- shared stages
    def expert_data(self, plus: bool) -> Path:
        folder = self.root / "data" / ("expert+" if plus else "expert")
        kind = "expert+triangular" if plus else "expert"

        def run() -> dict:
            return collect(self._collect_config(self.config.data.frames, self.seed("d0"), False,
                                                self.config.data.every),
                           ExpertFactory(kind), folder, workers=self.config.workers, resume=True,
                           pool=self.pool(ExpertFactory(kind)), progress=self.progress, driver_spec=kind)
        self.stage(folder, f"D0 ({kind}, {self.config.data.frames} frames)", run)
        return folder

    def d0_table(self, plus: bool) -> pd.DataFrame:
        return frame_table([self.expert_data(plus)]).assign(source=buffer.EXPERT_SOURCE)

    def iter0(self, v: Variant, seed: int) -> Path:
        """The iteration-0 policy of ``v``'s D0 (BC on it) for training seed ``seed``."""
        folder = iter0_folder(self.root, v, seed)
        return self._train(folder, self.d0_table(v.plus), self.seed("train", folder.name), None,
                           f"iteration 0 policy {folder.name}")

    def rollouts(self, key: str, factory, frames: int, keep_failed: bool) -> pd.DataFrame:
        folder = self.root / "rollouts" / key

        def run() -> dict:
            return collect(self._collect_config(frames, self.seed("rollouts", key), keep_failed), factory, folder,
                           workers=self.config.workers, resume=True, pool=self.pool(factory), progress=self.progress,
                           driver_spec=key)
        self.stage(folder, f"rollouts {key}", run)
        return frame_table([folder])

    def evaluation(self, key: str, factory, final: bool = True) -> Path:
        """Benchmark ``factory`` on ``final_routes`` per condition (a final policy, the expert) or on
        ``routes`` (an intermediate iteration's policy)."""
        c = self.config
        folder = self.root / "evals" / key

        def run() -> dict:
            specs = episodes(list(c.conditions), routes=c.final_routes if final else c.routes,
                             repetitions=c.repetitions, seed=c.seed, new_town=c.new_town, weathers=c.weathers,
                             per_route=c.weathers_per_route)
            learned = isinstance(factory, PolicyFactory)
            if learned:
                self.close()  # the benchmark starts its own `eval_envs` workers
            return evaluate(factory, specs, density=c.eval_density, out=folder, resume=True,
                            image_size=c.data.image_size, workers=c.workers, envs=c.eval_envs, timeout_cap=c.timeout_cap,
                            backend=self.backend, address=self.address,
                            pool=None if learned else self.pool(factory),
                            progress=self.progress, blocked=c.blocked, groups=c.eval_groups,
                            inference=c.eval_inference)
        self.stage(folder, f"benchmark {key}", run)
        return folder

    # ---------------------------------------------------------------------------------- one variant
    def run_variant(self, v: Variant, seed: int) -> list[dict]:
        """Train every iteration of ``v`` for training seed ``seed`` through its strategy; the records."""
        c = self.config
        plan = strategy(v, c)
        prev = self.iter0(v, seed)
        d0 = self.d0_table(v.plus)
        records = [{"variant": v.name, "seed": seed, "iteration": 0, "policy": str(prev), "frames": None,
                    "kept_share": None, "alpha": None, "stopped": False, "train_frames": len(d0)}]
        if not plan.iterative:
            return records
        table, alpha, learners = d0, None, [prev]
        for i in range(1, c.iterations + 1):
            folder = iteration_folder(self.root, v, seed, i)
            tag = f"iter{i}"
            saved = _done(folder / "selection")
            if saved is None:
                it = Iteration(i, seed, prev, table, d0, list(learners), alpha)
                candidates, recorded = plan.collect(self.context, it)
                sel = {"frames": len(candidates), "kept_share": 1.0, "alpha": None, "stopped": False, **recorded}
                new = plan.keep(self.context, it, candidates, sel)
                if sel["stopped"]:
                    _finish(folder / "selection", sel)
                    records.append({"variant": v.name, "seed": seed, "iteration": i, "policy": None, **sel})
                    self.log(f"{v.name} s{seed}: kept share {sel['kept_share']:.1%} < floor; stops before iteration {i}")
                    break
                table = plan.update(self.context, it, new, tag)
                folder.mkdir(parents=True, exist_ok=True)
                atomic_write(folder / "table.parquet", lambda p, t=table: t.to_parquet(p, index=False))
                sel["train_frames"] = len(table)
                _finish(folder / "selection", sel)
                saved = sel
            elif saved["stopped"]:
                records.append({"variant": v.name, "seed": seed, "iteration": i, "policy": None, **saved})
                break
            table = read_parquet(folder / "table.parquet", "an iteration's training set",
                                 f"delete {folder / 'selection'} and rerun with --resume, which chooses it again")
            alpha = saved["alpha"] if alpha is None else alpha
            prev = self._train(folder / "policy", table, self.seed("train", v.name, seed, i), prev,
                               f"{v.name} s{seed} iteration {i}")
            learners.append(prev)
            records.append({"variant": v.name, "seed": seed, "iteration": i, "policy": str(prev), **saved})
        return records

    # ----------------------------------------------------------------------------------- benchmark
    def run(self, variants: list[str] | None = None) -> dict:
        """Run (or resume) the study, or only ``variants`` of it; writes results and iterations tables."""
        c = self.config
        chosen = [parse_variant(v) for v in (variants or c.variants)]
        for v in list(chosen):  # an (E) variant needs its base trained
            if v.ensemble and v.trained not in {x.name for x in chosen}:
                chosen.insert(0, parse_variant(v.trained))
        iterations, results = [], []
        expert = self.evaluation(EXPERT, ExpertFactory())
        results.append(self._rows(expert, EXPERT, -1, -1))
        for seed in range(c.max_seeds()):
            done_records: dict[str, list[dict]] = {}
            seeded = [v for v in chosen if seed < c.seeds_of(v.name)]  # the variants with this training seed
            for v in seeded:
                records = done_records.get(v.trained) or self.run_variant(parse_variant(v.trained), seed)
                done_records[v.trained] = records
                if not v.ensemble:
                    iterations += records
            benchmarked = {v: strategy(v, c).policies(done_records[v.trained]) for v in seeded}
            jobs = [(v, *job) for v, policies in benchmarked.items() for job in policies]
            finals = {key for policies in benchmarked.values() for _, key, _ in policies[-1:]}
            for v, it, key, factory in jobs:  # a policy final for any variant (cilrs+'s = DAgger's iteration
                # 0) gets the final routes once, and every variant reads the same episodes
                results.append(self._rows(self.evaluation(key, factory, key in finals), v.name, seed, it))
        res = pd.concat(results, ignore_index=True)
        its = pd.DataFrame(iterations).drop(columns=["covariance"], errors="ignore")
        atomic_write(self.root / "results.parquet", lambda p: res.to_parquet(p, index=False))
        atomic_write(self.root / "iterations.parquet", lambda p: its.astype({"policy": str}).to_parquet(p, index=False))
        driven = len(res.drop_duplicates(["policy", "condition", "route", "repetition"]))  # iteration 0 is shared
        self.log(f"study finished: {driven} benchmark episodes ({len(res)} result rows), {self.stages_done} stages "
                 "run now")
        return {"out": str(self.root), "episodes": driven, "result_rows": len(res), "stages_run": self.stages_done,
                "minutes": (time.time() - self.t0) / 60}

    @staticmethod
    def _rows(folder: Path, variant: str, seed: int, iteration: int) -> pd.DataFrame:
        table = read_parquet(folder / "episodes.parquet", "an evaluation's episodes",
                             f"delete {folder} and rerun with --resume, which drives it again")
        return with_infractions(table).assign(
            variant=variant, seed=seed, iteration=iteration, policy=folder.name)
