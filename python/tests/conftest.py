"""Shared helpers of the Python tests (run by CTest: python/CMakeLists.txt sets
PYTHONPATH to the build tree's package, WRENCHCERT_CLI to the built CLI and
WRENCHCERT_SOURCE_DIR to the source tree)."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("WRENCHCERT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("WRENCHCERT_CLI", str(SOURCE_DIR / "build" / "wrenchcert"))
SEED = SOURCE_DIR / "cases" / "seed" / "seed_force_controlled.json"


def run_cli(*args, cwd=None):
    """Run the built CLI; returns CompletedProcess with bytes stdout/stderr."""
    return subprocess.run([CLI, *map(str, args)], capture_output=True, cwd=cwd, check=False)


def all_cases():
    return sorted((SOURCE_DIR / "cases").rglob("*.json"))


@pytest.fixture
def seed_path():
    return SEED
