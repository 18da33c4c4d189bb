"""Shared fixtures of the Python tests (run by ctest: tests/CMakeLists.txt sets NSPG_CLI and
PYTHONPATH to the build's `nspg` and package)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
CORRIDOR_PROBLEM = str(SOURCE / "examples" / "centauro_corridor.yaml")
CORRIDOR_SCENARIO = str(SOURCE / "scenarios" / "centauro_corridor.yaml")


@pytest.fixture(scope="session")
def cli():
    """The `nspg` command of the build under test."""
    path = os.environ.get("NSPG_CLI", str(SOURCE / "build" / "nspg"))
    assert os.access(path, os.X_OK), f"no nspg command at {path} (set NSPG_CLI)"
    return path


def run_cli(cli, *args):
    """Runs `nspg ARGS`; its stdout (raises when it fails)."""
    done = subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"nspg {' '.join(args)} failed:\n{done.stderr}"
    return done.stdout


def cli_json(cli, *args):
    return json.loads(run_cli(cli, *args))
# Talos walking the corridor: its stances need NSPG iterations (CENTAURO's pass at the nominal
# projection), so the runs compared below do search.
WALK_SCENARIO = str(SOURCE / "scenarios" / "talos_corridor.yaml")
