"""Training's random draws come from independent streams of one seed function (``stream_seed``)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import torch

from urbandrive.errors import UrbanDriveError
from urbandrive.policy.train import STREAMS, stream_seed


def test_every_seed_stream_and_epoch_draws_its_own_numbers():
    keys = list(itertools.product(range(4), STREAMS, range(6)))
    seeds = [stream_seed(*k) for k in keys]
    assert len(set(seeds)) == len(keys) and all(0 <= s < 2**63 for s in seeds)
    assert stream_seed(3, "order", 2) == stream_seed(3, "order", 2)  # a resumed epoch draws as the first time
    # seed + epoch gave training seed s in epoch e + 1 the shuffle of seed s + 1 in epoch e
    for s, e in itertools.product(range(3), range(3)):
        one, other = (torch.Generator().manual_seed(stream_seed(a, "order", b)) for a, b in ((s, e + 1), (s + 1, e)))
        assert not torch.equal(torch.randperm(500, generator=one), torch.randperm(500, generator=other))
    draws = [np.random.default_rng(stream_seed(0, k)).random(1000) for k in STREAMS]  # uncorrelated streams
    assert np.abs(np.corrcoef(draws) - np.eye(len(STREAMS))).max() < 0.15
    with pytest.raises(UrbanDriveError, match="unknown random stream 'shuffle'"):
        stream_seed(0, "shuffle")
