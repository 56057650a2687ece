"""Shared fixtures of the Python module's tests (run by CTest: tests/CMakeLists.txt).

CTest sets PYTHONPATH to <build>/python (the module) and VDSIM_BINARY to the CLI built beside it,
so every test compares the module with the CLI of the same build on the same config.
"""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs the vdsim CLI of this build; returns the CompletedProcess (fails on a non-zero exit
    unless check=False)."""
    binary = os.environ.get("VDSIM_BINARY", str(ROOT / "build/release/vdsim"))

    def run(*args, check=True):
        p = subprocess.run([binary, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        if check and p.returncode != 0:
            raise AssertionError(f"vdsim {' '.join(map(str, args))} exited {p.returncode}:\n"
                                 f"{p.stdout}\n{p.stderr}")
        return p

    return run
