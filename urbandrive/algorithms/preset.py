"""Study presets: typed configs from ``scenarios/presets/<name>.toml`` with CLI overrides (``--set k=v``)."""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from urbandrive.algorithms.criteria import CRITERIA
from urbandrive.algorithms.strategies.registry import settings_tables, strategy_class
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
        "eval_envs": 1024}
#: flat keys of a study that are keys of a variant kind's table ``[KIND]`` now, and where: a preset (or --set)
#: may still give them flat, and a study.json written with them resumes
MOVED = {"target_share": ("critical", "target_share"), "floor_share": ("critical", "floor_share"),
         "unc_passes": ("critical", "unc_passes"), "beta": ("dagger", "beta"), "safety_steps": ("safe", "steps"),
         "smile_rate": ("smile", "rate"), "dart_trace": ("dart", "trace")}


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
    # variant -> its own number of training seeds, for the variants that need more than ``seeds`` (the
    # paper's Table 4: variant_seeds = { "cilrs+" = 3, "dagger+" = 3, "da-rb+" = 3 })
    variant_seeds: dict[str, int] = field(default_factory=dict)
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
    # each variant kind's own keys: kind -> its Settings, the preset's table [KIND] (strategies/<kind module>)
    kinds: dict = field(default_factory=lambda: {kind: cls() for kind, cls in settings_tables().items()})
    gate: Gate = field(default_factory=Gate)  # HG-DAgger's takeovers and SafeDAgger's head's target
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
        if not self.iter_epochs <= 1000:
            raise UrbanDriveError(f"preset {self.name}: iter_epochs {self.iter_epochs}: epochs in (0, 1000]")
        tables = settings_tables()
        wrong = sorted(k for k, v in self.kinds.items() if k not in tables or not isinstance(v, tables[k]))
        if wrong:
            raise UrbanDriveError(f"preset {self.name}: kinds holds each kind's table ({', '.join(tables)}), each its "
                                  f"strategy's Settings, not {sorted(self.kinds)} (wrong: {wrong})")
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
        self._check_variant_seeds()
        if self.data.frames < 1 or self.data.every < 1:
            raise UrbanDriveError(f"preset {self.name}: data.frames and data.every must be at least 1")

    def _check_variant_seeds(self) -> None:
        if not isinstance(self.variant_seeds, dict):
            raise UrbanDriveError(f"preset {self.name}: variant_seeds = {self.variant_seeds!r}: give a table of "
                                  'variant = seeds, e.g. { "da-rb+" = 3 }')
        names = {parse_variant(v).name for v in self.variants}
        for name, n in self.variant_seeds.items():
            if parse_variant(name).name not in names:
                raise UrbanDriveError(f"preset {self.name}: variant_seeds names {name!r}, which is not among its "
                                      f"variants ({', '.join(self.variants)})")
            if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MOST["seeds"]:
                raise UrbanDriveError(f"preset {self.name}: variant_seeds {name} = {n!r}: a whole number of training "
                                      f"seeds, at least 1, at most {MOST['seeds']}")

    def seeds_of(self, variant: str) -> int:
        """Training seeds of ``variant``: its ``variant_seeds`` entry, else ``seeds``."""
        name = parse_variant(variant).name
        own = {parse_variant(k).name: n for k, n in self.variant_seeds.items()}
        return own.get(name, self.seeds)

    def max_seeds(self) -> int:
        """The most training seeds any variant of the study has."""
        return max((self.seeds_of(v) for v in self.variants), default=self.seeds)

    def weather_lists(self) -> dict[str, tuple[str, ...]]:
        """Each condition's weathers (its split's, or the preset's ``weathers`` list)."""
        return condition_weathers(self.conditions, self.weathers)

    def episodes_per_route(self) -> int:
        """Benchmark episodes one route index gives per evaluation run, over every condition."""
        return sum(weathers_driven(len(w), self.weathers_per_route) for w in self.weather_lists().values())

    def table(self, kind: str):
        """The Settings of variant kind ``kind`` (its preset table ``[KIND]``)."""
        return self.kinds[kind] if kind in self.kinds else strategy_class(kind).Settings()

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


def parse_variant_seeds(text: str) -> dict[str, int]:
    """``--set variant_seeds=cilrs+:3,da-rb+:3``: each variant's training seeds."""
    out = {}
    for item in (i.strip() for i in text.split(",") if i.strip()):
        name, colon, n = item.rpartition(":")
        if not colon or not n.strip().isdigit():
            raise UrbanDriveError(f"--set variant_seeds={text}: give VARIANT:SEEDS pairs, comma-separated "
                                  "(e.g. cilrs+:3,da-rb+:3)")
        out[name.strip()] = int(n)
    return out


def study_config(data: dict, overrides: list[str] = (), where: str = "study config") -> StudyConfig:
    """A StudyConfig from a preset's dict (nested tables as dicts) with ``--set`` overrides."""
    kinds = settings_tables()
    tables = {**SECTIONS, **kinds}
    data = {k: dict(v) if k in tables and isinstance(v, dict) else v for k, v in data.items()}
    overrides = [_moved(o) for o in overrides]
    for key in [k for k in data if k in MOVED]:
        table, sub = MOVED[key]
        into = data.setdefault(table, {})
        if not isinstance(into, dict) or sub in into:
            raise UrbanDriveError(f"{where}: {key} is [{table}] {sub}; give it once, in that table")
        into[sub] = data.pop(key)
    if "kinds" in data or any(o.partition("=")[0].strip() == "kinds" for o in overrides):
        raise UrbanDriveError(f"{where}: kinds is not a key; each kind's keys are its own table "
                              f"({', '.join(f'[{k}]' for k in kinds)})")
    top = [o for o in overrides if "." not in o.partition("=")[0]]
    own = {"weathers": parse_condition_weathers, "weathers_per_route": weathers_per_route,  # not key=value scalars
           "variant_seeds": parse_variant_seeds}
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
        if section not in tables:
            raise UrbanDriveError(f"--set {item!r}: no table {section!r}; the tables are {', '.join(tables)}")
        table = data.setdefault(section, {})
        if not isinstance(table, dict):
            raise UrbanDriveError(f"{where}: {section} must be a table of keys")
        table.update(assignments([f"{sub}={value}"], f"--set [{section}]", tables[section]))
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
        if section == "policy":  # after "data" (SECTIONS' order), which is a CollectConfig by now
            table["image_size"] = data["data"].image_size
        study_default = StudyConfig.__dataclass_fields__[section].default_factory()  # train: keep "last"
        data[section] = _table(cls, table, f"{where} [{section}]", study_default)
    data["kinds"] = {kind: _table(cls, data.pop(kind, {}), f"{where} [{kind}]") for kind, cls in kinds.items()}
    return from_dict(StudyConfig, data, where)


def _moved(override: str) -> str:
    """``--set KEY=VALUE`` with a flat key of MOVED as its table's ``TABLE.KEY=VALUE``."""
    key, eq, value = override.partition("=")
    if key.strip() not in MOVED:
        return override
    table, sub = MOVED[key.strip()]
    return f"{table}.{sub}{eq}{value}"


def _table(cls: type, table, where: str, base=None):
    """The dataclass ``cls`` of a preset's table: ``base``'s values (default: ``cls``'s defaults) with the
    table's keys; an error of ``cls``'s own checks names ``where``."""
    if not isinstance(table, dict):
        raise UrbanDriveError(f"{where} must be a table of keys of {cls.__name__}")
    try:
        return from_dict(cls, {**dataclasses.asdict(cls() if base is None else base), **table}, where)
    except UrbanDriveError as exc:
        if where in str(exc):
            raise
        raise UrbanDriveError(f"{where}: {exc}") from None
