"""What the Python tests share: where the build is, and each scenario's default run (the ctest
fixture scenario_defaults writes build/scenario_defaults/<name>/ with the binary itself)."""
import json
import os
import pathlib
import sys

import pytest

BUILD = pathlib.Path(os.environ.get("ROBOSIM_BINARY_DIR", pathlib.Path(__file__).resolve().parents[2] / "build"))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # laws.py


def default_run(name):
    """The folder of the scenario binary's own default run (--check --render none)."""
    folder = BUILD / "scenario_defaults" / name
    if not (folder / "summary.json").exists():
        pytest.skip(f"{folder} is missing: ctest runs the fixture scenario_defaults/{name} first")
    return folder


def default_summary(name):
    with open(default_run(name) / "summary.json") as f:
        return json.load(f)
