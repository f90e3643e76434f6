"""Dumps and analysis from Python: the CLI's reader, writer and analysis on numpy arrays."""

import json

import numpy as np
import pytest

import packsim
from conftest import DICE, HSP, cli


def test_analysis_of_arrays_equals_packsim_analyze_on_the_dump(small_run_dir, tmp_path):
    cli("analyze", small_run_dir / "packing.dump", "--scenario", small_run_dir / "scenario.resolved.toml",
        "--json", tmp_path / "a.json")
    expected = json.loads((tmp_path / "a.json").read_text())
    frame = packsim.read_dump(small_run_dir / "packing.dump")
    scenario = packsim.Scenario.load(small_run_dir / "scenario.resolved.toml")
    a = packsim.analyze(frame.positions, radii=frame.radii, ids=frame.ids, types=frame.types, scenario=scenario)
    assert a.measures == expected
    # Radii default to half the scenario's diameter; a Frame works as the packing too.
    assert packsim.analyze(frame.positions, scenario=scenario).measures == expected
    assert packsim.analyze(frame, scenario=scenario).measures == expected


def test_labels_are_arrays_with_one_value_per_particle(small_run_dir):
    frame = packsim.read_dump(small_run_dir / "packing.dump")
    a = packsim.analyze(frame, scenario=small_run_dir / "scenario.resolved.toml")
    n = len(frame)
    assert a.structure.dtype == np.int8 and a.structure.shape == (n,)
    assert a.interior.dtype == np.bool_ and a.labels["touching_wall"].dtype == np.bool_
    assert a.node_distance_d.dtype == np.float64 and a.node_distance_d.shape == (n,)
    assert a.labels["local_packing_fraction"].shape == (n,)
    assert a.misorientation_deg is None  # spheres
    # The same labels packsim run wrote into packing.dump.
    np.testing.assert_array_equal(a.structure, frame.columns["structure"])
    np.testing.assert_array_equal(a.node_distance_d, frame.columns["node_distance_d"])
    np.testing.assert_array_equal(a.interior, frame.columns["interior"] == 1)


def test_the_ideal_crystal_minus_one_sphere_has_one_vacancy(crystal_run_dir):
    frame = packsim.read_dump(crystal_run_dir / "packing.dump")
    scenario = packsim.Scenario.load(crystal_run_dir / "scenario.resolved.toml")
    full = packsim.analyze(frame, scenario=scenario)
    assert full["vacancies"] == 0 and full["lattice_within_0_05d"] == 1
    # Remove the lowest sphere (the apex node, covered by the ones above it): one vacancy.
    lowest = int(np.argmin(frame.positions[:, 2]))
    keep = np.arange(len(frame)) != lowest
    holed = packsim.analyze(frame.positions[keep], scenario=scenario)
    assert holed["vacancies"] == 1


def test_dice_get_misorientation_labels(tmp_path):
    out = tmp_path / "dice"
    cli("run", DICE, "--set", "particles.count=4", "--out", out)
    frame = packsim.read_dump(out / "packing.dump")
    a = packsim.analyze(frame, scenario=out / "scenario.resolved.toml")
    assert a.structure is None and a.misorientation_deg.shape == (4,)
    np.testing.assert_array_equal(a.misorientation_deg, frame.columns["misorientation_deg"])
    assert np.all(frame.half_extents > 0) and np.all(frame.radii == 0)


def test_write_dump_round_trips_exactly_with_quaternions_and_shapes(tmp_path):
    rng = np.random.default_rng(7)
    n = 6
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    positions = rng.uniform(-1, 1, size=(n, 3))
    half = np.abs(rng.normal(size=(n, 3))) * 1e-3
    packsim.write_dump(tmp_path / "a.dump", positions=positions, quaternions=q, half_extents=half,
                       types=np.array([1, 2, 1, 2, 1, 3]), step=42, columns={"mark": np.arange(n) * 0.5})
    f = packsim.read_dump(tmp_path / "a.dump")
    np.testing.assert_array_equal(f.positions, positions)
    np.testing.assert_array_equal(f.quaternions, q)
    np.testing.assert_array_equal(f.half_extents, half)
    np.testing.assert_array_equal(f.types, [1, 2, 1, 2, 1, 3])
    np.testing.assert_array_equal(f.ids, np.arange(1, n + 1))
    np.testing.assert_array_equal(f.columns["mark"], np.arange(n) * 0.5)
    assert f.step == 42
    # A Frame written again gives the same file.
    packsim.write_dump(tmp_path / "b.dump", f)
    assert (tmp_path / "a.dump").read_bytes() == (tmp_path / "b.dump").read_bytes()


def test_write_dump_keeps_an_existing_file_unless_force(tmp_path):
    p = tmp_path / "x.dump"
    p.write_text("mine")
    with pytest.raises(packsim.InputError, match="exists; use --force"):
        packsim.write_dump(p, positions=np.zeros((1, 3)), radii=0.001)
    assert p.read_text() == "mine"
    packsim.write_dump(p, positions=np.zeros((1, 3)), radii=0.001, force=True)
    assert packsim.read_dump(p).radii[0] == 0.001


def test_read_dump_picks_frames_as_python_indexes(tmp_path):
    out = tmp_path / "traj"
    cli("run", HSP, "--set", "particles.count=6", "--set", "output.trajectory_interval=0.5", "--out", out)
    frames = packsim.read_trajectory(out / "trajectory.dump")
    assert len(frames) > 2
    np.testing.assert_array_equal(packsim.read_dump(out / "trajectory.dump", frame=0).positions, frames[0].positions)
    np.testing.assert_array_equal(packsim.read_dump(out / "trajectory.dump", frame=-2).positions, frames[-2].positions)
    assert [len(f) for f in frames] == sorted(len(f) for f in frames)


@pytest.mark.parametrize("kwargs, message", [
    ({"positions": np.zeros((3, 2)), "radii": 0.001}, "positions must be an N x 3 array"),
    ({"positions": np.zeros((3, 3)), "radii": np.ones(2)}, "radii must have shape (3,)"),
    ({"positions": np.full((1, 3), np.nan), "radii": 0.001}, "positions must be finite"),
    ({"positions": np.zeros((1, 3)), "radii": 0.001, "quaternions": np.zeros((1, 4))}, "quaternions: row 0 is zero"),
    ({"positions": np.zeros((1, 3)), "radii": 0.001, "quaternions": np.array([[2.0, 0, 0, 0]])}, "has norm 2"),
    ({"positions": np.zeros((1, 3)), "radii": 0.001, "types": np.array([0])}, "types must be >= 1"),
    ({"positions": np.zeros((1, 3)), "radii": 0.001, "types": np.array([1.5])}, "types must be an array of integers"),
])
def test_bad_arrays_raise_value_error_naming_the_argument(tmp_path, kwargs, message):
    with pytest.raises(ValueError) as e:
        packsim.write_dump(tmp_path / "bad.dump", **kwargs)
    assert message in str(e.value)
    assert not (tmp_path / "bad.dump").exists()


def test_a_malformed_dump_raises_input_error_with_its_line(tmp_path):
    p = tmp_path / "m.dump"
    p.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                 "ITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 nan 0.1\n")
    with pytest.raises(packsim.InputError) as e:
        packsim.read_dump(p)
    assert str(e.value).startswith(f"{p}:10:")
    assert e.value.problems[0]["line"] == 10


def test_a_missing_dump_raises_input_error(tmp_path):
    with pytest.raises(packsim.InputError, match="no such file"):
        packsim.read_dump(tmp_path / "none.dump")


def test_dice_take_their_sizes_from_the_scenario(tmp_path):
    out = tmp_path / "dice"
    cli("run", DICE, "--set", "particles.count=5", "--out", out)
    cli("analyze", out / "packing.dump", "--scenario", out / "scenario.resolved.toml", "--json", tmp_path / "a.json")
    frame = packsim.read_dump(out / "packing.dump")
    scenario = out / "scenario.resolved.toml"
    a = packsim.analyze(frame.positions, quaternions=frame.quaternions, ids=frame.ids, scenario=scenario)
    assert a.measures == json.loads((tmp_path / "a.json").read_text())
    with pytest.raises(ValueError, match="dice need their orientations"):
        packsim.analyze(frame.positions, scenario=scenario)


def test_a_run_written_again_is_its_packing_dump(small_run_dir, tmp_path):
    packsim.write_dump(tmp_path / "again.dump", packsim.load_run(small_run_dir))
    assert (tmp_path / "again.dump").read_bytes() == (small_run_dir / "packing.dump").read_bytes()


def test_the_vacancy_list_names_the_hole_and_its_cover(crystal_run_dir):
    frame = packsim.read_dump(crystal_run_dir / "packing.dump")
    lowest = int(np.argmin(frame.positions[:, 2]))
    keep = np.arange(len(frame)) != lowest
    a = packsim.analyze(frame.positions[keep], ids=frame.ids[keep], scenario=crystal_run_dir / "scenario.resolved.toml")
    assert len(a.vacancies) == 1
    v = a.vacancies[0]
    assert v["layer"] == 1
    np.testing.assert_allclose(v["position"], frame.positions[lowest], atol=0.05 * 0.005)
    assert frame.ids[lowest] not in v["covering_ids"] and len(v["covering_ids"]) > 0


def test_quaternions_of_six_digits_read_and_analyse_as_the_cli_does(tmp_path):
    out = tmp_path / "dice"
    cli("run", DICE, "--set", "particles.count=4", "--out", out)
    lines = (out / "packing.dump").read_text().splitlines()
    rounded = lines[:9] + [" ".join(w if not 5 <= i <= 8 else f"{float(w):.6f}" for i, w in enumerate(l.split()))
                           for l in lines[9:]]
    (tmp_path / "six.dump").write_text("\n".join(rounded) + "\n")
    cli("analyze", tmp_path / "six.dump", "--scenario", out / "scenario.resolved.toml", "--json", tmp_path / "a.json")
    a = packsim.analyze(packsim.read_dump(tmp_path / "six.dump"), scenario=out / "scenario.resolved.toml")
    assert a.measures == json.loads((tmp_path / "a.json").read_text())


@pytest.mark.parametrize("columns, message", [
    ({"x y": [1.0]}, "one word"),
    ({"": [1.0]}, "one word"),
    ({"radius": [1.0]}, "standard column"),
])
def test_column_names_must_make_a_readable_header(tmp_path, columns, message):
    with pytest.raises(ValueError, match=message):
        packsim.write_dump(tmp_path / "c.dump", positions=np.zeros((1, 3)), radii=0.001, columns=columns)
    assert not (tmp_path / "c.dump").exists()


def test_a_scalar_radius_must_be_finite(tmp_path):
    with pytest.raises(ValueError, match="radii must be finite"):
        packsim.write_dump(tmp_path / "n.dump", positions=np.zeros((2, 3)), radii=np.nan)


def test_frames_are_indexed_as_python_sequences(small_run_dir):
    with pytest.raises(IndexError, match="out of range"):
        packsim.read_dump(small_run_dir / "packing.dump", frame=1)
    with pytest.raises(TypeError):
        packsim.read_dump(small_run_dir / "packing.dump", frame=0.5)


def test_arrays_beside_a_frame_are_refused(small_run_dir):
    f = packsim.read_dump(small_run_dir / "packing.dump")
    with pytest.raises(ValueError, match="not both"):
        packsim.analyze(f, radii=0.001, scenario=small_run_dir / "scenario.resolved.toml")
