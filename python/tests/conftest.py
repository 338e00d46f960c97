"""Shared fixtures: the `birp` tool the results are compared with, and the shared data folder.

ctest sets BIRP_CLI and BIRP_SHARED_DIR (python/CMakeLists.txt); without them the suite cannot
compare anything and refuses to run.
"""
import os
import pathlib
import subprocess

import pytest

CLI = os.environ.get("BIRP_CLI")
SHARED = os.environ.get("BIRP_SHARED_DIR")
if not CLI or not pathlib.Path(CLI).is_file():
    raise pytest.UsageError(f"BIRP_CLI must name the birp program (got {CLI!r}): run through ctest")
if not SHARED or not pathlib.Path(SHARED, "data").is_dir():
    raise pytest.UsageError(f"BIRP_SHARED_DIR must name ../shared (got {SHARED!r})")


@pytest.fixture
def motive_take():
    """The real Motive recording in ../shared/data/optitrack (third-party: read in place)."""
    return pathlib.Path(SHARED, "data", "optitrack", "Take 2023-03-29 06.23.40 PM.csv")


@pytest.fixture
def cli(tmp_path):
    """Runs `birp ARGS...` in tmp_path; fails the test on a non-zero exit unless check=False."""

    def run(*args, check=True):
        result = subprocess.run([CLI, *map(str, args)], cwd=tmp_path, capture_output=True,
                                text=True, check=False)
        if check and result.returncode != 0:
            raise AssertionError(f"birp {' '.join(map(str, args))} exited {result.returncode}:\n"
                                 f"{result.stderr}")
        return result

    return run
