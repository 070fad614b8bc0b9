"""How every job of urbandrive resumes: a collection's store, a study, a training run, an evaluation.

A job's folder holds its settings, written when it begins (``store.json``, ``study.json``,
``train.json``, ``evaluation.json``). Run again in that folder, the job continues only when asked to
(``--resume``: ``refuse_without_resume``) and only with the settings it began with
(``refuse_other_settings`` names each key that differs); a settings file an older urbandrive wrote
is first read with the defaults of keys added since, by the job that knows them. What a job has done
is its own record, each piece written atomically so that an interruption loses at most the work in
flight: a store's index file per episode, a study's ``done.json`` per stage, a training run's
``last.pt`` per epoch, an evaluation's log line per episode (``episodes.partial.jsonl``).

A training run compares its settings key by key inside each block (``policy.train.check_resume``):
where it runs may change on a resume (``RESUMABLE``), and a key its run lacks is one an older
version did not record.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from urbandrive.errors import UrbanDriveError


def differing(have: Mapping, want: Mapping) -> list[str]:
    """The keys whose values differ between settings read from a file (``have``) and those of this run
    (``want``, compared as they read back from JSON: tuples as lists)."""
    want = json.loads(json.dumps(want))
    return sorted(k for k in set(have) | set(want) if have.get(k) != want.get(k))


def refuse_other_settings(folder: Path, have: Mapping, want: Mapping, what: str, fix: str) -> None:
    """An UrbanDriveError naming the keys ``differing`` when ``what`` (a job) in ``folder`` began with
    other settings; ``fix`` says what to do instead."""
    diff = differing(have, want)
    if diff:
        raise UrbanDriveError(f"{folder} holds {what} begun with other settings ({', '.join(diff)} differ); {fix}")


def refuse_without_resume(folder: Path, what: str, resume: bool) -> None:
    """An UrbanDriveError when ``folder`` holds ``what`` (a job) and ``resume`` is not asked for."""
    if not resume:
        raise UrbanDriveError(f"{folder} holds {what}; pass --resume to continue it or choose another --out")
