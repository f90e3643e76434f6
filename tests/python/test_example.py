"""examples/nb_sweep.py runs as a researcher would run it, and draws its figure."""

import subprocess
import sys

import matplotlib.image

from conftest import ROOT


def test_the_nb_sweep_example_writes_its_figure(tmp_path):
    result = subprocess.run([sys.executable, str(ROOT / "examples" / "nb_sweep.py"), "--quick", "--out",
                             str(tmp_path / "nb")], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "N_B =   1: mean defects" in result.stdout and "N_B =   5: mean defects" in result.stdout
    image = matplotlib.image.imread(tmp_path / "nb" / "defects_vs_nb.png")
    assert image.shape[0] > 300 and image.shape[1] > 500
