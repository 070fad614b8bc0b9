"""Study presets: typed configs from ``scenarios/presets/<name>.toml`` with CLI overrides (``--set k=v``)."""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from urbandrive.algorithms.criteria import CRITERIA
from urbandrive.algorithms.variants import parse_variant
from urbandrive.benchmark.protocol import CONDITIONS, ROUTES_PER_TOWN
from urbandrive.config import assignments, from_dict
from urbandrive.errors import UrbanDriveError
from urbandrive.paths import SCENARIOS
from urbandrive.policy.config import Gate, PolicyConfig

PRESETS = SCENARIOS / "presets"


@dataclass(frozen=True)
class StudyConfig:
    name: str
    description: str = ""
    variants: tuple = ("cilrs+", "dagger+", "da-rb+", "da-rb+(e)")
    iterations: int = 3
    seeds: int = 1  # training seeds (each its own chain of iterations; D0 is shared)
    seed: int = 0  # master seed of data collection and evaluation
    # data
    expert_frames: int = 10_000  # |D0| (10 frames per second of driving / expert_every) and the buffer size
    expert_every: int = 1  # D0 stores every N-th step: the same frames span N x the driving
    onpolicy_frames: int = 15_000  # frames driven per iteration (the paper: 15 h against 10 h of D0)
    onpolicy_cap: float = 0.0  # [s] > 0: on-policy episodes end after this long, so a learner that stalls
    # spends the iteration's frames on more starts and junctions, not one long wait; 0: NoCrash's timeout
    town: str = "town01"  # where data is collected (the training town)
    weathers: str = "train"
    density: str = "dense"
    min_route: float = 250.0  # [m] random routes of data collection
    max_route: float = 600.0  # [m]
    image_size: int = 64  # [px]
    trail: float = 0.0  # [s] EnvConfig.trail of every collection (and so of every policy's camera); 0: none
    recovery_views: int = 0  # recovery views per stored D0 step (CollectConfig.recovery_views; 0: none)
    recovery_lateral: float = 1.0  # [m] their sideways displacement range
    recovery_yaw: float = 0.25  # [rad] their yaw range
    # training
    backbone: str = PolicyConfig.backbone  # resnet (sized by the next two), resnet18 or resnet34
    width: int = PolicyConfig.width  # channels of the first stage of backbone "resnet"
    blocks: tuple = PolicyConfig.blocks  # BasicBlocks per stage of backbone "resnet"
    pool: str = "avg"  # PolicyConfig.pool: "avg" (CILRS) or "flatten"
    speed_input: bool = True  # False: the policies never see the measured speed (PolicyConfig.speed_input)
    iter0_epochs: int = 10  # BC on D0
    keep: str = "last"  # which epoch becomes the policy: "last", or "best" on D0's held-out episodes (their
    # loss stopped the quick preset's BC at epoch 1 while driving kept improving to epoch 12)
    standstill_keep: float = 1.0  # share of standing frames in each epoch (TrainConfig.standstill_keep)
    command_balance: float = 0.0  # TrainConfig.command_balance (1: equal command shares in every epoch)
    iter_epochs: float = 2.0  # later iterations: epochs of their training set (rows, recovery views
    # included), from the previous policy, so the budget grows with the aggregated data (at least 1 step)
    batch_size: int = 120
    lr: float = 2e-4
    device: str = "auto"
    # sampling
    target_share: float = 0.13  # kept share of on-policy frames in iteration 1 (2 h of 15 h)
    floor_share: float = 0.03  # stop when the kept share falls below this (0.5 h of 15 h)
    unc_passes: int = 100  # dropout passes of the unc criterion
    beta: float = 0.0  # DAgger's expert share of control (0: the learner drives, as the paper's code)
    depart_steer: float = Gate.steer  # HG-DAgger / SafeDAgger: the learner departs from the expert when
    depart_pedal: float = Gate.pedal  # their steers, or pedals (throttle - brake), differ by more than these
    hg_lateral: float = Gate.lateral  # [m] HG-DAgger: ... or the car is this far off the route's centre line
    safety_steps: int = 400  # SafeDAgger: Adam steps of the safety head on the policy's frozen features
    smile_rate: float = 0.3  # SMILe's mixing rate a (our choice; the paper does not give it)
    dart_trace: float = 0.0  # > 0: rescale DART's covariance to this trace (its prior); 0: as fitted
    # benchmark
    conditions: tuple = ("train", "nw", "nt", "ntw")
    eval_density: str = "dense"
    routes: int = 10  # per condition, for intermediate iterations' policies
    final_routes: int = 25  # per condition, for each variant's final policy and the expert
    repetitions: int = 1
    timeout_cap: float = 0.0  # [s] > 0 shortens every episode (smoke runs only)
    workers: int = 2  # rollout / expert-benchmark processes
    eval_envs: int = 8  # envs a learned policy drives at once (one batched forward pass) in the benchmark

    def __post_init__(self):
        for v in self.variants:
            parse_variant(v)
        bad = [c for c in self.conditions if c not in CONDITIONS]
        if bad:
            raise UrbanDriveError(f"preset {self.name}: unknown condition(s) {bad}; choose from {', '.join(CONDITIONS)}")
        if not 1 <= self.routes <= self.final_routes <= ROUTES_PER_TOWN:
            raise UrbanDriveError(f"preset {self.name}: need 1 <= routes <= final_routes <= {ROUTES_PER_TOWN} "
                                  f"(routes per condition of intermediate and of final policies), not routes = "
                                  f"{self.routes}, final_routes = {self.final_routes}")
        if not self.iter_epochs > 0:
            raise UrbanDriveError(f"preset {self.name}: iter_epochs must be > 0 (epochs of each later iteration's "
                                  f"training set), not {self.iter_epochs}")
        if self.onpolicy_cap < 0 or self.timeout_cap < 0:
            raise UrbanDriveError(f"preset {self.name}: onpolicy_cap and timeout_cap are seconds >= 0 (0: no cap)")
        if not 0 < self.floor_share < self.target_share < 1:
            raise UrbanDriveError(f"preset {self.name}: need 0 < floor_share < target_share < 1")
        try:
            self.gate()
            PolicyConfig(backbone=self.backbone, width=self.width, blocks=self.blocks, image_size=self.image_size,
                         pool=self.pool)
        except UrbanDriveError as exc:
            raise UrbanDriveError(f"preset {self.name}: {exc}") from None
        for key in ("iterations", "seeds", "expert_frames", "expert_every", "onpolicy_frames", "workers", "repetitions"):
            if getattr(self, key) < 1:
                raise UrbanDriveError(f"preset {self.name}: {key} must be at least 1")

    def gate(self) -> Gate:
        """When the learner departs from the expert (HG-DAgger's takeovers, SafeDAgger's head's target)."""
        return Gate(self.depart_steer, self.depart_pedal, self.hg_lateral)

    def criteria(self) -> list[str]:
        return sorted({parse_variant(v).criterion for v in self.variants} - {""}, key=CRITERIA.index)


def preset_names() -> list[str]:
    return sorted(p.stem for p in PRESETS.glob("*.toml"))


def load_preset(name_or_path: str, overrides: list[str] = ()) -> StudyConfig:
    """A preset by name (``scenarios/presets``) or path, with ``key=value`` overrides."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = PRESETS / f"{name_or_path}.toml"
    if not path.is_file():
        raise UrbanDriveError(f"unknown preset {name_or_path!r}; presets are {', '.join(preset_names())} "
                              "(or give a .toml path)")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise UrbanDriveError(f"{path}: {exc}") from exc
    data.setdefault("name", path.stem)
    data.update(assignments(overrides, "--set", StudyConfig))
    for key in ("variants", "conditions"):
        if key in data:
            data[key] = tuple(data[key])
    if isinstance(data.get("blocks"), (list, tuple)):  # "--set blocks=1,1,1,1" gives strings
        data["blocks"] = tuple(int(b) if isinstance(b, str) and b.isdigit() else b for b in data["blocks"])
    return from_dict(StudyConfig, data, str(path))
