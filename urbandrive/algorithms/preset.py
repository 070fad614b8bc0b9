"""Study presets: typed configs from ``scenarios/presets/<name>.toml`` with CLI overrides (``--set k=v``)."""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from urbandrive.algorithms.criteria import CRITERIA
from urbandrive.algorithms.variants import parse_variant
from urbandrive.benchmark.protocol import (
    CONDITIONS,
    ROUTES_PER_TOWN,
    condition_weathers,
    parse_condition_weathers,
    weathers_driven,
    weathers_per_route,
)
from urbandrive.config import assignments, from_dict
from urbandrive.data.config import CollectConfig, resolve_weathers
from urbandrive.env.config import MAX_SECONDS  # [s] of the episode caps
from urbandrive.errors import UrbanDriveError
from urbandrive.paths import SCENARIOS
from urbandrive.policy.config import BRAKE_GAIN, Gate, PolicyConfig, TrainConfig, check_brake_gain
from urbandrive.rollouts.config import check_inference
from urbandrive.sim.town import resolve_town
from urbandrive.sim.density import DENSITIES

PRESETS = SCENARIOS / "presets"
#: the whole-number keys of a study and the most each may be (more asks for more than any machine holds)
MOST = {"iterations": 100, "seeds": 100, "onpolicy_frames": 100_000_000, "workers": 4096, "repetitions": 100,
        "eval_envs": 1024, "unc_passes": 10_000, "safety_steps": 10_000_000}


#: the nested tables of a preset and the config each is; ``[data]`` is D0's collection
SECTIONS = {"data": CollectConfig, "policy": PolicyConfig, "train": TrainConfig, "gate": Gate}
#: keys of those tables the study sets itself (from its own keys), so a preset may not
SET_BY_STUDY = {"data": {"seed": "seed", "keep_failed": "the kind of collection",
                         "timeout_cap": "timeout_cap and onpolicy_cap"},
                "policy": {"image_size": "data.image_size"},
                "train": {"seed": "seed and the run's name", "split_seed": "seed", "steps": "iter_epochs",
                          "checkpoint_every": "the study (none)"}}


@dataclass(frozen=True)
class StudyConfig:
    name: str
    description: str = ""
    variants: tuple = ("cilrs+", "dagger+", "da-rb+", "da-rb+(e)")
    iterations: int = 3
    seeds: int = 1  # training seeds (each its own chain of iterations; D0 is shared)
    seed: int = 0  # master seed of data collection and evaluation
    # D0: its frames are |D0| and the buffer's size; on-policy collections drive its town, weathers,
    # density, routes and camera, store every step, try no recovery views and keep failed episodes
    data: CollectConfig = field(default_factory=CollectConfig)
    onpolicy_frames: int = 15_000  # frames driven per iteration (the paper: 15 h against 10 h of D0)
    onpolicy_cap: float = 0.0  # [s] > 0: on-policy episodes end after this long, so a learner that stalls
    # spends the iteration's frames on more starts and junctions, not one long wait; 0: NoCrash's timeout
    policy: PolicyConfig = field(default_factory=PolicyConfig)  # its image_size is data.image_size
    # iteration 0 (BC on D0); "last" epoch, not "best": D0's held-out loss stopped the quick preset's BC
    # at epoch 1 while driving kept improving to epoch 12
    train: TrainConfig = field(default_factory=lambda: TrainConfig(keep="last"))
    iter_epochs: float = 2.0  # later iterations: epochs of their training set (rows, recovery views
    # included), from the previous policy, so the budget grows with the aggregated data (at least 1 step)
    # sampling
    target_share: float = 0.13  # kept share of on-policy frames in iteration 1 (2 h of 15 h)
    floor_share: float = 0.03  # stop when the kept share falls below this (0.5 h of 15 h)
    unc_passes: int = 100  # dropout passes of the unc criterion
    beta: float = 0.0  # DAgger's expert share of control (0: the learner drives, as the paper's code)
    gate: Gate = field(default_factory=Gate)  # HG-DAgger's takeovers and SafeDAgger's head's target
    safety_steps: int = 400  # SafeDAgger: Adam steps of the safety head on the policy's frozen features
    smile_rate: float = 0.3  # SMILe's mixing rate a (our choice; the paper does not give it)
    dart_trace: float = 0.0  # > 0: rescale DART's covariance to this trace (its prior); 0: as fitted
    brake_gain: float = BRAKE_GAIN  # every learner's drive-time brake gain, on-policy and in the benchmark
    # (1: CILRS's agent's rules; policy/config.py)
    # benchmark
    conditions: tuple = ("train", "nw", "nt", "ntw")
    new_town: str = "town02"  # the town of nt and ntw: town02, town03 (the ring town) or a .net.xml
    eval_density: str = "dense"
    routes: int = 10  # per condition, for intermediate iterations' policies
    final_routes: int = 25  # per condition, for each variant's final policy and the expert
    repetitions: int = 1  # evaluation runs: passes over every route (the report's spread is over them)
    # condition -> its own weather list, of its split (default: the whole split; NoCrash's two new
    # weathers: weathers = { nw = ["wet_sunset", "soft_rain_sunset"] })
    weathers: dict[str, tuple[str, ...]] = field(default_factory=dict)
    weathers_per_route: int = 1  # of its condition's weathers each route is driven in per run; 0 (or "all"
    # in a preset): every one, as NoCrash counts episodes (Train: 25 routes x 4 weathers)
    timeout_cap: float = 0.0  # [s] > 0 shortens every episode (smoke runs only)
    blocked: float = 0.0  # [s] > 0: a benchmark episode that stands this long where the expert would drive
    # ends as failure "blocked" (urbandrive.benchmark.blocked); 0: NoCrash's timeout only
    workers: int = 2  # rollout / expert-benchmark processes
    eval_envs: int = 8  # envs a learned policy drives at once (one batched forward pass) in the benchmark
    eval_groups: int = 1  # ... taking turns in this many groups (urbandrive.rollouts.lockstep; 1: all at once)
    eval_inference: str = "batched"  # batched (eval_envs lockstep envs) or worker (each of `workers` processes
    # runs the policy itself, one frame at a time: urbandrive.rollouts.pool.pool_for)

    def __post_init__(self):
        for v in self.variants:
            parse_variant(v)
        bad = [c for c in self.conditions if c not in CONDITIONS]
        if bad:
            raise UrbanDriveError(f"preset {self.name}: unknown condition(s) {bad}; choose from {', '.join(CONDITIONS)}")
        try:
            resolve_town(self.new_town)
        except UrbanDriveError as exc:
            raise UrbanDriveError(f"preset {self.name}: new_town: {exc}") from exc
        if not 1 <= self.routes <= self.final_routes <= ROUTES_PER_TOWN:
            raise UrbanDriveError(f"preset {self.name}: need 1 <= routes <= final_routes <= {ROUTES_PER_TOWN} "
                                  f"(routes per condition of intermediate and of final policies), not routes = "
                                  f"{self.routes}, final_routes = {self.final_routes}")
        if not self.iter_epochs > 0:
            raise UrbanDriveError(f"preset {self.name}: iter_epochs must be > 0 (epochs of each later iteration's "
                                  f"training set), not {self.iter_epochs}")
        check_brake_gain(self.brake_gain, f"preset {self.name}: brake_gain")
        try:
            weathers_per_route(self.weathers_per_route)
            if not isinstance(self.weathers, dict):
                raise UrbanDriveError(f"weathers = {self.weathers!r}: give a table of condition = [weather names]")
            condition_weathers(self.conditions, self.weathers)
        except UrbanDriveError as exc:
            raise UrbanDriveError(f"preset {self.name}: {exc}") from None
        for key in ("onpolicy_cap", "timeout_cap"):
            if not 0 <= getattr(self, key) <= MAX_SECONDS:
                raise UrbanDriveError(f"preset {self.name}: onpolicy_cap and timeout_cap are seconds >= 0 and at most "
                                      f"{MAX_SECONDS:g} (0: no cap), not {key} {getattr(self, key)}")
        if not 0 <= self.blocked <= MAX_SECONDS:
            raise UrbanDriveError(f"preset {self.name}: blocked {self.blocked}: seconds >= 0 and at most "
                                  f"{MAX_SECONDS:g} (0: off)")
        if not 0 < self.floor_share < self.target_share < 1:
            raise UrbanDriveError(f"preset {self.name}: need 0 < floor_share < target_share < 1")
        ranges = {"iter_epochs": (0.0, 1000.0, "epochs"), "beta": (0.0, 1.0, "a share"),
                  "smile_rate": (0.0, 1.0, "a share"), "dart_trace": (0.0, 1e6, "a trace (0: as fitted)")}
        for key, (low, high, what) in ranges.items():
            value = getattr(self, key)
            if not (low <= value <= high) or (key in ("iter_epochs", "smile_rate") and value == low):
                raise UrbanDriveError(f"preset {self.name}: {key} {value}: {what} in "
                                      f"{'(' if key in ('iter_epochs', 'smile_rate') else '['}{low:g}, {high:g}]")
        if self.eval_density not in DENSITIES:
            raise UrbanDriveError(f"preset {self.name}: eval_density {self.eval_density!r}: choose one of "
                                  f"{', '.join(DENSITIES)}")
        if self.seed < 0:
            raise UrbanDriveError(f"preset {self.name}: seed {self.seed}: a whole number >= 0")
        if self.policy.image_size != self.data.image_size:
            raise UrbanDriveError(f"preset {self.name}: policy.image_size {self.policy.image_size} is set by "
                                  f"data.image_size ({self.data.image_size}); set that one")
        check_inference(self.eval_inference, f"preset {self.name}: eval_inference")
        if not 1 <= self.eval_groups <= self.eval_envs:
            raise UrbanDriveError(f"preset {self.name}: eval_groups {self.eval_groups}: a whole number in "
                                  f"1..eval_envs ({self.eval_envs})")
        for key, most in MOST.items():
            if not 1 <= getattr(self, key) <= most:
                raise UrbanDriveError(f"preset {self.name}: {key} {getattr(self, key)}: at least 1, at most {most:,}")
        if self.data.frames < 1 or self.data.every < 1:
            raise UrbanDriveError(f"preset {self.name}: data.frames and data.every must be at least 1")

    def weather_lists(self) -> dict[str, tuple[str, ...]]:
        """Each condition's weathers (its split's, or the preset's ``weathers`` list)."""
        return condition_weathers(self.conditions, self.weathers)

    def episodes_per_route(self) -> int:
        """Benchmark episodes one route index gives per evaluation run, over every condition."""
        return sum(weathers_driven(len(w), self.weathers_per_route) for w in self.weather_lists().values())

    def criteria(self) -> list[str]:
        return sorted({parse_variant(v).criterion for v in self.variants} - {""}, key=CRITERIA.index)


def preset_names() -> list[str]:
    return sorted(p.stem for p in PRESETS.glob("*.toml"))


def load_preset(name_or_path: str, overrides: list[str] = ()) -> StudyConfig:
    """A preset by name (``scenarios/presets``) or path, with ``key=value`` overrides; a key of a nested
    table is written ``table.key`` (``train.lr=1e-4``)."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = PRESETS / f"{name_or_path}.toml"
    if not path.is_file():
        raise UrbanDriveError(f"unknown preset {name_or_path!r}; presets are {', '.join(preset_names())} "
                              "(or give a .toml path)")
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise UrbanDriveError(f"{path}: {exc}") from exc
    except UnicodeDecodeError as exc:
        raise UrbanDriveError(f"preset {path} is not UTF-8 text (byte {exc.start}); save it as UTF-8 TOML") from None
    data.setdefault("name", path.stem)
    return study_config(data, overrides, str(path))


def study_config(data: dict, overrides: list[str] = (), where: str = "study config") -> StudyConfig:
    """A StudyConfig from a preset's dict (nested tables as dicts) with ``--set`` overrides."""
    data = {k: dict(v) if k in SECTIONS and isinstance(v, dict) else v for k, v in data.items()}
    top = [o for o in overrides if "." not in o.partition("=")[0]]
    own = {"weathers": parse_condition_weathers, "weathers_per_route": weathers_per_route}  # not key=value scalars
    data.update(assignments([o for o in top if o.partition("=")[0].strip() not in own], "--set", StudyConfig))
    for item in top:
        key, _, value = item.partition("=")
        if key.strip() in own:
            data[key.strip()] = own[key.strip()](value.strip())
    if data.get("weathers_per_route") == "all":
        data["weathers_per_route"] = 0
    if isinstance(data.get("weathers"), dict):
        data["weathers"] = {k: tuple(v) if isinstance(v, list) else v for k, v in data["weathers"].items()}
    for item in overrides:
        key, _, value = item.partition("=")
        section, dot, sub = key.strip().partition(".")
        if not dot:
            continue
        if section not in SECTIONS:
            raise UrbanDriveError(f"--set {item!r}: no table {section!r}; the tables are {', '.join(SECTIONS)}")
        table = data.setdefault(section, {})
        if not isinstance(table, dict):
            raise UrbanDriveError(f"{where}: {section} must be a table of keys")
        table.update(assignments([f"{sub}={value}"], f"--set [{section}]", SECTIONS[section]))
    for key in ("variants", "conditions"):
        if key in data:
            if isinstance(data[key], str):  # "a, b" as from --set
                data[key] = [v.strip() for v in data[key].split(",") if v.strip()]
            if not isinstance(data[key], (list, tuple)):
                raise UrbanDriveError(f"{where}: {key} = {data[key]!r} must be a list of names")
            data[key] = tuple(data[key])
    for section, cls in SECTIONS.items():
        table = data.get(section, {})
        if not isinstance(table, dict):
            raise UrbanDriveError(f"{where}: {section} must be a table ([{section}] with keys of {cls.__name__})")
        taken = sorted(set(table) & set(SET_BY_STUDY.get(section, {})))
        if taken:
            raise UrbanDriveError(f"{where}: [{section}] {', '.join(taken)}: set by the study (from "
                                  f"{'; '.join(SET_BY_STUDY[section][k] for k in taken)}), not by a preset")
        if "weathers" in table:  # a split, "all" or names (each checked)
            names = table["weathers"]
            if not isinstance(names, (str, list, tuple)):
                raise UrbanDriveError(f"{where} [{section}]: weathers = {names!r} must be train, new, all or a list "
                                      "of weather names")
            table["weathers"] = resolve_weathers(names if isinstance(names, str) else ",".join(map(str, names)))
        if isinstance(table.get("blocks"), (list, tuple)):  # "--set policy.blocks=1,1,1,1" gives strings
            table["blocks"] = tuple(int(b) if isinstance(b, str) and b.isdigit() else b for b in table["blocks"])
        base = StudyConfig.__dataclass_fields__[section].default_factory()
        if section == "policy":  # after "data" (SECTIONS' order), which is a CollectConfig by now
            table["image_size"] = data["data"].image_size
        try:
            data[section] = from_dict(cls, {**dataclasses.asdict(base), **table}, f"{where} [{section}]")
        except UrbanDriveError as exc:
            if f"[{section}]" in str(exc):
                raise
            raise UrbanDriveError(f"{where} [{section}]: {exc}") from None
    return from_dict(StudyConfig, data, where)
