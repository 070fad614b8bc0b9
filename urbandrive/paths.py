"""Where the shipped scenario data lives (towns, weathers, routes, presets).

The data is the top-level ``scenarios`` package of this project, shipped inside the wheel as package
data and found through ``importlib.resources``, so an installed (non-editable) urbandrive has it too.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

#: The ``scenarios`` package's folder: a real directory, since ``urbandrive towns build`` and
#: ``urbandrive routes`` write into it.
SCENARIOS = Path(str(files("scenarios")))
TOWNS = SCENARIOS / "towns"
ROUTES = SCENARIOS / "routes"
