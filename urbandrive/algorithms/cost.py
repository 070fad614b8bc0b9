"""What a study costs: the work a preset asks for, turned into machine-hours with measured throughputs.

The work is counted from the preset the way ``Study`` runs it: D0 once per kind (plain / perturbed);
per training seed, iteration 0 (BC on D0) once per D0, iteration 1's on-policy rollouts of that policy
shared by the DAgger-family variants, every later iteration driven and trained per variant; every
final policy (and the expert) benchmarked on ``final_routes x repetitions`` route drives, each in
``weathers_per_route`` of every condition's weathers, every intermediate one on ``routes``. It is an
upper bound: critical-state variants that stop early do less, and learners' episodes end sooner than
the expert's.

Rates (``Rates``) default to this project's measurements on a 2-core CPU (README, "Measured"); pass
your own for other machines. Simulation (SUMO, the env, the expert) runs on CPU cores whatever the
machine; network work (training, policy inference while driving) is what a GPU speeds up, so the two
are reported apart.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from urbandrive.algorithms.preset import StudyConfig
from urbandrive.algorithms.strategies.registry import strategy_class
from urbandrive.algorithms.variants import parse_variant
from urbandrive.data.store import FPS
from urbandrive.errors import UrbanDriveError

EPISODE_S = 185.0  # [s] mean dense benchmark episode of the expert (its 100 in the quick study, docs/study.md)
LEARNER_EPISODE_S = 125.0  # [s] ... of a learner: the default study's final policies on its 100 episodes (CARLA
# 0.8.4's weather split) averaged 123-129 s; on the split before, 95-115 s in one run and 64-175 s in the next
VIEWS_KEPT = 0.73  # recovery views kept per one tried, moved up to 6 m along the heading as the presets' (the
# rest off the road or on someone; 0.80 without the move: docs/policy.md, run Y)


@dataclass(frozen=True)
class Rates:
    """Throughputs per CPU core (sim) or per machine (network). Defaults: measured on 2 CPU cores."""

    sim_steps_per_s_per_core: float = 280.0  # env + expert + image: `bench collect` 560 frames/s, 2 workers
    inference_steps_per_s: float = 390.0  # policy forward per env step, 8 envs batched, width-16 ResNet: a
    # dense benchmark of 25 episodes drove 27,117 steps in 118 s on 2 cores (230 steps/s with the simulation)
    train_samples_per_s: float = 1530.0  # training from the store, backbone resnet width 16 blocks 1,1,1,1, 64 px,
    # CPU: the quick study's iteration 0 alone on the machine (5,148 steps of 120 samples in 6.7 min)
    resnet18_samples_per_s: float = 171.0  # ... ResNet18 (`bench train`; ResNet34 counts half of it)
    worker_inference_steps_per_s_per_core: float = 370.0  # policy forward per env step run in each worker
    # (eval_inference = "worker"): `bench eval --in-worker` drove 370 steps/s on 2 cores where the expert
    # drove 741 on the same episodes, so the network adds 1 / 370 s to each step's 2 / 741 core-seconds

    def __post_init__(self):
        for key, value in asdict(self).items():
            if not (isinstance(value, (int, float)) and 0 < value < float("inf")):
                raise UrbanDriveError(f"--rate {key}={value}: a throughput > 0 and finite (per second)")

    def training(self, backbone: str) -> float:
        """Training samples/s of a study's ``backbone``."""
        return {"resnet18": self.resnet18_samples_per_s, "resnet34": self.resnet18_samples_per_s / 2}.get(
            backbone, self.train_samples_per_s)


def _steps(c: StudyConfig, episode_s: float) -> float:
    """[steps] of one benchmark episode of ``episode_s`` [s]."""
    return (min(episode_s, c.timeout_cap) if c.timeout_cap > 0 else episode_s) * FPS


def _seed_work(c: StudyConfig, names: list[str]) -> dict:
    """The work of one training seed whose variants are ``names``: its on-policy frames (the expert's
    and the policies'), training samples, and final and intermediate policies."""
    variants = [parse_variant(v) for v in names]
    trained = {v.trained: parse_variant(v.trained) for v in variants}.values()
    d0s = {v.plus for v in trained}
    iterative = [v for v in trained if v.iterative]
    later = max(c.iterations - 1, 0)
    terms = {v.name: strategy_class(v.kind).cost for v in trained}  # each kind's own (Strategy.cost)
    shared = [terms[v.name].shares_first for v in iterative]  # iteration 1 read from one collection per D0
    first = len({v.plus for v, s in zip(iterative, shared) if s}) + shared.count(False)
    d0_rows = c.data.frames * (1 + VIEWS_KEPT * c.data.recovery_views)
    no_bc = d0s - {v.plus for v in variants if not v.iterative}  # iteration 0 of these D0s is intermediate
    # later iterations train iter_epochs over their set: D0 plus i iterations' frames (all kept: an upper bound)
    later_rows = sum(d0_rows + i * c.onpolicy_frames for i in range(1, c.iterations + 1))
    return {"expert_frames": sum(c.iterations for v in iterative if terms[v.name].expert_drives) * c.onpolicy_frames,
            "policy_frames": (first + later * len(iterative)) * c.onpolicy_frames,
            "train_samples": len(d0s) * c.train.epochs * d0_rows + len(iterative) * c.iter_epochs * later_rows,
            "finals": len(variants),  # each variant's last iteration (cilrs+'s is DAgger's iteration 0)
            "intermediate": len(no_bc) + sum(c.iterations - 1 for v in trained if v.iterative)}


def work(config: StudyConfig) -> dict:
    """Frames driven by the expert and by policies, training samples and policies benchmarked, summed
    over the training seeds (each seed drives the variants that have it: ``seeds_of``)."""
    c = config
    per_seed = [_seed_work(c, [v for v in c.variants if s < c.seeds_of(v)]) for s in range(c.max_seeds())]
    total = {k: sum(w[k] for w in per_seed) for k in per_seed[0]}
    d0s = {parse_variant(v).plus for v in c.variants}
    per_route = c.episodes_per_route() * c.repetitions
    learner = (total["finals"] * c.final_routes + total["intermediate"] * c.routes) * _steps(c, LEARNER_EPISODE_S)
    return {
        "expert_frames": c.data.frames * c.data.every * len(d0s)  # steps driven (D0 stores every N-th)
        + total["expert_frames"],
        "policy_frames": total["policy_frames"],
        "train_samples": total["train_samples"],
        "benchmark_steps": (c.final_routes * _steps(c, EPISODE_S) + learner) * per_route,  # the expert's too
        "learner_benchmark_steps": learner * per_route,
        "policies_benchmarked": total["finals"] + total["intermediate"],
    }


def estimate(config: StudyConfig, rates: Rates = Rates(), cores: int = 2) -> dict:
    """Machine-hours of the study: simulation core-hours, network hours, and wall hours on ``cores``."""
    if not isinstance(cores, int) or cores < 1:
        raise UrbanDriveError(f"--cores {cores}: the CPU cores that run simulations, a whole number >= 1")
    w = work(config)
    sim_steps = w["expert_frames"] + w["policy_frames"] + w["benchmark_steps"]
    sim_core_h = sim_steps / rates.sim_steps_per_s_per_core / 3600
    # the benchmarks' networks run on the simulation's cores (eval_inference = worker) or in the caller's batch
    in_worker = w["learner_benchmark_steps"] if config.eval_inference == "worker" else 0
    sim_core_h += in_worker / rates.worker_inference_steps_per_s_per_core / 3600
    batched = w["policy_frames"] + w["learner_benchmark_steps"] - in_worker
    net_h = (batched / rates.inference_steps_per_s + w["train_samples"] / rates.training(config.policy.backbone)) / 3600
    return {"preset": config.name, **{k: int(v) for k, v in w.items()}, "rates": asdict(rates),
            "sim_core_hours": round(sim_core_h, 1), "network_hours": round(net_h, 1),
            "wall_hours_on_cores": round(sim_core_h / cores + net_h, 1), "cores": cores}
