"""Learned drivers: a policy (or an ensemble of policies) at the wheel, and mixtures with the expert.

``PolicyFactory`` is the picklable recipe workers build drivers from. ``members`` are the learners of
a stochastic mixture, each an ensemble of checkpoints whose controls are averaged (the (E) variants);
``weights`` their shares and ``expert_weight`` the expert's share (DAgger's beta, SMILe's mixture).
One member is drawn per episode or per step. With ``label`` the expert labels every frame (on-policy
data); the learner's prediction is recorded on every frame, also when the expert executed: the
network's output clipped to the action box, before the drive-time rules. ``drive_rules`` of it with
the driver's gain is what the car executes (or would have, where the expert drove): DA-CS's and
DA-RB's error criteria score that (``urbandrive.algorithms.criteria``).

The drive-time rules are ``urbandrive.policy.rules``; an ensemble's averaging ``urbandrive.policy.ensemble``.

With a ``Gate`` (HG-DAgger, Kelly et al. 2019) the learner drives and the expert takes the wheel when
the learner departs from it - steers away from its label, goes where it brakes or stands where it
goes, or leaves the route's centre line - and hands back when all three are close again; the frames it
drove are ``by_expert``. With a safety head (SafeDAgger, ``urbandrive/policy/safety.py``) the expert
drives every frame the head calls unsafe.

Inside a lockstep worker (``urbandrive/policy/batched.py``) a factory builds drivers whose members
ask the caller's process for their predictions (``RemoteEnsemble``): the caller batches the
questions of all workers into one forward pass.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from urbandrive.errors import UrbanDriveError
from urbandrive.policy.checkpoint import checkpoint_file, load_policy, policy_camera
from urbandrive.policy.config import BRAKE_GAIN, Gate, check_brake_gain
from urbandrive.policy.ensemble import Ensemble, load_ensemble
from urbandrive.policy.rules import drive_rules
from urbandrive.rollouts.drivers import Decision, ExpertDriver, ExpertFactory
from urbandrive.rollouts.worker import ask_caller, in_lockstep_worker

PER = ("episode", "step")


class RemoteEnsemble:
    """An ensemble that lives in the caller's process: ``predict`` asks it (in a lockstep worker)."""

    def __init__(self, runs: tuple[str, ...]):
        self.runs = tuple(runs)

    def predict(self, images: np.ndarray, speeds: np.ndarray, commands: np.ndarray) -> np.ndarray:
        return ask_caller(("predict", self.runs, images, speeds, commands))


class RemoteSafety:
    """A safety head that lives in the caller's process: ``unsafe`` asks it (in a lockstep worker)."""

    def __init__(self, path: str):
        self.path = path

    def unsafe(self, images: np.ndarray, speeds: np.ndarray, commands: np.ndarray) -> np.ndarray:
        return ask_caller(("unsafe", (self.path,), images, speeds, commands))


class PolicyDriver:
    """See the module docstring."""

    def __init__(self, members: list[Ensemble], weights: list[float], expert_weight: float = 0.0,
                 per: str = "episode", label: bool = False, name: str = "policy", gate: Gate | None = None,
                 safety=None, brake_gain: float = BRAKE_GAIN):
        self.members, self.name, self.per, self.label, self.gate = members, name, per, label, gate
        self.brake_gain = brake_gain
        self.safety = safety  # SafetyNet / RemoteSafety, or None
        probs = np.array([expert_weight, *weights], dtype=np.float64)
        self.probs = probs / probs.sum()
        self.expert = ExpertDriver() if (label or expert_weight > 0 or gate or safety) else None
        self.takeover = False  # the gate's expert has the wheel

    def reset(self, rng: np.random.Generator) -> None:
        self.rng = rng
        self.pick = self._draw()
        self.takeover = False

    def _draw(self) -> int:
        return int(self.rng.choice(len(self.probs), p=self.probs))  # 0 = the expert

    def act(self, obs: dict, view) -> Decision:
        pick = self._draw() if self.per == "step" else self.pick
        member = self.members[pick - 1] if pick > 0 else self.members[-1]
        raw = member.predict(obs["image"][None], obs["speed"][:1], np.array([obs["command"]]))[0]
        predicted = np.clip(raw, [-1.0, 0.0, 0.0], [1.0, 1.0, 1.0])  # what the network said (criteria use it)
        expert = self.expert.label(view) if self.expert is not None else None
        own = drive_rules(raw, self.brake_gain)
        if self.gate is not None:
            scale = self.gate.back if self.takeover else 1.0
            self.takeover = self.gate.departs(own, expert, view.lateral_offset, scale)
        elif self.safety is not None:
            self.takeover = bool(self.safety.unsafe(obs["image"][None], obs["speed"][:1],
                                                    np.array([obs["command"]]))[0])
        if pick == 0 or self.takeover:
            return Decision(expert, expert=expert, learner=predicted, by_expert=True)
        return Decision(own, expert=expert, learner=predicted, by_expert=False)


@dataclass(frozen=True)
class PolicyFactory:
    """Picklable recipe of a PolicyDriver (checkpoints are loaded in the process that drives)."""

    members: tuple  # of tuples of checkpoint paths (each an ensemble)
    weights: tuple = ()  # per member; () = equal
    expert_weight: float = 0.0
    per: str = "episode"
    label: bool = False
    device: str = "cpu"
    gate: Gate | None = None  # HG-DAgger: the expert takes over where the learner departs from it
    safety: str = ""  # SafeDAgger: a safety.pt whose head hands the wheel to the expert where it says unsafe
    brake_gain: float = BRAKE_GAIN  # the drive-time rules' brake gain (1: CILRS's agent)

    def __post_init__(self):
        check_brake_gain(self.brake_gain)
        if not self.members or not all(self.members):
            raise UrbanDriveError("a policy driver needs at least one checkpoint")
        if self.per not in PER:
            raise UrbanDriveError(f"mixture per {self.per!r}; choose from {', '.join(PER)}")
        if self.weights and len(self.weights) != len(self.members):
            raise UrbanDriveError("give one mixture weight per member")
        if self.gate is not None and self.safety:
            raise UrbanDriveError("a driver takes either a takeover gate (HG-DAgger) or a safety head (SafeDAgger)")
        if self.expert_weight < 0 or any(w < 0 for w in self.weights) or (
                self.expert_weight + sum(self.weights or [1.0]) <= 0):
            raise UrbanDriveError("mixture weights must be >= 0 and not all zero")

    @property
    def spec(self) -> str:
        gain = "" if self.brake_gain == BRAKE_GAIN else f" (brake x{self.brake_gain:g})"
        return "policy:" + " | ".join(",".join(m) for m in self.members) + gain

    def files(self) -> tuple[Path, ...]:
        """The checkpoint files a worker reads (shipped to workers that do not share this disk)."""
        files = [checkpoint_file(Path(p)) for m in self.members for p in m]
        return tuple(dict.fromkeys(files + ([Path(self.safety)] if self.safety else [])))

    def camera(self) -> dict:
        """The camera settings every member was trained with (``policy_camera``)."""
        return policy_camera(self.files())

    def inference_server(self, device: str = "auto", threads: int | None = None):
        """What answers this driver's workers in a lockstep pool (``rollouts.pool.pool_for``): every
        step's questions of all workers as one batched forward pass here, on ``device`` (with
        ``threads`` CPU threads; None: torch's own)."""
        from urbandrive.policy.batched import InferenceServer  # only the caller's process needs it

        return InferenceServer(device, threads)

    def __call__(self) -> PolicyDriver:
        remote = in_lockstep_worker()
        members = [RemoteEnsemble(m) if remote else load_ensemble(m, self.device) for m in self.members]
        weights = list(self.weights) or [1.0] * len(members)
        safety = None
        if self.safety:
            from urbandrive.policy.safety import SafetyNet

            safety = RemoteSafety(self.safety) if remote else SafetyNet(Path(self.safety), self.device)
        name = ("gated" if self.gate or self.safety else "mixture" if self.expert_weight or len(members) > 1
                else "policy")
        return PolicyDriver(members, weights, self.expert_weight, self.per, self.label, name=name, gate=self.gate,
                            safety=safety, brake_gain=self.brake_gain)


def driver_factory(spec: str):
    """Any driver by spec: the expert kinds, or ``policy:RUN`` (``policy:RUN1,RUN2`` averages an ensemble)."""
    name, _, arg = spec.partition(":")
    if name == "policy":
        if not arg:
            raise UrbanDriveError("policy needs a run folder or checkpoint: policy:RUN (policy:RUN1,RUN2 for an ensemble)")
        runs = tuple(r for r in arg.split(",") if r)
        for r in runs:
            load_policy(Path(r))  # fail here, with the path, rather than in a worker
        return PolicyFactory((runs,))
    try:
        return ExpertFactory.parse(spec)
    except UrbanDriveError as exc:
        raise UrbanDriveError(f"{exc}; or policy:RUN for a trained policy") from None
