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
