"""Shared fixtures of the Python module's tests: the packsim program and small scenarios."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HSP = ROOT / "scenarios" / "hsp-spheres.toml"
DICE = ROOT / "scenarios" / "corner-dice.toml"


def packsim_bin() -> str:
    import packsim
    return os.environ.get("PACKSIM_BIN") or packsim.program()


def cli(*args, check=True, cwd=None):
    """Runs the packsim program; returns the CompletedProcess (text output)."""
    result = subprocess.run([packsim_bin(), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check and result.returncode != 0:
        raise AssertionError(f"packsim {' '.join(map(str, args))} exited {result.returncode}:\n{result.stderr}")
    return result


@pytest.fixture(scope="session")
def small_run_dir(tmp_path_factory):
    """The default scenario cut to 30 spheres, run by the CLI once for the session."""
    out = tmp_path_factory.mktemp("cli") / "hsp30"
    cli("run", HSP, "--set", "particles.count=30", "--out", out)
    return out


@pytest.fixture(scope="session")
def crystal_run_dir(tmp_path_factory):
    """The default scenario cut to 35 spheres, run by the CLI once for the session: the
    headline case of tests/run/run_driver_test.cpp, a perfect crystal on its seeds. (At 30
    the last sphere of seed 1 lands over an open node of the layer below, a vacancy with one
    sphere over it: the top of a run at e = 0.1 is rough.)"""
    out = tmp_path_factory.mktemp("cli") / "hsp35"
    cli("run", HSP, "--set", "particles.count=35", "--out", out)
    return out
