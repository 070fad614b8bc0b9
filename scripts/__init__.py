"""Probes behind the docs' figures, each run from the repo root as ``python -m scripts.NAME``; its
docstring says which figure of docs/*.md it makes. Not part of the package (the tools are CLI
commands: ``urbandrive compare``, ``urbandrive towns build``)."""
