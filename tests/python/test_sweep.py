"""Campaigns from Python: packsim sweep, its table as numpy arrays."""

import numpy as np

import packsim
from conftest import HSP


def test_a_sweep_runs_every_point_and_returns_its_table(tmp_path):
    s = packsim.sweep(scenario=HSP, vary={"feed.batch": [1, 2]}, seeds=2, set={"particles.count": 8},
                      out=tmp_path / "c", jobs=2)
    assert s.exit_status == 0
    np.testing.assert_array_equal(s.table["feed.batch"], [1, 1, 2, 2])
    np.testing.assert_array_equal(s.table["seed"], [1, 2, 1, 2])
    assert list(s.table["status"]) == ["settled"] * 4
    np.testing.assert_array_equal(s.table["particles"], 8)
    runs = s.runs()
    assert len(runs) == 4 and all(r.positions.shape == (8, 3) for r in runs)
    assert [r.summary["settings"]["feed"]["batch"] for r in runs] == [1, 1, 2, 2]
    # Seeds 1 and 2 of one batch size are different runs.
    assert not np.array_equal(runs[0].positions, runs[1].positions)
    # A second call runs nothing again and gives the same table.
    again = packsim.sweep(scenario=HSP, vary={"feed.batch": [1, 2]}, seeds=2, set={"particles.count": 8},
                          out=tmp_path / "c", jobs=2)
    np.testing.assert_array_equal(again.table["wall_s"], s.table["wall_s"])


def test_a_bad_sweep_is_an_input_error(tmp_path):
    import pytest
    with pytest.raises(packsim.InputError, match="feed.bach"):
        packsim.sweep(scenario=HSP, vary={"feed.bach": [1, 2]}, out=tmp_path / "c")
