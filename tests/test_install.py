"""A non-editable install carries everything: the wheel holds the towns, weathers, routes and presets,
and installed into a fresh venv outside the checkout it evaluates and makes every env id."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

from urbandrive import ENV_IDS

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    source = out / "source"  # a copy, so the build's own folders stay out of the checkout
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(".git", ".venv", "build", "runs", "reports",
                                                                 "__pycache__", "*.egg-info", ".pytest_cache"))
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", str(source), "--no-deps", "--no-build-isolation",
                           "-w", str(out), "-q"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    (path,) = out.glob("urbandrive-*.whl")
    return path


def test_the_wheel_ships_every_scenario_file(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = {p.relative_to(REPO).as_posix() for p in (REPO / "scenarios").rglob("*")
               if p.is_file() and "__pycache__" not in p.parts}
    assert shipped and shipped <= names, sorted(shipped - names)
    assert any(n.startswith("experts/") for n in names)


@pytest.mark.slow
def test_a_fresh_venv_with_the_wheel_evaluates_and_makes_every_env(wheel, tmp_path):
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = env_dir / "bin" / "python"
    # the dependencies come from this interpreter's site-packages (a path entry: its .pth files,
    # among them the editable install of this checkout, are not run); urbandrive itself from the wheel
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                          capture_output=True, text=True, check=True).stdout.strip()
    Path(site, "deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    done = subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "-q", str(wheel)],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    run = dict(cwd=tmp_path, capture_output=True, text=True, timeout=900,
               env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
    code = ("import gymnasium as gym, urbandrive, urbandrive.paths as p\n"
            "print(urbandrive.__file__); print(p.SCENARIOS)\n"
            f"for env_id in {sorted(ENV_IDS)!r}:\n"
            "    env = gym.make(env_id, density='empty', warmup_s=1.0); env.reset(seed=0); env.close()\n"
            "print('made')\n")
    done = subprocess.run([str(python), "-c", code], **run)
    assert done.returncode == 0, done.stderr
    module, scenarios, made = done.stdout.strip().splitlines()[-3:]
    assert module.startswith(site) and scenarios.startswith(site) and made == "made", done.stdout
    done = subprocess.run([str(env_dir / "bin" / "urbandrive"), "evaluate", "--driver", "expert", "--conditions", "train,nt", "--routes", "1",
                           "--density", "empty", "--timeout-cap", "60", "--workers", "1", "--out", "ev",
                           "--no-progress", "--json"], **run)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    assert summary["episodes"] == 2  # one route of town01 and one of town02
    assert (tmp_path / "ev" / "episodes.parquet").is_file()


@pytest.mark.slow
def test_the_readme_gym_example_runs_as_written(tmp_path):
    text = (REPO / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    words = done.stdout.split()  # success, failure cause ("" on success), route completion
    assert words[0] == "True" and len(words) == 2 and 0.9 <= float(words[-1]) <= 1.0
