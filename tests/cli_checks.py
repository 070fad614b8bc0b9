"""Helpers the bad-input tests share: the CLI run in-process and a store copied to break."""

from __future__ import annotations

import shutil
from pathlib import Path

from urbandrive.cli import main


def refused(capsys, argv: list, *words: str, code: int = 2) -> str:
    """Run the CLI in-process: exit ``code`` and one line of error naming ``words``; returns the line."""
    assert main([str(a) for a in argv]) == code
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("urbandrive: error: "), err
    for w in words:
        assert w in err[0], (w, err[0])
    return err[0]


def copy_store(store: Path, to: Path) -> Path:
    shutil.copytree(store, to)
    return to
