"""Saving and loading policies: the state dict with every config that made it, so nothing is guessed.

A training run folder ``RUN`` holds ``policy.pt`` (the best validation checkpoint), ``last.pt`` (for
resuming), ``metrics.csv`` and TensorBoard events. ``load_policy`` accepts a run folder or a ``.pt``.
"""

from __future__ import annotations

import dataclasses
import io
from pathlib import Path

import torch

from urbandrive.config import from_dict
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, shipped
from urbandrive.policy.model import CILRS, SPEED_NORM, PolicyConfig, load_torch_file

FORMAT = "urbandrive-policy"
POLICY_FILE = "policy.pt"
DIVERGED_FILE = "diverged.json"  # a run folder whose training diverged (policy.train): its policy.pt is not the run's
CAMERA_KEYS = ("image_size", "view_ahead", "view_behind", "supersample", "trail", "walker_size", "bar_depth")  # the env
# settings a policy depends on
CAMERA_DEFAULTS = {"supersample": 1, "trail": 0.0, "walker_size": 0.7, "bar_depth": 0.8}  # what data and checkpoints made before a key existed were drawn with


def save_policy(path: Path, model: CILRS, *, env: dict, train: dict, extra: dict | None = None) -> Path:
    payload = {"format": FORMAT, "version": 1, "policy": dataclasses.asdict(model.config), "env": env,
               "train": train, "normalisation": {"pixels": "x / 255", "speed_norm": SPEED_NORM},
               "state_dict": model.state_dict(), **(extra or {})}
    return atomic_write(Path(path), lambda p: torch.save(payload, p))


def read_checkpoint(path: Path) -> dict:
    if (Path(path) / DIVERGED_FILE).is_file():
        raise UrbanDriveError(f"the training run {path} diverged ({Path(path) / DIVERGED_FILE}); its policy.pt is from "
                              f"before, not the run's end: train it again, or give {Path(path) / POLICY_FILE} to use "
                              "that one anyway")
    path = checkpoint_file(path)
    data = shipped(path)  # a worker on another machine gets the checkpoint's bytes from the pool
    if data is None and not path.is_file():
        raise UrbanDriveError(f"no policy at {path}; train one with `urbandrive train --out RUN`")
    payload = load_torch_file(io.BytesIO(data) if data is not None else path, f"policy checkpoint {path}")
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise UrbanDriveError(f"{path} is not an urbandrive policy checkpoint")
    for key in ("policy", "env", "state_dict"):
        if key not in payload:
            raise UrbanDriveError(f"{path} lacks its {key!r} config; it cannot be loaded without guessing")
    payload["path"] = str(path)
    return payload


def checkpoint_file(path: Path) -> Path:
    """The file ``read_checkpoint(path)`` reads (a run folder's ``policy.pt``)."""
    path = Path(path)
    in_folder = path / POLICY_FILE
    return in_folder if path.is_dir() or shipped(in_folder) is not None else path


def load_policy(path: Path, device: str | torch.device = "cpu") -> tuple[CILRS, dict]:
    """The model (eval mode) and the checkpoint's payload (configs) of ``path``."""
    payload = read_checkpoint(path)
    # the weights are in the state dict; checkpoints from before PolicyConfig.pool all averaged, and those
    # from before width / blocks are resnet18 / 34, which ignore them (PolicyConfig's defaults)
    where = payload["path"]
    fix = "it was not saved by this urbandrive's `train`; train the policy again"
    if not isinstance(payload["policy"], dict) or not isinstance(payload["state_dict"], dict):
        raise UrbanDriveError(f"{where}: its 'policy' config or its weights are not tables; {fix}")
    unknown = sorted(set(payload["policy"]) - {f.name for f in dataclasses.fields(PolicyConfig)})
    if unknown:
        raise UrbanDriveError(f"{where}: its policy config has unknown key(s) {', '.join(map(str, unknown))}; "
                              f"{fix}")
    config = from_dict(PolicyConfig, {"pool": "avg", **payload["policy"], "pretrained": ""}, f"{where}'s policy config")
    model = CILRS(config)
    try:
        model.load_state_dict(payload["state_dict"])
    except (RuntimeError, TypeError, AttributeError) as exc:  # missing, unexpected or misshapen tensors
        first = str(exc).strip().splitlines()
        raise UrbanDriveError(f"{where}: its weights do not fit its policy config ({' '.join(first[:2])[:300]}); "
                              f"{fix}") from None
    broken = [k for k, v in model.state_dict().items() if v.is_floating_point() and not torch.isfinite(v).all()]
    if broken:
        raise UrbanDriveError(f"{where}: {len(broken)} weight tensors hold NaN or inf ({', '.join(broken[:2])}, ...): "
                              "a diverged run saved it; train the policy again (e.g. with a lower --lr)")
    return model.to(device).eval(), payload


def agreed_camera(envs: dict, what: str) -> dict:
    """The camera settings (CAMERA_KEYS) of the 'env' configs ``envs`` ({source name: env dict}); every
    source must hold them and they must agree. ``what`` names the sources in the error."""
    cameras = {}
    for name, env in envs.items():
        env = {**CAMERA_DEFAULTS, **env}
        missing = [k for k in CAMERA_KEYS if k not in env]
        if missing:
            raise UrbanDriveError(f"{name} lacks the camera settings {missing} in its 'env' config; make it "
                                  "again with this version")
        cameras[str(name)] = {k: env[k] for k in CAMERA_KEYS}
    if len({tuple(c.values()) for c in cameras.values()}) > 1:
        raise UrbanDriveError(f"the {what} with different cameras: {cameras}; use them separately")
    return next(iter(cameras.values()))


def policy_camera(paths) -> dict:
    """The camera settings the checkpoints at ``paths`` were trained with (an env for them is built
    with these, never with a default)."""
    return agreed_camera({checkpoint_file(p): read_checkpoint(p)["env"] for p in paths}, "policies were trained")
