"""Shared fixtures: the source tree, the ggk binary of the same build, a maze and its samples."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("GGK_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("GGK_BINARY", str(SOURCE / "build" / "bin" / "ggk"))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def maze_path():
    return str(SOURCE / "data" / "mazes" / "sutton.txt")


def run_ggk(*args):
    """Runs the ggk command line; returns stdout, fails the test with stderr on a non-zero exit."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, f"ggk {' '.join(map(str, args))}: {done.stderr}"
    return done.stdout
