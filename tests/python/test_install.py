"""cmake --install puts the module where python3 finds it, with the packsim program beside it."""

import os
import subprocess
import sys

import pytest


@pytest.mark.skipif(not os.environ.get("PACKSIM_BUILD_DIR"), reason="needs the build folder (run through ctest)")
def test_an_installed_module_imports_and_finds_its_program(tmp_path):
    prefix = tmp_path / "prefix"
    # One component, so that the build's own install_manifest.txt (for an uninstall) is kept.
    subprocess.run(["cmake", "--install", os.environ["PACKSIM_BUILD_DIR"], "--prefix", str(prefix), "--component",
                    "Unspecified"], check=True, capture_output=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    assert (site / "packsim" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PACKSIM_PROGRAM")}
    env["PYTHONPATH"] = str(site)
    probe = subprocess.run([sys.executable, "-c", "import packsim; print(packsim.__file__); print(packsim.program())"],
                           capture_output=True, text=True, env=env, cwd=tmp_path, check=True)
    module_file, program = probe.stdout.split()
    assert module_file.startswith(str(site))
    assert program == str(prefix / "bin" / "packsim")
    version = subprocess.run([program, "--version"], capture_output=True, text=True, check=True)
    assert version.stdout.startswith("packsim ")
