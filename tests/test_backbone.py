"""The sized ResNet backbone (PolicyConfig.backbone "resnet", width / blocks): its shapes, training,
checkpoints, validation and the side-by-side timing of `bench train`. Real torch, small models."""

from __future__ import annotations

import dataclasses

import pytest
import torch
import torchvision

from cameras import OLD
from urbandrive.algorithms.preset import load_preset
from urbandrive.bench.train_bench import parse_candidate, side_by_side
from urbandrive.cli import _backbone_size, parser
from urbandrive.errors import UrbanDriveError
from urbandrive.policy.checkpoint import load_policy, save_policy
from urbandrive.policy.model import CILRS, PolicyConfig
from urbandrive.policy.train import TrainConfig, loss_fn

ENV = OLD  # a camera without the keys added since (CAMERA_DEFAULTS fill them)
SMALL = PolicyConfig(backbone="resnet", width=16, blocks=(1, 1, 1, 1))


def _batch(n=6, size=64, seed=0):
    g = torch.Generator().manual_seed(seed)
    return (torch.randint(0, 256, (n, size, size, 3), dtype=torch.uint8, generator=g),
            torch.rand(n, generator=g) * 10, torch.arange(n) % 4)


def test_width_64_blocks_2222_is_resnet18_layer_for_layer(tmp_path):
    resnet18 = torchvision.models.resnet18(weights=None)
    ours = CILRS(PolicyConfig(backbone="resnet", width=64, blocks=(2, 2, 2, 2))).backbone
    theirs = {k: v.shape for k, v in resnet18.state_dict().items() if not k.startswith("fc.")}
    assert {k: v.shape for k, v in ours.state_dict().items()} == theirs
    assert sum(p.numel() for p in ours.parameters()) == sum(
        p.numel() for n, p in resnet18.named_parameters() if not n.startswith("fc."))
    # --pretrained: resnet18's state dict (fc and all) loads into it and gives resnet18's features
    weights = tmp_path / "resnet18.pt"
    torch.save(resnet18.state_dict(), weights)
    as_resnet18 = PolicyConfig(backbone="resnet", width=64, blocks=(2, 2, 2, 2), pretrained=str(weights))
    loaded = CILRS(as_resnet18).backbone.eval()
    resnet18.fc = torch.nn.Identity()
    x = torch.rand(2, 3, 64, 64)
    with torch.no_grad():
        assert torch.allclose(loaded(x), resnet18.eval()(x), atol=1e-6)
    with pytest.raises(UrbanDriveError, match="does not fit a resnet of width 16"):
        CILRS(dataclasses.replace(SMALL, pretrained=str(weights)))
    with pytest.raises(UrbanDriveError, match="unexpected"):  # more blocks than the backbone has
        CILRS(PolicyConfig(backbone="resnet", width=64, blocks=(1, 1, 1, 1), pretrained=str(weights)))


def test_a_small_backbone_gives_8w_features_and_flattens_by_the_feature_side():
    model = CILRS(SMALL).eval()
    assert model.join[0].in_features == 8 * 16 + 128 and model.speed_out[0].in_features == 128
    assert sum(len(getattr(model.backbone, f"layer{i}")) for i in range(1, 5)) == 4
    with torch.no_grad():
        out = model(*_batch())
    assert out["controls"].shape == (6, 3) and out["speed"].shape == (6,)
    for size, side in ((64, 2), (88, 3)):
        flat = CILRS(PolicyConfig(backbone="resnet", width=8, blocks=(1, 2, 1, 1), image_size=size,
                                  pool="flatten")).eval()
        assert flat.join[0].in_features == 64 * side * side + 128
        with torch.no_grad():
            assert flat(*_batch(2, size))["controls"].shape == (2, 3)
    # resnet18 / resnet34 stay torchvision's, whatever width / blocks say
    assert sum(p.numel() for p in CILRS(PolicyConfig(backbone="resnet18")).backbone.parameters()) == \
        sum(p.numel() for n, p in torchvision.models.resnet18().named_parameters() if not n.startswith("fc."))


def test_a_small_backbone_learns_a_fixed_batch():
    torch.manual_seed(0)
    model = CILRS(dataclasses.replace(SMALL, dropout=0.0)).train()
    image, speed, command = _batch(16)
    batch = {"target": torch.rand(16, 3, generator=torch.Generator().manual_seed(1)), "speed": speed,
             "weight": torch.ones(16)}
    optimiser = torch.optim.Adam(model.parameters(), lr=1e-3)
    losses = []
    for _ in range(40):
        loss, _ = loss_fn(model(image, speed, command), batch, TrainConfig(), "cpu")
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        losses.append(loss.item())
    assert sum(losses[-5:]) / 5 < 0.3 * losses[0], losses


def test_width_and_blocks_survive_a_checkpoint_and_old_checkpoints_load_as_before(tmp_path):
    torch.manual_seed(0)
    model = CILRS(dataclasses.replace(SMALL, pool="flatten"))
    path = save_policy(tmp_path / "small.pt", model, env=ENV, train={})
    loaded, payload = load_policy(path)
    assert payload["policy"]["width"] == 16 and tuple(payload["policy"]["blocks"]) == (1, 1, 1, 1)
    assert loaded.config == model.config and loaded.config.blocks == (1, 1, 1, 1)
    image, speed, command = _batch()
    with torch.no_grad():
        assert torch.equal(loaded(image, speed, command)["controls"], model.eval()(image, speed, command)["controls"])
    # a checkpoint from before the fields: a resnet18, loaded with the defaults (which it ignores)
    legacy = tmp_path / "legacy.pt"
    save_policy(legacy, CILRS(PolicyConfig(backbone="resnet18")), env=ENV, train={})
    data = torch.load(legacy, weights_only=False)
    del data["policy"]["width"], data["policy"]["blocks"]
    torch.save(data, legacy)
    old, _ = load_policy(legacy)
    assert old.config == PolicyConfig(backbone="resnet18")
    assert (old.config.width, old.config.blocks) == (16, (1, 1, 1, 1))


@pytest.mark.parametrize("bad, field", [({"width": 3}, "width"), ({"width": 16.0}, "width"),
                                        ({"width": True}, "width"), ({"blocks": (1, 1, 1)}, "blocks"),
                                        ({"blocks": (1, 0, 1, 1)}, "blocks"), ({"blocks": (1, 1, 1, 1.5)}, "blocks"),
                                        ({"blocks": 2}, "blocks"), ({"width": 99999}, "width"),
                                        ({"blocks": (1, 99999, 1, 1)}, "blocks")])
def test_bad_width_or_blocks_are_refused_by_name(bad, field):
    with pytest.raises(UrbanDriveError, match=rf"^{field} must be"):
        PolicyConfig(backbone="resnet", **bad)


def test_the_cli_and_presets_pass_width_and_blocks():
    args = parser().parse_args(["train", "--data", "d", "--out", "o", "--backbone", "resnet", "--width", "32",
                                "--blocks", "1,2,1,1"])
    assert _backbone_size(args) == {"width": 32, "blocks": (1, 2, 1, 1)}
    assert _backbone_size(parser().parse_args(["train", "--data", "d", "--out", "o"])) == {}
    with pytest.raises(UrbanDriveError, match="--width / --blocks size --backbone resnet"):
        _backbone_size(parser().parse_args(["train", "--data", "d", "--out", "o", "--backbone", "resnet18",
                                            "--width", "16"]))
    with pytest.raises(UrbanDriveError, match="--blocks 1,x"):
        _backbone_size(parser().parse_args(["train", "--data", "d", "--out", "o", "--backbone", "resnet",
                                            "--blocks", "1,x"]))
    preset = load_preset("smoke", ["policy.backbone=resnet", "policy.width=16", "policy.blocks=1,1,1,1"])
    assert (preset.policy.backbone, preset.policy.width, preset.policy.blocks) == ("resnet", 16, (1, 1, 1, 1))
    with pytest.raises(UrbanDriveError, match=r"smoke.toml \[policy\]: blocks must be"):
        load_preset("smoke", ["policy.backbone=resnet", "policy.blocks=1,1"])


def test_bench_candidates_are_timed_side_by_side():
    assert parse_candidate("resnet18") == {"backbone": "resnet18"}
    assert parse_candidate("resnet:16:1,1,1,1") == {"backbone": "resnet", "width": 16, "blocks": (1, 1, 1, 1)}
    for bad in ("resnet", "resnet:16", "resnet18:4", "resnet:x:1,1,1,1"):
        with pytest.raises(UrbanDriveError, match="resnet:WIDTH:B1,B2,B3,B4"):
            parse_candidate(bad)
    image, speed, command = _batch(4, 32)
    batch = {"image": image, "speed": speed, "command": command, "target": torch.rand(4, 3), "weight": torch.ones(4)}
    configs = {s: PolicyConfig(image_size=32, **parse_candidate(s)) for s in ("resnet:4:1,1,1,1", "resnet:8:1,1,1,1")}
    figures = side_by_side(configs, batch, TrainConfig(), torch.device("cpu"), steps=5)
    small, big = figures["resnet:4:1,1,1,1"], figures["resnet:8:1,1,1,1"]
    assert small["steps"] == 5 and small["samples_per_s"] > 0 and small["slowest_round"] <= small["fastest_round"]
    assert small["backbone_params"] < big["backbone_params"] < big["params"]
    assert 0 < small["forward_macs_per_frame"] < big["forward_macs_per_frame"]
